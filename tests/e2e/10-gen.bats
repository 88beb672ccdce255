#!/usr/bin/env bats
# tmq-gen end to end: every family x {unit, random} widths (small size) passes
#  * the independent checker ../shared/tools/check_seamless.py (when present), and
#  * tmq-metrics input --json (when built),
# as exactly seamless, flip-free, with the expected cones and aligned boundaries
# (each test skips only when neither checker is available); output is
# deterministic by --seed; usage errors exit 2.

load helpers

setup() {
  require_tool tmq-gen
}

have_check_seamless() { command -v python3 >/dev/null && [[ -f "$CHECK_SEAMLESS" ]]; }

# check_gen FAMILY WIDTHS INTERIOR BOUNDARY GENUS BOUNDARY_LOOPS [FEATURE_EDGES]
#   INTERIOR / BOUNDARY: expected histograms of cone / boundary-corner valences as
#   JSON, without the regular valences 4 / 2 (e.g. '{"3": 8}').
check_gen() {
  local family=$1 widths=$2 interior=$3 boundary=$4 genus=$5 loops=$6 features=${7:-0}
  have_check_seamless || [[ -x "$TMQ_BIN/tmq-metrics" ]] ||
    skip "neither $CHECK_SEAMLESS nor tmq-metrics is available"
  local obj="$tmpdir/$family-$widths.obj"
  run_tool 0 tmq-gen "$family" --size small --widths "$widths" --seed 17 -o "$obj"
  [[ -s "$obj" ]] || fail "tmq-gen wrote no $obj"
  if [[ -x "$TMQ_BIN/tmq-metrics" ]]; then
    check_with_metrics "$obj" "$interior" "$boundary" "$genus" "$loops" "$features"
  fi
  if have_check_seamless; then
    check_with_checker "$obj" "$widths" "$interior" "$boundary" "$genus" "$loops"
  fi
}

# tmq-metrics input --json on OBJ: usable, exact, expected cones and corners.
check_with_metrics() {
  local obj=$1
  run_tool 0 tmq-metrics input --json "$obj"
  echo "$output" >"$obj.metrics.json"
  run_tool 0 python3 - "$obj.metrics.json" "${@:2}" <<'EOF'
import json, sys
r = json.load(open(sys.argv[1]))
want_int, want_bnd = json.loads(sys.argv[2]), json.loads(sys.argv[3])
genus, loops, features = int(sys.argv[4]), int(sys.argv[5]), int(sys.argv[6])
bad = []
def check(name, ok, got):
    if not ok: bad.append("%s: got %r" % (name, got))
check("usable", r["usable"] is True, r["verdict"])
check("contract_ok", r["contract_ok"] is True, r["contract_ok"])
check("no defects", r["defects"] == [], r["defects"])
check("seam residual before sanitization == 0", r["seam_residual_before"] == 0, r["seam_residual_before"])
check("sanitization moved nothing", r["max_uv_displacement"] == 0, r["max_uv_displacement"])
check("no folded uv triangles", r["folded_uv_triangles"] == 0, r["folded_uv_triangles"])
check("no degenerate uv triangles", r["degenerate_uv_triangles"] == 0, r["degenerate_uv_triangles"])
check("cones " + json.dumps(want_int), r["cones_by_valence"] == want_int, r["cones_by_valence"])
check("boundary corners " + json.dumps(want_bnd), r["boundary_corners_by_valence"] == want_bnd,
      r["boundary_corners_by_valence"])
check("Poincare-Hopf", r["poincare_hopf_sum"] == r["poincare_hopf_expected"],
      (r["poincare_hopf_sum"], r["poincare_hopf_expected"]))
check("holonomy", r["holonomy_valence_mismatches"] == 0, r["holonomy_valence_mismatches"])
check("one component of genus %d" % genus,
      len(r["components"]) == 1 and r["components"][0]["genus"] == genus, r["components"])
check("%d boundary loops" % loops, r["boundary_loops"] == loops, r["boundary_loops"])
check("boundary aligned", r["boundary_max_misalignment"] == 0 and r["unaligned_edges"] == 0,
      (r["boundary_max_misalignment"], r["unaligned_edges"]))
check("%d feature edges" % features, r["feature_edges"] == features, r["feature_edges"])
check("nothing welded", r["welded_vertices"] == 0, r["welded_vertices"])
if bad:
    print("tmq-metrics input disagrees:\n  " + "\n  ".join(bad))
    sys.exit(1)
EOF
}

# check_seamless.py --json on OBJ: seamless to 1e-12, flip-free, expected cones.
check_with_checker() {
  local obj=$1 widths=$2 interior=$3 boundary=$4 genus=$5 loops=$6
  run_tool 0 python3 "$CHECK_SEAMLESS" --json "$obj"
  echo "$output" >"$obj.json"
  run_tool 0 python3 - "$obj.json" "$widths" "$interior" "$boundary" "$genus" "$loops" <<'EOF'
import json, sys
r = json.load(open(sys.argv[1]))[0]
widths, genus, loops = sys.argv[2], float(sys.argv[5]), int(sys.argv[6])
want_int, want_bnd = json.loads(sys.argv[3]), json.loads(sys.argv[4])
cones = {k: v for k, v in r["interior_vertex_index_hist"].items() if k != "4"}
corners = {k: v for k, v in r["boundary_vertex_index_hist"].items() if k != "2"}
bad = []
def check(name, ok, got):
    if not ok: bad.append("%s: got %r" % (name, got))
check("per_corner_uv", r["per_corner_uv"] is True, r["per_corner_uv"])
check("seamless", r["seamless"] is True, r["seamless"])
check("seam residual <= 1e-12 (rel. extent)", r["seam_max_residual_rel_extent"] <= 1e-12,
      r["seam_max_residual_rel_extent"])
check("n_edges_residual_above_1e-12_extent == 0", r["n_edges_residual_above_1e-12_extent"] == 0,
      r["n_edges_residual_above_1e-12_extent"])
check("n_flipped_uv == 0", r["n_flipped_uv"] == 0, r["n_flipped_uv"])
check("n_degenerate_uv == 0", r["n_degenerate_uv"] == 0, r["n_degenerate_uv"])
check("angle sums are exact multiples of pi/2", r["angle_sum_max_dev_from_k_pi_2"] < 1e-9,
      r["angle_sum_max_dev_from_k_pi_2"])
check("holonomy matches angle sums", r["n_interior_v_holonomy_vs_anglesum_mismatch_mod4"] == 0,
      r["n_interior_v_holonomy_vs_anglesum_mismatch_mod4"])
check("cones " + json.dumps(want_int), cones == want_int, cones)
check("boundary corners " + json.dumps(want_bnd), corners == want_bnd, corners)
check("Poincare-Hopf", r["gauss_bonnet_sum_quarter_turns"] == r["gauss_bonnet_expected"],
      (r["gauss_bonnet_sum_quarter_turns"], r["gauss_bonnet_expected"]))
check("one component", r["n_components"] == 1, r["n_components"])
check("genus %g" % genus, r["genus"] == genus, r["genus"])
check("%d boundary loops" % loops, r["n_boundary_loops"] == loops, r["n_boundary_loops"])
check("manifold", r["n_nonmanifold_edges"] == 0 and r["n_misoriented_edges"] == 0,
      (r["n_nonmanifold_edges"], r["n_misoriented_edges"]))
if loops:
    check("boundary aligned", r["boundary_max_misalignment"] == 0, r["boundary_max_misalignment"])
if widths == "unit":
    check("integer translations", r["max_translation_dist_to_Z2"] == 0, r["max_translation_dist_to_Z2"])
    check("cones on Z^2", r["max_cone_uv_dist_to_Z2"] == 0, r["max_cone_uv_dist_to_Z2"])
elif r["n_cut_edges"] > 0:
    check("random widths give non-integer translations", r["max_translation_dist_to_Z2"] > 0,
          r["max_translation_dist_to_Z2"])
if bad:
    print("check_seamless.py disagrees:\n  " + "\n  ".join(bad))
    sys.exit(1)
EOF
}

@test "cube unit: 8 valence-3 cones, integer-grid map" {
  check_gen cube unit '{"3": 8}' '{}' 0 0
}
@test "cube random" {
  check_gen cube random '{"3": 8}' '{}' 0 0
}
@test "torus unit: no cones" {
  check_gen torus unit '{}' '{}' 1 0
}
@test "torus random" {
  check_gen torus random '{}' '{}' 1 0
}
@test "icosa unit: 20 valence-3 and 12 valence-5 cones" {
  check_gen icosa unit '{"3": 20, "5": 12}' '{}' 0 0
}
@test "icosa random" {
  check_gen icosa random '{"3": 20, "5": 12}' '{}' 0 0
}
@test "genus2 unit: 8 valence-3 and 16 valence-5 cones" {
  check_gen genus2 unit '{"3": 8, "5": 16}' '{}' 2 0
}
@test "genus2 random" {
  check_gen genus2 random '{"3": 8, "5": 16}' '{}' 2 0
}
@test "box unit: open box, 4 valence-3 cones, aligned rim" {
  check_gen box unit '{"3": 4}' '{}' 0 1
}
@test "box random" {
  check_gen box random '{"3": 4}' '{}' 0 1
}
@test "disk unit: L-shaped disk, 5 convex and 1 concave boundary corner" {
  check_gen disk unit '{}' '{"1": 5, "3": 1}' 0 1
}
@test "disk random" {
  check_gen disk random '{}' '{"1": 5, "3": 1}' 0 1
}
@test "feature unit: cube with 12 feature curves" {
  check_gen feature unit '{"3": 8}' '{}' 0 0 72
}
@test "feature random" {
  check_gen feature random '{"3": 8}' '{}' 0 0 72
}
@test "sphere unit: geodesic sphere split, 122 cones" {
  check_gen sphere unit '{"3": 80, "5": 12, "6": 30}' '{}' 0 0
}
@test "sphere random" {
  check_gen sphere random '{"3": 80, "5": 12, "6": 30}' '{}' 0 0
}
@test "cones unit: torus of 3 blocks, one rotated edge each (3:6 5:6)" {
  check_gen cones unit '{"3": 6, "5": 6}' '{}' 1 0
}
@test "cones random" {
  check_gen cones random '{"3": 6, "5": 6}' '{}' 1 0
}
@test "cones --n 21: 20580 triangles, 840 cones, exactly seamless" {
  require_tool tmq-metrics
  run_tool 0 tmq-gen cones --n 21 --widths random -o "$tmpdir/c.obj"
  run_tool 0 tmq-metrics input --json "$tmpdir/c.obj"
  echo "$output" >"$tmpdir/c.json"
  run_tool 0 python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); ok = r["usable"] and r["seam_residual_before"] == 0 and r["cones_by_valence"] == {"3": 420, "5": 420}; sys.exit(0 if ok else 1)' "$tmpdir/c.json"
  run grep -c '^f ' "$tmpdir/c.obj"
  [[ "$output" == 20580 ]] || fail "faces: $output"
}

@test "pillow unit: 6 valence-2 and 2 valence-6 cones" {
  check_gen pillow unit '{"2": 6, "6": 2}' '{}' 0 0
}
@test "pillow random" {
  check_gen pillow random '{"2": 6, "6": 2}' '{}' 0 0
}
@test "slit unit: a square cut to its centre, boundary corners 1:6 and 4:1 (360 degrees at the tip)" {
  check_gen slit unit '{}' '{"1": 6, "4": 1}' 0 1
}
@test "slit random" {
  check_gen slit random '{}' '{"1": 6, "4": 1}' 0 1
}
@test "fold unit: 2 valence-1 cones and 1 valence-2 cone (triangles, not quads)" {
  check_gen fold unit '{"1": 2, "2": 1}' '{}' 0 0
  run_tool 2 tmq-gen fold --widths random
  [[ "$stderr" == *"fold takes only --n or --size"* ]] || fail "stderr: $stderr"
}

@test "--zero-strips: zero-area (never folded) UV triangles, exact, same cones; tmq-metrics and the checker agree" {
  require_tool tmq-metrics
  local f want
  for f in cube:'{"3": 8}' icosa:'{"3": 20, "5": 12}' sphere:'{"3": 80, "5": 12, "6": 30}' pillow:'{"2": 6, "6": 2}'; do
    want=${f#*:}
    f=${f%%:*}
    run_tool 0 tmq-gen "$f" --zero-strips 3 --seed 5 --verbose -o "$tmpdir/$f.obj"
    [[ "$stderr" == *" of width 0)"* ]] || fail "$f: $stderr"
    run_tool 0 tmq-metrics input --json "$tmpdir/$f.obj"
    echo "$output" >"$tmpdir/$f.json"
    [[ "$(json_value "$tmpdir/$f.json" 'd["usable"] and d["contract_ok"] and d["max_uv_displacement"] == 0')" == true ]] ||
      fail "$f: $output"
    [[ "$(json_value "$tmpdir/$f.json" 'd["folded_uv_triangles"] == 0 and d["degenerate_uv_triangles"] > 0')" == true ]] ||
      fail "$f: $output"
    [[ "$(json_value "$tmpdir/$f.json" 'd["cones_by_valence"] == '"$want")" == true ]] || fail "$f: $output"
    if have_check_seamless; then
      # the checker: exactly seamless, no flips, the same zero-area count; its
      # cones away from zero-area triangles are ours (it gives the vertices at
      # zero-area corners other angle sums, so they are not compared)
      run_tool 0 python3 "$CHECK_SEAMLESS" --weld --json "$tmpdir/$f.obj"
      echo "$output" >"$tmpdir/$f.check.json"
      [[ "$(json_value "$tmpdir/$f.check.json" 'd[0]["seamless"] and d[0]["n_flipped_uv"] == 0')" == true ]] ||
        fail "$f: $output"
      [[ "$(json_value "$tmpdir/$f.check.json" 'd[0]["n_degenerate_uv"]')" == \
         "$(json_value "$tmpdir/$f.json" 'd["degenerate_uv_triangles"]')" ]] || fail "$f: degenerate counts differ"
    fi
  done
}

@test "--from-quads: any pure quad mesh as an integer-grid map (also with zero strips); bad files exit 4/5 naming the line" {
  require_tool tmq-metrics
  # a quad mesh written as OBJ quads: the icosa family's own quads
  run_tool 0 tmq-gen icosa -o "$tmpdir/i.obj"
  awk '/^v /{print} /^f /{n++; split($2,a,"/"); split($3,b,"/"); split($4,c,"/");
       if (n % 2) {q0=a[1]; q1=b[1]; q2=c[1]} else {print "f", q0, q1, q2, c[1]}}' "$tmpdir/i.obj" >"$tmpdir/q.obj"
  run_tool 0 tmq-gen --from-quads "$tmpdir/q.obj" -o "$tmpdir/fq.obj"
  run_tool 0 tmq-metrics input --json "$tmpdir/fq.obj"
  echo "$output" >"$tmpdir/fq.json"
  [[ "$(json_value "$tmpdir/fq.json" 'd["cones_by_valence"]')" == '{"3": 20, "5": 12}' ]] || fail "$output"
  run_tool 0 tmq-gen --from-quads "$tmpdir/q.obj" --zero-strips 3 --seed 2 -o "$tmpdir/fz.obj"
  run_tool 0 tmq-metrics input --json "$tmpdir/fz.obj"
  echo "$output" >"$tmpdir/fz.json"
  [[ "$(json_value "$tmpdir/fz.json" 'd["usable"] and d["degenerate_uv_triangles"] > 0 and d["folded_uv_triangles"] == 0')" == true ]] ||
    fail "$output"
  # the pillow's quads started at their second corner: the two quads at each
  # valence-2 vertex then have the same diagonal a-c, which must not become an
  # edge of four triangles (tmq-embed's quad output has such pairs)
  run_tool 0 tmq-gen pillow --n 1 -o "$tmpdir/pillow.obj"
  awk '/^v /{print} /^f /{n++; split($2,a,"/"); split($3,b,"/"); split($4,c,"/");
       if (n % 2) {q0=a[1]; q1=b[1]; q2=c[1]} else {print "f", q1, q2, c[1], q0}}' "$tmpdir/pillow.obj" >"$tmpdir/pq.obj"
  run_tool 0 tmq-gen --from-quads "$tmpdir/pq.obj" -o "$tmpdir/fp.obj"
  run_tool 0 tmq-metrics input --json "$tmpdir/fp.obj"
  echo "$output" >"$tmpdir/fp.json"
  [[ "$(json_value "$tmpdir/fp.json" 'd["cones_by_valence"]')" == '{"2": 6, "6": 2}' ]] || fail "$output"
  run_tool 2 tmq-gen cube --from-quads "$tmpdir/q.obj"
  run_tool 2 tmq-gen --from-quads "$tmpdir/q.obj" --n 3
  printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n' >"$tmpdir/tri.obj"
  run_tool 5 tmq-gen --from-quads "$tmpdir/tri.obj"
  [[ "$stderr" == *"tri.obj:4: not a quad mesh"* ]] || fail "$stderr"
  printf 'v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3 9\n' >"$tmpdir/range.obj"
  run_tool 4 tmq-gen --from-quads "$tmpdir/range.obj"
  [[ "$stderr" == *"range.obj:4:"*"out of range"* ]] || fail "$stderr"
  run_tool 3 tmq-gen --from-quads "$tmpdir/none.obj"
}

@test "feature: the cube's 12 edges are marked by l lines (12 n segments)" {
  run_tool 0 tmq-gen feature --n 5 -o "$tmpdir/f.obj"
  run grep -c '^l ' "$tmpdir/f.obj"
  assert_output 60
  # every l line joins two vertices that are consecutive corners of some face
  run_tool 0 python3 - "$tmpdir/f.obj" <<'EOF'
import sys
edges, lines = set(), []
for line in open(sys.argv[1]):
    p = line.split()
    if p and p[0] == "f":
        c = [int(x.split("/")[0]) for x in p[1:]]
        for i in range(3):
            edges.add(frozenset((c[i], c[(i + 1) % 3])))
    elif p and p[0] == "l":
        lines.append(frozenset(map(int, p[1:])))
missing = [sorted(l) for l in lines if l not in edges]
if missing:
    sys.exit("l lines that are not mesh edges: %r" % missing[:10])
EOF
}

@test "same seed twice gives the same bytes; another seed differs (random widths)" {
  run_tool 0 tmq-gen genus2 --widths random --seed 3 -o "$tmpdir/a.obj"
  run_tool 0 tmq-gen genus2 --widths random --seed 3 -o "$tmpdir/b.obj"
  run_tool 0 tmq-gen genus2 --widths random --seed 4 -o "$tmpdir/c.obj"
  cmp "$tmpdir/a.obj" "$tmpdir/b.obj"
  if cmp -s "$tmpdir/a.obj" "$tmpdir/c.obj"; then fail "seeds 3 and 4 gave the same file"; fi
}

@test "stdout and -o give the same bytes; unit widths do not depend on the seed" {
  tmq-gen icosa --seed 1 >"$tmpdir/stdout.obj"
  run_tool 0 tmq-gen icosa --seed 2 -o "$tmpdir/file.obj"
  cmp "$tmpdir/stdout.obj" "$tmpdir/file.obj"
}

@test "--verbose prints counts and cones by valence on stderr, nothing else on stdout" {
  run_tool 0 tmq-gen cube --n 3 --verbose -o "$tmpdir/c.obj"
  assert_output ""
  [[ "$stderr" == *"54 quads -> 108 triangles"* ]] || fail "stderr: $stderr"
  [[ "$stderr" == *"cones by valence: 3:8"* ]] || fail "stderr: $stderr"
}

@test "--sub splits every quad: same cones, sub^2 times the faces" {
  require_check_seamless
  run_tool 0 tmq-gen icosa --n 1 --sub 3 --widths random -o "$tmpdir/i.obj"
  run_tool 0 python3 "$CHECK_SEAMLESS" --json "$tmpdir/i.obj"
  echo "$output" >"$tmpdir/i.json"
  run json_value "$tmpdir/i.json" 'd[0]["n_faces"]'
  assert_output 1080
  run json_value "$tmpdir/i.json" 'd[0]["seamless"] and d[0]["n_flipped_uv"] == 0'
  assert_output true
}

@test "a medium model (sphere, 12000 triangles, 752 cones) passes the checker" {
  require_check_seamless
  run_tool 0 tmq-gen sphere --size medium --widths random -o "$tmpdir/s.obj"
  run_tool 0 python3 "$CHECK_SEAMLESS" --json "$tmpdir/s.obj"
  echo "$output" >"$tmpdir/s.json"
  run json_value "$tmpdir/s.json" \
    '[d[0]["n_faces"], d[0]["seamless"], d[0]["n_flipped_uv"], d[0]["n_interior_cones"]]'
  assert_output '[12000, true, 0, 752]'
}

@test "usage errors exit 2 with a message" {
  run_tool 2 tmq-gen dodecahedron
  [[ "$stderr" == *"unknown family 'dodecahedron'"* ]] || fail "stderr: $stderr"
  run_tool 2 tmq-gen cube --size small --n 3
  [[ -n "$stderr" ]]
  run_tool 2 tmq-gen cube --size huge
  run_tool 2 tmq-gen torus --n 2
  [[ "$stderr" == *"--n must be >= 3"* ]] || fail "stderr: $stderr"
  run_tool 2 tmq-gen cube --n 100000
  [[ "$stderr" == *"would exceed"* ]] || fail "stderr: $stderr"
  run_tool 2 tmq-gen cube --widths wide
}

@test "an unwritable output exits 3 and names the file" {
  run_tool 3 tmq-gen cube -o "$tmpdir/no/such/dir/c.obj"
  [[ "$stderr" == *"$tmpdir/no/such/dir/c.obj"* ]] || fail "stderr: $stderr"
}

@test "tmq-metrics input accepts the medium model of every family (random widths)" {
  require_tool tmq-metrics
  local f
  for f in cube torus icosa genus2 box disk feature sphere pillow slit cones; do
    run_tool 0 tmq-gen "$f" --size medium --widths random --seed 9 -o "$tmpdir/$f.obj"
    run_tool 0 tmq-metrics input --json "$tmpdir/$f.obj"
    [[ "$output" == *'"usable": true'* ]] || fail "$f medium: $output"
  done
}

@test "--sliver-caps: caps on sharp feature edges, exact and seamless (zero-area caps), three sharp edges each, by --seed" {
  require_tool tmq-metrics
  run_tool 0 tmq-gen feature --n 4 --sliver-caps 6 --verbose -o "$tmpdir/s.obj"
  [[ "$stderr" == *"sliver caps (crease edge a-b: vertex m, cap face):"* ]] || fail "$stderr"
  run_tool 0 tmq-metrics input --json "$tmpdir/s.obj"
  echo "$output" >"$tmpdir/s.json"
  [[ "$(json_value "$tmpdir/s.json" 'd["usable"] and d["contract_ok"] and d["max_uv_displacement"] == 0')" == true ]] ||
    fail "$output"
  [[ "$(json_value "$tmpdir/s.json" 'd["folded_uv_triangles"] == 0 and d["degenerate_uv_triangles"] == 6')" == true ]] ||
    fail "$output"
  [[ "$(json_value "$tmpdir/s.json" 'd["cones_by_valence"] == {"3": 8} and d["feature_edges"] == 54')" == true ]] || fail "$output"
  # 6 caps among the 12 faces added: an angle near 180 degrees and three edges whose dihedral is above 40
  python3 - "$tmpdir/s.obj" <<'PY'
import math, sys
V, F = [], []
for line in open(sys.argv[1]):
    p = line.split()
    if p and p[0] == "v": V.append(tuple(map(float, p[1:4])))
    if p and p[0] == "f": F.append([int(c.split("/")[0]) - 1 for c in p[1:]])
sub = lambda a, b: [x - y for x, y in zip(a, b)]
dot = lambda a, b: sum(x * y for x, y in zip(a, b))
def normal(f):
    a, b, c = (V[i] for i in f)
    u, w = sub(b, a), sub(c, a)
    n = [u[1]*w[2] - u[2]*w[1], u[2]*w[0] - u[0]*w[2], u[0]*w[1] - u[1]*w[0]]
    l = math.sqrt(dot(n, n)); return [x / l for x in n]
faces_of = {}
for i, f in enumerate(F):
    for k in range(3): faces_of.setdefault(frozenset((f[k], f[(k + 1) % 3])), []).append(i)
caps = 0
for i in range(len(F) - 12, len(F)):
    f = F[i]
    ang = []
    for k in range(3):
        u, w = sub(V[f[(k + 1) % 3]], V[f[k]]), sub(V[f[(k + 2) % 3]], V[f[k]])
        ang.append(math.degrees(math.acos(dot(u, w) / math.sqrt(dot(u, u) * dot(w, w)))))
    if max(ang) < 177: continue
    caps += 1
    for k in range(3):
        g = [j for j in faces_of[frozenset((f[k], f[(k + 1) % 3]))] if j != i]
        assert len(g) == 1
        d = math.degrees(math.acos(max(-1, min(1, dot(normal(f), normal(F[g[0]]))))))
        assert d > 40, (i, k, d)
assert caps == 6, caps
PY
  run_tool 0 tmq-gen feature --n 4 --sliver-caps 6 -o "$tmpdir/s2.obj"
  cmp "$tmpdir/s.obj" "$tmpdir/s2.obj"
  run_tool 0 tmq-gen feature --n 4 --sliver-caps 6 --seed 2 -o "$tmpdir/s3.obj"
  ! cmp -s "$tmpdir/s.obj" "$tmpdir/s3.obj"
  # a family without sharp feature edges, or too many caps: usage errors
  run_tool 2 tmq-gen cube --sliver-caps 1 -o "$tmpdir/x.obj"
  [[ "$stderr" == *"--sliver-caps 1: only 0 sharp feature edges"* ]] || fail "$stderr"
  run_tool 2 tmq-gen feature --n 4 --sliver-caps 1000 -o "$tmpdir/x.obj"
  [[ ! -e "$tmpdir/x.obj" ]]
}
