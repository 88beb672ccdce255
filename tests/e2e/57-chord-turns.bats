#!/usr/bin/env bats
# The chord route's third choice of the layout nodes' points (issue 12,
# node_turns.h): the shared block through tmq-param --feature-angle 40 at
# alpha 35 (skipped without the data). A separatrix leaves a cone along a strip
# of quantized width 0 (1.03 wide in the parametrization) and must cross it to
# end past its far side; the second choice (first and last pieces along the
# cones' directions) crossed it next to the cone, between two nodes 0.26 apart:
# a turn of 76 degrees at a crossing node whose corner then spanned 180.9
# degrees in the chart, an inverted quad, and tmq-quantize solve --mesh added an
# embedding row (561 patches). Chosen along each separatrix at once with no turn
# past 45 degrees where one can be avoided, it crosses where its nodes are 2.8
# apart: tmq-embed takes the first (optimal) quantization, 554 patches.
# At alpha 45 a strip 3.19 wide lies between a separatrix and its end cone, its
# nodes at most 0.87 apart along it: every crossing between two grid points
# turns by 74 degrees or more (a corner of 182.3 degrees at a crossing node, two
# embedding rows, 513 patches). The third choice also takes points between a
# node's two grid points across the strip (strip_points.h), and the separatrix
# crosses it node by node: no row, 475 patches.

load helpers

setup() {
  require_pipe_tools tmq-param
  require_shared_data plain/block.off
}

# $tmpdir/b.obj: the shared block through tmq-param --feature-angle 40, once for both tests
# (helpers.bash: once)
block_param() {
  run_tool 0 tmq-param "$SHARED_DATA/plain/block.off" --feature-angle 40 -o "$tmpdir/b.obj"
}

@test "chord turns: shared block with --feature-angle 40 at alpha 35: no embedding row, the chord route with no sharp turns at its nodes, every layout check passes, same bytes again" {
  once block-param block_param
  trace_solve_no_rows "$tmpdir/b.obj" 35 "$tmpdir/b"
  [[ "$(stat_value quantize embedding_check)" == tmq-embed ]] || fail "$stderr"
  run_tool 0 tmq-embed "$tmpdir/b.q.tmesh" "$tmpdir/b.obj" --prefix "$tmpdir/b" --stats
  [[ "$(stat_value embed chord_route)" == 1 ]] || fail "$stderr"
  [[ "$(stat_value embed chord_turns)" == 1 ]] || fail "$stderr"
  [[ "$stderr" == *"warning: embedded by the chord route"*"no separatrix turns by more than 45 degrees"* ]] || fail "$stderr"
  layout_passes "$tmpdir/b" --tmesh "$tmpdir/b.q.tmesh" --input "$tmpdir/b.obj"
  [[ "$output" =~ \#P\ +554 ]] || fail "$output"
  [[ "$output" == *"check no inverted quad"*"pass"* ]] || fail "$output"
  [[ "$output" != *" fail"* ]] || fail "$output"
  embeds_same_again "$tmpdir/b.q.tmesh" "$tmpdir/b.obj" "$tmpdir/b"
}

@test "chord turns: shared block with --feature-angle 40 at alpha 45: no embedding row, the chord route's nodes between their grid points across a wide strip of q = 0, every layout check passes" {
  once block-param block_param
  trace_solve_no_rows "$tmpdir/b.obj" 45 "$tmpdir/b"
  run_tool 0 tmq-embed "$tmpdir/b.q.tmesh" "$tmpdir/b.obj" --prefix "$tmpdir/b" --stats
  [[ "$(stat_value embed chord_turns)" == 1 ]] || fail "$stderr"
  layout_passes "$tmpdir/b" --tmesh "$tmpdir/b.q.tmesh" --input "$tmpdir/b.obj"
  [[ "$output" =~ \#P\ +475 ]] || fail "$output"
  [[ "$output" == *"check d_max <= alpha"*"pass"* ]] || fail "$output"
  [[ "$output" != *" fail"* ]] || fail "$output"
}
