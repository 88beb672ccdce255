#!/usr/bin/env bats
# Cones a hair off each other's iso-lines (issue 12; float-rounded UVs of integer-grid maps):
#  * tmq-gen --hair-strips gives strips of width 2^-21 where --zero-strips would give 0;
#  * the shared duck, repaired by tmq-repair (skipped without the data), at alpha 25: its cone at
#    input vertex 9314 (a fold repaired there) has a patch corner of 286 degrees on the surface (90
#    in the chart), and the separatrix from cone 9 whose end there the corner split moves passes
#    cones 2^-21 off its iso-line; the moved end's piece swept over them (another homotopy class:
#    "the developed displacement does not match its target vertex", so no end was moved and two
#    quads inverted). Now the piece is bent round them (bent_route.h) and the ILP's first
#    solution embeds: tmq-quantize solve --mesh adds no embedding row.

load helpers

setup() {
  require_pipe_tools tmq-gen
}

@test "corner-hair: tmq-gen --hair-strips gives strips of width 2^-21 (not with --zero-strips); the README pipe passes" {
  run_tool 0 tmq-gen cube --n 4 --hair-strips 2 --twist-cones 1 --seed 1 -v -o "$tmpdir/c.obj"
  [[ "$stderr" == *"strips (widths 4.76837158203125e-07..1, 2 of width 2^-21)"* ]] || fail "widths not reported: $stderr"
  run_tool 2 tmq-gen cube --n 4 --hair-strips 1 --zero-strips 1
  [[ "$stderr" == *"not both"* ]] || fail "no usage message: $stderr"
  readme_pipe "$tmpdir/c.obj" 25 "$tmpdir/c"
  layout_passes "$tmpdir/c"
}

@test "corner-hair: the repaired shared duck at alpha 25 embeds the ILP's first solution (its 286-degree cone corner split past cones a hair away)" {
  require_shared_data seamless/duck_miq_4_param.obj
  run_tool 0 tmq-repair "$SHARED_DATA/seamless/duck_miq_4_param.obj" -o "$tmpdir/duck.obj"
  trace_solve_no_rows "$tmpdir/duck.obj" 25 "$tmpdir/q"
  run_tool 0 tmq-embed "$tmpdir/q.q.tmesh" "$tmpdir/duck.obj" --prefix "$tmpdir/d" --quads 3000
  layout_passes "$tmpdir/d"
  assert_output --partial "285 patches"
}
