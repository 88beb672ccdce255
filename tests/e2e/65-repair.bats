#!/usr/bin/env bats
# tmq-repair end to end: folds injected into exact tmq-gen inputs
# (tests/tools/inject_folds.py) are removed locally, the result passes the
# independent checker with 0 flips and the whole pipeline; so are folds that
# tmq-gen --fold-cones injects beside cones; the shared duck's folds, among
# cones, are untangled; a region too small is refused, naming faces and cones;
# nothing to repair is a no-op.

load helpers

INJECT="$REPO/tests/tools/inject_folds.py"

setup() {
  require_tool tmq-repair
  require_tool tmq-gen
  command -v python3 >/dev/null || skip "python3 is needed to inject folds"
}

@test "repair: --help and --version" {
  run_tool 0 tmq-repair --help
  assert_output --partial "tmq-repair duck.obj -o duck-repaired.obj"
  run_tool 0 tmq-repair --version
}

@test "repair: injected folds on tmq-gen models are removed; checker 0 flips; the pipeline passes at alpha 15" {
  require_tool tmq-trace
  require_tool tmq-quantize
  require_tool tmq-embed
  local fam
  for fam in cube:6 genus2:3 box:4; do
    local name=${fam%%:*} n=${fam##*:}
    tmq-gen "$name" --n "$n" -o "$tmpdir/$name.obj"
    python3 "$INJECT" "$tmpdir/$name.obj" "$tmpdir/$name-f.obj" 3 7
    run_tool 6 tmq-trace --alpha 15 "$tmpdir/$name-f.obj" -o "$tmpdir/x.tmesh"
    run_tool 0 tmq-repair "$tmpdir/$name-f.obj" -o "$tmpdir/$name-r.obj" --stats
    [[ "$stderr" == *"tmq-repair: region 0: "*"faces changed"*"angle distortion"* ]] || fail "$name: $stderr"
    [[ "$stderr" == *"stats: folded_after 0"* ]] || fail "$name: $stderr"
    if [[ -f "$CHECK_SEAMLESS" ]]; then
      run python3 "$CHECK_SEAMLESS" --weld "$tmpdir/$name-r.obj"
      [[ "$output" == *"n_flipped_uv                       0"* ]] || fail "$name: checker: $output"
    fi
    run_tool 0 bash -c "tmq-trace --alpha 15 '$tmpdir/$name-r.obj' | tmq-quantize solve - | tmq-embed - '$tmpdir/$name-r.obj' -o '$tmpdir/$name.layout'"
  done
}

@test "repair: only the corners of the regions change; same bytes on a second run" {
  tmq-gen cube --n 6 -o "$tmpdir/c.obj"
  python3 "$INJECT" "$tmpdir/c.obj" "$tmpdir/cf.obj" 2 3
  run_tool 0 tmq-repair "$tmpdir/cf.obj" -o "$tmpdir/r1.obj"
  run_tool 0 tmq-repair "$tmpdir/cf.obj" -o "$tmpdir/r2.obj"
  cmp "$tmpdir/r1.obj" "$tmpdir/r2.obj"
  # nothing to repair: the UVs read back unchanged
  run_tool 0 tmq-repair "$tmpdir/c.obj" -o "$tmpdir/same.obj" --stats
  [[ "$stderr" == *"stats: folded_before 0"* && "$stderr" == *"stats: regions 0"* ]] || fail "$stderr"
  run_tool 0 tmq-metrics input --json "$tmpdir/c.obj"
  local want=$(sed 's/"file": "[^"]*"//' <<<"$output")
  run_tool 0 tmq-metrics input --json "$tmpdir/same.obj"
  [[ "$(sed 's/"file": "[^"]*"//' <<<"$output")" == "$want" ]] || fail "a no-op repair changed the mesh"
}

@test "repair: folds beside cones (tmq-gen --fold-cones) are removed; checker 0 flips; the pipeline passes at alpha 15" {
  require_tool tmq-trace
  require_tool tmq-quantize
  require_tool tmq-embed
  local spec
  for spec in "cones --n 2" "cube --n 6" "icosa --n 2"; do
    local name=${spec%% *}
    run_tool 0 tmq-gen $spec --fold-cones 2 --seed 3 -v -o "$tmpdir/$name-f.obj"
    [[ "$stderr" == *"folds injected: "*" folded triangles; cone (vertices pushed over it): "* ]] || fail "$name: $stderr"
    run_tool 6 tmq-trace --alpha 15 "$tmpdir/$name-f.obj" -o "$tmpdir/x.tmesh"
    [[ "$stderr" == *"folded UV triangles"*"tmq-repair"* ]] || fail "$name: $stderr"
    run_tool 0 tmq-repair "$tmpdir/$name-f.obj" -o "$tmpdir/$name-r.obj" --stats
    [[ "$stderr" == *"region 1: "*"cones in it (valence in the folded chart>repaired): "* ]] || fail "$name: $stderr"
    [[ "$stderr" == *"stats: folded_after 0"* ]] || fail "$name: $stderr"
    if [[ -f "$CHECK_SEAMLESS" ]]; then
      run python3 "$CHECK_SEAMLESS" --weld "$tmpdir/$name-r.obj"
      [[ "$output" == *"n_flipped_uv                       0"* ]] || fail "$name: checker: $output"
    fi
    # the cones are the exact map's again
    run_tool 0 tmq-metrics input "$tmpdir/$name-r.obj"
    local want
    want=$(tmq-gen $spec | tmq-metrics input - | grep '^cones ')
    [[ "$(grep '^cones ' <<<"$output")" == "$want" ]] || fail "$name: cones changed: $output"
    run_tool 0 bash -c "tmq-trace --alpha 15 '$tmpdir/$name-r.obj' | tmq-quantize solve - --mesh '$tmpdir/$name-r.obj' | tmq-embed - '$tmpdir/$name-r.obj' --prefix '$tmpdir/$name'"
    run_tool 0 tmq-metrics layout "$tmpdir/$name.layout" "$tmpdir/$name-quads.obj"
  done
  # too few cones two rings apart: a usage error naming the option
  run_tool 2 tmq-gen cube --n 2 --fold-cones 8 -o "$tmpdir/no.obj"
  [[ "$stderr" == *"--fold-cones 8: only "* ]] || fail "$stderr"
  [[ ! -e "$tmpdir/no.obj" ]]
}

@test "repair: a region kept too small is refused (exit 6) with its faces; nothing written" {
  tmq-gen cones --n 2 --fold-cones 1 -o "$tmpdir/f.obj"
  run_tool 6 tmq-repair "$tmpdir/f.obj" --max-region-faces 6 -o "$tmpdir/r.obj"
  [[ "$stderr" == *"groups of folded triangles cannot be repaired locally: [face "*"(at most 6) without a fold-free solution"* ]] || fail "$stderr"
  [[ ! -e "$tmpdir/r.obj" ]]
}

@test "repair: the shared duck's 18 folds among cones are untangled; checker passes; tmq-trace accepts it" {
  require_shared_data seamless/duck_miq_4_param.obj
  local duck="$SHARED_DATA/seamless/duck_miq_4_param.obj"
  run_tool 6 tmq-trace --alpha 15 "$duck" -o "$tmpdir/x.tmesh"
  run_tool 0 tmq-repair "$duck" -o "$tmpdir/duck.obj" --stats
  [[ "$stderr" == *"stats: folded_before 18"* && "$stderr" == *"stats: folded_after 0"* ]] || fail "$stderr"
  [[ "$stderr" == *"untangled ("*"cones in it (valence in the folded chart>repaired): 3618 (1>5)"* ]] || fail "$stderr"
  if [[ -f "$CHECK_SEAMLESS" ]]; then
    run python3 "$CHECK_SEAMLESS" --weld "$tmpdir/duck.obj"
    [[ "$output" == *"n_flipped_uv                       0"* ]] || fail "checker: $output"
    [[ "$output" == *"seamless                           True"* ]] || fail "checker: $output"
  fi
  run_tool 0 tmq-metrics input "$tmpdir/duck.obj"
  [[ "$output" == *"poincare-hopf         8 (expected 4 x chi = 8)"* ]] || fail "$output"
  # only the regions changed: the same repair twice gives the same bytes
  run_tool 0 tmq-repair "$duck" -o "$tmpdir/duck2.obj"
  cmp "$tmpdir/duck.obj" "$tmpdir/duck2.obj"
  # the layout (no quad mesh: see formats/FORMATS.md, tmq-repair) passes every check
  run_tool 0 bash -c "tmq-trace --alpha 15 '$tmpdir/duck.obj' | tmq-quantize solve - --mesh '$tmpdir/duck.obj' | tmq-embed - '$tmpdir/duck.obj' -o '$tmpdir/duck.layout'"
  run_tool 0 tmq-metrics layout "$tmpdir/duck.layout"
  [[ "$output" == *"check singularities                     pass: every input cone (36)"* ]] || fail "$output"
}

@test "repair: input without UVs is exit 6; usage errors exit 2" {
  printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$tmpdir/plain.obj"
  run_tool 6 tmq-repair "$tmpdir/plain.obj"
  [[ "$stderr" == *"plain.obj: the mesh has no UVs"* ]] || fail "$stderr"
  run_tool 2 tmq-repair "$tmpdir/plain.obj" --max-rings 0
}

@test "repair: a boundary off its iso-lines is re-aligned on the input's field (rotated tmq-gen box; --no-align refuses it)" {
  tmq-gen box --n 3 -o "$tmpdir/box.obj"
  # every UV turned by 5 degrees: still exactly seamless, no boundary edge on an iso-line
  awk '/^vt / {c = cos(5 * atan2(0, -1) / 180); s = sin(5 * atan2(0, -1) / 180);
               printf "vt %.17g %.17g\n", c * $2 - s * $3, s * $2 + c * $3; next} {print}' \
    "$tmpdir/box.obj" > "$tmpdir/rot.obj"
  run_tool 6 tmq-trace --alpha 15 "$tmpdir/rot.obj" -o "$tmpdir/x.tmesh"
  [[ "$stderr" == *"boundary not aligned"* ]] || fail "$stderr"
  run_tool 6 tmq-repair --no-align "$tmpdir/rot.obj" -o "$tmpdir/no.obj"
  [[ "$stderr" == *"boundary not aligned"* && ! -e "$tmpdir/no.obj" ]] || fail "$stderr"
  run_tool 0 tmq-repair "$tmpdir/rot.obj" -o "$tmpdir/al.obj" --stats
  [[ "$stderr" == *"boundary re-aligned on the input's field: 12 boundary/feature edges off their iso-line before"* ]] || fail "$stderr"
  [[ "$stderr" == *"stats: misaligned_after 0"* && "$stderr" == *"stats: cones 4"* ]] || fail "$stderr"
  run_tool 0 tmq-metrics input --json "$tmpdir/al.obj"
  [[ "$output" == *'"verdict": "ok'* ]] || fail "$output"
  # the cones and boundary corners of the unrotated box
  run_tool 0 tmq-metrics input "$tmpdir/box.obj"
  local want=$(grep -E '^(cones|boundary corners) ' <<<"$output")
  run_tool 0 tmq-metrics input "$tmpdir/al.obj"
  [[ "$(grep -E '^(cones|boundary corners) ' <<<"$output")" == "$want" ]] || fail "$output / want $want"
  run_tool 0 tmq-repair "$tmpdir/rot.obj" -o "$tmpdir/al2.obj"
  cmp "$tmpdir/al.obj" "$tmpdir/al2.obj"
}

@test "repair: the shared lilium (boundary off its iso-lines) is re-aligned; checker, tmq-metrics input and the pipe at alpha 25 pass" {
  require_shared_data seamless/lilium-param.obj
  require_tool tmq-trace
  require_tool tmq-quantize
  require_tool tmq-embed
  local L="$SHARED_DATA/seamless/lilium-param.obj"
  run_tool 0 tmq-repair "$L" -o "$tmpdir/L.obj" --stats
  [[ "$stderr" == *"boundary re-aligned on the input's field: 186 boundary/feature edges off their iso-line before"* ]] || fail "$stderr"
  [[ "$stderr" == *"stats: misaligned_after 0"* && "$stderr" == *"stats: cones 8"* && "$stderr" == *"stats: folded_after 0"* ]] || fail "$stderr"
  run_tool 0 tmq-metrics input "$tmpdir/L.obj"
  [[ "$output" == *"cones                 8 (valence 3 x 6, valence 5 x 2)"* ]] || fail "$output"
  [[ "$output" == *"verdict               ok"* ]] || fail "$output"
  if [[ -f "$CHECK_SEAMLESS" ]]; then
    run python3 "$CHECK_SEAMLESS" --weld "$tmpdir/L.obj"
    [[ "$output" == *"n_flipped_uv                       0"* ]] || fail "checker: $output"
    [[ "$output" == *"boundary_max_misalignment          0.0"* ]] || fail "checker: $output"
    [[ "$output" == *"clean_interior_cone_index_hist     {'3': 6, '5': 2}"* ]] || fail "checker: $output"
  fi
  run_tool 0 bash -c "tmq-trace --alpha 25 '$tmpdir/L.obj' | tmq-quantize solve - --mesh '$tmpdir/L.obj' | tmq-embed - '$tmpdir/L.obj' --prefix '$tmpdir/P'"
  run_tool 0 tmq-metrics layout "$tmpdir/P.layout" "$tmpdir/P-quads.obj"
}
