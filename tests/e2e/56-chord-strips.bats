#!/usr/bin/env bats
# The chord route where separatrices run along strips of quantized width 0
# (issue 12): the shared rocker arm through tmq-param at alpha 5 (skipped
# without the data). Its separatrices wind round the arm and have no straight
# segment in their homotopy class, so tmq-embed takes the chord route; some run
# along strips of q = 0 whose layout nodes each merge a T-mesh node on either
# side. Picked by node id alone, those points zig-zagged across the strips
# (patch corners of 0.4 and 179.6 degrees in the parametrization, an inverted
# quad, and tmq-quantize solve --mesh gave up after 50 separation rounds);
# chosen to keep the separatrices short (node_points.h), the README pipe passes
# with no separation round. Since the ninth session tmq-param's default
# (each handle loop's holonomy the nearest quarter turn after the cone
# cancellation) no longer winds the arm's iso-lines, and its layout at alpha 5
# embeds straight; --keep-handle-holonomy gives the winding input again.

load helpers

setup() {
  require_pipe_tools tmq-param
  require_shared_data plain/rocker-arm.obj
}

@test "chord strips: shared rocker arm at alpha 5: solve --mesh accepts the first solve, tmq-embed by the chord route, every layout check passes, same bytes again" {
  run_tool 0 tmq-param --keep-handle-holonomy "$SHARED_DATA/plain/rocker-arm.obj" -o "$tmpdir/r.obj"
  trace_solve "$tmpdir/r.obj" 5 "$tmpdir/r"
  [[ "$stderr" == *"stats: separation_rounds 0"* ]] || fail "$stderr"
  [[ "$stderr" == *"stats: embedding_check tmq-embed"* ]] || fail "$stderr"
  run_tool 0 tmq-embed "$tmpdir/r.q.tmesh" "$tmpdir/r.obj" --prefix "$tmpdir/r" --stats
  [[ "$stderr" == *"stats: chord_route 1"* ]] || fail "$stderr"
  [[ "$stderr" == *"warning: embedded by the chord route"* ]] || fail "$stderr"
  layout_passes "$tmpdir/r"
  [[ "$output" == *"check no inverted quad"*"pass"* ]] || fail "$output"
  [[ "$output" != *" fail"* ]] || fail "$output"
  embeds_same_again "$tmpdir/r.q.tmesh" "$tmpdir/r.obj" "$tmpdir/r"
}
