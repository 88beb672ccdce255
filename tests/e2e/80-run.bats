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
  run_tool 0 "$RUN" "$tmpdir/icosa.obj" --sweep 5,15,35 --no-pictures -o "$tmpdir/sw"
  local a
  for a in 5 15 35; do [[ -s "$tmpdir/sw/alpha-$a/metrics.json" ]] || fail "no run for alpha $a"; done
  for f in sweep.csv sweep.txt sweep.md sweep.gp sweep.png; do [[ -s "$tmpdir/sw/$f" ]] || fail "missing $f"; done
  run cat "$tmpdir/sw/sweep.csv"
  [[ ${#lines[@]} == 4 ]]
  [[ ${lines[1]} == icosa,1080,32,5,* && ${lines[2]} == icosa,1080,32,15,* && ${lines[3]} == icosa,1080,32,35,* ]]
  # #P does not grow with alpha; d_max stays within alpha (columns 4, 8, 10).
  awk -F, 'NR > 1 { if (NR > 2 && $8 > p) exit 1; p = $8; if ($10 > $4) exit 1 }' "$tmpdir/sw/sweep.csv" ||
    fail "$(cat "$tmpdir/sw/sweep.csv")"
  [[ $(png_size "$tmpdir/sw/sweep.png") == "1800 560" ]]
  run_tool 0 tmq-metrics image "$tmpdir/sw/sweep.png" --min-coverage 0.01
  [[ "$output" == *"distinct colours"* ]]
}

@test "tmq-run: a stage that fails stops the run with its exit code" {
  cp "$REPO/tests/fixtures/mesh/folded-uv.obj" "$tmpdir/"
  # files of an earlier run in the folder do not survive (they would pass for this run's)
  mkdir -p "$tmpdir/f"
  for f in model.tmesh model.lp solved.lp quantized.tmesh model.layout metrics.json; do echo stale >"$tmpdir/f/$f"; done
  run_tool 6 "$RUN" "$tmpdir/folded-uv.obj" -o "$tmpdir/f"
  [[ "$stderr" == *"input report"*"FAILED (exit 6)"* ]]
  [[ -s "$tmpdir/f/log.txt" ]]
  for f in model.tmesh model.lp solved.lp quantized.tmesh model.layout metrics.json; do [[ ! -e "$tmpdir/f/$f" ]]; done
}

@test "tmq-run: a plain mesh is parametrized with tmq-param first" {
  require_tool tmq-param
  require_shared_data plain/rocker-arm2500.obj
  # The later stages' success is theirs to test: here the run must get past the
  # parametrization into the T-mesh (exit 0, or 7 if a later check fails).
  run --separate-stderr "$RUN" -q "$SHARED_DATA/plain/rocker-arm2500.obj" --alpha 25 --no-pictures -o "$tmpdir/p"
  ((status == 0 || status == 7)) || fail "exit $status: $stderr"
  [[ -s "$tmpdir/p/param.obj" && -L "$tmpdir/p/model.obj" && -L "$tmpdir/p/plain.obj" ]]
  [[ $(readlink "$tmpdir/p/model.obj") == param.obj ]]
  grep -q '^verdict .*usable' "$tmpdir/p/input.txt" || fail "$(cat "$tmpdir/p/input.txt")"
  [[ -s "$tmpdir/p/model.tmesh" && -s "$tmpdir/p/quantized.tmesh" ]]
  if ((status == 0)); then
    [[ $(json_value "$tmpdir/p/metrics.json" 'd["model"]') == rocker-arm2500 ]]
    [[ $(json_value "$tmpdir/p/metrics.json" 'd["faces"]') == 5000 ]]
  fi
}

# stand_in_embed DIR OLD: DIR/tmq-embed, a stand-in whose quad mesh fails. With --keep-layout it
# writes the layout (the real tmq-embed without the quad outputs) and exits 8, as tmq-embed does;
# without it, exit 7 and nothing written. OLD = 1: an older tmq-embed, no --keep-layout in its
# --help. Each run is a line of $tmpdir/embed-runs; the other tools are the real ones.
stand_in_embed() {
  local dir=$1 old=$2 t
  mkdir "$dir"
  for t in "$TMQ_BIN"/tmq-*; do ln -s "$t" "$dir/"; done
  rm "$dir/tmq-embed"
  {
    echo '#!/usr/bin/env bash'
    echo "echo \"\$*\" >>'$tmpdir/embed-runs'"
    ((old)) && echo "[[ \$* == *--help* ]] && { '$TMQ_BIN/tmq-embed' --help | grep -v -- --keep-layout; exit 0; }"
    echo 'keep=0 quads=0 args=()'
    echo 'while (($#)); do case $1 in --keep-layout) keep=1 ;; --quads-obj|--ply) quads=1; shift ;; *) args+=("$1") ;; esac; shift; done'
    echo "((quads)) || exec '$TMQ_BIN/tmq-embed' \"\${args[@]}\""
    echo "((keep)) || { echo 'tmq-embed: error: quad 1 of patch 0 is inverted' >&2; exit 7; }"
    echo "'$TMQ_BIN/tmq-embed' \"\${args[@]}\" || exit"
    echo "echo 'tmq-embed: warning: quad 1 of patch 0 is inverted' >&2; exit 8"
  } >"$dir/tmq-embed"
  chmod +x "$dir/tmq-embed"
}

@test "tmq-run: when only the quad mesh fails, the layout, metrics and pictures are still made (tmq-embed run once, --keep-layout)" {
  stand_in_embed "$tmpdir/bin" 0
  stand_in_embed "$tmpdir/old" 1
  "$tmpdir/bin/tmq-embed" --help | grep -q -- --keep-layout || fail "the stand-in's --help names no --keep-layout"
  ! "$tmpdir/old/tmq-embed" --help | grep -q -- --keep-layout || fail "the old stand-in's --help names --keep-layout"
  tmq-gen icosa --n 3 --widths random --seed 1 -o "$tmpdir/icosa.obj"
  local dir runs
  for dir in bin old; do
    rm -f "$tmpdir/embed-runs"
    TMQ_BIN="$tmpdir/$dir" run "$RUN" "$tmpdir/icosa.obj" --size 200x150 -o "$tmpdir/r-$dir"
    runs=$(grep -vc -- --help "$tmpdir/embed-runs")
    if [[ $dir == bin ]]; then
      ((status == 8 && runs == 1)) || fail "$dir: exit $status, $runs runs of tmq-embed: $output"
      [[ "$output" == *"wrote the layout without the quad mesh"* ]] || fail "$output"
    else  # the older tmq-embed: run again without the quad mesh
      ((status == 7 && runs == 2)) || fail "$dir: exit $status, $runs runs of tmq-embed: $output"
      [[ "$output" == *"retrying tmq-embed without the quad mesh"* ]] || fail "$output"
    fi
    [[ -s "$tmpdir/r-$dir/model.layout" && -s "$tmpdir/r-$dir/metrics.json" && -s "$tmpdir/r-$dir/layout.png" ]] ||
      fail "$dir: $(ls "$tmpdir/r-$dir")"
    [[ ! -e "$tmpdir/r-$dir/quads.obj" ]]
    [[ $(json_value "$tmpdir/r-$dir/metrics.json" 'd["quads"]') == null ]]
  done
  cmp "$tmpdir/r-bin/model.layout" "$tmpdir/r-old/model.layout"
}

@test "embed_matrix.sh: the pipe on chosen inputs and alphas, one table; usage errors (exit 2)" {
  local M="$REPO/scripts/embed_matrix.sh"
  run_tool 0 "$M" --help
  [[ "$output" == *"--pipeline-bin"* ]]
  run_tool 2 "$M" --set nope
  [[ "$stderr" == *"--set nope"* ]]
  run_tool 2 "$M" --frobnicate
  run_tool 0 "$M" -o "$tmpdir/m" --set gen --only '^gen-(cube|disk-rand)$' --alphas 15,45 -j 1
  [[ "$output" == "4 of 4 runs pass every check" ]] || fail "$output"
  run_tool 0 awk -F, 'NR > 1 {print $1, $2, $3, $4, $5, $6}' "$tmpdir/m/results.csv"
  assert_output "gen-cube 15 0 ok 6 6
gen-cube 45 0 ok 6 6
gen-disk-rand 15 0 ok 3 3
gen-disk-rand 45 0 ok 3 3"
  [[ -s "$tmpdir/m/runs/gen-cube-a15/P-quads.obj" && -s "$tmpdir/m/results.md" ]]
}
