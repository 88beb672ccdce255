#!/usr/bin/env bats
# tmq-metrics input end to end:
#  * the tiny fixtures in tests/fixtures/mesh/ (one per defect): exit code + message;
#  * the real files in ../shared/data/seamless/ (skipped when absent): expected
#    verdicts, and agreement with ../shared/tools/check_seamless.py --weld on
#    counts, genus, boundary loops, cones by valence, folds, boundary alignment.

load helpers

FIX="$REPO/tests/fixtures/mesh"

setup() {
  require_tool tmq-metrics
}

# defect FIXTURE RC MESSAGE...: exit code RC, each MESSAGE on stderr
defect() {
  local fixture=$1 rc=$2
  shift 2
  run_tool "$rc" tmq-metrics input "$FIX/$fixture"
  for m in "$@"; do
    [[ "$stderr" == *"$m"* ]] || fail "stderr lacks '$m': $stderr"
  done
  [[ "$stderr" == "tmq-metrics: error: $FIX/$fixture"* ]] || fail "stderr does not start with the tool and file: $stderr"
}

@test "metrics input: a good cut mesh is welded and accepted" {
  run_tool 0 tmq-metrics input "$FIX/ok-disk.obj"
  assert_line --regexp '^vertices +9 \(3 welded, 0 isolated\)$'
  assert_line --regexp '^boundary corners +4 \(valence 1 x 4\)$'
  assert_line --regexp '^feature edges +2$'
  assert_line --regexp '^seam residual after +0$'
  assert_line --regexp '^verdict +ok: usable by the pipeline$'
  [[ -z "$stderr" ]] || fail "unexpected stderr: $stderr"
}

@test "metrics input: --json has the same content, and stdin works" {
  run_tool 0 tmq-metrics input --json - <"$FIX/ok-disk.obj"
  echo "$output" >"$tmpdir/r.json"
  [[ "$(json_value "$tmpdir/r.json" 'd["vertices"]')" == 9 ]]
  [[ "$(json_value "$tmpdir/r.json" 'd["welded_vertices"]')" == 3 ]]
  [[ "$(json_value "$tmpdir/r.json" 'd["boundary_corners_by_valence"]')" == '{"1": 4}' ]]
  [[ "$(json_value "$tmpdir/r.json" 'd["usable"]')" == true ]]
  [[ "$(json_value "$tmpdir/r.json" 'd["file"]')" == "-" ]]
}

@test "metrics input: --no-weld sees the cut as boundary" {
  grep -v '^l ' "$FIX/ok-disk.obj" >"$tmpdir/nofeature.obj"
  run_tool 0 tmq-metrics input --json --no-weld "$tmpdir/nofeature.obj"
  echo "$output" >"$tmpdir/r.json"
  [[ "$(json_value "$tmpdir/r.json" 'd["vertices"]')" == 12 ]]
  [[ "$(json_value "$tmpdir/r.json" 'len(d["components"])')" == 2 ]]
  # unwelded, the feature line 4-5-6 runs across the cut: not an edge of the mesh
  run_tool 4 tmq-metrics input --no-weld "$FIX/ok-disk.obj"
  [[ "$stderr" == *"ok-disk.obj:40: feature edge 4-5 (an \`l\` line) is not an edge of the mesh"* ]] || fail "$stderr"
}

@test "metrics input: same input, same bytes" {
  run_tool 0 tmq-metrics input --json "$FIX/ok-disk.obj" -o "$tmpdir/a.json"
  run_tool 0 tmq-metrics input --json "$FIX/ok-disk.obj" -o "$tmpdir/b.json"
  cmp "$tmpdir/a.json" "$tmpdir/b.json"
}

@test "defect: quad face -> 5, not a triangle mesh, with the line" {
  defect quad.obj 5 "quad.obj:22: not a triangle mesh: face 2 has 4 corners"
}

@test "defect: index out of range -> 4, with the line" {
  defect index-out-of-range.obj 4 "index-out-of-range.obj:22: vertex index 10 out of range (9 vertices"
}

@test "defect: non-manifold edge -> 5, names the edge and its faces" {
  defect non-manifold-edge.obj 5 "non-manifold edge 1-4: shared by 3 faces" "face 8 (line 29)"
}

@test "defect: non-manifold vertex -> 5, names the vertex and its fans" {
  defect non-manifold-vertex.obj 5 "non-manifold vertex 0" "2 separate fans"
}

@test "defect: inconsistent orientation -> 5" {
  defect inconsistent-orientation.obj 5 "non-orientable or inconsistently oriented" "edge 1-4" "face 3 (line 23)"
}

@test "defect: missing UVs on some faces -> 6, lists the faces" {
  defect missing-uvs.obj 6 "missing UVs: 2 of 8 faces" "face 2 (line 22), face 5 (line 25)"
}

@test "defect: no UVs at all -> 6" {
  defect no-uvs.obj 6 "missing UVs: the mesh has no texture coordinates"
}

@test "defect: seam residual above tolerance -> 6, names edges and residuals" {
  defect seam-residual.obj 6 "not seamless: 2 interior edge(s)" "edge 1-4" "residual 0.01"
  # a looser tolerance accepts it
  run_tool 0 tmq-metrics input --seam-tolerance 0.01 "$FIX/seam-residual.obj"
}

@test "defect: boundary not on iso-lines -> 6, names edges and misalignment" {
  defect unaligned-boundary.obj 6 "boundary not aligned to iso-lines: 2 boundary" "boundary edge 8-7" "misalignment 0.2" "tmq-param"
  run_tool 0 tmq-metrics input --allow-unaligned-boundary "$FIX/unaligned-boundary.obj"
}

@test "defect: folded UV triangle -> 6 with the face; --allow-folds reports it" {
  defect folded-uv.obj 6 "folded UV triangles: 1 of 8 faces have a negative signed UV area: face 3 (line 23)"
  assert_line --regexp '^folded uv triangles +1 \(faces 3\)$'
  run_tool 0 tmq-metrics input --allow-folds "$FIX/folded-uv.obj"
  assert_line --regexp '^folded uv triangles +1 \(faces 3\)$'
}

@test "zero-area UV triangle (a vertex on the opposite edge): accepted and reported" {
  run_tool 0 tmq-metrics input "$FIX/degenerate-uv.obj"
  assert_line --regexp '^degenerate uv triangles +1 \(faces 3\)$'
  assert_line --regexp '^folded uv triangles +0$'
  assert_line --regexp '^verdict +ok: usable by the pipeline$'
}

@test "zero-width strip (tmq-gen cube --n 3 --zero-strips 1): 24 zero-area triangles accepted, 8 cones" {
  run_tool 0 tmq-metrics input "$FIX/zero-strip-cube.obj"
  assert_line --regexp '^degenerate uv triangles +24 \(faces 38 39 44 45 '
  assert_line --regexp '^cones +8 \(valence 3 x 8\)$'
  assert_line --regexp '^contract +exact'
  assert_line --regexp '^verdict +ok: usable by the pipeline$'
  # the fixture is what tmq-gen makes (same bytes)
  run_tool 0 tmq-gen cube --n 3 --zero-strips 1 --seed 1 -o "$tmpdir/z.obj"
  cmp "$tmpdir/z.obj" "$FIX/zero-strip-cube.obj"
}

@test "defect: UV cell collapsed to a point -> 6, names the faces" {
  defect point-uv-cell.obj 6 "UV triangles collapsed to a point: 2 face(s)" "face 0 (line 20), face 1 (line 21)" \
    "cannot determine the rotation"
}

@test "defect: zero-length UV edge -> 6, rotation undetermined" {
  defect zero-length-uv-edge.obj 6 "cannot determine the rotation" "edge 1-4 between face 0 (line 20) and face 3 (line 23)"
}

@test "defect: NaN coordinate -> 4, with the line" {
  defect nan.obj 4 "nan.obj:6: 'nan' is not a finite number"
}

@test "metrics input: usage errors exit 2, --help 0" {
  run_tool 0 tmq-metrics input --help
  assert_output --partial "--allow-folds"
  run_tool 2 tmq-metrics input
  run_tool 2 tmq-metrics input --no-such-option "$FIX/ok-disk.obj"
  run_tool 2 tmq-metrics
  run_tool 3 tmq-metrics input "$tmpdir/does-not-exist.obj"
}

# --- real data -------------------------------------------------------------

# cross_check FILE RC: tmq-metrics input exits RC; its numbers agree with the checker's.
cross_check() {
  local file="$SHARED_DATA/seamless/$1" rc=$2
  require_shared_data "seamless/$1"
  require_check_seamless
  run_tool "$rc" tmq-metrics input --json "$file"
  echo "$output" >"$tmpdir/ours.json"
  echo "$stderr" >"$tmpdir/stderr.txt"
  run_tool 0 python3 "$CHECK_SEAMLESS" --weld --json "$file"
  echo "$output" >"$tmpdir/theirs.json"
  run_tool 0 python3 - "$tmpdir/ours.json" "$tmpdir/theirs.json" <<'EOF'
import json, sys
a = json.load(open(sys.argv[1]))
b = json.load(open(sys.argv[2]))[0]
bad = []
def same(name, x, y):
    if x != y: bad.append("%s: tmq %r, checker %r" % (name, x, y))
same("vertices", a["vertices"], b["n_v"])
same("faces", a["faces"], b["n_faces"])
same("edges", a["edges"], b["n_edges"])
same("boundary edges", a["boundary_edges"], b["n_boundary_edges"])
same("boundary loops", a["boundary_loops"], b["n_boundary_loops"])
same("components", len(a["components"]), b["n_components"])
same("euler characteristic", a["euler_characteristic"], b["euler_char"])
same("genus", a["components"][0]["genus"], int(b["genus"]))
cones = {k: v for k, v in b["interior_vertex_index_hist"].items() if k != "4"}
same("cones by valence", a["cones_by_valence"], cones)
corners = {k: v for k, v in b["boundary_vertex_index_hist"].items() if k != "2"}
same("boundary corners by valence", a["boundary_corners_by_valence"], corners)
same("folded uv triangles", a["folded_uv_triangles"], b["n_flipped_uv"])
same("degenerate uv triangles", a["degenerate_uv_triangles"], b["n_degenerate_uv"])
same("poincare-hopf", (a["poincare_hopf_sum"], a["poincare_hopf_expected"]),
     (b["gauss_bonnet_sum_quarter_turns"], b["gauss_bonnet_expected"]))
theirs = b["boundary_max_misalignment"] or 0.0
if abs(a["boundary_max_misalignment_ratio"] - theirs) > 1e-9:
    bad.append("boundary misalignment ratio: tmq %r, checker %r" % (a["boundary_max_misalignment_ratio"], theirs))
# seam residual: the same max |R e_f - e_g| over interior edges
if abs(a["seam_residual_before"] - b["seam_max_residual_abs"]) > 1e-9 * max(1.0, b["seam_max_residual_abs"]):
    bad.append("seam residual: tmq %r, checker %r" % (a["seam_residual_before"], b["seam_max_residual_abs"]))
if bad:
    print("tmq-metrics input and check_seamless.py disagree:\n  " + "\n  ".join(bad))
    sys.exit(1)
EOF
}

@test "real data: spherer accepted, agrees with check_seamless.py" {
  cross_check spherer-param.obj 0
  [[ "$(json_value "$tmpdir/ours.json" 'd["cones_by_valence"]')" == '{"3": 8}' ]]
}

@test "real data: horse 2018 integer-grid map accepted, agrees" {
  cross_check horsers-param-full-seamless_2018.obj 0
  [[ "$(json_value "$tmpdir/ours.json" 'd["cones_by_valence"]')" == '{"3": 26, "5": 18}' ]]
}

@test "real data: horse 2018 seamless (rot) accepted, agrees" {
  cross_check horsers-param-rot-seamless_2018.obj 0
}

@test "real data: horse 2025 (6 digits) accepted under the default tolerance, agrees" {
  cross_check horsers-param-rot-seamless_2025.obj 0
  run_tool 0 python3 -c 'import json,sys; d=json.load(open(sys.argv[1]));
assert 1e-7 < d["seam_residual_before_relative"] < 1e-5, d["seam_residual_before_relative"]
assert d["seam_residual_after"] == 0 and d["contract_ok"]' "$tmpdir/ours.json"
  # a stricter tolerance refuses it, naming edges
  run_tool 6 tmq-metrics input --seam-tolerance 1e-6 "$SHARED_DATA/seamless/horsers-param-rot-seamless_2025.obj"
  [[ "$stderr" == *"not seamless"*"residual"* ]] || fail "$stderr"
}

@test "real data: lilium refused, boundary not aligned (precise message), agrees" {
  cross_check lilium-param.obj 6
  grep -q "boundary not aligned to iso-lines: 186 boundary/feature edge(s) (186 boundary)" "$tmpdir/stderr.txt" ||
    fail "$(cat "$tmpdir/stderr.txt")"
  grep -q "boundary edge [0-9]*-[0-9]* (face [0-9]* (line [0-9]*)) du .* misalignment" "$tmpdir/stderr.txt" ||
    fail "$(cat "$tmpdir/stderr.txt")"
}

@test "real data: duck refused, 18 folds with face ids, agrees" {
  cross_check duck_miq_4_param.obj 6
  grep -q "folded UV triangles: 18 of 19720 faces have a negative signed UV area: face 4640 (line 73664)" "$tmpdir/stderr.txt" ||
    fail "$(cat "$tmpdir/stderr.txt")"
  [[ "$(json_value "$tmpdir/ours.json" 'len(d["folded_faces"])')" == 18 ]]
  run_tool 0 tmq-metrics input --allow-folds "$SHARED_DATA/seamless/duck_miq_4_param.obj"
}
