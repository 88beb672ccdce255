#!/usr/bin/env bash
# make bench: times the pipeline's stages on large synthetic models and on the
# shared horse, and prints the figures (also written to out/bench/results.tsv).
# Wall time: hyperfine (mean ± standard deviation over BENCH_RUNS runs) when
# installed, else one /usr/bin/time run; peak memory: /usr/bin/time -f %M.
# A stage whose tool is not built yet says "not yet available"; exits 0 only if
# every step that could run passed.
#
# Environment: TMQ_BIN (default <repo>/bin), BENCH_OUT (default <repo>/out/bench),
# BENCH_RUNS (default 3), SHARED_DATA (default <repo>/../shared/data).
# To add a stage: append a line to STEPS (format: scripts/steps.bash) whose
# command is `measure LABEL COMMAND...`.
set -uo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
TMQ_BIN="${TMQ_BIN:-$REPO/bin}"
OUT="${BENCH_OUT:-$REPO/out/bench}"
SHARED_DATA="${SHARED_DATA:-$REPO/../shared/data}"
BENCH_RUNS="${BENCH_RUNS:-3}"
HORSE="$SHARED_DATA/seamless/horsers-param-rot-seamless_2018.obj"
# shellcheck source=scripts/steps.bash
source "$REPO/scripts/steps.bash"
[[ -x /usr/bin/time ]] || { echo "bench: /usr/bin/time is missing (Debian package 'time'; make deps)" >&2; exit 1; }

# measure LABEL COMMAND... : runs COMMAND (in the current directory), appends
# "label  runs  mean_s  sd_s  max_rss_mb" to results.tsv.
measure() {
  local label=$1
  shift
  local cmd mean sd runs rss
  cmd=$(printf '%q ' "$@")
  if command -v hyperfine >/dev/null; then
    hyperfine --shell=bash --runs "$BENCH_RUNS" --warmup 1 --export-json hyperfine.json \
      --command-name "$label" "$cmd" || return 1
    read -r mean sd runs < <(python3 -c 'import json
r = json.load(open("hyperfine.json"))["results"][0]
print("%.3f %.3f %d" % (r["mean"], r["stddev"] or 0.0, len(r["times"])))') || return 1
    rm -f hyperfine.json
  fi
  /usr/bin/time -f '%e %M' -o time.txt "$@" || { cat time.txt; return 1; }
  if [[ -z "${mean:-}" ]]; then
    mean=$(awk '{print $1}' time.txt) sd=- runs=1
  fi
  rss=$(awk '{printf "%.1f", $2 / 1024}' time.txt)
  rm -f time.txt
  printf '%s\t%s\t%s\t%s\t%s\n' "$label" "$runs" "$mean" "$sd" "$rss" >>results.tsv
}
export -f measure

# The motorcycle-graph time measured inside tmq-trace (t_MCG of the paper's
# Table 1: tracing + T-mesh assembly, without reading the mesh), median of 5 runs.
trace_internal_times() {
  local f a
  for f in horse.obj sphere100k.obj large.obj; do
    [[ -e $f ]] || continue
    for a in 15 5; do
      for _ in 1 2 3 4 5; do
        tmq-trace --alpha "$a" --stats "$f" -o discard.out 2>&1 |
          awk '/time trace/ { gsub(",", ""); print $4 + $7 }'
      done | sort -g | awk -v f="$f" -v a="$a" '{ v[NR] = $1 } END { printf "t_MCG %s alpha %s: median %.1f ms (trace + build, 5 runs)\n", f, a, v[3] }'
    done
  done | tee -a internal.txt
}
export -f trace_internal_times

# embed_figures PREFIX MESH: the stage times measured inside tmq-embed (one more
# run) and the sizes of the outputs of the measured run.
embed_figures() {
  local p=$1 m=$2 f
  tmq-embed "$p.q.tmesh" "$m" -o discard.out --quads-obj discard.obj --stats 2>&1 |
    awk -v p="$p" '/stats: (patches|quads|d_max|msj_avg|combinatorial_ms|embedding_ms|split_ms|param_ms|sample_ms) / { printf "tmq-embed %s: %s %s\n", p, $3, $4 }' | tee -a internal.txt
  for f in "$p.layout" "$p-curves.obj" "$p-quads.obj" "$p-split.ply"; do
    printf 'tmq-embed %s: output %s %s bytes\n' "$p" "$f" "$(stat -c %s "$f")"
  done | tee -a internal.txt
}
export -f embed_figures

# The ILP of tmq-quantize on each T-mesh: its size (paper Section 5.2: #variables
# ~ 1.3 x #traces) and the solve time measured inside the tool, with the CBC
# library (default), lp_solve (library) and the CBC program (--solver
# cbc-program, the same model as MPS), side by side.
quantize_internal_times() {
  local f s
  for f in horse15.tmesh horse5.tmesh sphere3k-15.tmesh sphere15k-15.tmesh; do
    [[ -e $f ]] || continue
    for s in cbc lp_solve cbc-program; do
      if [[ $s == cbc-program ]] && ! command -v cbc >/dev/null; then
        echo "t_ILP $f cbc-program: cbc not installed (Debian coinor-cbc)"
        continue
      fi
      local mesh=()
      [[ $f == horse* ]] && mesh=(--mesh horse.obj)
      tmq-quantize solve --solver "$s" --stats "${mesh[@]}" "$f" -o discard.out 2>q.stats
      awk -v f="$f" -v s="$s" '$2 == "stats:" { v[$3] = $4 }
        END { printf "t_ILP %s %-8s: %d traces, %d arcs -> %d variables (%.2f x traces), %d rows (%d consistency, %d validity, %d layout, %d end); build %.1f ms, solve %.1f ms (all rounds), %s, objective %s; separation: %d rounds, %d rows (%d for the embedding), %.1f ms\n",
                     f, s, v["traces"], v["arcs"], v["variables"], v["variables"] / v["traces"], v["rows"],
                     v["rows_consistency"], v["rows_validity"], v["rows_layout"], v["rows_end"],
                     v["build_ms"], v["solve_ms"], v["status"], v["objective"],
                     v["separation_rounds"], v["separation_rows"], v["separation_rows_embedding"], v["separation_ms"] }' q.stats
    done
  done | tee -a internal.txt
  rm -f q.stats
}
export -f quantize_internal_times
export BENCH_RUNS

STEPS=(
  "gen large sphere  | tmq-gen           |               | measure 'tmq-gen sphere --size large (192000 tri, 3002 cones)' tmq-gen sphere --size large --widths random -o large.obj"
  "gen 100k sphere   | tmq-gen           |               | measure 'tmq-gen sphere --n 2 --sub 14 (94080 tri, 122 cones)' tmq-gen sphere --n 2 --sub 14 --widths random -o sphere100k.obj"
  "gen large genus2  | tmq-gen           |               | measure 'tmq-gen genus2 --size large (202500 tri)' tmq-gen genus2 --size large -o genus2.obj"
  "input large       | tmq-metrics input | large.obj     | measure 'tmq-metrics input large.obj' tmq-metrics input large.obj -o large.input.txt"
  "input horse       | tmq-metrics input | horse.obj     | measure 'tmq-metrics input horse (6000 tri)' tmq-metrics input horse.obj -o horse.input.txt"
  "param rocker arm  | tmq-param         | rocker.obj    | measure 'tmq-param rocker-arm (20088 tri)' tmq-param rocker.obj -o rocker-param.obj"
  "trace horse a15   | tmq-trace         | horse.obj     | measure 'tmq-trace --alpha 15 horse (6000 tri, 44 cones)' tmq-trace --alpha 15 horse.obj -o horse15.tmesh"
  "trace horse a5    | tmq-trace         | horse.obj     | measure 'tmq-trace --alpha 5 horse' tmq-trace --alpha 5 horse.obj -o horse5.tmesh"
  "trace 100k a15    | tmq-trace         | sphere100k.obj | measure 'tmq-trace --alpha 15 sphere100k (94080 tri, 122 cones)' tmq-trace --alpha 15 sphere100k.obj -o sphere100k-15.tmesh"
  "trace 100k a5     | tmq-trace         | sphere100k.obj | measure 'tmq-trace --alpha 5 sphere100k' tmq-trace --alpha 5 sphere100k.obj -o sphere100k-5.tmesh"
  "trace large a15   | tmq-trace         | large.obj     | measure 'tmq-trace --alpha 15 large (192000 tri, 3002 cones)' tmq-trace --alpha 15 large.obj -o large-15.tmesh"
  "t_MCG (in-tool)   | tmq-trace         |               | trace_internal_times"
  "gen sphere 3k tr  | tmq-gen           |               | measure 'tmq-gen sphere --n 5 --sub 2 (12000 tri, 752 cones)' tmq-gen sphere --n 5 --sub 2 --widths random -o sphere3k.obj"
  "gen sphere 15k tr | tmq-gen           |               | measure 'tmq-gen sphere --n 11 (14520 tri, 3632 cones)' tmq-gen sphere --n 11 --widths random -o sphere15k.obj"
  "trace 3k a15      | tmq-trace         | sphere3k.obj  | tmq-trace --alpha 15 sphere3k.obj -o sphere3k-15.tmesh"
  "trace 15k a15     | tmq-trace         | sphere15k.obj | tmq-trace --alpha 15 sphere15k.obj -o sphere15k-15.tmesh"
  "quantize horse a15 | tmq-quantize     | horse15.tmesh | measure 'tmq-quantize solve horse a15 (168 traces, CBC library, no --mesh)' tmq-quantize solve horse15.tmesh -o horse15.nomesh.q.tmesh"
  "quantize horse a15 mesh | tmq-quantize | horse15.tmesh | measure 'tmq-quantize solve --mesh horse a15 (separation rounds with embedding)' tmq-quantize solve horse15.tmesh --mesh horse.obj -o horse15.q.tmesh"
  "quantize horse a5 | tmq-quantize      | horse5.tmesh  | measure 'tmq-quantize solve --mesh horse a5 (CBC library)' tmq-quantize solve horse5.tmesh --mesh horse.obj -o horse5.q.tmesh"
  "quantize 3k lps   | tmq-quantize      | sphere3k-15.tmesh | measure 'tmq-quantize solve --solver lp_solve sphere3k a15 (3000 traces)' tmq-quantize solve --solver lp_solve sphere3k-15.tmesh -o sphere3k-15.q.tmesh"
  "quantize 3k cbc   | tmq-quantize      | sphere3k-15.tmesh | measure 'tmq-quantize solve sphere3k a15 (CBC library)' tmq-quantize solve sphere3k-15.tmesh -o sphere3k-15.cbc.tmesh"
  "quantize 15k cbc  | tmq-quantize      | sphere15k-15.tmesh | measure 'tmq-quantize solve sphere15k a15 (14520 traces, CBC library)' tmq-quantize solve sphere15k-15.tmesh -o sphere15k-15.cbc.tmesh"
  "t_ILP (in-tool)   | tmq-quantize      |               | quantize_internal_times"
  "embed 100k a15    | tmq-embed         | sphere100k-15.tmesh | tmq-quantize solve sphere100k-15.tmesh -o sphere100k-15.q.tmesh && measure 'tmq-embed sphere100k a15 (layout, curves, quads, split PLY)' tmq-embed sphere100k-15.q.tmesh sphere100k.obj --prefix sphere100k-15 && embed_figures sphere100k-15 sphere100k.obj"
  "embed horse a15   | tmq-embed         | horse15.q.tmesh | measure 'tmq-embed horse a15 (layout, curves, quads, split PLY)' tmq-embed horse15.q.tmesh horse.obj --prefix horse15 && embed_figures horse15 horse.obj"
)

[[ -n "$OUT" && "$OUT" != / ]] || { echo "bench: refusing BENCH_OUT='$OUT'" >&2; exit 2; }
rm -rf "$OUT"
mkdir -p "$OUT"
for link in "horse.obj:$HORSE" "rocker.obj:$SHARED_DATA/plain/rocker-arm.obj"; do
  if [[ -f "${link#*:}" ]]; then
    ln -s "${link#*:}" "$OUT/${link%%:*}"
  else
    echo "bench: shared data not found at ${link#*:}: the steps that need ${link%%:*} are skipped"
  fi
done
printf 'step\truns\tmean_s\tsd_s\tmax_rss_mb\n' >"$OUT/results.tsv"
echo "bench: tools from $TMQ_BIN, $BENCH_RUNS runs per step, $(nproc) CPU(s), output in $OUT"
if run_steps "$OUT" "${STEPS[@]}"; then rc=0; else rc=1; fi
echo
column -t -s $'\t' "$OUT/results.tsv" 2>/dev/null || cat "$OUT/results.tsv"
if [[ -s "$OUT/internal.txt" ]]; then
  echo
  echo "Times measured inside the tools (stage only, without reading and writing files):"
  cat "$OUT/internal.txt"
fi
if ((rc != 0)); then echo "bench: FAILED ($STEPS_FAILED step(s))" >&2; fi
exit "$rc"
