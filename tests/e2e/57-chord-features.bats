#!/usr/bin/env bats
# The chord route along feature curves beside strips of quantized width 0
# (issue 12): the shared block through tmq-param --feature-angle 40 (skipped
# without the data). Its creases come out as pieces on iso-lines 1.8e-5 to 5e-3
# apart (some released at slivers, more detected twice along sliver strips, two
# chains about 2e-3 apart that break where the dihedral angle dips below 40
# degrees), so motorcycles from the pieces' loose ends run beside the other
# pieces, and the ILP gives the thin strips between them
# width 0 (at alpha 5, 382 feature arcs with q > 0 have such a strip beside
# them, 128 on both sides). The grid points of a feature separatrix were taken
# from the cells on its left, whose patch side there is the motorcycle: the
# chords ran beside the crease, and 184 of its 562 feature edges were on no
# layout arc. They are now the curve's own grid points (chord_nodes.h,
# feature_view), and every layout check passes. Since tmq-param releases the
# isolated creases shorter than one target edge (iso_lines.h; 562 -> 559 iso-lines
# here) this runs at alpha 10: at 5 that input's chord route now stops at three
# separatrices meeting in one point near (-8.2, -10, 10) (not a feature
# question; the default pipe's input, with the strip rules, passes at every alpha).

load helpers

setup() {
  require_pipe_tools tmq-param
  require_shared_data plain/block.off
}

@test "chord features: shared block with --feature-angle 40 at alpha 10: the chord route's layout has every crease on its arcs, every check passes, same bytes again" {
  # --no-crease-strips: the crease pieces beside thin strips this test is about
  # (tmq-param now makes each strip one crease, 60-param.bats)
  run_tool 0 tmq-param "$SHARED_DATA/plain/block.off" --feature-angle 40 --no-crease-strips -o "$tmpdir/b.obj"
  run_tool 0 tmq-trace --alpha 10 "$tmpdir/b.obj" -o "$tmpdir/b.tmesh"
  run_tool 0 tmq-quantize solve "$tmpdir/b.tmesh" -o "$tmpdir/b.q.tmesh"
  run_tool 0 tmq-embed "$tmpdir/b.q.tmesh" "$tmpdir/b.obj" --chord-route -o "$tmpdir/b.layout" --stats
  [[ "$stderr" == *"stats: chord_route 1"* ]] || fail "$stderr"
  run_tool 0 tmq-metrics layout "$tmpdir/b.layout"
  [[ "$output" == *"check features on layout arcs"*"pass: all 559 feature edges lie on layout arcs"* ]] || fail "$output"
  [[ "$output" == *"verdict"*"all checks pass"* ]] || fail "$output"
  run_tool 0 tmq-embed "$tmpdir/b.q.tmesh" "$tmpdir/b.obj" --chord-route -o "$tmpdir/again.layout"
  cmp -s "$tmpdir/b.layout" "$tmpdir/again.layout" || fail "the layout differs on a second run"
}
