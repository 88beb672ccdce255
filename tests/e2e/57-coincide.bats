#!/usr/bin/env bats
# Coinciding traces (issue 12): tmq-gen cones at --n 12 is an integer-grid map
# with cone pairs on one iso-line, so traces of two cones coincide and the
# T-mesh has strips of width 0 between them. At alpha 45 the straight route
# finds a separatrix (cone node 53 to 56) with no straight segment in its
# homotopy class, and its displacement across depends on no ILP variable: no
# separation row can exist for it. tmq-quantize solve --mesh used to stop there
# (exit 7) before trying tmq-embed's run, which embeds that quantization by the
# chord route; now the first solve is accepted with no separation row.

load helpers

setup() {
  require_pipe_tools tmq-gen
}

@test "coincide: cones --n 12 at alpha 45: solve --mesh adds no row, tmq-embed by the chord route, every layout check passes" {
  run_tool 0 tmq-gen cones --n 12 -o "$tmpdir/c.obj"
  trace_solve "$tmpdir/c.obj" 45 "$tmpdir/c"
  [[ "$stderr" == *"stats: separation_rounds 0"* ]] || fail "$stderr"
  [[ "$stderr" == *"stats: embedding_check tmq-embed"* ]] || fail "$stderr"
  run_tool 0 tmq-embed "$tmpdir/c.q.tmesh" "$tmpdir/c.obj" --prefix "$tmpdir/c" --stats
  [[ "$stderr" == *"stats: chord_route 1"* ]] || fail "$stderr"
  layout_passes "$tmpdir/c"
  [[ "$output" != *" fail"* ]] || fail "$output"
}

# cones --n 14 at alpha 45, the smallest of the family that failed the README pipe: coinciding
# traces put T-mesh nodes of one point of the input into two consecutive layout nodes of a
# separatrix, and the chord route picked that point for both (cells of no width on the surface),
# then, past that, a layout node's point further along the line of a patch side past its corner,
# so that the piece to it crossed the separatrix along that side (three separatrices in one
# point). tmq-quantize solve --mesh gave up after 2 rounds, exit 8 (the old build: "no route of
# tmq-embed embeds it").
@test "coincide: cones --n 14 at alpha 45 passes the README pipe by the chord route, #P 2176, every check passes" {
  run_tool 0 tmq-gen cones --n 14 -o "$tmpdir/c.obj"
  trace_solve "$tmpdir/c.obj" 45 "$tmpdir/c"
  [[ "$stderr" == *"stats: embedding_check tmq-embed"* ]] || fail "$stderr"
  run_tool 0 tmq-embed "$tmpdir/c.q.tmesh" "$tmpdir/c.obj" --prefix "$tmpdir/c" --stats
  [[ "$stderr" == *"stats: chord_route 1"* ]] || fail "$stderr"
  run_tool 0 tmq-metrics layout "$tmpdir/c.layout" "$tmpdir/c-quads.obj" --json
  python3 - "$output" <<'PY' || fail "$output"
import json, sys
m = json.loads(sys.argv[1])
assert m["patches"] == 2176, m["patches"]
assert m["quad_base_complex_patches"] == m["patches"], m
assert m["d_max"] <= 45, m["d_max"]
PY
  layout_passes "$tmpdir/c"
}
