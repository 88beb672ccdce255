#!/usr/bin/env bats
# Patch corners wider than 180 degrees on the surface at cones (issues 12, 17):
#  * tmq-gen --twist-cones reproduces one (the parametrization unchanged, the
#    surface twisted round a cone) and the README pipe passes every check on it;
#  * the shared duck, repaired by tmq-repair (skipped without the data), whose
#    cone at input vertex 3462 has a corner of 221 degrees on the surface (91
#    in the chart): tmq-embed bends the separatrices round it (corner_bend.h)
#    and the README pipe passes every check at alpha 5 and 15;
#  * the shared spherer's integer-grid map (its own quads at alpha 15, tmq-gen
#    --from-quads; skipped without the data) at alpha 45: a corner of 260
#    degrees on the surface at a cone whose separatrices run along mesh edges
#    (d 45), the nearest other cone 5.7 grid units away; tmq-embed bends it and
#    tmq-quantize solve --mesh adds no row for the embedding (it added 2).

load helpers

setup() {
  require_tool tmq-gen
  require_tool tmq-trace
  require_tool tmq-quantize
  require_tool tmq-embed
  require_tool tmq-metrics
}

# The README pipe on $1 at alpha $2, outputs with prefix $3; then tmq-metrics layout on them.
readme_pipe() {
  run_tool 0 bash -c "tmq-trace --alpha $2 '$1' | tmq-quantize solve - --mesh '$1' | tmq-embed - '$1' --prefix '$3' --stats"
  run_tool 0 tmq-metrics layout "$3.layout" "$3-quads.obj"
  assert_output --partial "all checks pass"
}

@test "corner: tmq-gen --twist-cones widens a patch corner at a cone to 240 degrees, UVs unchanged; the README pipe passes" {
  run_tool 0 tmq-gen cube --n 4 --sub 4 -o "$tmpdir/cube.obj"
  run_tool 0 tmq-gen cube --n 4 --sub 4 --twist-cones 1 -v -o "$tmpdir/twisted.obj"
  local widest
  widest=$(sed -n 's/.*cones twisted (vertices moved, widest patch corner on the surface): [0-9]* ([0-9]*, \([0-9.]*\) degrees).*/\1/p' <<<"$stderr")
  [[ -n "$widest" ]] || fail "no twist reported: $stderr"
  awk -v w="$widest" 'BEGIN { exit !(w > 200) }' || fail "widest corner $widest degrees"
  # the same parametrization: faces and UVs unchanged, positions moved
  cmp <(grep -E '^(vt|f) ' "$tmpdir/cube.obj") <(grep -E '^(vt|f) ' "$tmpdir/twisted.obj")
  ! cmp -s <(grep '^v ' "$tmpdir/cube.obj") <(grep '^v ' "$tmpdir/twisted.obj")
  run_tool 2 tmq-gen cube --twist-cones 99
  readme_pipe "$tmpdir/twisted.obj" 15 "$tmpdir/tw"
}

@test "corner: the repaired shared duck passes the README pipe with every check at alpha 5 and 15 (its 221-degree cone corner bent)" {
  require_shared_data seamless/duck_miq_4_param.obj
  run_tool 0 tmq-repair "$SHARED_DATA/seamless/duck_miq_4_param.obj" -o "$tmpdir/duck.obj"
  local a
  for a in 5 15; do
    run_tool 0 bash -c "tmq-trace --alpha $a '$tmpdir/duck.obj' | tmq-quantize solve - --mesh '$tmpdir/duck.obj' | tmq-embed - '$tmpdir/duck.obj' --prefix '$tmpdir/duck-$a' --stats"
    local ends
    ends=$(sed -n 's/^tmq-embed: stats: split_corner_ends //p' <<<"$stderr")
    ((ends >= 1)) || fail "alpha $a: no end moved or bent: $stderr"
    run_tool 0 tmq-metrics layout "$tmpdir/duck-$a.layout" "$tmpdir/duck-$a-quads.obj"
    assert_output --partial "all checks pass"
  done
}

@test "corner: the shared spherer's integer-grid map at alpha 45: cone corners bent along grid lines, no separation row for the embedding, every check passes" {
  require_shared_data seamless/spherer-param.obj
  local src="$SHARED_DATA/seamless/spherer-param.obj"
  run_tool 0 bash -c "tmq-trace --alpha 15 '$src' | tmq-quantize solve - --mesh '$src' | tmq-embed - '$src' --prefix '$tmpdir/q'"
  run_tool 0 tmq-gen --from-quads "$tmpdir/q-quads.obj" -o "$tmpdir/igm.obj"
  run_tool 0 bash -c "tmq-trace --alpha 45 '$tmpdir/igm.obj' | tmq-quantize solve - --mesh '$tmpdir/igm.obj' --stats -o '$tmpdir/igm.q.tmesh'"
  grep -qx "tmq-quantize: stats: separation_rows_embedding 0" <<<"$stderr" || fail "rows for the embedding: $stderr"
  run_tool 0 tmq-embed "$tmpdir/igm.q.tmesh" "$tmpdir/igm.obj" --prefix "$tmpdir/igm" --stats
  local ends
  ends=$(sed -n 's/^tmq-embed: stats: split_corner_ends //p' <<<"$stderr")
  ((ends >= 1)) || fail "no end moved or bent: $stderr"
  run_tool 0 tmq-metrics layout "$tmpdir/igm.layout" "$tmpdir/igm-quads.obj"
  assert_output --partial "all checks pass"
}
