#!/usr/bin/env bats
# tmq-embed end to end (paper Section 6):
#  * the cube quantized by hand (q = arc length: an integer-grid map, a valid
#    consistent quantization) is its 6 faces with d_max = 0 at every alpha;
#  * trace | quantize solve | embed as a pipe on the tmq-gen families, every
#    output written and well formed, byte-identical across runs;
#  * the shared spherer at alpha 5/15/35: fewer patches for larger alpha;
#  * the checks: a separatrix deviating more than alpha is exit 7 naming it;
#    usage, I/O and parse errors.

load helpers

setup() {
  require_tool tmq-embed tmq-trace tmq-gen
}

# quantize_by_length (helpers.bash): q = arc length, integer on integer-grid maps.
# The value of a --stats line "tmq-embed: stats: KEY VALUE" in $stderr.
stat_of() { stat_value embed "$1"; }

@test "embed: --help and --version" {
  run_tool 0 tmq-embed --help
  assert_output --partial "tmq-quantize solve - --mesh icosa.obj | tmq-embed - icosa.obj --prefix icosa"
  run_tool 0 tmq-embed --version
}

@test "embed: the cube quantized by q = length is its 6 faces, d_max 0, at alpha 5, 15 and 35" {
  tmq-gen cube --n 2 -o "$tmpdir/cube.obj"
  local a
  for a in 5 15 35; do
    tmq-trace --alpha "$a" "$tmpdir/cube.obj" | quantize_by_length >"$tmpdir/cube-$a.tmesh"
    run_tool 0 tmq-embed "$tmpdir/cube-$a.tmesh" "$tmpdir/cube.obj" --prefix "$tmpdir/cube-$a" --stats
    [[ "$(stat_of patches)" == 6 ]] || fail "alpha $a: $(stat_of patches) patches"
    [[ "$(stat_of d_max)" == 0 ]] || fail "alpha $a: d_max $(stat_of d_max)"
    [[ "$(stat_of nodes)" == 8 && "$(stat_of arcs)" == 12 ]]
    (($(stat_of quads) > 0))
  done
  # the layout file: 8 cones of valence 3, 12 arcs, 6 patches
  run grep -c '^[0-9]* cone 3 ' "$tmpdir/cube-15.layout"
  [[ "$output" == 8 ]]
  grep -q '^patches 6$' "$tmpdir/cube-15.layout"
  grep -q '^arcs 12$' "$tmpdir/cube-15.layout"
}

@test "embed: trace | quantize solve | embed as a pipe on the tmq-gen families; every output well formed" {
  require_tool tmq-quantize
  local fam a
  for fam in icosa genus2 box disk feature sphere; do
    tmq-gen "$fam" -o "$tmpdir/$fam.obj"
    for a in 5 15 35; do
      run_tool 0 bash -c "tmq-trace --alpha $a '$tmpdir/$fam.obj' | tmq-quantize solve - | tmq-embed - '$tmpdir/$fam.obj' --prefix '$tmpdir/$fam-$a' --stats"
      local p
      p=$(stat_of patches)
      ((p > 0)) || fail "$fam alpha $a: no patches"
      awk -v a="$a" '$1 == "#" && $2 == "d_max" { exit !($3 <= a) }' "$tmpdir/$fam-$a.layout" || fail "$fam alpha $a: d_max above alpha"
      head -n 1 "$tmpdir/$fam-$a.layout" | grep -qx 'layout 1'
      tail -n 1 "$tmpdir/$fam-$a.layout" | grep -qx 'end'
      # quad OBJ: one group per patch, quads only
      [[ "$(grep -c '^g patch_' "$tmpdir/$fam-$a-quads.obj")" == "$p" ]]
      ! grep -q '^f [0-9]* [0-9]* [0-9]*$' "$tmpdir/$fam-$a-quads.obj"
      # curves OBJ: one polyline per arc
      [[ "$(grep -c '^l ' "$tmpdir/$fam-$a-curves.obj")" == "$(stat_of arcs)" ]]
      # PLY: a colour and a patch per face
      head -n 2 "$tmpdir/$fam-$a-split.ply" | grep -qx 'format ascii 1.0'
      grep -q '^property uchar red$' "$tmpdir/$fam-$a-split.ply"
      awk -v s="$(stat_of msj_min)" 'BEGIN { exit !(s > 0) }' || fail "$fam alpha $a: an inverted quad (msj_min $(stat_of msj_min))"
    done
  done
}

@test "embed: a chart sheared round twisted cones: the layout's optimized map gives MSJ_avg >= 0.95, the patches' own (--chart-param) below 0.92" {
  require_tool tmq-metrics
  # two cones twisted: a patch corner at each spans about 240 degrees on the surface, the chart unchanged
  tmq-gen cube --twist-cones 2 -o "$tmpdir/tc.obj"
  tmq-trace --alpha 15 "$tmpdir/tc.obj" | quantize_by_length >"$tmpdir/tc.tmesh"
  run_tool 0 tmq-embed "$tmpdir/tc.tmesh" "$tmpdir/tc.obj" --prefix "$tmpdir/opt" --stats
  awk -v s="$(stat_of msj_avg)" 'BEGIN { exit !(s >= 0.95) }' || fail "optimized: msj_avg $(stat_of msj_avg)"
  (($(stat_of param_unknowns) > 0))
  [[ "$(stat_of flipped_map_triangles)" == 0 ]]
  run_tool 0 tmq-metrics layout "$tmpdir/opt.layout" "$tmpdir/opt-quads.obj"
  assert_output --partial "all checks pass"
  run_tool 0 tmq-embed "$tmpdir/tc.tmesh" "$tmpdir/tc.obj" --prefix "$tmpdir/chart" --chart-param --stats
  awk -v s="$(stat_of msj_avg)" 'BEGIN { exit !(s < 0.92) }' || fail "--chart-param: msj_avg $(stat_of msj_avg)"
  [[ "$(stat_of param_unknowns)" == 0 ]]
  # the layout is the same either way; only the quads differ
  cmp "$tmpdir/opt.layout" "$tmpdir/chart.layout"
}

@test "embed: same input, same bytes (all four outputs)" {
  require_tool tmq-quantize
  tmq-gen icosa -o "$tmpdir/m.obj"
  tmq-trace --alpha 15 "$tmpdir/m.obj" | tmq-quantize solve - -o "$tmpdir/m.tmesh"
  run_tool 0 tmq-embed "$tmpdir/m.tmesh" "$tmpdir/m.obj" --prefix "$tmpdir/a" --quads 2000
  run_tool 0 tmq-embed "$tmpdir/m.tmesh" "$tmpdir/m.obj" --prefix "$tmpdir/b" --quads 2000
  local x
  for x in .layout -curves.obj -quads.obj -split.ply; do cmp "$tmpdir/a$x" "$tmpdir/b$x"; done
  # -o - writes the layout on stdout
  run_tool 0 tmq-embed "$tmpdir/m.tmesh" "$tmpdir/m.obj"
  [[ "$output" == "$(cat "$tmpdir/a.layout")" ]]
}

# --keep-layout (make bench): the cube --n 1 quantized by length, its positions flattened to z = 0
# (--no-weld: top and bottom then share positions): the side faces have no area, so every quad
# there is inverted at every resolution and by every route, while the layout (from the
# parametrization) embeds. Without the option exit 7 and nothing written; with it exit 8, the
# bytes and stats of a run without quad outputs, no quad mesh or PLY. Where the quads embed it
# changes nothing.
@test "embed: --keep-layout: where only the quad mesh fails, the layout of a run without quads (exit 8); elsewhere the same bytes" {
  tmq-gen cube --n 1 -o "$tmpdir/c.obj"
  tmq-trace --alpha 15 "$tmpdir/c.obj" | quantize_by_length >"$tmpdir/c.tmesh"
  awk '$1 == "v" { $4 = 0 } { print }' "$tmpdir/c.obj" >"$tmpdir/flat.obj"
  run_tool 7 tmq-embed "$tmpdir/c.tmesh" "$tmpdir/flat.obj" --no-weld --prefix "$tmpdir/n"
  [[ "$stderr" == *"is inverted"* ]] || fail "$stderr"
  [[ -z "$(ls "$tmpdir" | grep '^n')" ]] || fail "written: $(ls "$tmpdir")"
  run_tool 8 tmq-embed "$tmpdir/c.tmesh" "$tmpdir/flat.obj" --no-weld --prefix "$tmpdir/k" --keep-layout --stats
  [[ "$stderr" == *"warning: no quad mesh ("*"k-quads.obj, "*"k-split.ply not written; the layout written, --keep-layout): quad "*"is inverted"* ]] ||
    fail "$stderr"
  [[ -f "$tmpdir/k.layout" && -f "$tmpdir/k-curves.obj" && ! -e "$tmpdir/k-quads.obj" && ! -e "$tmpdir/k-split.ply" ]] ||
    fail "$(ls "$tmpdir")"
  local keep_stats
  keep_stats=$(grep 'stats:' <<<"$stderr" | grep -v '_ms ')
  [[ "$keep_stats" != *quad_resolution* && "$(stat_value embed patches)" == 6 ]] || fail "$stderr"
  run_tool 0 tmq-embed "$tmpdir/c.tmesh" "$tmpdir/flat.obj" --no-weld -o "$tmpdir/o.layout" --curves-obj "$tmpdir/o-curves.obj" --stats
  cmp "$tmpdir/k.layout" "$tmpdir/o.layout"
  cmp "$tmpdir/k-curves.obj" "$tmpdir/o-curves.obj"
  [[ "$keep_stats" == "$(grep 'stats:' <<<"$stderr" | grep -v '_ms ')" ]] || fail "stats differ: $keep_stats"
  # where the quads embed: exit 0, the same four outputs
  run_tool 0 tmq-embed "$tmpdir/c.tmesh" "$tmpdir/c.obj" --prefix "$tmpdir/a"
  run_tool 0 tmq-embed "$tmpdir/c.tmesh" "$tmpdir/c.obj" --prefix "$tmpdir/b" --keep-layout
  local x
  for x in .layout -curves.obj -quads.obj -split.ply; do cmp "$tmpdir/a$x" "$tmpdir/b$x"; done
}

@test "embed: --quads and --edge-length set the density" {
  tmq-gen disk --n 2 -o "$tmpdir/d.obj"
  tmq-trace --alpha 15 "$tmpdir/d.obj" | quantize_by_length >"$tmpdir/d.tmesh"
  run_tool 0 tmq-embed "$tmpdir/d.tmesh" "$tmpdir/d.obj" --quads-obj "$tmpdir/q1.obj" --quads 12 --stats -o /dev/null
  local q1=$(stat_of quads)
  run_tool 0 tmq-embed "$tmpdir/d.tmesh" "$tmpdir/d.obj" --quads-obj "$tmpdir/q2.obj" --quads 1200 --stats -o /dev/null
  local q2=$(stat_of quads)
  ((q2 > 4 * q1)) || fail "quads: $q1 for --quads 12, $q2 for --quads 1200"
  run_tool 0 tmq-embed "$tmpdir/d.tmesh" "$tmpdir/d.obj" --quads-obj "$tmpdir/q3.obj" --edge-length 0.125 --stats -o /dev/null
  local k1=$(stat_of quad_resolution)
  run_tool 0 tmq-embed "$tmpdir/d.tmesh" "$tmpdir/d.obj" --quads-obj "$tmpdir/q3.obj" --edge-length 0.0625 --stats -o /dev/null
  local k2=$(stat_of quad_resolution)
  ((k1 >= 2 && k2 == 2 * k1)) || fail "resolution $k1 for edge length 0.125, $k2 for 0.0625"
  run_tool 2 tmq-embed "$tmpdir/d.tmesh" "$tmpdir/d.obj" --quads 10 --edge-length 1
  # P%: P % of the input's bounding-box diagonal
  local diag
  diag=$(python3 -c "import math,sys; V=[list(map(float,l.split()[1:4])) for l in open(sys.argv[1]) if l.startswith('v ')]; print(math.dist([min(c) for c in zip(*V)], [max(c) for c in zip(*V)]))" "$tmpdir/d.obj")
  run_tool 0 tmq-embed "$tmpdir/d.tmesh" "$tmpdir/d.obj" --quads-obj "$tmpdir/q4.obj" --edge-length 2% --stats -o /dev/null
  local k3=$(stat_of quad_resolution)
  run_tool 0 tmq-embed "$tmpdir/d.tmesh" "$tmpdir/d.obj" --quads-obj "$tmpdir/q5.obj" --edge-length "$(python3 -c "print($diag * 0.02)")" --stats -o /dev/null
  local k4=$(stat_of quad_resolution)
  ((k3 > 2 * k1 && k3 == k4)) || fail "resolution $k3 for edge length 2%, $k4 for 2 % of the diagonal $diag"
  cmp "$tmpdir/q4.obj" "$tmpdir/q5.obj"
  local bad
  for bad in 0% -1% x% 1%% ''; do
    run_tool 2 tmq-embed "$tmpdir/d.tmesh" "$tmpdir/d.obj" --edge-length "$bad"
    [[ "$stderr" == *"--edge-length"* ]] || fail "$bad: $stderr"
  done
}

@test "embed: shared spherer, trace | quantize | embed at alpha 5, 15, 35: checks pass, fewer patches for larger alpha" {
  require_tool tmq-quantize
  require_shared_data seamless/spherer-param.obj
  local m="$SHARED_DATA/seamless/spherer-param.obj" a prev=1000000000 p
  for a in 5 15 35; do
    run_tool 0 bash -c "tmq-trace --alpha $a '$m' | tmq-quantize solve - | tmq-embed - '$m' --prefix '$tmpdir/s$a' --quads 5000 --stats"
    p=$(stat_of patches)
    ((p < prev)) || fail "alpha $a: $p patches, not fewer than $prev"
    awk -v a="$a" '$1 == "#" && $2 == "d_max" { exit !($3 <= a) }' "$tmpdir/s$a.layout" || fail "alpha $a: d_max above alpha"
    prev=$p
  done
}

@test "embed: shared horse, trace | quantize solve --mesh | embed at alpha 5, 15, 35: tmq-embed's own run checked, layout checks pass" {
  require_tool tmq-quantize
  require_tool tmq-metrics
  require_shared_data seamless/horsers-param-rot-seamless_2018.obj
  local m="$SHARED_DATA/seamless/horsers-param-rot-seamless_2018.obj" a prev=1000000000 p
  for a in 5 15 35; do
    tmq-trace --alpha $a "$m" -o "$tmpdir/h$a.tmesh"
    run_tool 0 tmq-quantize solve "$tmpdir/h$a.tmesh" --mesh "$m" --write-lp "$tmpdir/h$a.lp" --stats -o "$tmpdir/h$a.q.tmesh"
    [[ "$stderr" == *"stats: separation_rounds "* ]] || fail "$stderr"
    # the last solution embeds straight, or as tmq-embed runs it (layout and quad mesh)
    [[ "$stderr" =~ "stats: embedding_check "(straight|tmq-embed) ]] || fail "alpha $a: $stderr"
    run_tool 0 tmq-embed "$tmpdir/h$a.q.tmesh" "$m" -o "$tmpdir/h$a.layout" --quads-obj "$tmpdir/h$a-quads.obj" --stats
    p=$(stat_of patches)
    awk -v s="$(stat_of msj_min)" 'BEGIN { exit !(s > 0) }' || fail "alpha $a: an inverted quad"
    # at 15 degrees some separatrices have no straight segment in their class and are bent round a cone
    [[ $a != 15 ]] || (($(stat_of bent_separatrices) >= 1)) || fail "alpha 15: no bent separatrix: $stderr"
    ((p < prev)) || fail "alpha $a: $p patches, not fewer than $prev"
    awk -v a="$a" '$1 == "#" && $2 == "d_max" { exit !($3 <= a) }' "$tmpdir/h$a.layout" || fail "alpha $a: d_max above alpha"
    prev=$p
  done
  # At 15 degrees the paper's ILP alone has a separatrix passing a cone on the wrong
  # side of its straight segment: on the input its route bent round the cone crosses
  # otherwise than the layout; on the input subdivided once (waypoints nearer the cone)
  # it is embedded, and every layout check passes.
  run_tool 0 tmq-quantize solve "$tmpdir/h15.tmesh" --max-rounds 0 --stats -o "$tmpdir/plain15.q.tmesh"
  [[ "$stderr" == *"stats: separation_rounds 0"* && "$stderr" != *"separatrix_d_max"* ]] || fail "$stderr"
  run_tool 0 tmq-embed "$tmpdir/plain15.q.tmesh" "$m" --prefix "$tmpdir/plain15" --stats
  [[ "$stderr" == *"subdivided 1 time(s)"*"homotopy class"* ]] || fail "$stderr"
  (($(stat_of bent_separatrices) >= 1)) || fail "$stderr"
  run_tool 0 tmq-metrics layout "$tmpdir/plain15.layout" "$tmpdir/plain15-quads.obj"
  [[ "$output" == *"verdict"*"all checks pass"* && "$output" != *"fail"* ]] || fail "$output"
  # so solve --mesh adds no row for the embedding at 15 degrees (it added rows for
  # separatrices without a straight segment while it checked the straight embedding
  # alone): its quantization is the ILP's own, and re-solving the written LP gives it again
  cmp "$tmpdir/h15.q.tmesh" "$tmpdir/plain15.q.tmesh" || fail "solve --mesh changed the ILP's quantization at 15 degrees"
  ! grep -q '^S[0-9]*_n[0-9]*_n[0-9]*: ' "$tmpdir/h15.lp" || fail "a separation row in the LP at 15 degrees"
  run_tool 0 tmq-quantize solve "$tmpdir/h15.tmesh" --lp "$tmpdir/h15.lp" -o "$tmpdir/again15.q.tmesh"
  cmp "$tmpdir/h15.q.tmesh" "$tmpdir/again15.q.tmesh" || fail "re-solving the written LP gives another quantization"
}

@test "embed: shared spherer at alpha 40 and 45 without --mesh: reflex patch corners at the cones are split on the surface; at 45 the ILP's 6-patch cube" {
  require_tool tmq-quantize
  require_tool tmq-metrics
  require_shared_data seamless/spherer-param.obj
  local m="$SHARED_DATA/seamless/spherer-param.obj" a
  for a in 40 45; do
    tmq-trace --alpha $a "$m" -o "$tmpdir/s$a.tmesh"
    # the ILP alone keeps separatrices that open valence-3 cones' patch corners to about 210
    # degrees on the surface along their straight segments (the straight embedding refuses
    # them): their ends move onto other mesh edges at the cones (the same d), and the ILP's
    # optimum is embedded as it is, without separation rows
    run_tool 0 tmq-quantize solve "$tmpdir/s$a.tmesh" --max-rounds 0 --stats -o "$tmpdir/s$a.q.tmesh"
    [[ "$stderr" == *"stats: separation_rounds 0"* ]] || fail "alpha $a: $stderr"
    run_tool 0 tmq-embed "$tmpdir/s$a.q.tmesh" "$m" --prefix "$tmpdir/s$a" --stats
    (($(stat_of split_corner_ends) >= 1)) || fail "alpha $a: no end moved: $stderr"
    [[ $a != 45 || "$(stat_of patches)" == 6 ]] || fail "alpha 45: $(stat_of patches) patches, not the cube's 6"
    run_tool 0 tmq-metrics layout "$tmpdir/s$a.layout" "$tmpdir/s$a-quads.obj"
    [[ "$output" == *"verdict"*"all checks pass"* ]] || fail "alpha $a: $output"
    [[ "$output" != *"fail"* ]] || fail "alpha $a: $output"
  done
  # solve --mesh runs what tmq-embed runs, so it adds no rows here either: the cube
  # (it added 2 rows for the straight embedding's reflex corners, 13 patches)
  run_tool 0 tmq-quantize solve "$tmpdir/s45.tmesh" --mesh "$m" --stats -o "$tmpdir/m45.q.tmesh"
  [[ "$stderr" == *"stats: separation_rows 0"*"stats: embedding_check tmq-embed"* ]] || fail "$stderr"
  cmp "$tmpdir/s45.q.tmesh" "$tmpdir/m45.q.tmesh" || fail "solve --mesh changed the ILP's optimum"
  run_tool 0 tmq-embed "$tmpdir/m45.q.tmesh" "$m" --prefix "$tmpdir/m45" --stats
  [[ "$(stat_of patches)" == 6 ]] || fail "solve --mesh at 45: $(stat_of patches) patches, not the cube's 6"
}

@test "embed: the ILP's optimum is embedded as it is where the quad mesh mends its inverted quads, so solve --mesh adds no rows (tmq-gen sphere, random widths, alpha 45)" {
  require_tool tmq-quantize
  require_tool tmq-metrics
  tmq-gen sphere --widths random -o "$tmpdir/s.obj"
  tmq-trace --alpha 45 "$tmpdir/s.obj" -o "$tmpdir/s.tmesh"
  # the ILP alone: cones' patch corners opened past 180 degrees on the surface by the deviation
  # are split on the input subdivided; with the patches' own chart maps (--chart-param) quads
  # inverted as sampled are mended on the surface (the layout's optimized map inverts none here)
  tmq-quantize solve "$tmpdir/s.tmesh" --max-rounds 0 -o "$tmpdir/p.q.tmesh"
  run_tool 0 tmq-embed "$tmpdir/p.q.tmesh" "$tmpdir/s.obj" --prefix "$tmpdir/c" --chart-param --stats
  (($(stat_of mended_vertices) >= 1)) || fail "nothing mended: $stderr"
  run_tool 0 tmq-metrics layout "$tmpdir/c.layout" "$tmpdir/c-quads.obj"
  [[ "$output" == *"verdict"*"all checks pass"* ]] || fail "--chart-param: $output"
  run_tool 0 tmq-embed "$tmpdir/p.q.tmesh" "$tmpdir/s.obj" --prefix "$tmpdir/p" --stats
  run_tool 0 tmq-metrics layout "$tmpdir/p.layout" "$tmpdir/p-quads.obj"
  [[ "$output" == *"verdict"*"all checks pass"* ]] || fail "$output"
  # solve --mesh runs what tmq-embed runs: no row for the embedding, the same solution
  run_tool 0 tmq-quantize solve "$tmpdir/s.tmesh" --mesh "$tmpdir/s.obj" --stats -o "$tmpdir/m.q.tmesh"
  [[ "$stderr" == *"stats: separation_rows_embedding 0"*"stats: embedding_check tmq-embed"* ]] || fail "$stderr"
  cmp "$tmpdir/p.q.tmesh" "$tmpdir/m.q.tmesh" || fail "solve --mesh changed the ILP's optimum"
}

@test "embed: shared horse integer-grid map at alpha 5 and 15 without --mesh: on the input by the optimized maps; by the chart maps cones distorted on coarse triangles get split corners on the input subdivided; every layout check passes" {
  require_tool tmq-quantize
  require_tool tmq-metrics
  require_shared_data seamless/horsers-param-full-seamless_2018.obj
  local m="$SHARED_DATA/seamless/horsers-param-full-seamless_2018.obj" a
  for a in 5 15; do
    tmq-trace --alpha $a "$m" | tmq-quantize solve - --max-rounds 0 -o "$tmpdir/h$a.q.tmesh"
    # the layout's optimized patch maps give the quad mesh on the input itself
    run_tool 0 tmq-embed "$tmpdir/h$a.q.tmesh" "$m" --prefix "$tmpdir/o$a" --stats
    [[ "$(stat_of subdivisions)" == 0 ]] || fail "alpha $a: $stderr"
    run_tool 0 tmq-metrics layout "$tmpdir/o$a.layout" "$tmpdir/o$a-quads.obj"
    [[ "$output" == *"verdict"*"all checks pass"* ]] || fail "alpha $a: $output"
    # with the patches' own chart maps (--chart-param): on the input a valence-3 cone's patch corner
    # spans 261 degrees on the surface (124 in the parametrization), a quad there is inverted, and
    # no mesh edge at the cone is close enough to move an end onto
    run_tool 0 tmq-embed "$tmpdir/h$a.q.tmesh" "$m" --prefix "$tmpdir/h$a" --chart-param --stats
    [[ "$(stat_of subdivisions)" == 1 ]] || fail "alpha $a: $stderr"
    [[ "$stderr" == *"warning: embedded on the input subdivided 1 time(s)"*"inverted"* ]] || fail "alpha $a: $stderr"
    (($(stat_of split_corner_ends) >= 1)) || fail "alpha $a: $stderr"
    # the layout names the input mesh (its faces and barycentric coordinates there)
    local counts
    counts=$(tmq-metrics input "$m" | awk '$1 == "vertices" {v = $2} $1 == "faces" {f = $2} END {print v, f}')
    grep -qx "mesh $counts" "$tmpdir/h$a.layout" || fail "alpha $a: the layout is not of the input ($counts)"
    run_tool 0 tmq-metrics layout "$tmpdir/h$a.layout" "$tmpdir/h$a-quads.obj"
    [[ "$output" == *"verdict"*"all checks pass"* ]] || fail "alpha $a: $output"
    [[ "$output" != *"fail"* ]] || fail "alpha $a: $output"
  done
  # same input, same bytes on the subdivided route too
  run_tool 0 tmq-embed "$tmpdir/h15.q.tmesh" "$m" --prefix "$tmpdir/again15" --chart-param
  local x
  for x in .layout -curves.obj -quads.obj -split.ply; do cmp "$tmpdir/h15$x" "$tmpdir/again15$x"; done
}

# tmq-embed on $tmpdir/M.q.tmesh and $tmpdir/M.obj, straight (prefix s-M) and by the chord route
# forced (c-M, no warning for the route asked for): the chord route's layout has the straight
# one's header (mesh counts, alpha) and every separatrix (ends, d, arcs), and passes every
# tmq-metrics layout check; its #P in CHORD_P.
chord_same_as_straight() {
  local m=$1 x
  run_tool 0 tmq-embed "$tmpdir/$m.q.tmesh" "$tmpdir/$m.obj" --prefix "$tmpdir/s-$m" --stats
  [[ "$(stat_of chord_route)" == 0 ]] || fail "$m: $stderr"
  run_tool 0 tmq-embed "$tmpdir/$m.q.tmesh" "$tmpdir/$m.obj" --prefix "$tmpdir/c-$m" --stats --chord-route
  [[ "$(stat_of chord_route)" == 1 ]] || fail "$m: $stderr"
  [[ "$stderr" != *warning*"chord route"* ]] || fail "$m: a warning for the route asked for: $stderr"
  for x in s c; do
    awk '/^(mesh|alpha) / {print} $1 == "separatrices" {n = $2; print; next} n > 0 && $1 !~ /^#/ {print; n--}' \
      "$tmpdir/$x-$m.layout" >"$tmpdir/$x-$m.seps"
  done
  (($(wc -l <"$tmpdir/s-$m.seps") > 3)) || fail "$m: no separatrices"
  diff "$tmpdir/s-$m.seps" "$tmpdir/c-$m.seps"
  run_tool 0 tmq-metrics layout "$tmpdir/c-$m.layout" "$tmpdir/c-$m-quads.obj"
  [[ "$output" == *"verdict"*"all checks pass"* ]] || fail "$m: $output"
  [[ "$output" =~ \#P\ +([0-9]+) ]] || fail "$m: no #P: $output"
  CHORD_P=${BASH_REMATCH[1]}
}

@test "embed: the weighted energy of the optimized map: kept on tmq-gen icosa (MSJ_avg above the plain Dirichlet map's), refused on twisted cones (the plain map's quads, byte for byte)" {
  tmq-gen icosa -o "$tmpdir/i.obj"
  tmq-trace --alpha 15 "$tmpdir/i.obj" | tmq-quantize solve - --mesh "$tmpdir/i.obj" >"$tmpdir/i.tmesh"
  run_tool 0 tmq-embed "$tmpdir/i.tmesh" "$tmpdir/i.obj" --prefix "$tmpdir/iw" --stats
  local w p
  w=$(stat_of msj_avg)
  [[ "$(stat_of param_weighted_kept)" == 1 ]] || fail "icosa: the weighted map not kept"
  [[ "$(stat_of param_reweights)" == 1 ]]
  run_tool 0 tmq-embed "$tmpdir/i.tmesh" "$tmpdir/i.obj" --prefix "$tmpdir/ip" --param-dirichlet --stats
  p=$(stat_of msj_avg)
  [[ "$(stat_of param_weighted_kept)" == -1 ]]
  # measured: 0.9455 (plain) -> 0.9481
  awk -v w="$w" -v p="$p" 'BEGIN { exit !(w > p + 0.002) }' || fail "icosa: msj_avg $w (weighted) against $p (plain)"
  cmp "$tmpdir/iw.layout" "$tmpdir/ip.layout"
  # two twisted cones: the weights bunch an arc's samples next to a corner of about 240 degrees
  # (msj_min 0.237 -> 0.008 measured), so the plain map is kept
  tmq-gen cube --twist-cones 2 -o "$tmpdir/tc.obj"
  tmq-trace --alpha 15 "$tmpdir/tc.obj" | tmq-quantize solve - --mesh "$tmpdir/tc.obj" >"$tmpdir/tc.tmesh"
  run_tool 0 tmq-embed "$tmpdir/tc.tmesh" "$tmpdir/tc.obj" --prefix "$tmpdir/tw" --stats
  [[ "$(stat_of param_weighted_kept)" == 0 ]] || fail "twisted cones: the weighted map kept"
  run_tool 0 tmq-embed "$tmpdir/tc.tmesh" "$tmpdir/tc.obj" --prefix "$tmpdir/tp" --param-dirichlet
  cmp "$tmpdir/tw-quads.obj" "$tmpdir/tp-quads.obj"
  run_tool 2 tmq-embed "$tmpdir/tc.tmesh" "$tmpdir/tc.obj" --param-dirichlet --param-reweights 2
  run_tool 2 tmq-embed "$tmpdir/tc.tmesh" "$tmpdir/tc.obj" --param-reweights 6
}

@test "embed: the chord route forced (--chord-route) on tmq-gen icosa and genus2: the straight route's #P and d, on the input, every layout check passes" {
  require_tool tmq-quantize
  require_tool tmq-metrics
  local fam
  for fam in icosa genus2; do
    tmq-gen "$fam" -o "$tmpdir/$fam.obj"
    tmq-trace --alpha 15 "$tmpdir/$fam.obj" | tmq-quantize solve - --mesh "$tmpdir/$fam.obj" -o "$tmpdir/$fam.q.tmesh"
    chord_same_as_straight "$fam"
    run_tool 0 tmq-metrics layout "$tmpdir/s-$fam.layout" "$tmpdir/s-$fam-quads.obj"
    [[ "$output" =~ \#P\ +([0-9]+) ]] && [[ "${BASH_REMATCH[1]}" == "$CHORD_P" ]] || fail "$fam: #P $CHORD_P by the chord route: $output"
  done
}

@test "embed: the chord route forced on tmq-gen belt (alpha 5) and random-width feature (alpha 25, qgp edge length 0.6): grid points on feature arcs, the straight route's separatrices and d, every layout check passes" {
  require_tool tmq-quantize
  require_tool tmq-metrics
  tmq-gen belt -o "$tmpdir/belt.obj"
  tmq-trace --alpha 5 "$tmpdir/belt.obj" | tmq-quantize solve - --mesh "$tmpdir/belt.obj" -o "$tmpdir/belt.q.tmesh"
  tmq-gen feature --widths random --seed 3 -o "$tmpdir/feat.obj"
  tmq-trace --alpha 25 "$tmpdir/feat.obj" | tmq-quantize solve - --objective qgp --edge-length 0.6 -o "$tmpdir/feat.q.tmesh"
  local m
  for m in belt feat; do chord_same_as_straight "$m"; done
}

@test "embed: shared horse integer-grid map at alpha 35: no straight embedding, solve --mesh adds no row, tmq-embed embeds by the chord route; every layout check passes" {
  require_tool tmq-quantize
  require_tool tmq-metrics
  require_shared_data seamless/horsers-param-full-seamless_2018.obj
  local m="$SHARED_DATA/seamless/horsers-param-full-seamless_2018.obj"
  tmq-trace --alpha 35 "$m" -o "$tmpdir/h.tmesh"
  run_tool 0 tmq-quantize solve "$tmpdir/h.tmesh" --mesh "$m" --stats -o "$tmpdir/h.q.tmesh"
  [[ "$stderr" == *"stats: separation_rounds 0"* ]] || fail "$stderr"
  [[ "$stderr" == *"stats: embedding_check tmq-embed"* ]] || fail "$stderr"
  run_tool 0 tmq-embed "$tmpdir/h.q.tmesh" "$m" --prefix "$tmpdir/h" --stats
  [[ "$(stat_of chord_route)" == 1 ]] || fail "$stderr"
  (($(stat_of chord_points) > 0)) || fail "$stderr"
  [[ "$stderr" == *"warning: embedded by the chord route"*"the straight route failed: "*"is not embedded like the layout"* ]] || fail "$stderr"
  local counts
  counts=$(tmq-metrics input "$m" | awk '$1 == "vertices" {v = $2} $1 == "faces" {f = $2} END {print v, f}')
  grep -qx "mesh $counts" "$tmpdir/h.layout" || fail "the layout is not of the input ($counts)"
  run_tool 0 tmq-metrics layout "$tmpdir/h.layout" "$tmpdir/h-quads.obj"
  [[ "$output" == *"verdict"*"all checks pass"* ]] || fail "$output"
  [[ "$output" != *"fail"* ]] || fail "$output"
  # same input, same bytes
  run_tool 0 tmq-embed "$tmpdir/h.q.tmesh" "$m" --prefix "$tmpdir/again"
  local x
  for x in .layout -curves.obj -quads.obj -split.ply; do cmp "$tmpdir/h$x" "$tmpdir/again$x"; done
}

@test "embed: feature curves are layout arcs: an open curve that ends at regular vertices (tmq-gen belt, half its l lines) splits the sides it runs on" {
  require_tool tmq-quantize
  require_tool tmq-metrics
  tmq-gen belt -o "$tmpdir/belt.obj"
  # keep the first half of the belt's feature edges: a curve with two feature
  # nodes (its ends) at regular vertices, which no cone's separatrix follows
  awk '/^l / {n++} END {print n}' "$tmpdir/belt.obj" >"$tmpdir/nl"
  awk -v half=$(( $(cat "$tmpdir/nl") / 2 )) '/^l / {if (++k > half) next} {print}' "$tmpdir/belt.obj" >"$tmpdir/open.obj"
  local a
  for a in 5 45; do
    tmq-trace --alpha "$a" "$tmpdir/open.obj" | tmq-quantize solve - --mesh "$tmpdir/open.obj" >"$tmpdir/open.tmesh"
    run_tool 0 tmq-embed "$tmpdir/open.tmesh" "$tmpdir/open.obj" --prefix "$tmpdir/open" --stats
    run_tool 0 tmq-metrics layout "$tmpdir/open.layout" "$tmpdir/open-quads.obj"
    assert_output --regexp "check features on layout arcs +pass: all [0-9]+ feature edges lie on layout arcs"
    assert_output --partial "all checks pass"
    # the cube's 6 faces, the sides the curve runs on split along it
    [[ "$output" =~ \#P\ +([0-9]+) ]] && (( BASH_REMATCH[1] > 6 )) || fail "#P: $output"
  done
}

@test "embed: a closed feature curve that passes no node (tmq-gen belt) gets a feature node and is a chain of layout arcs" {
  require_tool tmq-quantize
  require_tool tmq-metrics
  local w a
  for w in unit random; do
    tmq-gen belt --widths "$w" --seed 4 -o "$tmpdir/belt.obj"
    for a in 5 45; do
      tmq-trace --alpha "$a" "$tmpdir/belt.obj" | tmq-quantize solve - --mesh "$tmpdir/belt.obj" >"$tmpdir/belt.tmesh"
      run_tool 0 tmq-embed "$tmpdir/belt.tmesh" "$tmpdir/belt.obj" --prefix "$tmpdir/belt"
      run_tool 0 tmq-metrics layout "$tmpdir/belt.layout" "$tmpdir/belt-quads.obj"
      assert_output --regexp "check features on layout arcs +pass: all 24 feature edges lie on layout arcs"
      assert_output --partial "all checks pass"
      # the cube's 6 faces with the 4 it runs round cut in two
      assert_output --regexp "#P +10"$'\n'
    done
  done
}

@test "embed: a separatrix deviating more than alpha is exit 7 naming it, nothing written" {
  # Inflate the cube's zero-width strips (q = 1 on the length-0 arcs, 0 elsewhere):
  # neighbouring cones end up diagonal, 45 degrees off the iso-lines.
  tmq-gen cube --n 2 -o "$tmpdir/cube.obj"
  tmq-trace --alpha 15 "$tmpdir/cube.obj" |
    awk '$1 == "arcs" {n = $2; print; next} n > 0 && $1 !~ /^#/ {$7 = ($5 == 0 ? 1 : 0); n--} {print}' >"$tmpdir/bad.tmesh"
  run_tool 7 tmq-embed "$tmpdir/bad.tmesh" "$tmpdir/cube.obj" -o "$tmpdir/bad.layout"
  [[ "$stderr" == *"separatrix "*"deviates 45 degrees from the iso-lines, more than alpha = 15"* ]] || fail "$stderr"
  [[ ! -e "$tmpdir/bad.layout" ]]
}

@test "embed: usage, I/O and parse errors" {
  tmq-gen cube --n 2 -o "$tmpdir/cube.obj"
  tmq-gen cube --n 3 -o "$tmpdir/cube3.obj"
  tmq-trace --alpha 15 "$tmpdir/cube.obj" -o "$tmpdir/raw.tmesh"
  quantize_by_length <"$tmpdir/raw.tmesh" >"$tmpdir/q.tmesh"
  run_tool 4 tmq-embed "$tmpdir/raw.tmesh" "$tmpdir/cube.obj"
  [[ "$stderr" == *"not quantized"*"tmq-quantize solve"* ]] || fail "$stderr"
  run_tool 4 tmq-embed "$tmpdir/q.tmesh" "$tmpdir/cube3.obj"
  [[ "$stderr" == *"traced from a mesh with"* ]] || fail "$stderr"
  run_tool 3 tmq-embed "$tmpdir/missing.tmesh" "$tmpdir/cube.obj"
  run_tool 2 tmq-embed - - <"$tmpdir/q.tmesh"
  run_tool 2 tmq-embed "$tmpdir/q.tmesh"
  run_tool 2 tmq-embed "$tmpdir/q.tmesh" "$tmpdir/cube.obj" --no-such-option
  run_tool 2 tmq-embed "$tmpdir/q.tmesh" "$tmpdir/cube.obj" --alpha 10
  [[ "$stderr" == *"below the alpha"* ]] || fail "$stderr"
}

@test "embed: fold (cones of valence 1, 2, 1): cells with two corners identified give the layout; every layout check passes" {
  require_tool tmq-quantize
  require_tool tmq-metrics
  # the one cell at a valence-1 cone has its two edges there glued: its other two corners are
  # one vertex of the coarse quad mesh, and each patch touches itself (was exit 7 "cell (0, 0)
  # of patch 1 has two corners identified", and tmq-quantize solve --mesh exit 8)
  local a
  tmq-gen fold -o "$tmpdir/fold.obj"
  for a in 5 25 45; do
    run_tool 0 bash -c "tmq-trace --alpha $a '$tmpdir/fold.obj' | tmq-quantize solve - --mesh '$tmpdir/fold.obj' -o '$tmpdir/f$a.tmesh'"
    run_tool 0 tmq-embed "$tmpdir/f$a.tmesh" "$tmpdir/fold.obj" -o "$tmpdir/f$a.layout" --stats
    [[ "$(stat_of patches)" == 2 ]] || fail "alpha $a: $(stat_of patches) patches, expected the 2 folded squares"
    run_tool 0 tmq-metrics layout "$tmpdir/f$a.layout" --tmesh "$tmpdir/f$a.tmesh"
    assert_line --regexp '^verdict +all checks pass$'
    assert_line --regexp '^check patches are disks +pass'
  done
}

# Per quad OBJ $1: the fold blocks (a vertex of 2 quads, both with one vertex of 3 quads), the
# smallest scaled Jacobian of their quads and of all quads (as tmq-metrics measures it: the
# quad's normal from its diagonals), as "blocks MIN_BLOCK MIN_ALL".
fold_blocks_of() {
  python3 - "$1" <<'PY'
import sys, math
V, F = [], []
for l in open(sys.argv[1]):
    t = l.split()
    if t and t[0] == 'v': V.append([float(x) for x in t[1:4]])
    if t and t[0] == 'f': F.append([int(x) - 1 for x in t[1:5]])
sub = lambda a, b: [a[i] - b[i] for i in range(3)]
cross = lambda a, b: [a[1]*b[2] - a[2]*b[1], a[2]*b[0] - a[0]*b[2], a[0]*b[1] - a[1]*b[0]]
dot = lambda a, b: sum(a[i] * b[i] for i in range(3))
def msj(f):
    x = [V[v] for v in f]
    n = cross(sub(x[2], x[0]), sub(x[3], x[1])); ln = math.sqrt(dot(n, n))
    return min(dot(cross(sub(x[(c+1)%4], x[c]), sub(x[(c+3)%4], x[c])), n) / ln /
               math.sqrt(dot(sub(x[(c+1)%4], x[c]), sub(x[(c+1)%4], x[c])) * dot(sub(x[(c+3)%4], x[c]), sub(x[(c+3)%4], x[c])))
               for c in range(4))
at = {}
for i, f in enumerate(F):
    for v in f: at.setdefault(v, []).append(i)
blocks, worst = 0, 2
for c, qs in at.items():
    if len(qs) != 2: continue
    w = [v for v in F[qs[0]] if v != c and v in F[qs[1]] and len(at[v]) == 3]
    if len(w) != 1: continue
    blocks += 1
    worst = min([worst] + [msj(F[i]) for i in at[w[0]]])
print(blocks, "%.4f" % worst, "%.4f" % min(msj(f) for f in F))
PY
}

@test "embed: fold: a block of 3 quads at each valence-1 cone; the README pipe passes every check at alpha 5 and 45" {
  require_tool tmq-quantize
  require_tool tmq-metrics
  # the grid cell at a valence-1 cone has its two edges there on one arc, a quad folded onto
  # itself (was exit 7 "is a cone of valence 1, the only quad there", after trying 10 more
  # resolutions, the subdivided input and the chord route): its 2 x 2 cells are written as 3
  # quads round a new vertex (the cone then has 2 quads, the new vertex 3)
  local a
  tmq-gen fold -o "$tmpdir/fold.obj"
  for a in 5 45; do
    run_tool 0 bash -c "tmq-trace --alpha $a '$tmpdir/fold.obj' | tmq-quantize solve - --mesh '$tmpdir/fold.obj' | tmq-embed - '$tmpdir/fold.obj' --prefix '$tmpdir/f$a' --stats"
    [[ "$(stat_of fold_blocks)" == 2 ]] || fail "alpha $a: $(stat_of fold_blocks) fold blocks"
    [[ "$(stat_of quad_resolution)" == "$(stat_of quad_resolution_asked)" ]] || fail "alpha $a: resolution raised: $stderr"
    [[ "$stderr" != *"warning"* ]] || fail "alpha $a: $stderr"
    run_tool 0 tmq-metrics layout "$tmpdir/f$a.layout" "$tmpdir/f$a-quads.obj"
    assert_line --regexp '^verdict +all checks pass$'
    assert_line --regexp '^check no inverted quad +pass'
    assert_line --regexp '^check quad mesh base complex = #P +pass: .* has 2 patches, the layout 2; 2 of the layout.s 2 cones of valence 1 found as fold blocks'
    local r
    r=$(fold_blocks_of "$tmpdir/f$a-quads.obj")
    # measured: 2 blocks, their quads' smallest scaled Jacobian 0.60 (all quads: 0.23, grid
    # cells next to the blocks round the sharp cones)
    awk -v r="$r" 'BEGIN { split(r, x, " "); exit !(x[1] == 2 && x[2] > 0.5 && x[3] > 0) }' || fail "alpha $a: blocks, min block, min all: $r"
  done
  # the JSON report has the quads' own count
  run_tool 0 tmq-metrics layout "$tmpdir/f5.layout" "$tmpdir/f5-quads.obj" --json
  [[ "$(json_value <(echo "$output") 'd["quad_base_complex_patches"]')" == 2 ]] || fail "$output"
}

@test "embed: separatrices across strips of width 0 (box --zero-strips): the pipe passes every check" {
  require_tool tmq-quantize
  require_tool tmq-metrics
  # separatrices reach the UV point of a strip of width 0 at one vertex and leave it from the
  # vertex across the strip: they walk along the edge of UV length 0 between them (was exit 7
  # "separatrix 1 ... cannot find its way around mesh vertex 8")
  local zs a
  for zs in 2 5; do
    tmq-gen box --zero-strips "$zs" -o "$tmpdir/box$zs.obj"
    for a in 5 35; do
      run_tool 0 bash -c "tmq-trace --alpha $a '$tmpdir/box$zs.obj' | tmq-quantize solve - --mesh '$tmpdir/box$zs.obj' -o '$tmpdir/b$zs-$a.tmesh'"
      run_tool 0 tmq-embed "$tmpdir/b$zs-$a.tmesh" "$tmpdir/box$zs.obj" --prefix "$tmpdir/b$zs-$a" --stats
      [[ "$(stat_of patches)" == 5 ]] || fail "zero strips $zs, alpha $a: $(stat_of patches) patches"
      run_tool 0 tmq-metrics layout "$tmpdir/b$zs-$a.layout" "$tmpdir/b$zs-$a-quads.obj" --tmesh "$tmpdir/b$zs-$a.tmesh"
      assert_line --regexp '^verdict +all checks pass$'
    done
  done
}

@test "embed: three separatrices of a cone on a strip of width 0 reach it through the vertex across (icosa --zero-strips 3): they leave it apart, every check passes" {
  require_tool tmq-quantize
  require_tool tmq-metrics
  # at alpha 35 and 45 the ILP's layout has separatrices of 26.6 degrees whose directions at a
  # valence-3 cone next to the strip all lie in the corners of the vertex across it: they all
  # walked the one edge of UV length 0 to the cone (was: tmq-quantize exit 8 "... run along the
  # same mesh edge; tmq-embed will refuse this T-mesh")
  local a
  tmq-gen icosa --zero-strips 3 --seed 2 -o "$tmpdir/iz.obj"
  for a in 35 45; do
    run_tool 0 bash -c "tmq-trace --alpha $a '$tmpdir/iz.obj' | tmq-quantize solve - --mesh '$tmpdir/iz.obj' -o '$tmpdir/iz$a.tmesh'"
    run_tool 0 tmq-embed "$tmpdir/iz$a.tmesh" "$tmpdir/iz.obj" --prefix "$tmpdir/iz$a" --stats
    [[ "$(stat_of split_corner_ends)" -gt 0 ]] || fail "alpha $a: no end moved"
    run_tool 0 tmq-metrics layout "$tmpdir/iz$a.layout" "$tmpdir/iz$a-quads.obj" --tmesh "$tmpdir/iz$a.tmesh"
    assert_line --regexp '^verdict +all checks pass$'
    assert_line --regexp '^d_max +26\.57 deg'
  done
}

@test "embed: a sharp crease oblique to the iso-lines under a patch (tmq-gen crease, 160 degrees): the quads of the chart maps it cuts a corner off are mended on the surface; every layout check passes" {
  require_tool tmq-quantize
  require_tool tmq-metrics
  local a
  # random widths: the crease (a line of triangle diagonals) is oblique to the quad grid and
  # cuts corners off quads at every resolution (tmq-embed before quad_mend: exit 7 here), of the
  # patches' own chart maps (--chart-param); the layout's optimized map inverts none there (MSJ_avg
  # 0.954 against 0.912)
  tmq-gen crease --widths random -o "$tmpdir/c.obj"
  for a in 5 25 45; do
    tmq-trace --alpha $a "$tmpdir/c.obj" | tmq-quantize solve - --mesh "$tmpdir/c.obj" -o "$tmpdir/c$a.q.tmesh"
    run_tool 0 tmq-embed "$tmpdir/c$a.q.tmesh" "$tmpdir/c.obj" --prefix "$tmpdir/o$a" --stats
    run_tool 0 tmq-metrics layout "$tmpdir/o$a.layout" "$tmpdir/o$a-quads.obj"
    [[ "$output" == *"verdict"*"all checks pass"* ]] || fail "alpha $a: $output"
    run_tool 0 tmq-embed "$tmpdir/c$a.q.tmesh" "$tmpdir/c.obj" --prefix "$tmpdir/c$a" --chart-param --stats
    (($(stat_of inverted_sampled) >= 1)) || fail "alpha $a: no quad inverted as sampled: $stderr"
    (($(stat_of mended_vertices) >= 1)) || fail "alpha $a: nothing mended: $stderr"
    [[ "$(stat_of quad_resolution)" == "$(stat_of quad_resolution_asked)" ]] || fail "alpha $a: resolution raised: $stderr"
    run_tool 0 tmq-metrics layout "$tmpdir/c$a.layout" "$tmpdir/c$a-quads.obj"
    [[ "$output" == *"verdict"*"all checks pass"* ]] || fail "alpha $a: $output"
  done
}

@test "solve --stats: one round_<k> line per checked solve, saying what its rows are for" {
  # without layout rows only the separation rounds bound d: round 0 needs deviation rows
  run --separate-stderr bash -c "'$TMQ_BIN/tmq-gen' icosa --widths random --seed 3 > '$BATS_TEST_TMPDIR/i.obj' &&
    '$TMQ_BIN/tmq-trace' --alpha 15 '$BATS_TEST_TMPDIR/i.obj' |
    '$TMQ_BIN/tmq-quantize' solve - --no-layout-rows --stats -o '$BATS_TEST_TMPDIR/i.q.tmesh'"
  assert_success
  rounds=$(sed -n 's/^tmq-quantize: stats: separation_rounds //p' <<<"$stderr")
  [ "$rounds" -ge 1 ] || fail "expected separation rounds: $stderr"
  lines=$(grep -c '^tmq-quantize: stats: round_[0-9]* objective ' <<<"$stderr")
  [ "$lines" -eq $((rounds + 1)) ] || fail "$rounds rounds, $lines round lines: $stderr"
  grep -Eq '^tmq-quantize: stats: round_0 objective [0-9.]+, d_max [0-9.]+, solve_ms [0-9.]+, check_ms [0-9.]+, rows [1-9][0-9]* \(deviation, S0_n[0-9]+_n[0-9]+' <<<"$stderr" ||
    fail "round_0 names its deviation rows: $stderr"
  last=$(grep '^tmq-quantize: stats: round_' <<<"$stderr" | tail -1)
  [[ "$last" == *", rows 0" ]] || fail "the last round adds no row: $last"
}

@test "embed: cones next to strips of width 0 (tmq-gen --zero-strips): the README pipe passes every check, #P of the ILP's first solve" {
  require_tool tmq-quantize
  require_tool tmq-metrics
  # a strip of width 0 runs past a cone: a separatrix along the strip left the cone across it
  # (along an edge of UV length 0) where a perpendicular one has to cross it, and both walked
  # that edge (was exit 8 at every alpha: "separatrix 1 ... and separatrix 7 ... run along the
  # same mesh edge"); now it takes the cone's own edge along the strip. On the sphere a patch
  # corner at such a cone then spanned 242.6 degrees on the surface (an inverted quad): ends move
  # onto the strip's other edges along their directions
  local spec name a
  for spec in "cube --zero-strips 3 --seed 2:5 25 45" "genus2 --zero-strips 3 --seed 2:5 25 45" \
              "icosa --zero-strips 3 --seed 2:5 25" "icosa --widths random --zero-strips 2 --seed 5:5 25" \
              "sphere --zero-strips 3 --seed 2:5 45"; do
    name=${spec%%:*}
    name=${name// /}
    tmq-gen ${spec%%:*} -o "$tmpdir/$name.obj"
    for a in ${spec#*:}; do
      run_tool 0 bash -c "tmq-trace --alpha $a '$tmpdir/$name.obj' | tmq-quantize solve - --mesh '$tmpdir/$name.obj' --stats -o '$tmpdir/$name-$a.tmesh'"
      [[ "$stderr" == *"stats: separation_rounds 0"* ]] || fail "$name alpha $a: separation rounds: $stderr"
      run_tool 0 tmq-embed "$tmpdir/$name-$a.tmesh" "$tmpdir/$name.obj" --prefix "$tmpdir/$name-$a"
      run_tool 0 tmq-metrics layout "$tmpdir/$name-$a.layout" "$tmpdir/$name-$a-quads.obj" --tmesh "$tmpdir/$name-$a.tmesh"
      assert_line --regexp '^verdict +all checks pass$'
      assert_line --regexp '^check quad mesh base complex = #P +pass'
    done
  done
}
