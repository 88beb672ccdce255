#!/usr/bin/env bash
# make bench-scale: tmq-quantize at the scale of the paper's largest models
# (issue 13). For tmq-gen cones models (exact seamless, many cones; see
# tmq-gen --help) it prints, per model: trace time (whole process and inside
# tmq-trace), T-mesh size and read time, and per alpha the ILP's variables and
# rows and, side by side per solver, the solve time (the tool's solve_ms, all
# separation rounds), the rounds, the status and the whole process's wall time
# and peak memory (/usr/bin/time). Times are medians of BENCH_RUNS runs.
# lp_solve gets --time-limit BENCH_LP_SOLVE_LIMIT (it stalls on the large
# models: then one run, reported as stopped with its gap).
#
# glpsol (GLPK, Debian glpk-utils) solves the final model of the CBC
# library's run (its --write-lp text with the separation rows, converted to
# MPS by lp_solve -wfmps), so its objective must equal CBC's; its solve_ms is
# the whole glpsol run (reading the MPS included), with --tmlim
# BENCH_LP_SOLVE_LIMIT.
#
# Environment: TMQ_BIN (default <repo>/bin), BENCH_OUT (default
# <repo>/out/bench-scale), BENCH_RUNS (default 3), BENCH_MODELS (default
# "21 44": tmq-gen cones --n values), BENCH_EXTRA_TMESH (space-separated
# NAME=FILE.tmesh: T-meshes of other models, solved the same way),
# BENCH_ALPHAS (default "5 15 35"), BENCH_SOLVERS (default "cbc lp_solve
# cbc-program", add glpsol), BENCH_LP_SOLVE_LIMIT (seconds, default 30).
# Results also in BENCH_OUT/scale.tsv.
set -uo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
TMQ_BIN="${TMQ_BIN:-$REPO/bin}"
OUT="${BENCH_OUT:-$REPO/out/bench-scale}"
RUNS="${BENCH_RUNS:-3}"
MODELS="${BENCH_MODELS:-21 44}"
EXTRA="${BENCH_EXTRA_TMESH:-}"
ALPHAS="${BENCH_ALPHAS:-5 15 35}"
SOLVERS="${BENCH_SOLVERS:-cbc lp_solve cbc-program}"
LPS_LIMIT="${BENCH_LP_SOLVE_LIMIT:-30}"
PATH="$TMQ_BIN:$PATH"
[[ -x /usr/bin/time ]] || { echo "bench-scale: /usr/bin/time is missing (Debian package 'time'; make deps)" >&2; exit 1; }
for t in tmq-gen tmq-trace tmq-quantize; do
  [[ -x $TMQ_BIN/$t ]] || { echo "bench-scale: $TMQ_BIN/$t is not built (make)" >&2; exit 1; }
done
[[ -n "$OUT" && "$OUT" != / ]] || { echo "bench-scale: refusing BENCH_OUT='$OUT'" >&2; exit 2; }
rm -rf "$OUT"
mkdir -p "$OUT"
cd "$OUT" || exit 1

median() { sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) print "nan"; else if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
# stat_of FILE KEY: the value of a "tool: stats: KEY VALUE" line.
stat_of() { awk -v k="$2" '$2 == "stats:" && $3 == k { print $4 }' "$1" | tail -1; }
# timed LOG CMD...: runs CMD with stderr to LOG; prints "wall_s peak_mb exit".
timed() {
  local log=$1
  shift
  /usr/bin/time -f '%e %M %x' -o time.txt "$@" 2>"$log" >/dev/null
  # (the last line: GNU time puts "Command exited with non-zero status N" before it)
  tail -1 time.txt | awk '{ printf "%s %.1f %s\n", $1, $2 / 1024, $3 }'
}

# glpsol_run MODEL ALPHA: GLPK on the final model of the CBC library's run;
# prints its line and appends it to scale.tsv.
glpsol_run() {
  local m=$1 a=$2 lp="$1-$2.final.lp" mps="$1-$2.final.mps" ws=() w p x st obj
  if ! command -v glpsol >/dev/null; then echo "$a glpsol: not installed (Debian glpk-utils; make deps)"; return; fi
  [[ -f $lp ]] || { echo "$a glpsol: no final LP of the CBC library's run (put cbc before glpsol)"; return; }
  lp_solve -S1 -parse_only "$lp" -wfmps "$mps.raw" >/dev/null 2>&1 || { echo "$a glpsol: lp_solve could not convert $lp"; fail=1; return; }
  # GLPK bounds an integer column without an upper bound by 1 (binary): give
  # every integer column an explicit PL (upper bound +infinity), as our MPS does
  awk '/MARKER/ && /INTORG/ { inint = 1; print; next } /MARKER/ && /INTEND/ { inint = 0; print; next }
       inint && $1 != "" { isint[$1] = 1 } /^BOUNDS/ { inb = 1 }
       /^ENDATA/ { if (!inb) print "BOUNDS"; for (c in isint) print " PL BND " c }
       { print }' "$mps.raw" >"$mps"
  local r
  for ((r = 0; r < RUNS; r++)); do
    read -r w p x < <(timed glpsol.log glpsol --freemps "$mps" --tmlim "$LPS_LIMIT" -o glpsol.sol)
    ws+=("$w")
    st=$(sed -n 's/^Status: *//p' glpsol.sol 2>/dev/null | head -1)
    [[ $st == "INTEGER OPTIMAL" ]] || break  # a stalled solve is not repeated
  done
  obj=$(sed -n 's/^Objective: *[^ ]* = \([^ ]*\).*/\1/p' glpsol.sol 2>/dev/null | head -1)
  local wm status
  wm=$(printf '%s\n' "${ws[@]}" | median)
  case $st in
    "INTEGER OPTIMAL") status=optimal ;;
    "INTEGER NON-OPTIMAL") status="stopped@${LPS_LIMIT}s" ;;
    *) status="none@${LPS_LIMIT}s(${st:-exit $x})" obj=- ;;
  esac
  local vars rows
  vars=$(awk '$1 == "Columns:" { print $2 }' glpsol.sol 2>/dev/null | head -1)
  rows=$(awk '$1 == "Rows:" { print $2 }' glpsol.sol 2>/dev/null | head -1)
  printf '%-6s %-12s %9s %7s %11.1f %7s %-11s %8s %8s %s\n' "$a" glpsol "${vars:--}" "${rows:--}" \
    "$(awk -v w="$wm" 'BEGIN { print w * 1000 }')" - "$status" "$wm" "$p" "$obj"
  if [[ $status == optimal && -n ${best[$a]:-} ]] &&
     ! awk -v a="$obj" -v b="${best[$a]}" 'BEGIN { exit !((a - b) ^ 2 <= 1e-12 * (1 + b * b)) }'; then
    echo "bench-scale: glpsol: objective $obj differs from ${best[$a]}" >&2
    fail=1
  fi
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$m" "$a" glpsol "${vars:--}" "${rows:--}" \
    "$(awk -v w="$wm" 'BEGIN { print w * 1000 }')" - "$status" "$wm" "$p" "$obj" >>scale.tsv
}

printf 'model\talpha\tsolver\tvariables\trows\tsolve_ms\trounds\tstatus\twall_s\tpeak_mb\tobjective\n' >scale.tsv
fail=0
echo "bench-scale: tools from $TMQ_BIN, $RUNS runs per figure (median), $(nproc) CPU(s), output in $OUT"
for n in $MODELS $EXTRA; do
 if [[ $n == *=* ]]; then
  m=${n%%=*}
  [[ -f ${n#*=} ]] || { echo "bench-scale: ${n#*=}: no such T-mesh, $m skipped"; continue; }
  cp "${n#*=}" "$m-5.tmesh"
  echo
  echo "== $m: $(stat -c %s "$m-5.tmesh") bytes of T-mesh (${n#*=})"
 else
  m="cones$n"
  tmq-gen cones --n "$n" --widths random -o "$m.obj" -v 2>gen.log || { echo "bench-scale: tmq-gen failed" >&2; exit 1; }
  faces=$(grep -c '^f ' "$m.obj")
  cones=$(sed -n 's/^tmq-gen: cones by valence: //p' gen.log)
  echo
  echo "== $m: tmq-gen cones --n $n --widths random: $faces triangles, cones $cones, $(stat -c %s "$m.obj") bytes"
  walls=() rss=0 inside=()
  for ((r = 0; r < RUNS; r++)); do
    read -r w p x < <(timed trace.log tmq-trace --alpha 5 --stats "$m.obj" -o "$m-5.tmesh")
    ((x == 0)) || { echo "bench-scale: tmq-trace failed:"; cat trace.log; exit 1; }
    walls+=("$w")
    rss=$p
    inside+=("$(awk '/time trace/ { gsub(",", ""); print $4 + $7 }' trace.log)")
  done
  echo "trace (alpha 5): whole process $(printf '%s\n' "${walls[@]}" | median) s, peak $rss MB;" \
    "inside (sweep + assembly) $(printf '%s\n' "${inside[@]}" | median) ms"
  reads=()
  for ((r = 0; r < RUNS; r++)); do
    tmq-quantize emit "$m-5.tmesh" --stats -o discard.lp 2>emit.log
    reads+=("$(stat_of emit.log read_ms)")
  done
  size=$(stat -c %s "$m-5.tmesh")
  rd=$(printf '%s\n' "${reads[@]}" | median)
  echo "T-mesh: $size bytes ($(awk -v a="$size" -v b="$(stat -c %s "$m.obj")" 'BEGIN { printf "%.1f", a / b }') x the OBJ)," \
    "read $rd ms ($(awk -v s="$size" -v t="$rd" 'BEGIN { printf "%.0f", s / 1e6 / (t / 1e3) }') MB/s)"
 fi
  declare -A best=()
  printf '%-6s %-12s %9s %7s %11s %7s %-11s %8s %8s %s\n' alpha solver variables rows solve_ms rounds status wall_s peak_MB \
    objective
  for a in $ALPHAS; do
    for s in $SOLVERS; do
      if [[ $s == cbc-program ]] && ! command -v cbc >/dev/null; then
        echo "$a $s: cbc not installed (Debian coinor-cbc)"
        continue
      fi
      if [[ $s == glpsol ]]; then
        glpsol_run "$m" "$a"
        continue
      fi
      extra=() runs=$RUNS
      [[ $s == lp_solve ]] && extra=(--time-limit "$LPS_LIMIT")
      [[ $s == cbc ]] && extra=(--write-lp "$m-$a.final.lp")
      sms=() ws=() peak=0 status=- rounds=- vars=- rows=-
      for ((r = 0; r < runs; r++)); do
        read -r w p x < <(timed solve.log tmq-quantize solve "$m-5.tmesh" --alpha "$a" --solver "$s" --stats \
          "${extra[@]}" -o "$m-$a.$s.tmesh")
        status=$(stat_of solve.log status)
        if [[ $s == lp_solve ]] && ((x == 12)); then
          status="none@${LPS_LIMIT}s"
          ws+=("$w") peak=$p
          rounds=- vars=$(stat_of solve.log variables) rows=$(stat_of solve.log rows) obj=-
          sms+=("$(awk -v l="$LPS_LIMIT" 'BEGIN { print l * 1000 }')")
          break
        fi
        if ((x != 0 && x != 9)); then
          echo "bench-scale: tmq-quantize solve --solver $s failed (exit $x):"
          tail -3 solve.log
          fail=1
          break
        fi
        sms+=("$(stat_of solve.log solve_ms)")
        ws+=("$w")
        peak=$p
        rounds=$(stat_of solve.log separation_rounds)
        vars=$(stat_of solve.log variables)
        rows=$(stat_of solve.log rows)
        obj=$(stat_of solve.log objective)
        # a stalled solve is not repeated
        ((x == 9)) && { status="stopped@${LPS_LIMIT}s:$(grep -o 'gap [0-9.e+-]*%' solve.log | head -1 | tr ' ' '_')"; break; }
      done
      ((${#sms[@]})) || continue
      sm=$(printf '%s\n' "${sms[@]}" | median)
      wm=$(printf '%s\n' "${ws[@]}" | median)
      printf '%-6s %-12s %9s %7s %11.1f %7s %-11s %8s %8s %s\n' "$a" "$s" "$vars" "$rows" "$sm" "$rounds" "$status" "$wm" \
        "$peak" "$obj"
      # every solver that proves optimality must reach the same objective
      if [[ $status == optimal ]]; then
        if [[ -z ${best[$a]:-} ]]; then best[$a]=$obj
        elif [[ ${best[$a]} != "$obj" ]]; then
          echo "bench-scale: --solver $s: objective $obj differs from ${best[$a]}" >&2
          fail=1
        fi
      fi
      printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$m" "$a" "$s" "$vars" "$rows" "$sm" "$rounds" "$status" "$wm" \
        "$peak" "$obj" >>scale.tsv
    done
  done
done
rm -f time.txt
exit "$fail"
