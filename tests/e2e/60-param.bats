#!/usr/bin/env bats
# tmq-param end to end: plain meshes in, seamless parametrizations out.
#  * the shared plain meshes (../shared/data/plain, skipped when absent) and
#    Debian's libcgal-demo meshes (elk, fandisk with features, eight of genus 2,
#    lion with boundaries; skipped when the package is absent): exit 0, and the
#    output passes ../shared/tools/check_seamless.py --weld and tmq-metrics input;
#  * the pipeline tmq-param | tmq-trace | tmq-quantize solve (| tmq-embed);
#  * determinism, stdin/stdout, options, refusals and the flip exit code.
# The largest shared models (rocker-arm.obj, fertility.obj) go through the
# whole pipeline once, at alpha 15 (about a second each); `make bench` times them.

load helpers

CGAL_DATA=/usr/share/doc/libcgal-dev/data.tar.gz

setup_file() {
  # Extract the libcgal-demo meshes once for the whole file.
  if [[ -f "$CGAL_DATA" ]]; then
    mkdir -p "$BATS_FILE_TMPDIR/cgal"
    tar -xzf "$CGAL_DATA" -C "$BATS_FILE_TMPDIR/cgal" \
      data/meshes/elk.off data/meshes/fandisk.off data/meshes/eight.off data/meshes/lion.off \
      data/meshes/triangle.off 2>/dev/null || true
  fi
}

setup() {
  require_tool tmq-param
}

# cgal_mesh NAME: path of a libcgal-demo mesh, or skip.
cgal_mesh() {
  local p="$BATS_FILE_TMPDIR/cgal/data/meshes/$1"
  [[ -f "$p" ]] || skip "libcgal-demo meshes not installed ($CGAL_DATA; make deps installs libcgal-demo)"
  echo "$p"
}

# param_once OUT [OPTIONS] MESH: tmq-param --stats OPTIONS MESH -o $tmpdir/OUT, exit 0, its
# stderr in $stderr; run once per file for the same OPTIONS MESH (helpers.bash: once), the
# tests that parametrize a mesh alike share that run (the output's bytes do not depend on
# --stats). A test that checks determinism runs tmq-param itself a second time.
param_once() {
  local out=$1 key
  shift
  key=param-$(printf '%s\0' "$@" | md5sum | cut -c1-16)
  once "$key" run_tool 0 tmq-param --stats "$@" -o "$BATS_FILE_TMPDIR/once/$key/param-once.obj"
  [[ "$out" == param-once.obj ]] || mv "$tmpdir/param-once.obj" "$tmpdir/$out"
}

# check_param OUT.obj: the independent checker says seamless (residual <= 1e-9
# of the UV extent), no flipped or degenerate triangle, Gauss-Bonnet holds,
# boundary aligned; tmq-metrics input accepts it. The checker's report (--weld
# --json) is left in OUT.obj.json.
check_param() {
  local out=$1 bad
  require_check_seamless
  python3 "$CHECK_SEAMLESS" --weld --json "$out" >"$out.json"
  # the checks read in one python run
  bad=$(python3 - "$out.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))[0]
if d["seamless"] is not True: print("not seamless")
elif not d["seam_max_residual_rel_extent"] <= 1e-9: print("seam residual: %r" % d["seam_max_residual_rel_extent"])
elif d["n_flipped_or_degenerate_uv"] != 0: print("flipped/degenerate: %r" % d["n_flipped_or_degenerate_uv"])
elif d["gauss_bonnet_sum_quarter_turns"] != d["gauss_bonnet_expected"]: print("Gauss-Bonnet does not hold")
elif d["n_interior_v_holonomy_vs_anglesum_mismatch_mod4"] != 0: print("holonomy and angle sums disagree")
elif not (d["boundary_max_misalignment"] or 0) <= 1e-9: print("boundary not aligned: %r" % d["boundary_max_misalignment"])
PY
  ) || fail "$out: the checker's report unreadable"
  [[ -z "$bad" ]] || fail "$out: $bad"
  if [[ -x "$TMQ_BIN/tmq-metrics" ]]; then
    run_tool 0 tmq-metrics input "$out"
    assert_line --regexp '^verdict +ok'
    assert_line --regexp '^seam residual before +0 '
  fi
}

@test "param: --help names the options and an example pipeline; --version" {
  run_tool 0 tmq-param --help
  for o in --edge-length --scale --curvature-weight --feature-angle --alpha --stats -o; do
    assert_output --partial -- "$o"
  done
  assert_output --partial "tmq-trace"
  run_tool 0 tmq-param --version
  assert_output --partial "tmq "
}

@test "param: usage errors exit 2" {
  run_tool 2 tmq-param
  run_tool 2 tmq-param --no-such-option x.obj
  run_tool 2 tmq-param --edge-length 1 --scale 2 x.obj
  run_tool 2 tmq-param --edge-length -1 x.obj
  run_tool 2 tmq-param --feature-angle 200 x.obj
  run_tool 2 tmq-param --alpha 0.5 x.obj
  run_tool 2 tmq-param --alpha 50 x.obj
  run_tool 2 tmq-param --alpha-each-trial x.obj
  run_tool 2 tmq-param --align-cones 45 x.obj
  run_tool 2 tmq-param --align-distance 4 x.obj
}

@test "param: shared rocker-arm2500 (genus 1), bunny (genus 0), block (genus 3, CAD)" {
  require_shared_data plain/rocker-arm2500.obj
  for m in rocker-arm2500.obj bunny.off block.off; do
    param_once "$m.obj" "$SHARED_DATA/plain/$m"
    [[ "$stderr" == *"flipped faces 0"* ]] || fail "$m: $stderr"
    [[ "$stderr" == *"seam residual 0 "* ]] || fail "$m: $stderr"
    check_param "$tmpdir/$m.obj"
  done
  # genus from the checker (its report by check_param)
  [[ "$(json_value "$tmpdir/rocker-arm2500.obj.obj.json" 'd[0]["genus"]')" == 1.0 ]]
  [[ "$(json_value "$tmpdir/block.off.obj.json" 'd[0]["genus"]')" == 3.0 ]]
}

@test "param: libcgal-demo elk and eight (genus 2) are flip-free and seamless" {
  for m in elk.off eight.off; do
    local p
    p=$(cgal_mesh "$m")
    param_once "$m.obj" "$p"
    check_param "$tmpdir/$m.obj"
  done
  # (the checker's report by check_param)
  [[ "$(json_value "$tmpdir/eight.off.obj.json" 'd[0]["genus"]')" == 2.0 ]]
  [[ "$(json_value "$tmpdir/eight.off.obj.json" 'd[0]["gauss_bonnet_expected"]')" == -8 ]]
}

@test "param: the elk's map is not sheared by the cancellation: iso-line orthogonality >= 0.97 (0.915 with --keep-handle-holonomy)" {
  require_tool tmq-metrics
  local p o
  p=$(cgal_mesh elk.off)
  # measured: 0.982 (76 cones); with the handle loops' holonomy kept, 0.915 (the cancellation
  # at radius 2 forced 1.65 rad round one handle loop); --cone-metric 1: 0.991
  param_once elk.off.obj "$p"
  run_tool 0 tmq-metrics input --json "$tmpdir/elk.off.obj" -o "$tmpdir/elk.json"
  o=$(json_value "$tmpdir/elk.json" 'd["map_orthogonality"]')
  python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) >= 0.97 else 1)" "$o" || fail "orthogonality $o"
  run_tool 0 tmq-param --keep-handle-holonomy "$p" -o "$tmpdir/keep.obj"
  run_tool 0 tmq-metrics input --json "$tmpdir/keep.obj" -o "$tmpdir/keep.json"
  o=$(json_value "$tmpdir/keep.json" 'd["map_orthogonality"]')
  python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) < 0.95 else 1)" "$o" || fail "kept: orthogonality $o"
}

@test "param: fandisk with --feature-angle 40: feature edges written as l lines, on iso-lines" {
  local p
  p=$(cgal_mesh fandisk.off)
  param_once fandisk.obj --feature-angle 40 "$p"
  local nl
  nl=$(grep -c '^l ' "$tmpdir/fandisk.obj")
  ((nl > 500)) || fail "only $nl feature lines"
  [[ "$stderr" == *"boundary/feature misalignment 0"* ]] || fail "$stderr"
  check_param "$tmpdir/fandisk.obj"
  # every `l` edge has one coordinate exactly constant in every face it borders
  python3 - "$tmpdir/fandisk.obj" <<'EOF'
import sys
V, T, F, L = [], [], [], []
for line in open(sys.argv[1]):
    p = line.split()
    if not p: continue
    if p[0] == 'vt': T.append((float(p[1]), float(p[2])))
    elif p[0] == 'f': F.append([tuple(int(x) - 1 for x in c.split('/')) for c in p[1:]])
    elif p[0] == 'l': L.append((int(p[1]) - 1, int(p[2]) - 1))
feat = set((min(a, b), max(a, b)) for a, b in L)
bad = 0
for f in F:
    for j in range(3):
        a, b = f[j], f[(j + 1) % 3]
        if (min(a[0], b[0]), max(a[0], b[0])) in feat:
            ua, ub = T[a[1]], T[b[1]]
            if ua[0] != ub[0] and ua[1] != ub[1]: bad += 1
sys.exit(1 if bad else 0)
EOF
}

# boundary_angle_gap OUT.obj: the largest |chart angle - surface angle| (degrees)
# over the boundary vertices of a tmq-param output, and the vertex.
boundary_angle_gap() {
  python3 - "$1" <<'PY'
import math, sys
V, T, F, count = [], [], [], {}
for line in open(sys.argv[1]):
    s = line.split()
    if s and s[0] == "v": V.append([float(x) for x in s[1:4]])
    elif s and s[0] == "vt": T.append([float(x) for x in s[1:3]])
    elif s and s[0] == "f": F.append([[int(x) - 1 for x in c.split("/")[:2]] for c in s[1:4]])
for f in F:
    for i in range(3):
        e = tuple(sorted((f[i][0], f[(i + 1) % 3][0])))
        count[e] = count.get(e, 0) + 1
boundary = {v for e, n in count.items() if n == 1 for v in e}
def angle(p, q, r):
    u = [b - a for a, b in zip(p, q)]; w = [b - a for a, b in zip(p, r)]
    if len(u) == 3:
        c = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
    else:
        c = [u[0] * w[1] - u[1] * w[0]]
    return math.atan2(math.sqrt(sum(x * x for x in c)), sum(a * b for a, b in zip(u, w)))
surface, chart = {}, {}
for f in F:
    for i in range(3):
        (v, t), (v1, t1), (v2, t2) = f[i], f[(i + 1) % 3], f[(i + 2) % 3]
        if v in boundary:
            surface[v] = surface.get(v, 0) + angle(V[v], V[v1], V[v2])
            chart[v] = chart.get(v, 0) + angle(T[t], T[t1], T[t2])
gap, at = max((abs(math.degrees(chart[v] - surface[v])), v) for v in boundary)
print("%.1f %d" % (gap, at))
PY
}

@test "param: libcgal-demo lion (boundary loops): boundary exactly on iso-lines, corners reported" {
  local p
  p=$(cgal_mesh lion.off)
  param_once lion.obj "$p"
  [[ "$stderr" == *"boundary corners"* ]]
  check_param "$tmpdir/lion.obj"
  # (the checker's report by check_param)
  [[ "$(json_value "$tmpdir/lion.obj.json" 'd[0]["boundary_max_misalignment"]')" == 0.0 ]]
  # no boundary vertex is a quarter turn or more off its surface angle (the
  # 8-degree spike at vertex 4165 is the largest gap, 82 degrees: a triangle
  # corner is a right angle; before, vertex 6787 spanned 198.1 degrees at 90)
  local gap
  gap=$(boundary_angle_gap "$tmpdir/lion.obj")
  [[ "$(python3 -c "print(${gap% *} < 90)")" == True ]] || fail "largest boundary angle gap: $gap"
}

@test "param: a jagged disk (an 8-degree spike): the cusp's quarter turn taken where convex quads can fill the corner" {
  # A flat disk (centre, 3 rings of 8), vertex 18 of the outer ring pushed out,
  # an ear triangle 18 17 25 with an 8-degree tip at 25 on the outer edge 17-18.
  # The tip becomes a right angle; vertex 18 (191.8 degrees on the surface)
  # or 17 (232.5) gives a quarter turn up. From 18 (the field's choice) it
  # would be a 90-degree corner over 191.8 degrees, which no convex quad fills
  # (before: boundary corners 6, {1:5, 3:1}).
  python3 - "$tmpdir/jagged.obj" <<'PY'
import math, sys
n, rings, P, F = 8, 3, [[0.0, 0.0]], []
ring = lambda k, i: 1 + k * n + i % n
for k in range(rings):
    for i in range(n):
        a = 2 * math.pi * i / n - math.pi / 2 - math.pi / n
        r = (k + 1) / rings * (1 + 0.3 * (k + 1) / rings if i == 1 else 1)
        P.append([r * math.cos(a), r * math.sin(a)])
F += [[0, ring(0, i), ring(0, i + 1)] for i in range(n)]
for k in range(rings - 1):
    for i in range(n):
        F += [[ring(k, i), ring(k + 1, i), ring(k + 1, i + 1)], [ring(k, i), ring(k + 1, i + 1), ring(k, i + 1)]]
A, B = P[ring(rings - 1, 0)], P[ring(rings - 1, 1)]
d = [B[0] - A[0], B[1] - A[1]]; ln = math.hypot(*d); u = [d[0] / ln, d[1] / ln]; o = [u[1], -u[0]]
t = math.radians(80)
P.append([A[0] + 7 * ln * (math.cos(t) * u[0] + math.sin(t) * o[0]), A[1] + 7 * ln * (math.cos(t) * u[1] + math.sin(t) * o[1])])
F.append([ring(rings - 1, 1), ring(rings - 1, 0), len(P) - 1])
with open(sys.argv[1], "w") as f:
    f.writelines("v %.9f %.9f 0\n" % (x, y) for x, y in P)
    f.writelines("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in F)
PY
  run_tool 0 tmq-param --stats "$tmpdir/jagged.obj" -o "$tmpdir/jagged.p.obj"
  [[ "$stderr" == *"boundary corners 4 by valence {1:4}"* ]] || fail "$stderr"
  [[ "$stderr" == *"1 boundary edges turned at cusps, 0 cusps left"* ]] || fail "$stderr"
  check_param "$tmpdir/jagged.p.obj"
  local gap
  gap=$(boundary_angle_gap "$tmpdir/jagged.p.obj")
  [[ "$(python3 -c "print(${gap% *} < 90)")" == True ]] || fail "largest boundary angle gap: $gap"
}

@test "param: libcgal-demo lion through the README pipe at alpha 15 (layout and quads; it stopped at a 198-degree corner)" {
  require_tool tmq-trace
  require_tool tmq-quantize
  require_tool tmq-embed
  local p
  p=$(cgal_mesh lion.off)
  param_once lion.obj "$p"
  run_tool 0 tmq-trace --alpha 15 "$tmpdir/lion.obj" -o "$tmpdir/lion.tmesh"
  run_tool 0 tmq-quantize solve "$tmpdir/lion.tmesh" --mesh "$tmpdir/lion.obj" -o "$tmpdir/lion.q.tmesh"
  run_tool 0 tmq-embed "$tmpdir/lion.q.tmesh" "$tmpdir/lion.obj" --prefix "$tmpdir/lion" --stats
  [[ "$stderr" == *"tmq-embed: stats: patches "* ]] || fail "$stderr"
}

# lion_quantize ALPHA: the libcgal-demo lion through tmq-param, tmq-trace and tmq-quantize solve
# --mesh --stats (its stderr left in $stderr), or skip.
lion_quantize() {
  require_tool tmq-trace
  require_tool tmq-quantize
  require_tool tmq-embed
  require_tool tmq-metrics
  local p
  p=$(cgal_mesh lion.off)
  param_once lion.obj "$p"
  run_tool 0 tmq-trace --alpha "$1" "$tmpdir/lion.obj" -o "$tmpdir/lion.tmesh"
  run_tool 0 tmq-quantize solve "$tmpdir/lion.tmesh" --mesh "$tmpdir/lion.obj" -o "$tmpdir/lion.q.tmesh" --stats
}

# lion_embed_moved: tmq-embed on lion_quantize's output (its stderr kept in $embed_stderr), at
# least one separatrix to the boundary ending off its iso-line, every tmq-metrics layout check.
lion_embed_moved() {
  run_tool 0 tmq-embed "$tmpdir/lion.q.tmesh" "$tmpdir/lion.obj" --prefix "$tmpdir/lion" --stats
  embed_stderr=$stderr
  local moved
  moved=$(sed -n 's/^tmq-embed: stats: boundary_ends_moved //p' <<<"$stderr")
  ((moved >= 1)) || fail "no end moved: $stderr"
  run_tool 0 tmq-metrics layout "$tmpdir/lion.layout" "$tmpdir/lion-quads.obj"
  [[ "$output" == *"verdict"*"all checks pass"* ]] || fail "$output"
}

@test "param: libcgal-demo lion at alpha 45: separatrices to the boundary whose iso-line misses their boundary arc end on it (no embedding rows)" {
  # The quantization has two separatrices from boundary corners on the other side of a cone's
  # trace than their iso-lines (next to boundary arcs of q = 0): main's tmq-quantize stopped
  # with exit 8 ("is not embedded like the layout") after embedding rows.
  lion_quantize 45
  [[ "$stderr" == *"stats: separation_rows_embedding 0"* ]] || fail "$stderr"
  lion_embed_moved
}

@test "param: libcgal-demo lion at alpha 35: the chord route's separatrices to the boundary end on their arc off their iso-line, d measured (it was refused at 0.0965 degrees)" {
  # The straight route fails there (separatrices 45 and 139 end beyond cone 70's trace end);
  # the chord route's last chords meet their boundary sides off the iso-lines. main's
  # tmq-quantize stopped with exit 8, its check refusing separatrix 8 at d 0.0965 (layout: 0).
  lion_quantize 35
  lion_embed_moved
  [[ "$embed_stderr" == *"stats: chord_route 1"* ]] || fail "$embed_stderr"
}

@test "param: same input, same bytes; stdin to stdout" {
  require_shared_data plain/rocker-arm2500.obj
  run_tool 0 tmq-param "$SHARED_DATA/plain/rocker-arm2500.obj" -o "$tmpdir/a.obj"
  run_tool 0 tmq-param "$SHARED_DATA/plain/rocker-arm2500.obj" -o "$tmpdir/b.obj"
  cmp "$tmpdir/a.obj" "$tmpdir/b.obj"
  tmq-param - <"$SHARED_DATA/plain/rocker-arm2500.obj" >"$tmpdir/c.obj"
  # the comment names the input; the data are the same
  cmp <(grep -v '^#' "$tmpdir/a.obj") <(grep -v '^#' "$tmpdir/c.obj")
  # one vt per cut-mesh vertex: shared among the corners of a wedge
  nvt=$(grep -c '^vt ' "$tmpdir/a.obj")
  nf=$(grep -c '^f ' "$tmpdir/a.obj")
  ((nvt < 3 * nf / 2)) || fail "$nvt vt lines for $nf faces"
}

@test "param: --edge-length and --scale set the UV scale" {
  require_shared_data plain/bunny.off
  run_tool 0 tmq-param --stats --edge-length 0.01 "$SHARED_DATA/plain/bunny.off" -o "$tmpdir/a.obj"
  [[ "$stderr" == *"(h = 100)"* ]] || fail "$stderr"
  run_tool 0 tmq-param --stats --scale 50 "$SHARED_DATA/plain/bunny.off" -o "$tmpdir/b.obj"
  [[ "$stderr" == *"(h = 50)"* ]] || fail "$stderr"
  require_check_seamless
  python3 "$CHECK_SEAMLESS" --weld --json "$tmpdir/a.obj" >"$tmpdir/a.json"
  python3 "$CHECK_SEAMLESS" --weld --json "$tmpdir/b.obj" >"$tmpdir/b.json"
  # twice the scale, about twice the mean UV edge length
  python3 -c 'import json,sys; a=json.load(open(sys.argv[1]))[0]["mean_uv_edge_len"]; b=json.load(open(sys.argv[2]))[0]["mean_uv_edge_len"]; sys.exit(0 if 1.8 < a / b < 2.2 else 1)' \
    "$tmpdir/a.json" "$tmpdir/b.json"
}

@test "param: the pipeline tmq-param | tmq-trace | tmq-quantize solve" {
  require_tool tmq-trace
  require_tool tmq-quantize
  local inputs=()
  [[ -f "$SHARED_DATA/plain/rocker-arm2500.obj" ]] && inputs+=("$SHARED_DATA/plain/rocker-arm2500.obj")
  [[ -f "$SHARED_DATA/plain/bunny.off" ]] && inputs+=("$SHARED_DATA/plain/bunny.off")
  [[ -f "$BATS_FILE_TMPDIR/cgal/data/meshes/elk.off" ]] && inputs+=("$BATS_FILE_TMPDIR/cgal/data/meshes/elk.off")
  ((${#inputs[@]})) || skip "no input mesh (shared data and libcgal-demo absent)"
  for m in "${inputs[@]}"; do
    local n
    n=$(basename "$m")
    tmq-param "$m" | tmq-trace --alpha 15 - | tmq-quantize solve - -o "$tmpdir/$n.q.tmesh"
    [[ -s "$tmpdir/$n.q.tmesh" ]]
    head -1 "$tmpdir/$n.q.tmesh" | grep -qx 'tmesh 1'
  done
}

@test "param: eight (genus 2) and fandisk (features) through tmq-embed: a conforming layout" {
  require_tool tmq-trace
  require_tool tmq-quantize
  require_tool tmq-embed
  local p
  for spec in "eight.off" "fandisk.off --feature-angle 40"; do
    set -- $spec
    p=$(cgal_mesh "$1")
    shift
    param_once p.obj "$@" "$p"
    run_tool 0 tmq-trace --alpha 15 "$tmpdir/p.obj" -o "$tmpdir/p.tmesh"
    run_tool 0 tmq-quantize solve "$tmpdir/p.tmesh" -o "$tmpdir/p.q.tmesh"
    run_tool 0 tmq-embed "$tmpdir/p.q.tmesh" "$tmpdir/p.obj" -o "$tmpdir/p.layout" --stats
    [[ "$stderr" == *"tmq-embed: stats: patches "* ]] || fail "$stderr"
  done
}

@test "param: every shared plain mesh and elk through tmq-embed at alpha 15 (solve --mesh): the layout checks pass" {
  require_tool tmq-trace
  require_tool tmq-quantize
  require_tool tmq-embed
  require_tool tmq-metrics
  local inputs=() m n
  for m in rocker-arm2500.obj rocker-arm.obj fertility.obj bunny.off block.off; do
    [[ -f "$SHARED_DATA/plain/$m" ]] && inputs+=("$SHARED_DATA/plain/$m")
  done
  [[ -f "$BATS_FILE_TMPDIR/cgal/data/meshes/elk.off" ]] && inputs+=("$BATS_FILE_TMPDIR/cgal/data/meshes/elk.off")
  ((${#inputs[@]})) || skip "no input mesh (shared data and libcgal-demo absent)"
  # (coarse_run: the pipe and tmq-metrics layout's checks, shared with the tests below)
  for m in "${inputs[@]}"; do
    coarse_run "$m" 15 1000000
  done
}

# coarse_run MESH ALPHA MAX_P [PARAM OPTIONS]: tmq-param (defaults) and the pipeline
# at ALPHA; the layout passes every check, d_max <= ALPHA and #P <= MAX_P (issue 14:
# measured with the default field: curvature at the scale of one target edge length,
# cone pairs within 2 cancelled: rocker arm 153, block 76, fertility 142, bunny 149,
# elk 852; before them, --curvature-scale 0 --cancel-cones 0: 274, 98, 137, 234, 1335;
# the smoothest field, --curvature-weight 0, gave 887, 214, 440, 467, 2486).
# The pipe runs once per file for the same MESH, ALPHA and options (helpers.bash: once;
# several tests and the loop over every shared mesh take the same runs).
coarse_run() {
  local m=$1 a=$2 max=$3 n
  shift 3
  n=$(basename "$m")
  once "coarse-$(printf '%s\0' "$m" "$a" "$@" | md5sum | cut -c1-16)" coarse_pipe "$m" "$a" "$@"
  coarse_check "$n" "$a" "$max"
}

# coarse_check NAME ALPHA MAX_P: the pipe's $tmpdir/NAME.json passes every check, d_max <= ALPHA,
# #P <= MAX_P (in COARSE_P).
coarse_check() {
  local n=$1 a=$2 max=$3 p
  [[ $(json_value "$tmpdir/$n.json" 'd["all_pass"]') == true ]] || fail "$n: $(cat "$tmpdir/$n.json")"
  python3 -c "import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if d['d_max'] <= $a else 1)" "$tmpdir/$n.json" ||
    fail "$n: d_max above $a"
  p=$(json_value "$tmpdir/$n.json" 'd["patches"]')
  ((p <= max)) || fail "$n at alpha $a: $p patches, more than $max"
  COARSE_P=$p
}

# coarse_pipe MESH ALPHA [PARAM OPTIONS]: coarse_run's pipe into $tmpdir/NAME.{obj,tmesh,q.tmesh,layout,json}.
coarse_pipe() {
  local m=$1 a=$2 n
  shift 2
  n=$(basename "$m")
  param_once "$n.obj" "$@" "$m"
  layout_pipe "$n" "$a"
}

# layout_pipe NAME ALPHA: the README pipe on $tmpdir/NAME.obj into $tmpdir/NAME.{tmesh,q.tmesh,layout,json}.
layout_pipe() {
  local n=$1 a=$2
  run_tool 0 tmq-trace --alpha "$a" "$tmpdir/$n.obj" -o "$tmpdir/$n.tmesh"
  run_tool 0 tmq-quantize solve "$tmpdir/$n.tmesh" --mesh "$tmpdir/$n.obj" -o "$tmpdir/$n.q.tmesh"
  run_tool 0 tmq-embed "$tmpdir/$n.q.tmesh" "$tmpdir/$n.obj" -o "$tmpdir/$n.layout"
  run_tool 0 tmq-metrics layout --json "$tmpdir/$n.layout" -o "$tmpdir/$n.json"
}

@test "param: as coarse as measured: the shared rocker arm at alpha 15, #P <= 130 (paper 159)" {
  require_shared_data plain/rocker-arm.obj
  require_tool tmq-embed
  # measured: 118 (153 with --keep-handle-holonomy: the handle's field twisted)
  coarse_run "$SHARED_DATA/plain/rocker-arm.obj" 15 130
}

# quads_run NAME MESH ALPHA MAX_P MIN_MSJ [PARAM OPTIONS]: the README pipe with the quad mesh into
# $tmpdir/NAME.*: every check passes, d_max <= ALPHA, #P <= MAX_P, MSJ_avg >= MIN_MSJ. The array
# QUADS_EMBED, when set, holds more tmq-embed options.
quads_run() {
  local n=$1 m=$2 a=$3 max=$4 msj=$5 p
  shift 5
  param_once "$n.obj" "$@" "$m"
  run_tool 0 tmq-trace --alpha "$a" "$tmpdir/$n.obj" -o "$tmpdir/$n.tmesh"
  run_tool 0 tmq-quantize solve "$tmpdir/$n.tmesh" --mesh "$tmpdir/$n.obj" -o "$tmpdir/$n.q.tmesh"
  run_tool 0 tmq-embed "$tmpdir/$n.q.tmesh" "$tmpdir/$n.obj" --prefix "$tmpdir/$n" "${QUADS_EMBED[@]}"
  run_tool 0 tmq-metrics layout --json "$tmpdir/$n.layout" "$tmpdir/$n-quads.obj" -o "$tmpdir/$n.json"
  [[ $(json_value "$tmpdir/$n.json" 'd["all_pass"]') == true ]] || fail "$(cat "$tmpdir/$n.json")"
  p=$(json_value "$tmpdir/$n.json" 'd["patches"]')
  ((p <= max)) || fail "$p patches"
  python3 -c "import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if d['d_max'] <= $a and d['msj_avg'] >= $msj else 1)" "$tmpdir/$n.json" ||
    fail "d_max or MSJ_avg $(json_value "$tmpdir/$n.json" 'd["msj_avg"]')"
}

@test "param: --conformal-iterations 3 on the shared rocker arm at alpha 15: #P <= 90 (paper 159), MSJ_avg >= 0.975 (0.973 and 118 without)" {
  require_shared_data plain/rocker-arm.obj
  require_tool tmq-embed
  # measured: 74 patches, MSJ_avg 0.979, map orthogonality 0.991 (0.986 without)
  quads_run rc "$SHARED_DATA/plain/rocker-arm.obj" 15 90 0.975 --conformal-iterations 3
}

@test "param: --conformal-target orthogonal on the shared rocker arm at alpha 15: #P <= 115 (paper 159), MSJ_avg >= 0.982 (0.979 with the similarity target)" {
  require_shared_data plain/rocker-arm.obj
  require_tool tmq-embed
  # measured: 104 patches, MSJ_avg 0.986, map orthogonality 0.998 (0.991 with the similarity target)
  quads_run ro "$SHARED_DATA/plain/rocker-arm.obj" 15 115 0.982 --conformal-iterations 3 --conformal-target orthogonal
}

@test "param: as coarse as measured: the shared block at alpha 35, #P <= 84 (paper 76)" {
  require_shared_data plain/block.off
  require_tool tmq-embed
  coarse_run "$SHARED_DATA/plain/block.off" 35 84
}

@test "param: the shared fertility at alpha 5 as coarse as the paper: #P <= 421 (paper 337; --alpha 5 alone 607)" {
  require_shared_data plain/fertility.obj
  require_tool tmq-embed
  # measured: 403 (d_max 4.81, MSJ_avg 0.972): the field of curvature weight 0.0003 (48 cones,
  # 513 patches unaligned; 607 with the default 0.001) aligned three times (499 / none, rejected
  # at 662 / 403). --cancel-cones 1 leaves only the field with all its cones to align: the same
  # bytes as the default 8 stages, in 13 s of tmq-param CPU instead of 55 s (cpu_total_ms).
  coarse_run "$SHARED_DATA/plain/fertility.obj" 5 421 --alpha 5 --curvature-weight 0.0003 --cancel-cones 1 \
    --align-cones 15 --align-each-stage --align-rounds 3
}

@test "param: as coarse as measured: the shared fertility at alpha 20, #P <= 201 (paper 161; --realign 1 below: <= 172)" {
  require_shared_data plain/fertility.obj
  require_tool tmq-embed
  # measured: 178 patches, MSJ_avg 0.984
  coarse_run "$SHARED_DATA/plain/fertility.obj" 20 201
}

@test "param: as coarse as measured: the shared fertility at alpha 30, #P <= 156 (paper 105)" {
  require_shared_data plain/fertility.obj
  require_tool tmq-embed
  coarse_run "$SHARED_DATA/plain/fertility.obj" 30 156
}

@test "param: as coarse as measured: the shared bunny at alpha 35, #P <= 165 (paper 148 at 20-35)" {
  require_shared_data plain/bunny.off
  require_tool tmq-embed
  coarse_run "$SHARED_DATA/plain/bunny.off" 35 165
}

@test "param: as coarse as measured: elk (libcgal-demo) at alpha 15, #P <= 940 (paper 134)" {
  require_tool tmq-embed
  local elk="$BATS_FILE_TMPDIR/cgal/data/meshes/elk.off"
  [[ -f "$elk" ]] || skip "libcgal-demo meshes not installed ($CGAL_DATA; make deps installs libcgal-demo)"
  coarse_run "$elk" 15 940
}

@test "param: --align-cones 30: the shared fertility at alpha 30, #P <= 120 (142 without; paper 105), the pairs on shared iso-lines, seamless, flip-free" {
  require_shared_data plain/fertility.obj
  require_tool tmq-embed
  local m="$SHARED_DATA/plain/fertility.obj"
  param_once al.obj --align-cones 30 "$m"
  [[ "$stderr" =~ stats:\ align_kept\ ([0-9]+) ]] || fail "$stderr"
  ((BASH_REMATCH[1] >= 5)) || fail "only ${BASH_REMATCH[1]} pairs aligned"
  [[ "$stderr" =~ stats:\ align_residual\ ([0-9.e+-]+) ]] || fail "$stderr"
  python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) <= 1e-9 else 1)" "${BASH_REMATCH[1]}" ||
    fail "alignment residual ${BASH_REMATCH[1]}"
  check_param "$tmpdir/al.obj"
  coarse_run "$m" 30 120 --align-cones 30
}

@test "param: the default field is coarser than the former one: the shared bunny at alpha 35, cone pairs cancelled" {
  require_shared_data plain/bunny.off
  require_tool tmq-embed
  local m="$SHARED_DATA/plain/bunny.off" now before
  param_once now.obj "$m"
  [[ "$stderr" =~ stats:\ cancelled_cone_pairs\ ([0-9]+) ]] || fail "$stderr"
  ((BASH_REMATCH[1] > 0)) || fail "no cone pair cancelled"
  coarse_run "$m" 35 165
  now=$COARSE_P
  coarse_run "$m" 35 1000 --curvature-scale 0 --cancel-cones 0
  before=$COARSE_P
  ((now < before)) || fail "#P $now with the default field, $before before"
}

@test "param: --cancel-cones 0 keeps every cone of the field; bad values are usage errors" {
  require_shared_data plain/bunny.off
  run_tool 0 tmq-param --stats --cancel-cones 0 "$SHARED_DATA/plain/bunny.off" -o "$tmpdir/a.obj"
  [[ "$stderr" == *"stats: cancelled_cone_pairs 0"* ]] || fail "$stderr"
  [[ "$stderr" =~ stats:\ cones\ ([0-9]+) ]]
  local all=${BASH_REMATCH[1]}
  param_once b.obj "$SHARED_DATA/plain/bunny.off"
  [[ "$stderr" =~ stats:\ cones\ ([0-9]+) ]]
  ((BASH_REMATCH[1] < all)) || fail "cones ${BASH_REMATCH[1]} with cancellation, $all without"
  run_tool 2 tmq-param --cancel-cones -1 x.obj
  run_tool 2 tmq-param --cancel-smoothing 2 x.obj
  run_tool 2 tmq-param --curvature-scale -1 x.obj
}

@test "param: the cancellation goes radius by radius; a stage that misses its cones or folds more is refused, the stages before it kept" {
  require_shared_data plain/rocker-arm.obj
  require_shared_data plain/fertility.obj
  # --cancel-smoothing 0 on the rocker arm: cancelled in one shot, the field did not
  # reach its cones in 8 steps and all 39 cones came back; now 2 trials are refused
  # and 8 pairs stay cancelled (23 cones).
  run_tool 0 tmq-param --stats --cancel-smoothing 0 "$SHARED_DATA/plain/rocker-arm.obj" -o "$tmpdir/r.obj"
  [[ "$stderr" =~ stats:\ cancel_refused\ ([0-9]+) ]] && ((BASH_REMATCH[1] > 0)) || fail "$stderr"
  [[ "$stderr" =~ stats:\ cancelled_cone_pairs\ ([0-9]+) ]] && ((BASH_REMATCH[1] > 0)) || fail "$stderr"
  check_param "$tmpdir/r.obj"
  # --cancel-cones 4 on fertility with the handle holonomy kept (the cancellation before
  # the ninth session): in one shot the solution folded (174 flipped triangles) and all 48
  # cones came back; now the trials that fold more are refused, 7 pairs stay cancelled, no
  # flip. With the default (the nearest quarter turn round each handle) no trial folds more:
  # 8 pairs, none refused.
  run_tool 0 tmq-param --stats --cancel-cones 4 --keep-handle-holonomy "$SHARED_DATA/plain/fertility.obj" -o "$tmpdir/f.obj"
  [[ "$stderr" =~ stats:\ cancel_refused\ ([0-9]+) ]] && ((BASH_REMATCH[1] > 0)) || fail "$stderr"
  [[ "$stderr" =~ stats:\ cancelled_cone_pairs\ ([0-9]+) ]] && ((BASH_REMATCH[1] > 2)) || fail "$stderr"
  [[ "$stderr" == *"stats: flips 0"* ]] || fail "$stderr"
  check_param "$tmpdir/f.obj"
  run_tool 0 tmq-param --stats --cancel-cones 4 "$SHARED_DATA/plain/fertility.obj" -o "$tmpdir/f2.obj"
  [[ "$stderr" == *"stats: cancel_refused 0"* ]] || fail "$stderr"
  [[ "$stderr" =~ stats:\ cancelled_cone_pairs\ ([0-9]+) ]] && ((BASH_REMATCH[1] > 7)) || fail "$stderr"
  [[ "$stderr" == *"stats: flips 0"* ]] || fail "$stderr"
  # the default refuses nothing on the shared models
  param_once d.obj "$SHARED_DATA/plain/rocker-arm.obj"
  [[ "$stderr" == *"stats: cancel_refused 0"* ]] || fail "$stderr"
  run_tool 2 tmq-param --cancel-step -1 x.obj
}

@test "param: --cancel-cones 8 on the elk keeps 33 pairs cancelled (in one shot: all 98 cones back), #P <= 560 at alpha 15" {
  require_tool tmq-embed
  local elk="$BATS_FILE_TMPDIR/cgal/data/meshes/elk.off"
  [[ -f "$elk" ]] || skip "libcgal-demo meshes not installed ($CGAL_DATA; make deps installs libcgal-demo)"
  # measured: 32 cones, #P 513 at alpha 15 (870 / 611 at 5 / 10); the one-shot
  # cancellation fell back to all 98 cones: 1128 at 15.
  param_once e.obj --cancel-cones 8 "$elk"
  [[ "$stderr" =~ stats:\ cones\ ([0-9]+) ]] && ((BASH_REMATCH[1] <= 40)) || fail "$stderr"
  coarse_run "$elk" 15 560 --cancel-cones 8
}

# candidates_checked STDERR: the candidate_<i> lines of tmq-param --alpha --stats: at least
# two, the chosen one has the fewest patches (CANDIDATE_MIN).
candidates_checked() {
  local min=-1 chosen=-1 n=0 line
  while read -r line; do
    [[ "$line" =~ candidate_[0-9]+\ component\ [0-9]+\ K\ ([0-9.]+)\ pairs\ [0-9]+\ cones\ [0-9]+\ patches\ ([0-9]+|none) ]] || fail "bad line: $line"
    n=$((n + 1))
    [[ ${BASH_REMATCH[2]} == none ]] && continue
    ((min < 0 || BASH_REMATCH[2] < min)) && min=${BASH_REMATCH[2]}
    [[ "$line" == *" chosen" ]] && chosen=${BASH_REMATCH[2]}
  done < <(grep -o 'stats: candidate_.*' <<<"$1")
  ((n >= 2)) || fail "$n candidates: $1"
  ((chosen == min)) || fail "chosen $chosen patches, fewest $min: $1"
  CANDIDATE_MIN=$min
}

@test "param: --alpha 15 chooses the cone set by its layout: tmq-gen sphere, #P 60 -> <= 39 (cancellation stages K 0, 2, 6, 8)" {
  require_tool tmq-gen
  require_tool tmq-embed
  # measured: the default (K = 2) keeps 32 cones and gives 60 patches at alpha 15;
  # the candidates give 540 / 60 / 51 / 39 patches at K 0 / 2 / 6 / 8 (152 / 32 / 16 / 8 cones).
  run_tool 0 tmq-gen sphere --size medium -o "$tmpdir/sphere.obj"
  param_once a.obj --alpha 15 "$tmpdir/sphere.obj"
  candidates_checked "$stderr"
  [[ "$stderr" == *"stats: select_alpha 15"* ]] || fail "$stderr"
  [[ "$stderr" =~ stats:\ cones\ ([0-9]+) ]] && ((BASH_REMATCH[1] <= 8)) || fail "$stderr"
  run_tool 0 tmq-param --alpha 15 "$tmpdir/sphere.obj" -o "$tmpdir/b.obj"
  cmp "$tmpdir/a.obj" "$tmpdir/b.obj" || fail "not deterministic"
  coarse_run "$tmpdir/sphere.obj" 15 39 --alpha 15
  ((COARSE_P == CANDIDATE_MIN)) || fail "the pipe gives $COARSE_P patches, tmq-param counted $CANDIDATE_MIN"
  local chosen=$COARSE_P
  coarse_run "$tmpdir/sphere.obj" 15 1000
  ((chosen < COARSE_P)) || fail "#P $chosen with --alpha, $COARSE_P without"
  # --alpha-each-trial: a second pass, trial by trial; never more patches than the stages'
  run_tool 0 tmq-param --alpha 15 --alpha-each-trial --stats "$tmpdir/sphere.obj" -o "$tmpdir/t.obj"
  [[ "$stderr" == *" trial"* ]] || fail "no trial candidate: $stderr"
  candidates_checked "$stderr"
  ((CANDIDATE_MIN <= chosen)) || fail "--alpha-each-trial: $CANDIDATE_MIN patches, --alpha: $chosen"
  # --cancel-cones 0: nothing to choose from, the output of --cancel-cones 0 alone
  run_tool 0 tmq-param --alpha 15 --cancel-cones 0 --stats "$tmpdir/sphere.obj" -o "$tmpdir/c.obj"
  [[ "$stderr" != *"candidate_"* ]] || fail "$stderr"
  run_tool 0 tmq-param --cancel-cones 0 "$tmpdir/sphere.obj" -o "$tmpdir/d.obj"
  cmp "$tmpdir/c.obj" "$tmpdir/d.obj" || fail "--alpha changed the output of --cancel-cones 0"
}

@test "param: --alpha 10 on the elk (libcgal-demo): #P <= 660; with --align-cones 20 --align-each-stage <= 257, 1.25 x the paper's 206 (default 1300)" {
  require_tool tmq-embed
  local elk="$BATS_FILE_TMPDIR/cgal/data/meshes/elk.off" plain=-1 line p
  [[ -f "$elk" ]] || skip "libcgal-demo meshes not installed ($CGAL_DATA; make deps installs libcgal-demo)"
  # measured (the handle loops' holonomy the nearest quarter turn, cone_cancel.h): candidates
  # K 0 / 1 / 2 / 4 / 5 / 6 / 7 / 8 give 1612 / 1599 / 1300 / 915 / 943 / 643 / 745 / 778
  # patches at alpha 10 (--alpha alone keeps K 6: 28 pairs, 42 cones); each aligned
  # (--align-each-stage, DEG 20): rejected at 1781 / 1890 / 1375 / 916, 403, 244, rejected
  # at 488 / 589; K 6 aligned (48 pairs) is kept. With the holonomy kept
  # (--keep-handle-holonomy) the unaligned ones gave 500 and the aligned 403. One run
  # checks both: the unaligned candidates are --alpha's own.
  param_once elk.obj --alpha 10 --align-cones 20 --align-each-stage "$elk"
  candidates_checked "$stderr"
  while read -r line; do
    [[ "$line" == *" aligned "* ]] && continue
    [[ "$line" =~ patches\ ([0-9]+) ]] || continue
    ((plain < 0 || BASH_REMATCH[1] < plain)) && plain=${BASH_REMATCH[1]}
  done < <(grep -o 'stats: candidate_.*' <<<"$stderr")
  ((plain > 0 && plain <= 660)) || fail "--alpha's own candidates: fewest $plain patches"
  grep -q 'stats: candidate_.* aligned [0-9]* chosen' <<<"$stderr" || fail "no aligned candidate kept: $stderr"
  # early rejection: aligned candidates whose first ILP solution has more patches than the
  # best so far are not laid out further (measured: 6 of the 8; with the holonomy kept 7 of
  # the 8, among them K 8's, which never embeds: 50 separation rounds); each has more
  # patches than the one kept
  local rejected=0
  while read -r line; do
    [[ "$line" == *" aligned "* ]] || fail "an unaligned candidate rejected: $line"
    [[ "$line" =~ rejected_at\ ([0-9]+) ]] && ((BASH_REMATCH[1] > CANDIDATE_MIN)) || fail "$line"
    rejected=$((rejected + 1))
  done < <(grep -o 'stats: candidate_.* rejected_at .*' <<<"$stderr")
  ((rejected >= 1)) || fail "no aligned candidate rejected early: $stderr"
  layout_pipe elk 10
  coarse_check elk 10 257
  ((COARSE_P < plain)) || fail "aligned $COARSE_P, not fewer than $plain"
}

# elk_orthogonal NAME ALPHA MAX_P ALIGN_DEG ROUNDS: quads_run on the libcgal-demo elk at ALPHA with
# MSJ_avg >= 0.95, tmq-param --alpha ALPHA --align-cones ALIGN_DEG --align-rounds ROUNDS and the
# options the issue 14 search found (curvature weight 0.004, both holonomies, three orthogonal
# refinement steps); QUADS_EMBED as for quads_run. Skips without the libcgal-demo meshes.
elk_orthogonal() {
  local n=$1 a=$2 max=$3 deg=$4 rounds=$5
  local elk="$BATS_FILE_TMPDIR/cgal/data/meshes/elk.off"
  [[ -f "$elk" ]] || skip "libcgal-demo meshes not installed ($CGAL_DATA; make deps installs libcgal-demo)"
  require_tool tmq-embed
  quads_run "$n" "$elk" "$a" "$max" 0.95 --alpha "$a" --align-cones "$deg" --align-each-stage --align-rounds "$rounds" \
    --curvature-weight 0.004 --alpha-both-holonomies --conformal-iterations 3 --conformal-target orthogonal
}

@test "param: the elk at alpha 5 as coarse as the paper and as square: #P <= 515 (paper 412), MSJ_avg >= 0.95 at 1 % of the diagonal (orthogonal refinement)" {
  # measured: 468 patches, d_max 4.21, MSJ_avg 0.965 (0.946 at the default density of half the
  # input's triangles), map orthogonality 0.979. Without the refinement the fewest were 489
  # patches at MSJ_avg 0.933 at 1 % (0.891). --align-rounds 3: 533; 10: 399 (MSJ_avg 0.972 at 1 %),
  # at about twice the time (176 s against 95).
  local QUADS_EMBED=(--edge-length 1%)
  elk_orthogonal elk5o 5 515 17 5
}

@test "param: as coarse as measured and as square: the shared bunny at alpha 5, #P <= 1360 (paper 1088), MSJ_avg >= 0.95" {
  require_shared_data plain/bunny.off
  require_tool tmq-embed
  # measured: 1212 patches, d_max 4.96, MSJ_avg 0.978 (0.983 at 1 % of the diagonal)
  quads_run bunny5 "$SHARED_DATA/plain/bunny.off" 5 1360 0.95
}

@test "param: the elk at alpha 10 as coarse as the paper and as square: #P <= 257 (paper 206), MSJ_avg >= 0.95 (orthogonal refinement, quads at 1 % of the diagonal, --relax-passes 3)" {
  # measured: 250 patches, d_max 9.63, MSJ_avg 0.9519 (0.9499 without the relaxation, 0.929 at the
  # default density of half the input's triangles); map orthogonality 0.951. The pinned run above
  # (244 patches, no refinement) has MSJ_avg 0.915 at 1 %.
  local QUADS_EMBED=(--edge-length 1% --relax-passes 3)
  elk_orthogonal elk10o 10 257 25 10
}

@test "param: the elk at alpha 15 as coarse as the paper and as square: #P <= 167 (paper 134), MSJ_avg >= 0.95 at 1 % of the diagonal (orthogonal refinement)" {
  # measured: 163 patches, d_max 13.44, MSJ_avg 0.951 (0.910 at the default density of half the
  # input's triangles), map orthogonality 0.957. --align-cones 25: 169 patches, MSJ_avg 0.969. The
  # fewest without the refinement were 176 patches, MSJ_avg 0.944 at 1 % (0.877), orthogonality
  # 0.91 (--align-cones 20 --curvature-weight 0.003).
  local QUADS_EMBED=(--edge-length 1%)
  elk_orthogonal elk15o 15 167 23 10
}

@test "param: --realign 1 (not the default): the shared fertility at alpha 20, #P <= 172 (default field 178, paper 161)" {
  require_shared_data plain/fertility.obj
  require_tool tmq-embed
  coarse_run "$SHARED_DATA/plain/fertility.obj" 20 172 --realign 1
  run_tool 2 tmq-param --realign -1 x.obj
}

# Issue 14, diagnosis: the paper's layout rows (4) do not make the layouts dense.
# Without them (solve --no-layout-rows: validity rows only, deviation bounded by
# the separation rounds alone) the optimum is the same on every tmq-param output
# measured (rocker arm 15, block 35, fertility 5/20/30, bunny 5/35, elk 5/10/15);
# the ILP at alpha 45 without rounds (no deviation bound) reaches fewer patches
# (block 61 of 98 with the former field). What the rows enforce is what the cone positions of the input
# require at alpha.
@test "param: the layout rows are not what makes the shared block dense: --no-layout-rows gives the same #P at 35" {
  require_shared_data plain/block.off
  require_tool tmq-embed
  local m="$SHARED_DATA/plain/block.off" kind p0 p1
  param_once b.obj "$m"
  run_tool 0 tmq-trace --alpha 35 "$tmpdir/b.obj" -o "$tmpdir/b.tmesh"
  for kind in paper ablation; do
    local extra=()
    [[ $kind == ablation ]] && extra=(--no-layout-rows)
    run_tool 0 tmq-quantize solve "$tmpdir/b.tmesh" --mesh "$tmpdir/b.obj" "${extra[@]}" -o "$tmpdir/$kind.q.tmesh"
    run_tool 0 tmq-embed "$tmpdir/$kind.q.tmesh" "$tmpdir/b.obj" -o "$tmpdir/$kind.layout"
    run_tool 0 tmq-metrics layout --json "$tmpdir/$kind.layout" -o "$tmpdir/$kind.json"
    [[ $(json_value "$tmpdir/$kind.json" 'd["all_pass"]') == true ]] || fail "$kind: $(cat "$tmpdir/$kind.json")"
  done
  p0=$(json_value "$tmpdir/paper.json" 'd["patches"]')
  p1=$(json_value "$tmpdir/ablation.json" 'd["patches"]')
  ((p0 == p1)) || fail "#P with the paper's rows $p0, without layout rows $p1"
  ((p0 <= 84)) || fail "#P $p0"
}

# Issue 14, diagnosis: the UV scale is not what makes the layouts dense. With the
# field's radii kept in model units (--curvature-scale and --cancel-cones halved),
# twice the target edge length gives the same #P: measured on the shared bunny at
# 35 (149) and fertility at 5 / 20 / 30 (1118 / 178 / 142, also at 0.5x and 4x).
@test "param: twice the target edge length, the same field: the same #P (shared bunny at alpha 35)" {
  require_shared_data plain/bunny.off
  require_tool tmq-embed
  local m="$SHARED_DATA/plain/bunny.off" el p1
  param_once s.obj "$m"
  [[ "$stderr" =~ stats:\ edge_length\ ([0-9.e-]+) ]] || fail "$stderr"
  el=$(python3 -c "print(repr(2 * ${BASH_REMATCH[1]}))")
  coarse_run "$m" 35 165
  p1=$COARSE_P
  coarse_run "$m" 35 165 --edge-length "$el" --curvature-scale 0.5 --cancel-cones 1
  ((COARSE_P == p1)) || fail "#P $p1 at the default scale, $COARSE_P at twice the edge length"
}

@test "param: the fandisk features go through tmq-trace as feature traces" {
  require_tool tmq-trace
  require_tool tmq-quantize
  local p
  p=$(cgal_mesh fandisk.off)
  param_once fandisk.obj --feature-angle 40 "$p"
  run_tool 0 tmq-trace --alpha 15 --stats "$tmpdir/fandisk.obj" -o "$tmpdir/fandisk.tmesh"
  [[ "$stderr" =~ [1-9][0-9]*\ feature ]] || fail "no feature traces: $stderr"
  run_tool 0 tmq-quantize solve "$tmpdir/fandisk.tmesh" -o "$tmpdir/fandisk.q.tmesh"
}

@test "param: refuses non-manifold, non-orientable, degenerate input and bad l lines" {
  local FIX="$REPO/tests/fixtures/mesh"
  run_tool 5 tmq-param "$FIX/non-manifold-edge.obj" -o "$tmpdir/x.obj"
  [[ "$stderr" == "tmq-param: error: "*"non-manifold edge"* ]] || fail "$stderr"
  run_tool 5 tmq-param "$FIX/inconsistent-orientation.obj" -o "$tmpdir/x.obj"
  [[ "$stderr" == *"orient"* ]] || fail "$stderr"
  run_tool 5 tmq-param "$FIX/quad.obj" -o "$tmpdir/x.obj"
  [[ ! -e "$tmpdir/x.obj" ]]
  printf 'v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 2 1 4\n' >"$tmpdir/degenerate.obj"
  run_tool 5 tmq-param "$tmpdir/degenerate.obj" -o "$tmpdir/x.obj"
  [[ "$stderr" == *"degenerate triangle: face 0 (line 5"* ]] || fail "$stderr"
  printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 4\nf 1 4 3\nl 2 3\n' >"$tmpdir/bad-l.obj"
  run_tool 4 tmq-param "$tmpdir/bad-l.obj" -o "$tmpdir/x.obj"
  [[ "$stderr" == *"bad-l.obj:7: feature edge 1-2"* ]] || fail "$stderr"
  [[ ! -e "$tmpdir/x.obj" ]]
}

@test "param: remaining flips: output written, count and faces on stderr, exit 8" {
  # A lone triangle cannot have all three boundary edges on iso-lines.
  local p
  p=$(cgal_mesh triangle.off)
  run_tool 8 tmq-param "$p" -o "$tmpdir/t.obj"
  [[ -s "$tmpdir/t.obj" ]]
  [[ "$stderr" == *"1 parametric triangle(s) flipped or degenerate"*"faces 0"* ]] || fail "$stderr"
}

@test "param: sliver caps on the creases (tmq-gen feature --sliver-caps 6): the feature graph cleaned as curves, the pipe passes" {
  require_tool tmq-gen
  require_tool tmq-trace
  require_tool tmq-quantize
  require_tool tmq-embed
  require_tool tmq-metrics
  run_tool 0 tmq-gen feature --n 4 --sliver-caps 6 -v -o "$tmpdir/s.obj"
  # the caps: "a-b: m, face;" per cap
  local caps
  caps=$(sed -n 's/.*sliver caps (crease edge a-b: vertex m, cap face)://p' <<<"$stderr")
  [[ $(tr ';' '\n' <<<"$caps" | grep -c ':') == 6 ]] || fail "caps: $caps"
  # as detected (dihedral above 40), every cap has three feature edges: 48 + 6 * 2
  run_tool 0 tmq-param "$tmpdir/s.obj" --no-feature-lines --feature-angle 40 --stats -o "$tmpdir/p.obj"
  [[ "$stderr" == *"tmq-param: stats: feature_edges 60"* ]] || fail "$stderr"
  [[ "$stderr" == *"feature graph: 12 feature edges dropped (6 sliver caps, 0 doubled creases, 0 spur edges, 0 beside a parallel chain in 0 sliver strips, 0 caps straightened), 0 added (joins and bridges)"* ]] || fail "$stderr"
  [[ "$stderr" == *"tmq-param: stats: feature_graph_dropped 12"* ]] || fail "$stderr"
  [[ "$stderr" == *"tmq-param: stats: released_features 0"* ]] || fail "$stderr"
  [[ "$stderr" == *"flipped faces 0"* ]] || fail "$stderr"
  check_param "$tmpdir/p.obj"
  # the crease runs along each cap's long edge a-b; its short edges are no `l` lines
  [[ $(grep -c '^l ' "$tmpdir/p.obj") == 48 ]] || fail "$(grep -c '^l ' "$tmpdir/p.obj") l lines"
  python3 - "$tmpdir/p.obj" "$caps" <<'PY' || fail "cap edges: $caps"
import sys
L = set()
for line in open(sys.argv[1]):
    p = line.split()
    if p and p[0] == "l":
        a, b = int(p[1]) - 1, int(p[2]) - 1
        L.add((min(a, b), max(a, b)))
for c in sys.argv[2].split(";"):
    if ":" not in c: continue
    ab, rest = c.split(":")
    a, b = map(int, ab.split("-"))
    m = int(rest.split(",")[0])
    assert (min(a, b), max(a, b)) in L, c
    assert (min(a, m), max(a, m)) not in L and (min(b, m), max(b, m)) not in L, c
PY
  local a
  for a in 15 45; do
    run_tool 0 tmq-trace --alpha $a "$tmpdir/p.obj" -o "$tmpdir/p.tmesh"
    run_tool 0 tmq-quantize solve "$tmpdir/p.tmesh" --mesh "$tmpdir/p.obj" -o "$tmpdir/p.q.tmesh"
    run_tool 0 tmq-embed "$tmpdir/p.q.tmesh" "$tmpdir/p.obj" --prefix "$tmpdir/P"
    run_tool 0 tmq-metrics layout --json "$tmpdir/P.layout" "$tmpdir/P-quads.obj" --input "$tmpdir/p.obj" -o "$tmpdir/m.json"
    [[ $(json_value "$tmpdir/m.json" 'd["all_pass"]') == true ]] || fail "alpha $a: $(cat "$tmpdir/m.json")"
    [[ $(json_value "$tmpdir/m.json" 'd["patches"]') == 6 ]] || fail "alpha $a: $(cat "$tmpdir/m.json")"
    # with feature edges the quads' own count is not comparable: skipped, none reported
    [[ $(json_value "$tmpdir/m.json" 'd["quad_base_complex_patches"] is None') == true ]] || fail "alpha $a: $(cat "$tmpdir/m.json")"
  done
  # without the cleaning the caps' short edges are released one by one (iso-line sectors)
  run_tool 0 tmq-param "$tmpdir/s.obj" --no-feature-lines --feature-angle 40 --sliver-angle 0 --stats -o "$tmpdir/p0.obj"
  [[ "$stderr" == *"tmq-param: stats: feature_graph_dropped 0"* ]] || fail "$stderr"
  [[ "$stderr" == *"tmq-param: stats: released_features 12"* ]] || fail "$stderr"
  run_tool 2 tmq-param "$tmpdir/s.obj" --sliver-angle 60 -o "$tmpdir/x.obj"
}

@test "param: the shared block with --feature-angle 40: its creases through slivers cleaned as curves, flip-free" {
  require_shared_data plain/block.off
  param_once block.obj --feature-angle 40 "$SHARED_DATA/plain/block.off"
  [[ "$stderr" == *"flipped faces 0"* ]] || fail "$stderr"
  [[ "$stderr" == *"tmq-param: stats: feature_edges 668"* ]] || fail "$stderr"
  [[ "$stderr" == *"feature graph: 144 feature edges dropped (26 sliver caps, 47 doubled creases, 0 spur edges, 54 beside a parallel chain in 18 sliver strips, 3 caps straightened), 10 added (joins and bridges)"* ]] || fail "$stderr"
  # faces 641 and 644 (which fold as detected): the crease 340 - 302 - 304 is kept, the edges
  # of the slivers beside it (dihedral 178.4 deg, and the one then left to a dead end) go
  [[ "$stderr" == *"edge 340-342 dropped: it meets feature edge 302-340 at 3.65 deg in face 641"* ]] || fail "$stderr"
  [[ "$stderr" == *"edge 302-342 dropped: it meets feature edge 304-302 at 0.56 deg in face 644 (one crease drawn twice) and vertex 342 is a dead end"* ]] || fail "$stderr"
  [[ "$stderr" == *"tmq-param: stats: cones_valence_0"* ]] && fail "a cone of valence 0: $stderr"
  check_param "$tmpdir/block.obj"
  # as detected (--sliver-angle 0) faces 641 and 644 fold
  run_tool 8 tmq-param --feature-angle 40 --sliver-angle 0 "$SHARED_DATA/plain/block.off" -o "$tmpdir/block0.obj"
  [[ "$stderr" == *"faces 641 644"* ]] || fail "$stderr"
}

# Creases detected twice along strips of slivers (tools/param/crease_strips.h):
# the block's rounded edges are strips of slivers about 2e-3 wide, both sides
# marked by the dihedral test and broken where it dips below 40 degrees.
@test "param: the shared block's creases detected twice along sliver strips become one crease each; the README pipe passes at alpha 5" {
  require_shared_data plain/block.off
  require_tool tmq-trace
  require_tool tmq-quantize
  require_tool tmq-embed
  require_tool tmq-metrics
  param_once b.obj --feature-angle 40 "$SHARED_DATA/plain/block.off"
  [[ "$stderr" == *"tmq-param: stats: feature_graph_dropped 144"* ]] || fail "$stderr"
  [[ "$stderr" == *"tmq-param: stats: feature_graph_strips 18"* ]] || fail "$stderr"
  [[ "$stderr" == *"tmq-param: stats: feature_graph_bridged 10"* ]] || fail "$stderr"
  # 21 that would fold, and the 3 edges left as isolated creases shorter than one target edge
  # (fold-over slivers, dihedral 130-170 deg: the next test)
  [[ "$stderr" == *"tmq-param: stats: released_features 24"* ]] || fail "$stderr"
  [[ "$stderr" == *"24 feature edges released (21 would fold, 3 of isolated creases shorter than one target edge)"* ]] || fail "$stderr"
  [[ "$stderr" == *"flipped faces 0"* ]] || fail "$stderr"
  # along y = z = -10: the chain 362 .. 377 (the side that leaves the strip) goes
  # beside 366 .. 392, whose end 366 is joined to 362 (dihedral 38.83 deg)
  [[ "$stderr" == *"edge 365-367 dropped: with the chain of 13 edge(s) from vertex 366 to vertex 392, the chain of 7 edge(s) from vertex 362 to vertex 377 is one crease detected twice along a strip of slivers"* ]] || fail "$stderr"
  [[ "$stderr" == *"edge 366-362 added: it joins the end 366 of the chain of 13 edge(s) from vertex 366 to vertex 392 to vertex 362"* ]] || fail "$stderr"
  [[ "$stderr" == *"overlap side by side"* ]] || fail "$stderr"
  check_param "$tmpdir/b.obj"
  [[ $(grep -c '^l ' "$tmpdir/b.obj") == 510 ]] || fail "$(grep -c '^l ' "$tmpdir/b.obj") l lines"
  # no two iso-line edges (sharing no vertex) within 5% of the target edge and 20 deg of parallel
  python3 - "$tmpdir/b.obj" 0.0592 <<'PY' || fail "parallel iso-lines left"
import math, sys
V, L = [], []
for line in open(sys.argv[1]):
    p = line.split()
    if p and p[0] == "v": V.append(tuple(map(float, p[1:4])))
    elif p and p[0] == "l": L.append((int(p[1].split("/")[0]) - 1, int(p[2].split("/")[0]) - 1))
eps = float(sys.argv[2])
sub = lambda a, b: tuple(x - y for x, y in zip(a, b))
dot = lambda a, b: sum(x * y for x, y in zip(a, b))
def dist(p, a, b):
    ab = sub(b, a); t = max(0.0, min(1.0, dot(sub(p, a), ab) / dot(ab, ab)))
    return math.dist(p, tuple(x + t * y for x, y in zip(a, ab)))
cells = {}
key = lambda v: tuple(int(math.floor(c)) for c in V[v])
for i, (a, b) in enumerate(L):
    for v in (a, b): cells.setdefault(key(v), set()).add(i)
bad = []
for i, (a, b) in enumerate(L):
    for v in (a, b):
        k = key(v)
        for d in [(x, y, z) for x in (-1, 0, 1) for y in (-1, 0, 1) for z in (-1, 0, 1)]:
            for j in cells.get(tuple(c + e for c, e in zip(k, d)), ()):
                c, e = L[j]
                if len({a, b, c, e}) < 4 or dist(V[v], V[c], V[e]) > eps: continue
                u, w = sub(V[b], V[a]), sub(V[e], V[c])
                if abs(dot(u, w)) / math.sqrt(dot(u, u) * dot(w, w)) > math.cos(math.radians(20)):
                    bad.append((a, b, c, e))
assert not bad, bad[:5]
PY
  run_tool 0 tmq-param --feature-angle 40 "$SHARED_DATA/plain/block.off" -o "$tmpdir/b2.obj"
  cmp -s "$tmpdir/b.obj" "$tmpdir/b2.obj" || fail "not the same bytes on a second run"
  # without the strip rules: the graph as before (562 iso-lines, 559 after the isolated creases)
  run_tool 0 tmq-param --feature-angle 40 --no-crease-strips --stats "$SHARED_DATA/plain/block.off" -o "$tmpdir/n.obj"
  [[ "$stderr" == *"tmq-param: stats: feature_graph_dropped 85"* ]] || fail "$stderr"
  [[ $(grep -c '^l ' "$tmpdir/n.obj") == 559 ]] || fail "$(grep -c '^l ' "$tmpdir/n.obj") l lines"
  # the README pipe at alpha 5 (with the old graph: 50 separation rounds, exit 7)
  run_tool 0 tmq-trace --alpha 5 "$tmpdir/b.obj" -o "$tmpdir/b.tmesh"
  run_tool 0 tmq-quantize solve "$tmpdir/b.tmesh" --mesh "$tmpdir/b.obj" -o "$tmpdir/b.q.tmesh"
  run_tool 0 tmq-embed "$tmpdir/b.q.tmesh" "$tmpdir/b.obj" --prefix "$tmpdir/P"
  run_tool 0 tmq-metrics layout --json "$tmpdir/P.layout" "$tmpdir/P-quads.obj" -o "$tmpdir/m.json"
  [[ $(json_value "$tmpdir/m.json" 'd["all_pass"]') == true ]] || fail "$(cat "$tmpdir/m.json")"
}

# Isolated creases shorter than one target edge (tools/param/iso_lines.h,
# release_isolated_creases): after the iso-line sectors released what would fold, the
# block kept 3 single feature edges with two dead ends, 0.94 to 1.18 long (target edge
# 1.18), at fold-over slivers of its triangulation (dihedral 130-170 deg; edge
# 1344-1347 beside faces 2622 and 2624 near (0.9, -10, 5.9), folded 177 deg onto the
# face y = -10). The ILP quantized each to 0 and its edge lay on no layout arc: the
# README pipe failed tmq-metrics' check "features on layout arcs" at alpha 15, 25
# (1 edge: 1344-1347) and 45 (3: 314-357 ...). They are released now.
@test "param: the shared block with --feature-angle 40: isolated creases shorter than one edge released; the README pipe passes at alpha 15 and 45" {
  require_shared_data plain/block.off
  require_tool tmq-trace
  require_tool tmq-quantize
  require_tool tmq-embed
  require_tool tmq-metrics
  param_once b.obj --feature-angle 40 "$SHARED_DATA/plain/block.off"
  # the three pieces are no feature lines any more (vertex ids 1-based in the OBJ)
  for l in "l 1345 1348" "l 1348 1345" "l 315 358" "l 358 315" "l 657 851" "l 851 657"; do
    grep -qx "$l" "$tmpdir/b.obj" && fail "feature line '$l' left"
  done
  local a
  for a in 15 45; do
    run_tool 0 tmq-trace --alpha $a "$tmpdir/b.obj" -o "$tmpdir/b.tmesh"
    run_tool 0 tmq-quantize solve "$tmpdir/b.tmesh" --mesh "$tmpdir/b.obj" -o "$tmpdir/b.q.tmesh"
    run_tool 0 tmq-embed "$tmpdir/b.q.tmesh" "$tmpdir/b.obj" --prefix "$tmpdir/P"
    run_tool 0 tmq-metrics layout --json "$tmpdir/P.layout" "$tmpdir/P-quads.obj" -o "$tmpdir/m.json"
    [[ $(json_value "$tmpdir/m.json" 'd["all_pass"]') == true ]] || fail "alpha $a: $(cat "$tmpdir/m.json")"
    [[ $(json_value "$tmpdir/m.json" 'd["d_max"] <= '$a) == true ]] || fail "alpha $a: $(cat "$tmpdir/m.json")"
  done
}
