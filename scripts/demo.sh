#!/usr/bin/env bash
# make demo: runs the pipeline on a default model into out/demo/, one step per
# stage, with whatever stages exist. A stage whose tool is not built yet says
# "not yet available"; the script exits 0 only if every step that could run passed.
#
# Environment: TMQ_BIN (default <repo>/bin), DEMO_OUT (default <repo>/out/demo),
# DEMO_ALPHA (default 15 degrees), DEMO_MODEL (the tmq-gen arguments of the model),
# DEMO_PLAIN (a plain mesh for tmq-param; default the shared rocker arm, 5000 faces),
# DEMO_SWEEP (the alphas of the sweep table and plot).
# It leaves in out/demo/: layout.png (the layout of the default model), tmesh.png,
# metrics.txt (its Table 1 row and checks), table.txt/.md/.csv (the alpha sweep in
# the style of the paper's Table 1), plot.png (#P against d_max, d_mean, alpha),
# and run/ and sweep/ with every file of those runs (scripts/tmq-run); with the
# shared data also sphere-table.txt, sphere-plot.png and sphere-layout-{5,35}.png
# (DEMO_SPHERE, default the shared spherer-param.obj).
# To add a stage: append a line to STEPS (format: scripts/steps.bash).
set -uo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
TMQ_BIN="${TMQ_BIN:-$REPO/bin}"
OUT="${DEMO_OUT:-$REPO/out/demo}"
ALPHA="${DEMO_ALPHA:-15}"
SHARED_DATA="${SHARED_DATA:-$REPO/../shared/data}"
# A real plain mesh for the tmq-param steps (skipped when the shared data is absent).
PLAIN="${DEMO_PLAIN:-$SHARED_DATA/plain/rocker-arm2500.obj}"
# A real seamless mesh for a second alpha sweep (skipped when the shared data is absent).
SPHERE="${DEMO_SPHERE:-$SHARED_DATA/seamless/spherer-param.obj}"
# Default model: Catmull-Clark-split icosahedron, 1080 triangles, 32 cones
# (20 of valence 3, 12 of valence 5), random strip widths (not an integer-grid map).
MODEL="${DEMO_MODEL:-icosa --n 3 --widths random --seed 1}"
MODEL_NAME="${MODEL%% *}"
# The alpha sweep of the table and the plot (tmq-run --sweep; DEMO_SWEEP): the
# paper's whole range, 5 to 45 degrees.
SWEEP="${DEMO_SWEEP:-5,10,15,20,25,30,35,40,45}"
# shellcheck source=scripts/steps.bash
source "$REPO/scripts/steps.bash"

STEPS=(
  "generate       | tmq-gen               |                 | tmq-gen $MODEL --verbose -o model.obj"
  "input report   | tmq-metrics input     | model.obj       | tmq-metrics input model.obj -o input.txt && tmq-metrics input --json model.obj -o input.json && cat input.txt"
  "trace          | tmq-trace             | model.obj       | tmq-trace --alpha $ALPHA --stats model.obj -o model.tmesh"
  "T-mesh report  | tmq-metrics tmesh     | model.tmesh     | tmq-metrics tmesh model.tmesh -o tmesh.txt && cat tmesh.txt"
  "quantize       | tmq-quantize solve    | model.tmesh     | tmq-quantize emit model.tmesh -o model.lp && tmq-quantize solve model.tmesh --mesh model.obj --write-lp solved.lp -o quantized.tmesh"
  "embed          | tmq-embed             | quantized.tmesh | tmq-embed quantized.tmesh model.obj -o layout"
  "embed outputs  | tmq-embed             | quantized.tmesh | tmq-embed quantized.tmesh model.obj --prefix embedded --stats"
  "layout report  | tmq-metrics layout    | layout          | tmq-metrics layout layout -o layout.txt && cat layout.txt"
  "tmq-run        | tmq-embed             | model.obj       | rc=0; TMQ_BIN=$TMQ_BIN $REPO/scripts/tmq-run model.obj --alpha $ALPHA --model $MODEL_NAME -o run || rc=\$?; copy_out run layout.png tmesh.png quads.png metrics.txt; exit \$rc"
  "alpha sweep    | tmq-embed             | model.obj       | rc=0; TMQ_BIN=$TMQ_BIN $REPO/scripts/tmq-run -q model.obj --sweep $SWEEP --model $MODEL_NAME --size 800x600 -o sweep || rc=\$?; copy_out sweep sweep.txt=table.txt sweep.md=table.md sweep.csv=table.csv sweep.png=plot.png; exit \$rc"
  "sphere sweep   | tmq-embed             | sphere.obj      | rc=0; TMQ_BIN=$TMQ_BIN $REPO/scripts/tmq-run -q sphere.obj --sweep $SWEEP --model spherer --size 800x600 -o sphere-sweep || rc=\$?; copy_out sphere-sweep sweep.txt=sphere-table.txt sweep.png=sphere-plot.png alpha-5/layout.png=sphere-layout-5.png alpha-35/layout.png=sphere-layout-35.png; exit \$rc"
  "param plain    | tmq-param             | plain.obj       | tmq-param --stats plain.obj -o plain-param.obj"
  "param report   | tmq-metrics input     | plain-param.obj | tmq-metrics input plain-param.obj -o plain-param.txt"
  "param pipeline | tmq-embed             | plain-param.obj | rc=0; TMQ_BIN=$TMQ_BIN $REPO/scripts/tmq-run plain-param.obj --alpha $ALPHA --model plain -o plain-run || rc=\$?; copy_out plain-run layout.png=plain-layout.png quads.png=plain-quads.png metrics.txt=plain-metrics.txt; exit \$rc"
)

# copy_out DIR FILE[=NAME]...: copies DIR/FILE to NAME (default: FILE's base name)
# in the work directory, for each that exists (a failed run may have made some).
copy_out() {
  local dir=$1 f
  shift
  for f in "$@"; do
    local src=${f%%=*} dst=${f#*=}
    [[ $f == *=* ]] || dst=$(basename "$src")
    [[ ! -f "$dir/$src" ]] || cp "$dir/$src" "$dst"
  done
}
export -f copy_out

[[ -n "$OUT" && "$OUT" != / ]] || { echo "demo: refusing DEMO_OUT='$OUT'" >&2; exit 2; }
rm -rf "$OUT"
mkdir -p "$OUT"
if [[ -f "$PLAIN" ]]; then
  ln -s "$PLAIN" "$OUT/plain.obj"
else
  echo "demo: plain mesh not found at $PLAIN: the tmq-param steps are skipped"
fi
if [[ -f "$SPHERE" ]]; then
  ln -s "$SPHERE" "$OUT/sphere.obj"
else
  echo "demo: seamless sphere not found at $SPHERE: its sweep is skipped"
fi
echo "demo: model 'tmq-gen $MODEL', alpha $ALPHA, tools from $TMQ_BIN, output in $OUT"
if run_steps "$OUT" "${STEPS[@]}"; then rc=0; else rc=1; fi
echo "demo: files in $OUT:"
(cd "$OUT" && find . -maxdepth 1 \( -type f -o -type l \) | sort | sed 's/^\.\//  /')
for d in "$OUT"/*/; do
  [[ -d "$d" && "$d" != "$OUT/logs/" ]] && echo "  ${d#"$OUT"/} (every file of a tmq-run run or sweep)"
done
for report in "$OUT"/*.txt; do
  [[ -f "$report" ]] || continue
  echo "demo: ---- ${report#"$OUT"/} ----"
  head -n 60 "$report"
done
if ((rc != 0)); then echo "demo: FAILED ($STEPS_FAILED step(s))" >&2; fi
exit "$rc"
