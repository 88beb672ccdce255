#!/usr/bin/env bash
# make bench / make bench-quick: the paper's tables reproduced side by side
# (issue 15). Writes into BENCH_OUT (default <repo>/out/bench):
#   table1.md/.csv   Table 1 on every model we have (shared seamless inputs,
#                    the paper's models through tmq-param, tmq-gen cones up to
#                    BRAIN scale), the paper's figures beside ours
#   table2.md/.csv   Table 2: QGP (tmq-quantize --objective qgp) at L = 1, 5, 20 %
#                    of the bounding-box diagonal against alpha 5..45 on
#                    fertility, bunny, elk; sweep.csv every run; figure8.png
#   solvers.tsv      the solvers side by side on the same LP (scripts/bench_scale.sh)
#   scaling.csv      time and peak memory per stage against #faces and #cones;
#                    scaling.png (log-log)
#   runs/<model>/<method>-<param>/   every run: inputs, outputs, stderr of each
#                    stage, stages.tsv (stage, rc, wall_s, peak_mb, message)
# A failing run is a row with its exit code and message; the bench goes on.
# Wall times and peak memory: GNU time (/usr/bin/time, the -v "Maximum resident
# set size"); t_MCG and t_ILP as the tools measure them (--stats). trace and
# quantize run BENCH_RUNS times where one run takes under 2 s (medians).
#
# Environment: TMQ_BIN (default <repo>/bin), BENCH_OUT, BENCH_QUICK (1: the
# small set of make bench-quick), BENCH_RUNS (default 5, quick 3),
# SHARED_DATA (default <repo>/../shared/data), CGAL_MESHES (default: extracted from
# libcgal-dev's /usr/share/doc/libcgal-dev/data.tar.gz into BENCH_OUT/cgal), BENCH_SECTIONS (default
# "table1 table2 solvers scaling"), BENCH_QGP_LIMIT (seconds per QGP solve,
# default 30: then the best solution found, exit 9, is used and reported),
# BENCH_STAGE_LIMIT (seconds, default 240: a stage still running then is
# stopped, a row with exit 124).
set -uo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
TMQ_BIN="${TMQ_BIN:-$REPO/bin}"
OUT="${BENCH_OUT:-$REPO/out/bench}"
QUICK="${BENCH_QUICK:-0}"
if ((QUICK)); then RUNS="${BENCH_RUNS:-3}"; else RUNS="${BENCH_RUNS:-5}"; fi
SHARED_DATA="${SHARED_DATA:-$REPO/../shared/data}"
SECTIONS="${BENCH_SECTIONS:-table1 table2 solvers scaling}"
QGP_LIMIT="${BENCH_QGP_LIMIT:-30}"
STAGE_LIMIT="${BENCH_STAGE_LIMIT:-240}"
PATH="$TMQ_BIN:$PATH"
export PATH
[[ -x /usr/bin/time ]] || { echo "bench: /usr/bin/time is missing (Debian package 'time'; make deps)" >&2; exit 1; }
for t in tmq-gen tmq-param tmq-repair tmq-trace tmq-quantize tmq-embed tmq-metrics; do
  [[ -x $TMQ_BIN/$t ]] || { echo "bench: $TMQ_BIN/$t is not built (make)" >&2; exit 1; }
done
[[ -n "$OUT" && "$OUT" != / ]] || { echo "bench: refusing BENCH_OUT='$OUT'" >&2; exit 2; }
rm -rf "$OUT"
mkdir -p "$OUT/runs" "$OUT/inputs"
START=$EPOCHREALTIME
note() { echo "bench: $*" | tee -a "$OUT/notes.txt"; }
elapsed() { awk -v s="$START" -v e="$EPOCHREALTIME" 'BEGIN { printf "%.0f", e - s }'; }
median() { sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) print ""; else if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

# stage DIR NAME CMD...: runs CMD in DIR under GNU time, stderr to DIR/NAME.err
# (the --stats log); appends "NAME rc wall_s peak_mb message" to DIR/stages.tsv.
stage() {
  local dir=$1 name=$2 rc wall peak msg
  shift 2
  (cd "$dir" && timeout "$STAGE_LIMIT" /usr/bin/time -f '%e %M' -o "$name.time" "$@" >"$name.out" 2>"$name.err")
  rc=$?
  if ((rc == 124)); then
    printf '%s\t%s\t%s\t%s\t%s\n' "$name" "$rc" "$STAGE_LIMIT" - \
      "stopped by the bench after $STAGE_LIMIT s (BENCH_STAGE_LIMIT): $(tail -1 "$dir/$name.err" | cut -c1-200 | tr '\t' ' ')" \
      >>"$dir/stages.tsv"
    return "$rc"
  fi
  read -r wall peak < <(tail -1 "$dir/$name.time")
  msg=$(grep -m1 -E ': (error|warning):' "$dir/$name.err" | cut -c1-400 | tr '\t' ' ')
  printf '%s\t%s\t%s\t%s\t%s\n' "$name" "$rc" "$wall" "$(awk -v p="${peak:-0}" 'BEGIN { printf "%.1f", p / 1024 }')" \
    "$msg" >>"$dir/stages.tsv"
  return "$rc"
}

# repeat DIR NAME CMD...: stage, then while one run takes under 2 s, RUNS - 1
# more runs (NAME.wall holds every wall time; stages.tsv the median).
repeat() {
  local dir=$1 name=$2 rc
  shift 2
  stage "$dir" "$name" "$@"
  rc=$?
  local w
  w=$(awk -F'\t' -v n="$name" '$1 == n { w = $3 } END { print w }' "$dir/stages.tsv")
  echo "$w" >"$dir/$name.wall"
  if ((rc == 0)) && awk -v w="$w" 'BEGIN { exit !(w < 2) }'; then
    local i inside=()
    inside+=("$(internal_ms "$dir" "$name")")
    for ((i = 1; i < RUNS; i++)); do
      (cd "$dir" && /usr/bin/time -f '%e' -o "$name.time" "$@" >/dev/null 2>"$name.rep.err")
      tail -1 "$dir/$name.time" >>"$dir/$name.wall"
      inside+=("$(internal_ms "$dir" "$name" rep)")
    done
    printf '%s\n' "${inside[@]}" | median >"$dir/$name.inside"
    local med
    med=$(median <"$dir/$name.wall")
    awk -F'\t' -v OFS='\t' -v n="$name" -v m="$med" '$1 == n { $3 = m } { print }' "$dir/stages.tsv" >"$dir/stages.tmp" &&
      mv "$dir/stages.tmp" "$dir/stages.tsv"
  fi
  rm -f "$dir/$name.rep.err"
  return "$rc"
}

# internal_ms DIR NAME [rep]: the stage's own time (t_MCG: trace + build; t_ILP: solve_ms).
internal_ms() {
  local f="$1/$2.err"
  [[ ${3:-} == rep ]] && f="$1/$2.rep.err"
  case $2 in
    trace) awk '/time trace/ { gsub(",", ""); print $4 + $7 }' "$f" ;;
    quantize) awk '$2 == "stats:" && $3 == "solve_ms" { print $4 }' "$f" ;;
  esac
}

# edge_length MESH PERCENT: PERCENT of the bounding-box diagonal, in parametric
# units (scaled by sqrt(UV area / surface area)).
edge_length() { python3 "$REPO/scripts/bench_report.py" edge-length "$1" "$2"; }

# pipeline DIR MESH ALPHA [QGP_PERCENT]: trace, quantize (solve --mesh), embed
# (layout and quad mesh in one run; where only the quad mesh fails, tmq-embed --keep-layout
# writes the layout alone, exit 8, and the run is exit 7 as a failed check), metrics.
# With QGP_PERCENT: trace at ALPHA, tmq-quantize --objective qgp.
pipeline() {
  local dir=$1 mesh=$2 a=$3 qgp=${4:-}
  mkdir -p "$dir"
  : >"$dir/stages.tsv"
  ln -sf "$mesh" "$dir/model.obj"
  local qopt=() eopt=()
  if [[ -n $qgp ]]; then
    local L
    L=$(edge_length "$mesh" "$qgp") || { printf 'edge-length\t1\t0\t0\tcannot compute the bounding box\n' >>"$dir/stages.tsv"; return 1; }
    echo "$L" >"$dir/edge_length"
    qopt=(--objective qgp --edge-length "$L" --time-limit "$QGP_LIMIT")
    eopt=(--alpha 45)
  fi
  repeat "$dir" trace tmq-trace --alpha "$a" --stats model.obj -o model.tmesh || return
  repeat "$dir" quantize tmq-quantize solve --stats --mesh model.obj "${qopt[@]}" model.tmesh -o quantized.tmesh
  local q=$?
  ((q == 0 || q == 8 || q == 9)) || return $q
  stage "$dir" embed tmq-embed --stats --keep-layout "${eopt[@]}" quantized.tmesh model.obj -o model.layout --quads-obj quads.obj
  local e=$? quads=(quads.obj)
  if ((e == 8)); then
    quads=()
    e=7
  elif ((e)); then
    return $e
  fi
  stage "$dir" metrics tmq-metrics layout --json model.layout "${quads[@]}" --model "$(basename "$(dirname "$dir")")" \
    --stats trace.err --stats quantize.err -o metrics.json
  local m=$?
  ((e)) && return $e
  return $m
}

# --- inputs: name, mesh (seamless after param/repair), where from
declare -A SRC KIND
MODELS=()
add_model() { MODELS+=("$1"); SRC[$1]=$2; KIND[$1]=$3; }
seamless="$SHARED_DATA/seamless"
plain="$SHARED_DATA/plain"
# The libcgal-demo meshes (elk, eight, fandisk, lion) ship in libcgal-dev's data
# archive: extracted once into the output folder.
CGAL_DATA=/usr/share/doc/libcgal-dev/data.tar.gz
if [[ -z "${CGAL_MESHES:-}" ]]; then
  CGAL_MESHES="$OUT/cgal/data/meshes"
  if [[ -f $CGAL_DATA && ! -d $CGAL_MESHES ]]; then
    mkdir -p "$OUT/cgal"
    tar -xzf "$CGAL_DATA" -C "$OUT/cgal" data/meshes/elk.off data/meshes/eight.off data/meshes/fandisk.off \
      data/meshes/lion.off 2>/dev/null || true
  fi
fi
cgal_mesh() {
  local f
  for f in "$CGAL_MESHES/$1.off"; do
    [[ -f $f ]] && { echo "$f"; return 0; }
  done
  return 1
}
if ((QUICK)); then
  add_model spherer "$seamless/spherer-param.obj" seamless
  add_model rocker-arm2500 "$plain/rocker-arm2500.obj" plain
  add_model elk "$(cgal_mesh elk)" plain
  add_model cones5 "cones --n 5" gen
else
  add_model horse-rot "$seamless/horsers-param-rot-seamless_2018.obj" seamless
  add_model horse-rot-2025 "$seamless/horsers-param-rot-seamless_2025.obj" seamless
  add_model horse-full "$seamless/horsers-param-full-seamless_2018.obj" seamless
  add_model spherer "$seamless/spherer-param.obj" seamless
  add_model lilium "$seamless/lilium-param.obj" repair
  add_model duck "$seamless/duck_miq_4_param.obj" repair
  add_model rocker-arm "$plain/rocker-arm.obj" plain
  add_model block "$plain/block.off" plain
  add_model fertility "$plain/fertility.obj" plain
  add_model bunny "$plain/bunny.off" plain
  for m in elk eight fandisk lion; do add_model "$m" "$(cgal_mesh $m)" plain; done
  add_model cones5 "cones --n 5" gen
  add_model cones21 "cones --n 21" gen
  add_model cones44 "cones --n 44" gen
fi
# alphas of Table 1: the paper's where it has the model, else 15 (45 for the
# generated BRAIN-scale models, as the paper's BRAIN)
declare -A T1_ALPHAS=([rocker-arm]="15" [rocker-arm2500]="15" [block]="35" [duck]="5 35" [fertility]="20"
                      [bunny]="20" [cones5]="45" [cones21]="45" [cones44]="45")

# prepare MODEL: the seamless mesh in inputs/MODEL.obj (tmq-param for plain
# meshes, tmq-repair for folded or unaligned ones, tmq-gen); its stages in inputs/MODEL/.
prepare() {
  local m=$1 src=${SRC[$1]} kind=${KIND[$1]} d="$OUT/inputs/$1"
  mkdir -p "$d"
  : >"$d/stages.tsv"
  case $kind in
    seamless) [[ -f $src ]] || return 3; ln -sf "$src" "$OUT/inputs/$m.obj" ;;
    repair) [[ -f $src ]] || return 3
      stage "$d" repair tmq-repair "$src" -o "$OUT/inputs/$m.obj" || return ;;
    plain) [[ -n $src && -f $src ]] || return 3
      stage "$d" param tmq-param --stats "$src" -o "$OUT/inputs/$m.obj" || return ;;
    gen) # shellcheck disable=SC2086
      stage "$d" gen tmq-gen $src --widths random -v -o "$OUT/inputs/$m.obj" || return ;;
  esac
}

echo "bench: tools from $TMQ_BIN, $(nproc) CPU(s), load $(cut -d' ' -f1-3 /proc/loadavg), $RUNS runs where cheap," \
  "quick=$QUICK, output in $OUT"
date -u '+%Y-%m-%d %H:%M UTC' >"$OUT/date.txt"
READY=()
for m in "${MODELS[@]}"; do
  if prepare "$m"; then
    READY+=("$m")
    echo "bench: input $m ready ($(grep -c '^f ' "$OUT/inputs/$m.obj") faces, $(elapsed) s)"
  else
    rc=$?
    if ((rc == 3)) && [[ ${KIND[$m]} != gen ]]; then
      note "input $m: not found (${SRC[$m]:-no file in $CGAL_MESHES, from the libcgal-dev data archive}): skipped"
    else
      note "input $m: ${KIND[$m]} failed (exit $rc): $(cut -f5 "$OUT/inputs/$m/stages.tsv" | tail -1)"
      printf '%s\t%s\t%s\n' "$m" "$rc" "$(cut -f5 "$OUT/inputs/$m/stages.tsv" | tail -1)" >>"$OUT/inputs/failed.tsv"
    fi
  fi
done
has() { local x; for x in "${READY[@]}"; do [[ $x == "$1" ]] && return 0; done; return 1; }

# run MODEL METHOD PARAM: one pipeline run (cached: Table 1 and 2 share runs);
# appends "model method param dir rc" to runs.tsv once.
run() {
  local m=$1 method=$2 p=$3 dir="$OUT/runs/$1/$2-$3" rc
  if [[ -f $dir/rc ]]; then return "$(cat "$dir/rc")"; fi
  if [[ $method == qgp ]]; then pipeline "$dir" "$OUT/inputs/$m.obj" 45 "$p"; else pipeline "$dir" "$OUT/inputs/$m.obj" "$p"; fi
  rc=$?
  echo "$rc" >"$dir/rc"
  printf '%s\t%s\t%s\t%s\t%s\n' "$m" "$method" "$p" "runs/$m/$method-$p" "$rc" >>"$OUT/runs.tsv"
  printf 'bench: %-16s %-5s %-4s exit %-2s (%s s)\n' "$m" "$method" "$p" "$rc" "$(elapsed)"
  return "$rc"
}
printf 'model\tmethod\tparam\tdir\trc\n' >"$OUT/runs.tsv"

# --- Table 2 first (its sweeps are Table 1's runs of fertility, bunny, elk)
T2_MODELS=() T2_ALPHAS="5 10 15 20 25 30 35 40 45" T2_L="1 5 20"
if ((QUICK)); then T2_MODELS=(elk); T2_ALPHAS="15 45"; T2_L="5 20"; else T2_MODELS=(fertility bunny elk); fi
if [[ " $SECTIONS " == *" table2 "* ]]; then
  for m in "${T2_MODELS[@]}"; do
    has "$m" || { note "table 2: $m is not available: skipped"; continue; }
    for a in $T2_ALPHAS; do run "$m" tmq "$a"; done
    for l in $T2_L; do run "$m" qgp "$l"; done
  done
fi

# --- Table 1
if [[ " $SECTIONS " == *" table1 "* ]]; then
  for m in "${READY[@]}"; do
    for a in ${T1_ALPHAS[$m]:-15}; do
      run "$m" tmq "$a"
      printf '%s\t%s\n' "$m" "$a" >>"$OUT/table1.list"
    done
  done
fi

# --- solvers side by side (the same LP: CBC library, lp_solve library, the CBC
# and GLPK programs on its MPS)
if [[ " $SECTIONS " == *" solvers "* ]]; then
  extra=()
  for m in bunny fertility elk rocker-arm2500; do
    [[ -f $OUT/runs/$m/tmq-20/model.tmesh ]] && extra+=("$m-a20=$OUT/runs/$m/tmq-20/model.tmesh")
    [[ -f $OUT/runs/$m/tmq-15/model.tmesh ]] && extra+=("$m-a15=$OUT/runs/$m/tmq-15/model.tmesh")
  done
  if ((QUICK)); then models="5"; limit=5; else models="5 21 44"; limit=20; fi
  BENCH_OUT="$OUT/solvers" BENCH_RUNS=3 BENCH_MODELS="$models" BENCH_ALPHAS="45" BENCH_LP_SOLVE_LIMIT=$limit \
    BENCH_SOLVERS="cbc lp_solve cbc-program glpsol" BENCH_EXTRA_TMESH="${extra[*]}" TMQ_BIN="$TMQ_BIN" \
    bash "$REPO/scripts/bench_scale.sh" >"$OUT/solvers.txt" 2>&1
  echo "bench: solvers side by side: exit $? ($(elapsed) s)"
  cp "$OUT/solvers/scale.tsv" "$OUT/solvers.tsv" 2>/dev/null
fi

# --- scaling: every stage against #faces (cones --n 3 --sub S: 12 cones) and
# #cones (cones --n N --sub S at about 95k faces); trace at alpha 45, quantize
# without --mesh (the separation rounds with the embedding are Table 1's)
if [[ " $SECTIONS " == *" scaling "* ]]; then
  if ((QUICK)); then POINTS="3x2 3x4 2x1 5x1"; else POINTS="3x2 3x4 3x8 3x16 3x37 2x22 5x9 11x4 22x2 44x1"; fi
  printf 'series\tn\tsub\tfaces\tcones\tstage\trc\twall_s\tpeak_mb\tinside_ms\n' >"$OUT/scaling.tsv"
  for pt in $POINTS; do
    n=${pt%x*} s=${pt#*x} d="$OUT/scaling/n$n-s$s"
    mkdir -p "$d"
    : >"$d/stages.tsv"
    stage "$d" gen tmq-gen cones --n "$n" --sub "$s" --widths random -v -o model.obj
    faces=$(grep -c '^f ' "$d/model.obj")
    cones=$(sed -n 's/^tmq-gen: cones by valence: //p' "$d/gen.err" | tr ' :' '\n ' | awk '{ c += $2 } END { print c }')
    repeat "$d" trace tmq-trace --alpha 45 --stats model.obj -o model.tmesh &&
      repeat "$d" quantize tmq-quantize solve --stats --max-rounds 0 model.tmesh -o quantized.tmesh &&
      stage "$d" embed tmq-embed --stats quantized.tmesh model.obj -o model.layout --quads-obj quads.obj
    series=faces
    [[ $n == 3 ]] || series=cones
    while IFS=$'\t' read -r st rc w p _; do
      inside=
      [[ -f $d/$st.inside ]] && inside=$(cat "$d/$st.inside")
      [[ -z $inside && $rc == 0 ]] && inside=$(internal_ms "$d" "$st")
      printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$series" "$n" "$s" "$faces" "$cones" "$st" "$rc" "$w" "$p" \
        "$inside" >>"$OUT/scaling.tsv"
    done <"$d/stages.tsv"
    echo "bench: scaling cones --n $n --sub $s ($faces faces, $cones cones) ($(elapsed) s)"
  done
fi

python3 "$REPO/scripts/bench_report.py" tables "$OUT" "$REPO/scripts/bench_paper.tsv"
rc=$?
echo "bench: done in $(elapsed) s; tables in $OUT (table1.md, table2.md, solvers.txt, scaling.md)"
exit "$rc"
