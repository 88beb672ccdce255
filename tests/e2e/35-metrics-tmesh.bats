#!/usr/bin/env bats
# tmq-metrics tmesh: statistics and checks of T-meshes, quantized or not.

load helpers

setup() {
  require_tool tmq-metrics tmq-trace tmq-gen
}

@test "metrics tmesh: statistics of a traced cube, text and JSON" {
  run_tool 0 tmq-gen cube --n 2 -o "$tmpdir/cube.obj"
  run_tool 0 tmq-trace --alpha 15 "$tmpdir/cube.obj" -o "$tmpdir/cube.tmesh"
  run_tool 0 tmq-metrics tmesh "$tmpdir/cube.tmesh"
  assert_line --regexp '^nodes +32 \(cone 8, corner 0, crossing 0, tjunction 24\)'
  assert_line --regexp '^traces +24 '
  assert_line --regexp '^V - E \+ F +2$'
  assert_line --regexp '^quantization +none'
  run_tool 0 tmq-metrics tmesh --json "$tmpdir/cube.tmesh" -o "$tmpdir/r.json"
  [[ $(json_value "$tmpdir/r.json" 'd["patches"]') == 18 ]]
  [[ $(json_value "$tmpdir/r.json" 'd["cones_by_valence"]["3"]') == 8 ]]
  [[ $(json_value "$tmpdir/r.json" 'd["quantized"]') == false ]]
}

@test "metrics tmesh: reads a pipe, and checks a quantized T-mesh" {
  require_tool tmq-quantize
  tmq-gen icosa --widths random | tmq-trace --alpha 15 - | tmq-quantize solve - -o "$tmpdir/q.tmesh"
  run_tool 0 tmq-metrics tmesh "$tmpdir/q.tmesh"
  assert_line --regexp '^consistency +pass'
  assert_line --regexp '^validity +pass'
  # break consistency by hand: set q of arc 0 to 7 more
  awk '/^arcs /{a=1; print; next} /^patches /{a=0} a && $1 == "0" { $7 = $7 + 7 } {print}' "$tmpdir/q.tmesh" > "$tmpdir/bad.tmesh"
  run_tool 7 tmq-metrics tmesh "$tmpdir/bad.tmesh"
  assert_line --regexp '^consistency +FAIL'
  [[ "$stderr" == *"patch"* ]]
}

@test "metrics tmesh: a broken hand edit is refused with file and line" {
  run_tool 0 tmq-gen cube -o "$tmpdir/cube.obj"
  run_tool 0 tmq-trace --alpha 15 "$tmpdir/cube.obj" -o "$tmpdir/cube.tmesh"
  sed 's/^alpha 15$/alpha 15 16/' "$tmpdir/cube.tmesh" > "$tmpdir/bad.tmesh"
  run_tool 4 tmq-metrics tmesh "$tmpdir/bad.tmesh"
  [[ "$stderr" == *"bad.tmesh:5:"* ]]
  sed 's/^nodes 32$/nodes 33/' "$tmpdir/cube.tmesh" > "$tmpdir/bad2.tmesh"
  run_tool 4 tmq-metrics tmesh "$tmpdir/bad2.tmesh"
  [[ "$stderr" == *"bad2.tmesh:"* ]]
}
