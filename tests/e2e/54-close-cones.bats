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
