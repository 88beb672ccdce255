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
# the ILP's first solution (50 patches) embeds.

load helpers

setup() {
  require_tool tmq-gen
  require_tool tmq-trace
  require_tool tmq-quantize
  require_tool tmq-embed
  require_tool tmq-metrics
}

@test "zero-strip corner: icosa --widths random --zero-strips 2 --seed 5 at alpha 35 and 45 embeds the ILP's first solution (no embedding row), every check passes" {
  run_tool 0 tmq-gen icosa --widths random --zero-strips 2 --seed 5 -o "$tmpdir/iz.obj"
  local a rows
  for a in 35 45; do
    run_tool 0 bash -c "tmq-trace --alpha $a '$tmpdir/iz.obj' | tmq-quantize solve - --mesh '$tmpdir/iz.obj' --stats -o '$tmpdir/q$a.tmesh'"
    rows=$(sed -n 's/^tmq-quantize: stats: separation_rows_embedding //p' <<<"$stderr")
    [[ "$rows" == 0 ]] || fail "alpha $a: separation_rows_embedding '$rows'"
    run_tool 0 tmq-embed "$tmpdir/q$a.tmesh" "$tmpdir/iz.obj" --prefix "$tmpdir/iz$a"
    run_tool 0 tmq-metrics layout "$tmpdir/iz$a.layout" "$tmpdir/iz$a-quads.obj" --tmesh "$tmpdir/q$a.tmesh"
    assert_line --regexp '^verdict +all checks pass$'
    assert_line --regexp '^check quad mesh base complex = #P +pass'
    assert_line --regexp '^#P +50$'
  done
}
