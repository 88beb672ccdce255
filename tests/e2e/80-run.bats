#!/usr/bin/env bats
# scripts/tmq-run: the whole pipeline into one folder, and the alpha sweep with its
# table and plot.

load helpers

RUN="$REPO/scripts/tmq-run"

setup() {
  for t in tmq-gen tmq-trace tmq-quantize tmq-embed tmq-metrics; do require_tool $t; done
}

png_size() {  # prints "width height" from the PNG header
  python3 -c 'import struct, sys
d = open(sys.argv[1], "rb").read(24)
assert d[:8] == b"\x89PNG\r\n\x1a\n"
print(*struct.unpack(">II", d[16:24]))' "$1"
}

@test "tmq-run: --help, --version and usage errors (exit 2)" {
  run_tool 0 "$RUN" --help
  [[ "$output" == *"Usage:"* && "$output" == *"--sweep"* ]]
  run_tool 0 "$RUN" --version
  run_tool 2 "$RUN"
  [[ "$stderr" == *"missing MESH"* ]]
  tmq-gen cube -o "$tmpdir/c.obj"
  run_tool 2 "$RUN" "$tmpdir/c.obj"
  [[ "$stderr" == *"missing -o"* ]]
  run_tool 2 "$RUN" "$tmpdir/c.obj" -o "$tmpdir/o" --alpha 50
  run_tool 2 "$RUN" "$tmpdir/c.obj" -o "$tmpdir/o" --sweep 5,x
  run_tool 2 "$RUN" "$tmpdir/c.obj" -o "$tmpdir/o" --no-such-option
  run_tool 2 "$RUN" "$tmpdir/c.obj" -o "$tmpdir/o" --size 100
  run_tool 3 "$RUN" "$tmpdir/none.obj" -o "$tmpdir/o"
  [[ ! -e "$tmpdir/o" ]]
}

@test "tmq-run: one run leaves every file, metrics and pictures in its folder" {
  command -v python3 >/dev/null || skip "python3 not found"
  tmq-gen icosa --n 3 --widths random --seed 1 -o "$tmpdir/icosa.obj"
  run_tool 0 "$RUN" "$tmpdir/icosa.obj" --alpha 15 --size 400x300 -o "$tmpdir/run"
  [[ "$output" == *"#P "* ]]
  local f
  for f in model.obj input.txt model.tmesh trace.stats model.lp quantized.tmesh quantize.stats \
           model.layout curves.obj embed.stats metrics.txt metrics.json tmesh.png layout.png log.txt; do
    [[ -s "$tmpdir/run/$f" ]] || fail "missing or empty: $f"
  done
  [[ $(json_value "$tmpdir/run/metrics.json" 'd["model"]') == icosa ]]
  [[ $(json_value "$tmpdir/run/metrics.json" 'd["all_pass"]') == true ]]
  [[ $(json_value "$tmpdir/run/metrics.json" 'd["t_mcg_ms"] > 0 and d["t_ilp_ms"] >= 0') == true ]]
  [[ $(png_size "$tmpdir/run/layout.png") == "400 300" ]]
  [[ $(png_size "$tmpdir/run/tmesh.png") == "400 300" ]]
  run_tool 0 tmq-metrics image "$tmpdir/run/layout.png" --min-coverage 0.2
  # The files are those of the tools run by hand (but for the input's name).
  tmq-trace --alpha 15 "$tmpdir/icosa.obj" -o "$tmpdir/by-hand.tmesh"
  cmp <(grep -v '^input ' "$tmpdir/run/model.tmesh") <(grep -v '^input ' "$tmpdir/by-hand.tmesh")
  # The same folder again: files replaced, same T-mesh and layout bytes.
  cp "$tmpdir/run/model.layout" "$tmpdir/first.layout"
  run_tool 0 "$RUN" -q "$tmpdir/icosa.obj" --alpha 15 --no-pictures -o "$tmpdir/run"
  cmp "$tmpdir/run/model.layout" "$tmpdir/first.layout"
  [[ ! -e "$tmpdir/run/layout.png" ]]
  # A table over run folders.
  run_tool 0 tmq-metrics table "$tmpdir/run" --format csv
  [[ ${lines[1]} == icosa,1080,32,15,* ]]
}

@test "tmq-run --sweep: one folder per alpha, the table and the plot" {
  command -v gnuplot >/dev/null || skip "gnuplot not found (Debian: gnuplot-nox)"
  command -v python3 >/dev/null || skip "python3 not found"
  tmq-gen icosa --n 3 --widths random --seed 1 -o "$tmpdir/icosa.obj"
  run_tool 0 "$RUN" "$tmpdir/icosa.obj" --sweep 15,40,45 --no-pictures -o "$tmpdir/sw"
  local a
  for a in 15 40 45; do [[ -s "$tmpdir/sw/alpha-$a/metrics.json" ]] || fail "no run for alpha $a"; done
  for f in sweep.csv sweep.txt sweep.md sweep.gp sweep.png; do [[ -s "$tmpdir/sw/$f" ]] || fail "missing $f"; done
  run cat "$tmpdir/sw/sweep.csv"
  [[ ${#lines[@]} == 4 ]]
  [[ ${lines[1]} == icosa,1080,32,15,* && ${lines[2]} == icosa,1080,32,40,* && ${lines[3]} == icosa,1080,32,45,* ]]
  # #P does not grow with alpha; d_max stays within alpha (columns 4, 8, 10).
  awk -F, 'NR > 1 { if (NR > 2 && $8 > p) exit 1; p = $8; if ($10 > $4) exit 1 }' "$tmpdir/sw/sweep.csv" ||
    fail "$(cat "$tmpdir/sw/sweep.csv")"
  [[ $(png_size "$tmpdir/sw/sweep.png") == "1800 560" ]]
  run_tool 0 tmq-metrics image "$tmpdir/sw/sweep.png" --min-coverage 0.02
  [[ "$output" == *"distinct colours"* ]]
}

@test "tmq-run: a stage that fails stops the run with its exit code" {
  cp "$REPO/tests/fixtures/mesh/folded-uv.obj" "$tmpdir/"
  run_tool 6 "$RUN" "$tmpdir/folded-uv.obj" -o "$tmpdir/f"
  [[ "$stderr" == *"input report"*"FAILED (exit 6)"* ]]
  [[ -s "$tmpdir/f/log.txt" && ! -e "$tmpdir/f/model.tmesh" ]]
}

@test "tmq-run: a plain mesh is parametrized with tmq-param first" {
  require_tool tmq-param
  require_shared_data plain/rocker-arm2500.obj
  run_tool 0 "$RUN" -q "$SHARED_DATA/plain/rocker-arm2500.obj" --alpha 25 --no-pictures -o "$tmpdir/p"
  [[ -s "$tmpdir/p/param.obj" && -L "$tmpdir/p/model.obj" ]]
  [[ $(json_value "$tmpdir/p/metrics.json" 'd["model"]') == rocker-arm2500 ]]
  [[ $(json_value "$tmpdir/p/metrics.json" 'd["faces"]') == 5000 ]]
}
