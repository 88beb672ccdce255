#!/usr/bin/env bats
# A cone one quad off a strip of width 0 (issue 12): tmq-gen icosa --widths random --zero-strips 2
# --seed 5 (480 triangles). Two separatrices into cone vertex 49 start at cones on the strip, where
# each shares its edge of UV length 0 with another separatrix; tmq-embed moves such ends apart
# across the strip (strip_separation.h). Run straight from the strip's side to cone 49, they
# arrived there 10-11 degrees off their old directions and a patch corner at 49 widened from 163.5
# to 185.1 degrees on the surface while the crossings were matched; no disk round 49 could bend it
# back (the strip's triangles have no area in the charts), so tmq-quantize solve --mesh added 6
# (alpha 35) and 4 (alpha 45) embedding rows and gave 60 patches. Now the moved ends go back onto
# their old lines right after the strip (strip_rejoin.h), cone 49's corners stay as they were, and
# the ILP's first solution (50 patches) embeds. Also: an end along the second edge of a zero-area
# face's corner (genus2 --zero-strips 3 --seed 5), measured at the corner's end (vertex_wedges.h).

load helpers

setup() {
  require_pipe_tools tmq-gen
}

# The README pipe's first two stages on mesh $1 at alpha $2 into $tmpdir/$3.q.tmesh: no embedding
# row; then tmq-embed and tmq-metrics layout on it: every check passes, #P is $4.
first_solution_embeds() {
  trace_solve_no_rows "$1" "$2" "$tmpdir/$3"
  run_tool 0 tmq-embed "$tmpdir/$3.q.tmesh" "$1" --prefix "$tmpdir/$3"
  layout_passes "$tmpdir/$3" --tmesh "$tmpdir/$3.q.tmesh"
  assert_line --regexp '^check quad mesh base complex = #P +pass'
  assert_line --regexp "^#P +$4\$"
}

@test "zero-strip corner: icosa --widths random --zero-strips 2 --seed 5 at alpha 35 and 45 embeds the ILP's first solution (no embedding row), every check passes" {
  run_tool 0 tmq-gen icosa --widths random --zero-strips 2 --seed 5 -o "$tmpdir/iz.obj"
  local a
  for a in 35 45; do first_solution_embeds "$tmpdir/iz.obj" "$a" "iz$a" 50; done
}

# tmq-gen genus2 --zero-strips 3 --seed 5: a valence-3 cone on a strip of width 0 whose three
# separatrix ends reach it along edges of a face of zero area in the charts; the end along that
# face's second edge was measured at the face's start, so two ends seemed to leave at one place and
# a patch corner measured 180 degrees on the surface (90 in the chart) instead of 90 (2 embedding
# rows at alpha 35 and 45; seed 7 the same, 1 row).
@test "zero-strip corner: genus2 --zero-strips 3 --seed 5 at alpha 35 embeds the ILP's first solution (an end along a zero-area face's edge measured where it is)" {
  run_tool 0 tmq-gen genus2 --zero-strips 3 --seed 5 -o "$tmpdir/g.obj"
  first_solution_embeds "$tmpdir/g.obj" 35 g 42
}
