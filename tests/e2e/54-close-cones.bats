#!/usr/bin/env bats
# Reflex patch corners at cones with another singular vertex close by (issue 12):
# the shared horse (integer-grid map, skipped without the data) at alpha 45 has
# two valence-3 cones 1.41 chart units apart, each with about 345 degrees of
# surface angle, joined by a separatrix of d 45; the first (optimal) quantization
# puts a corner of 257 degrees on the surface at one of them. The input's triangles
# there are as large as that distance, so no corner bend fits (corner_bend.h:
# its disk must stay inside the distance to the other cone and be more than
# twice the first ring). tmq-embed splits the edges at such cones near them
# (cone_rings.h) and embeds the first solution, so tmq-quantize solve --mesh
# needs no embedding row (it added 2, and the layout had 405 patches, not 345).

load helpers

setup() {
  require_pipe_tools
}

@test "close cones: the shared horse's first quantization at alpha 45 embeds, with the edges at its close cones split; every check passes" {
  require_shared_data seamless/horsers-param-full-seamless_2018.obj
  local src="$SHARED_DATA/seamless/horsers-param-full-seamless_2018.obj"
  # the first solution only: solve --mesh adds rows only where tmq-embed refuses it
  trace_solve "$src" 45 "$tmpdir/h" --max-rounds 0
  run_tool 0 tmq-embed "$tmpdir/h.q.tmesh" "$src" --prefix "$tmpdir/h" --stats
  local ring
  ring=$(stat_value embed ring_points)
  ((ring > 0)) || fail "no edges split at close cones (the input's routes took it): $stderr"
  grep -q "points on the edges at cones with another singular vertex close by" <<<"$stderr" || fail "no warning: $stderr"
  grep -qx "tmq-embed: stats: patches 345" <<<"$stderr" || fail "not the 345 patches of the first solution: $stderr"
  layout_passes "$tmpdir/h"
}

# tests/fixtures/mesh/elk-close-cones.obj.gz: tmq-param --alpha 15 --align-cones 20
# --align-each-stage --align-rounds 5 --curvature-weight 0.005 on the libcgal-demo elk (about
# 60-90 s, so kept). Its valence-3 cones at mesh vertices 718 and 719 are one edge apart (0.35
# chart units); the chart squeezes 334 degrees of surface angle into 270, so one patch corner at
# 718 spans 227.7 degrees on the surface (102.1 in the chart) even along the separatrices'
# iso-lines. Its bend has no room on the input (the disk must stay within 0.9 of the distance
# to the other cone and be more than twice the first ring), the subdivided input and the chord
# routes fail elsewhere: only the straight route with the edges at close cones split embeds it
# (before: exit 7, quad 6936 of patch 141 inverted).
@test "close cones: the elk's corner of 227.7 degrees next to another cone embeds by the straight route with the edges at close cones split; every check passes" {
  gzip -dc "$REPO/tests/fixtures/mesh/elk-close-cones.obj.gz" > "$tmpdir/p.obj"
  run_tool 0 tmq-trace --alpha 15 "$tmpdir/p.obj" -o "$tmpdir/t.tmesh"
  run_tool 0 tmq-quantize solve "$tmpdir/t.tmesh" -o "$tmpdir/q.tmesh"
  run_tool 0 tmq-embed "$tmpdir/q.tmesh" "$tmpdir/p.obj" --prefix "$tmpdir/e" --stats
  grep -q "embedded by the straight route on the input with [0-9]* points on the edges at cones" <<<"$stderr" ||
    fail "not by the straight route with the ring points: $stderr"
  local ring
  ring=$(sed -n 's/^tmq-embed: stats: ring_points //p' <<<"$stderr")
  ((ring > 0)) || fail "no edges split at close cones: $stderr"
  grep -qx "tmq-embed: stats: patches 221" <<<"$stderr" || fail "not the 221 patches of the solution: $stderr"
  run_tool 0 tmq-metrics layout "$tmpdir/e.layout" "$tmpdir/e-quads.obj"
  assert_output --partial "all checks pass"
}

# A patch corner reflex on the surface between its separatrices' iso-lines (tmq-gen's twisted
# cone: about 240 degrees, the chart unchanged) is the parametrization's own: the straight
# embedding accepts the layout, its quads are not valid. solve --mesh runs tmq-embed's route on
# it (before: `embedding_check straight`, as on the elk above, whose quads tmq-embed refused).
@test "solve --mesh: a corner reflex between its separatrices' iso-lines is checked by tmq-embed's route, not taken as straight" {
  run_tool 0 tmq-gen cube --twist-cones 1 -o "$tmpdir/c.obj"
  run_tool 0 tmq-trace --alpha 15 "$tmpdir/c.obj" -o "$tmpdir/c.tmesh"
  run_tool 0 tmq-quantize solve "$tmpdir/c.tmesh" --mesh "$tmpdir/c.obj" --stats -o "$tmpdir/c.q.tmesh"
  grep -qx "tmq-quantize: stats: embedding_check tmq-embed" <<<"$stderr" || fail "$stderr"
  grep -qx "tmq-quantize: stats: separation_rows_embedding 0" <<<"$stderr" || fail "$stderr"
  run_tool 0 tmq-gen cube -o "$tmpdir/p.obj"
  run_tool 0 tmq-trace --alpha 15 "$tmpdir/p.obj" -o "$tmpdir/p.tmesh"
  run_tool 0 tmq-quantize solve "$tmpdir/p.tmesh" --mesh "$tmpdir/p.obj" --stats -o "$tmpdir/p.q.tmesh"
  grep -qx "tmq-quantize: stats: embedding_check straight" <<<"$stderr" || fail "the plain cube: $stderr"
}
