#!/usr/bin/env bats
# Bad input of every kind ends with a message that names the place and the
# defect, and a documented exit code; never an internal error, an allocation the
# file cannot back, or a silent change (fixtures: tests/fixtures/robust/README.md).
#  * readers: header counts checked against the file, records beyond the
#    counts, overflowing counts, node valences, alpha, PNG sizes;
#  * text: a UTF-8 byte order mark and CR-only line ends;
#  * a directory given as an input file, in every tool;
#  * options: only plain decimal numbers (no nan, inf, hex), alpha in [1, 45];
#  * isolated vertices do not break tracing.

load helpers

FIX="$REPO/tests/fixtures/robust"

setup() {
  require_tool tmq-metrics
}

@test "robust: a header count no file could hold is refused at once (OFF, T-mesh)" {
  require_tool tmq-param
  run_tool 4 timeout 5 tmq-param "$FIX/huge-count.off" -o "$tmpdir/x.obj"
  [[ "$stderr" == *"huge-count.off:3: the header says 100000001 vertices and faces, but the rest of the file"* ]] ||
    fail "message: $stderr"
  run_tool 4 timeout 5 tmq-metrics tmesh "$FIX/huge-nodes.tmesh"
  [[ "$stderr" == *"huge-nodes.tmesh:6: the header says 100000000 records in section 'nodes'"* ]] || fail "message: $stderr"
}

@test "robust: records beyond the header's counts are refused, not dropped (OFF, PLY)" {
  require_tool tmq-param
  run_tool 4 tmq-param "$FIX/extra-faces.off" -o "$tmpdir/x.obj"
  [[ "$stderr" == *"extra-faces.off:9: a record after the 4 vertices and 1 faces"* ]] || fail "message: $stderr"
  run_tool 4 tmq-param "$FIX/extra-faces.ply" -o "$tmpdir/x.obj"
  [[ "$stderr" == *"extra-faces.ply:16: a record after the elements the header announces"* ]] || fail "message: $stderr"
  [[ ! -e "$tmpdir/x.obj" ]]
}

@test "robust: T-mesh records: an overflowing arc count, bad valences, a tiny alpha" {
  run_tool 4 tmq-metrics tmesh "$FIX/overflow-arcs.tmesh"
  [[ "$stderr" == *"overflow-arcs.tmesh:30: the trace says 9223372036854775807 arcs but lists 2"* ]] || fail "message: $stderr"
  local f
  for f in valence-0 valence-negative valence-huge; do
    run_tool 4 tmq-metrics tmesh "$FIX/$f.tmesh"
    [[ "$stderr" == *"$f.tmesh:8: valence "*" out of range [1, 1000]"* ]] || fail "$f: $stderr"
  done
  run_tool 4 tmq-metrics tmesh "$FIX/valence-4-cone.tmesh"
  [[ "$stderr" == *"valence-4-cone.tmesh:8: a cone has valence != 4"* ]] || fail "message: $stderr"
  run_tool 4 tmq-metrics tmesh "$FIX/tiny-alpha.tmesh"
  [[ "$stderr" == *"tiny-alpha.tmesh:5: alpha must be in [1, 45] degrees, got 1e-300"* ]] || fail "message: $stderr"
  if [[ -x "$TMQ_BIN/tmq-quantize" ]]; then
    run_tool 4 timeout 5 tmq-quantize solve "$FIX/tiny-alpha.tmesh" -o "$tmpdir/q.tmesh"
  fi
}

@test "robust: a PNG header of 200000 x 200000 pixels is a parse error, not out of memory" {
  run_tool 4 timeout 5 tmq-metrics image "$FIX/huge-header.png"
  [[ "$stderr" == *"huge-header.png: broken PNG: the image is larger than 100 megapixels"* ]] || fail "message: $stderr"
}

@test "robust: a UTF-8 byte order mark and CR-only line ends read like the plain file" {
  run_tool 0 tmq-metrics input --json "$REPO/tests/fixtures/mesh/ok-disk.obj"
  local want
  want=$(sed 's/"file": "[^"]*"//' <<<"$output")
  local f
  for f in bom cr-only; do
    run_tool 0 tmq-metrics input --json "$FIX/$f.obj"
    [[ "$(sed 's/"file": "[^"]*"//' <<<"$output")" == "$want" ]] || fail "$f.obj reads differently: $output"
  done
}

@test "robust: a directory as the input file is an I/O error naming it, in every tool" {
  local c
  for c in "tmq-metrics input" "tmq-metrics tmesh" "tmq-metrics layout" "tmq-metrics image" \
    "tmq-trace --alpha 15" "tmq-quantize emit" "tmq-quantize solve" "tmq-param"; do
    local tool=${c%% *}
    [[ -x "$TMQ_BIN/$tool" ]] || continue
    run_tool 3 $c "$tmpdir"
    [[ "$stderr" == "$tool: error: $tmpdir: is a directory, not a file"* ]] || fail "$c: $stderr"
  done
  if [[ -x "$TMQ_BIN/tmq-embed" ]]; then
    run_tool 3 tmq-embed "$tmpdir" "$REPO/tests/fixtures/mesh/ok-disk.obj"
    [[ "$stderr" == "tmq-embed: error: $tmpdir: is a directory, not a file"* ]] || fail "tmq-embed: $stderr"
  fi
}

@test "robust: numeric options take plain decimal numbers only; alpha is in [1, 45]" {
  run_tool 2 tmq-metrics input --seam-tolerance nan "$REPO/tests/fixtures/mesh/ok-disk.obj"
  [[ "$stderr" == "tmq-metrics: error: "*"'nan' is not a finite decimal number"* ]] || fail "message: $stderr"
  run_tool 2 tmq-metrics input --seam-tolerance inf "$REPO/tests/fixtures/mesh/ok-disk.obj"
  if [[ -x "$TMQ_BIN/tmq-trace" ]]; then
    local a
    for a in 0x10 1e-300 0.5 46 '' 15abc; do
      run_tool 2 tmq-trace --alpha "$a" "$REPO/tests/fixtures/mesh/ok-disk.obj" -o "$tmpdir/t.tmesh"
      [[ "$stderr" == "tmq-trace: error: "* ]] || fail "--alpha '$a': $stderr"
    done
    [[ ! -e "$tmpdir/t.tmesh" ]]
    tmq-gen cube --n 1 -o "$tmpdir/cube.obj"
    run_tool 0 tmq-trace --alpha 1 "$tmpdir/cube.obj" -o "$tmpdir/t.tmesh"
    run_tool 0 tmq-trace --alpha 1.5e1 "$tmpdir/cube.obj" -o "$tmpdir/t.tmesh"
  fi
  if [[ -x "$TMQ_BIN/tmq-embed" ]]; then
    run_tool 2 tmq-embed --quads 0x10 - "$REPO/tests/fixtures/mesh/ok-disk.obj"
    [[ "$stderr" == "tmq-embed: error: "*"'0x10' is not a whole decimal number"* ]] || fail "message: $stderr"
  fi
}

@test "robust: a vertex that no face uses does not break tracing" {
  require_tool tmq-trace
  run_tool 0 tmq-metrics input --json "$FIX/isolated-vertex.obj"
  [[ "$output" == *'"isolated_vertices": 1'* ]] || fail "not reported: $output"
  require_tool tmq-gen
  tmq-gen cube --n 1 -o "$tmpdir/cube.obj"
  run_tool 0 tmq-trace --alpha 15 "$tmpdir/cube.obj" -o "$tmpdir/want.tmesh"
  run_tool 0 tmq-trace --alpha 15 "$FIX/isolated-vertex.obj" -o "$tmpdir/got.tmesh"
  # the same T-mesh but for the input line and the vertex count
  diff <(grep -v '^input\|^mesh' "$tmpdir/want.tmesh") <(grep -v '^input\|^mesh' "$tmpdir/got.tmesh")
}

@test "robust: tmq-embed refuses a quad density beyond its bound instead of running out of memory" {
  require_tool tmq-embed
  require_tool tmq-trace
  require_tool tmq-quantize
  require_tool tmq-gen
  tmq-gen icosa -o "$tmpdir/icosa.obj"
  tmq-trace --alpha 15 "$tmpdir/icosa.obj" | tmq-quantize solve - -o "$tmpdir/q.tmesh"
  run_tool 2 timeout 20 tmq-embed "$tmpdir/q.tmesh" "$tmpdir/icosa.obj" --quads 2000000000 --quads-obj "$tmpdir/x.obj"
  [[ "$stderr" == "tmq-embed: error: the quad mesh asked for (--quads / --edge-length) would have about "*"more than the 20000000"* ]] ||
    fail "message: $stderr"
  run_tool 2 timeout 20 tmq-embed "$tmpdir/q.tmesh" "$tmpdir/icosa.obj" --edge-length 1e-300 --quads-obj "$tmpdir/x.obj"
  [[ ! -e "$tmpdir/x.obj" ]]
  # a quantization q beyond 2^40 is refused by the reader, naming the line
  awk '$1 == "arcs" {n = $2; print; next} n > 0 && $1 !~ /^#/ {$7 = "9223372036854775807"; n = 0} {print}' "$tmpdir/q.tmesh" >"$tmpdir/big-q.tmesh"
  run_tool 4 tmq-embed "$tmpdir/big-q.tmesh" "$tmpdir/icosa.obj"
  [[ "$stderr" == *"big-q.tmesh:"*": quantization q 9223372036854775807 is larger than 2^40"* ]] || fail "message: $stderr"
}

@test "robust: UVs at an extreme scale are refused with the range, not an internal error or -nan" {
  require_tool tmq-trace
  require_tool tmq-gen
  tmq-gen cube -o "$tmpdir/cube.obj"
  local s
  for s in 1e-320 1e-200 1e200 1e300 1e307; do
    awk -v s=$s '$1 == "vt" {printf "vt %.17g %.17g\n", $2 * s, $3 * s; next} {print}' "$tmpdir/cube.obj" >"$tmpdir/s.obj"
    run_tool 6 tmq-trace --alpha 15 "$tmpdir/s.obj" -o "$tmpdir/s.tmesh"
    [[ "$stderr" == *"s.obj: the UV coordinates reach "*"outside the range tmq computes in exactly"* ]] || fail "scale $s: $stderr"
    run_tool 6 tmq-metrics input "$tmpdir/s.obj"
  done
  [[ ! -e "$tmpdir/s.tmesh" ]]
  # a moderate scale is fine
  awk '$1 == "vt" {printf "vt %.17g %.17g\n", $2 * 1e-50, $3 * 1e-50; next} {print}' "$tmpdir/cube.obj" >"$tmpdir/s.obj"
  run_tool 0 tmq-metrics input "$tmpdir/s.obj"
}

@test "robust: tmq-trace's fold refusal names tmq-repair" {
  require_tool tmq-trace
  run_tool 6 tmq-trace --alpha 15 "$REPO/tests/fixtures/mesh/folded-uv.obj"
  [[ "$stderr" == *"repair them with tmq-repair"* ]] || fail "message: $stderr"
  [[ "$stderr" != *"pass --allow-folds"* ]] || fail "message: $stderr"
}
