#!/usr/bin/env bats
# tmq-embed --relax-passes N (tools/embed/separatrix_relax.h, issue 14): every
# arc redrawn inside its two patches as a level line of their cotangent-harmonic
# map where that samples better quads, a pass kept only if MSJ_avg rises and
# msj_min does not fall. The layout (nodes, arcs, patches, d) stays; only where
# the arcs run moves.
#  * tmq-gen cube --twist-cones 2 quantized by arc length: MSJ_avg 0.9558 (min
#    0.237) as embedded, 0.9733 after one pass, 0.9735 (min 0.522) after two;
#  * the shared rocker arm through tmq-param at alpha 15 (skipped without the
#    data): 0.9473 -> 0.9490 after one pass (min 0.3812 -> 0.3813), the same
#    153 patches and d_max (measured).

load helpers

setup() {
  require_tool tmq-embed tmq-trace tmq-gen tmq-metrics
}

stat_of() { stat_value embed "$1"; }

@test "relax: the twisted cube: two passes raise MSJ_avg from 0.956 to >= 0.973 with the same layout, every check passing, same bytes again" {
  tmq-gen cube --twist-cones 2 -o "$tmpdir/tc.obj"
  tmq-trace --alpha 15 "$tmpdir/tc.obj" | quantize_by_length >"$tmpdir/tc.tmesh"
  run_tool 0 tmq-embed "$tmpdir/tc.tmesh" "$tmpdir/tc.obj" --prefix "$tmpdir/a" --stats
  local before=$(stat_of msj_avg) k=$(stat_of quad_resolution) min=$(stat_of msj_min)
  [[ "$(stat_of relax_passes_kept)" == 0 ]]
  awk -v s="$before" 'BEGIN { exit !(s < 0.96) }' || fail "as embedded: msj_avg $before"
  run_tool 0 tmq-embed "$tmpdir/tc.tmesh" "$tmpdir/tc.obj" --prefix "$tmpdir/b" --stats --relax-passes 2
  awk -v s="$(stat_of msj_avg)" 'BEGIN { exit !(s >= 0.973) }' || fail "relaxed: msj_avg $(stat_of msj_avg)"
  awk -v s="$(stat_of msj_min)" -v b="$min" 'BEGIN { exit !(s >= b) }' || fail "relaxed: msj_min $(stat_of msj_min), before $min"
  [[ "$(stat_of relax_passes_kept)" == 2 ]] || fail "$(stat_of relax_passes_kept) passes kept"
  [[ "$(stat_of relax_msj_before)" == "$before" ]]
  [[ "$(stat_of quad_resolution)" == "$k" ]]
  [[ "$(stat_of patches)" == 6 && "$(stat_of d_max)" == 0 ]]
  run_tool 0 tmq-metrics layout "$tmpdir/b.layout" "$tmpdir/b-quads.obj"
  assert_output --partial "all checks pass"
  # the arcs moved; nodes, arcs and patches did not
  ! cmp -s "$tmpdir/a.layout" "$tmpdir/b.layout"
  diff <(sed -n '/^nodes/,/^separatrices/p' "$tmpdir/a.layout") <(sed -n '/^nodes/,/^separatrices/p' "$tmpdir/b.layout")
  diff <(sed -n '/^separatrices/,/^arcs/p' "$tmpdir/a.layout") <(sed -n '/^separatrices/,/^arcs/p' "$tmpdir/b.layout")
  diff <(sed -n '/^patches/,$p' "$tmpdir/a.layout") <(sed -n '/^patches/,$p' "$tmpdir/b.layout")
  run_tool 0 tmq-embed "$tmpdir/tc.tmesh" "$tmpdir/tc.obj" --prefix "$tmpdir/c" --relax-passes 2
  cmp "$tmpdir/b.layout" "$tmpdir/c.layout"
  cmp "$tmpdir/b-quads.obj" "$tmpdir/c-quads.obj"
}

@test "relax: --relax-passes takes 0 to 10; the plain cube's squares keep their arcs" {
  tmq-gen cube -o "$tmpdir/c.obj"
  tmq-trace --alpha 15 "$tmpdir/c.obj" | quantize_by_length >"$tmpdir/c.tmesh"
  run_tool 2 tmq-embed "$tmpdir/c.tmesh" "$tmpdir/c.obj" --relax-passes 11
  run_tool 2 tmq-embed "$tmpdir/c.tmesh" "$tmpdir/c.obj" --relax-passes -1
  run_tool 0 tmq-embed "$tmpdir/c.tmesh" "$tmpdir/c.obj" --prefix "$tmpdir/c" --relax-passes 3 --stats
  [[ "$(stat_of relax_passes_kept)" == 0 && "$(stat_of relax_arcs_moved)" == 0 ]] || fail "$stderr"
  [[ "$(stat_of relax_msj_before)" == "$(stat_of msj_avg)" ]] || fail "$stderr"
  run_tool 0 tmq-embed "$tmpdir/c.tmesh" "$tmpdir/c.obj" --prefix "$tmpdir/d"
  cmp "$tmpdir/c.layout" "$tmpdir/d.layout"
}

@test "relax: shared rocker arm at alpha 15, the plain Dirichlet map (--param-dirichlet): one pass raises MSJ_avg to >= 0.9489 with the same patches, d_max and no lower msj_min" {
  require_tool tmq-param tmq-quantize
  require_shared_data plain/rocker-arm.obj
  run_tool 0 tmq-param "$SHARED_DATA/plain/rocker-arm.obj" -o "$tmpdir/r.obj"
  trace_solve "$tmpdir/r.obj" 15 "$tmpdir/r"
  # (with the default weighted map the rocker arm's MSJ_avg is 0.960 already and a pass is not kept)
  run_tool 0 tmq-embed "$tmpdir/r.q.tmesh" "$tmpdir/r.obj" --prefix "$tmpdir/a" --stats --param-dirichlet
  local before=$(stat_of msj_avg) patches=$(stat_of patches) dmax=$(stat_of d_max) min=$(stat_of msj_min)
  run_tool 0 tmq-embed "$tmpdir/r.q.tmesh" "$tmpdir/r.obj" --prefix "$tmpdir/b" --stats --relax-passes 1 --param-dirichlet
  awk -v s="$(stat_of msj_avg)" -v b="$before" 'BEGIN { exit !(s >= 0.9489 && s > b) }' ||
    fail "relaxed: msj_avg $(stat_of msj_avg), before $before"
  awk -v s="$(stat_of msj_min)" -v b="$min" 'BEGIN { exit !(s >= b) }' || fail "relaxed: msj_min $(stat_of msj_min), before $min"
  [[ "$(stat_of patches)" == "$patches" && "$(stat_of d_max)" == "$dmax" ]]
  run_tool 0 tmq-metrics layout "$tmpdir/b.layout" "$tmpdir/b-quads.obj"
  assert_output --partial "all checks pass"
}
