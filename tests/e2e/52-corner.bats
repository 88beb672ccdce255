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
  require_pipe_tools tmq-gen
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
  readme_pipe "$tmpdir/twisted.obj" 15 "$tmpdir/tw" --stats
  layout_passes "$tmpdir/tw"
}

@test "corner: the repaired shared duck passes the README pipe with every check at alpha 5 and 15 (its 221-degree cone corner bent)" {
  require_shared_data seamless/duck_miq_4_param.obj
  run_tool 0 tmq-repair "$SHARED_DATA/seamless/duck_miq_4_param.obj" -o "$tmpdir/duck.obj"
  local a
  for a in 5 15; do
    readme_pipe "$tmpdir/duck.obj" "$a" "$tmpdir/duck-$a" --stats
    local ends
    ends=$(stat_value embed split_corner_ends)
    ((ends >= 1)) || fail "alpha $a: no end moved or bent: $stderr"
    layout_passes "$tmpdir/duck-$a"
  done
}

@test "corner: the shared spherer's integer-grid map at alpha 45: cone corners bent along grid lines, no separation row for the embedding, every check passes" {
  require_shared_data seamless/spherer-param.obj
  local src="$SHARED_DATA/seamless/spherer-param.obj"
  readme_pipe "$src" 15 "$tmpdir/q"
  run_tool 0 tmq-gen --from-quads "$tmpdir/q-quads.obj" -o "$tmpdir/igm.obj"
  trace_solve_no_rows "$tmpdir/igm.obj" 45 "$tmpdir/igm"
  run_tool 0 tmq-embed "$tmpdir/igm.q.tmesh" "$tmpdir/igm.obj" --prefix "$tmpdir/igm" --stats
  local ends
  ends=$(stat_value embed split_corner_ends)
  ((ends >= 1)) || fail "no end moved or bent: $stderr"
  layout_passes "$tmpdir/igm"
}
