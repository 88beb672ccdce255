#!/usr/bin/env bash
# embed_matrix.sh: the README pipe (tmq-trace | tmq-quantize solve --mesh | tmq-embed,
# then tmq-metrics layout with the quads) on every input we have, at several alphas,
# as one table: does every valid quantization embed, with every check passing?
# Run `scripts/embed_matrix.sh --help`.
set -uo pipefail

usage() {
  cat <<'EOF'
embed_matrix.sh: the whole pipeline on many inputs and alphas, one table of results.

Usage: scripts/embed_matrix.sh [options]

Options:
  -o DIR          output folder (default out/matrix)
  --inputs DIR    folder of the inputs (default DIR/inputs of -o): made where missing and
                  reused (tmq-param outputs and integer-grid maps are kept), so that two
                  tables (before and after a change) run on the same inputs
  -j N            runs in parallel (default 2)
  --alphas LIST   comma-separated alphas (default 5,15,25,35,45)
  --set NAME      gen (tmq-gen families only), shared (../shared seamless inputs; a
                  folded one repaired by tmq-repair first),
                  plain (plain meshes through tmq-param), igm (integer-grid maps from
                  tmq-embed's own quads), all (default: all)
  --only REGEX    only inputs whose name matches REGEX
  --time-limit S  per-run limit in seconds for each tool (default 300; a run over it is rc 124)
  --pipeline-bin DIR  take tmq-param, tmq-trace, tmq-quantize and tmq-embed from DIR (an
                  older build, for a table before a change); tmq-gen and tmq-metrics stay
                  those of this build, so both tables are made and checked alike
  -h, --help      this text

Per run (DIR/runs/<input>-a<alpha>/): model.tmesh, quantized.tmesh, P.layout, P-quads.obj,
the tools' --stats and stderr, metrics.json. Results: DIR/results.csv and DIR/results.md,
one row per run: input, alpha, rc (0 = every check of tmq-metrics layout passed), the
failing stage, #P, the quads' own base-complex #P ('-' for an input with feature edges, whose
feature nodes at regular vertices the quads do not show: tmq-metrics layout reports no count
then), d_max, MSJ_avg, separation rounds and
rows, seconds (wall, whole pipe), and the first error line.

Inputs that are missing (../shared/data, the libcgal-demo meshes elk, eight and fandisk
from /usr/share/doc/libcgal-dev/data.tar.gz) are skipped, saying so.
EOF
}

ROOT=$(cd "$(dirname "$0")/.." && pwd)
BIN=${TMQ_BIN:-$ROOT/bin}
SHARED=${TMQ_SHARED:-$ROOT/../shared}
OUT=out/matrix
JOBS=2
ALPHAS=5,15,25,35,45
SET=all
ONLY=.
LIMIT=300
PBIN=
IN=
while [ $# -gt 0 ]; do
  case "$1" in
    -o) OUT=$2; shift 2 ;;
    -j) JOBS=$2; shift 2 ;;
    -j[0-9]*) JOBS=${1#-j}; shift ;;
    --alphas) ALPHAS=$2; shift 2 ;;
    --set) SET=$2; shift 2 ;;
    --only) ONLY=$2; shift 2 ;;
    --time-limit) LIMIT=$2; shift 2 ;;
    --pipeline-bin) PBIN=$2; shift 2 ;;
    --inputs) IN=$2; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "embed_matrix.sh: error: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
case "$SET" in gen|shared|plain|igm|all) ;; *) echo "embed_matrix.sh: error: --set $SET (see --help)" >&2; exit 2 ;; esac
PBIN=${PBIN:-$BIN}
for t in tmq-gen tmq-metrics; do
  [ -x "$BIN/$t" ] || { echo "embed_matrix.sh: error: $BIN/$t missing (run make all)" >&2; exit 3; }
done
for t in tmq-param tmq-trace tmq-quantize tmq-embed; do
  [ -x "$PBIN/$t" ] || { echo "embed_matrix.sh: error: $PBIN/$t missing (run make all)" >&2; exit 3; }
done
IN=${IN:-$OUT/inputs}
mkdir -p "$IN" "$OUT/runs"
want() { [ "$SET" = all ] || [ "$SET" = "$1" ]; }
note() { echo "embed_matrix: $*" >&2; }
# tmq-gen into its last argument (the -o file), unless that input is there already
gen() { [ -s "${!#}" ] || "$BIN/tmq-gen" "$@"; }

# --- Inputs -------------------------------------------------------------------
if want gen; then
  # (torus: no cones and no boundary, refused by tmq-trace by design: a layout needs a node)
  for fam in cube icosa genus2 box disk feature sphere pillow fold slit crease; do
    gen "$fam" -o "$IN/gen-$fam.obj"
    case "$fam" in fold) continue ;; esac
    gen "$fam" --widths random --seed 3 -o "$IN/gen-$fam-rand.obj"
  done
  gen cones --n 2 -o "$IN/gen-cones.obj"
  for fam in cube icosa genus2 sphere; do
    gen "$fam" --zero-strips 3 --seed 2 -o "$IN/gen-$fam-zero3.obj"
  done
  gen icosa --widths random --zero-strips 2 --seed 5 -o "$IN/gen-icosa-rand-zero2.obj"
  # feature curves: a closed one that passes no cone, and half of it (two feature nodes)
  gen belt -o "$IN/gen-belt.obj"
  [ -s "$IN/gen-belt-open.obj" ] || awk -v half="$(( $(grep -c '^l ' "$IN/gen-belt.obj") / 2 ))" '/^l / {if (++k > half) next} {print}' \
    "$IN/gen-belt.obj" > "$IN/gen-belt-open.obj"
fi
if want shared; then
  for f in spherer-param horsers-param-full-seamless_2018 horsers-param-rot-seamless_2018 \
           horsers-param-rot-seamless_2025 lilium-param duck_miq_4_param; do
    src=$SHARED/data/seamless/$f.obj
    [ -f "$src" ] || { note "skipped $f: $src not found"; continue; }
    if ! why=$("$BIN/tmq-metrics" input "$src" 2>&1 >/dev/null); then
      # A folded input goes in repaired (tmq-repair), as a user would run it.
      if [ -s "$IN/shared-$f-repaired.obj" ] ||
         "$BIN/tmq-repair" "$src" -o "$IN/shared-$f-repaired.obj" 2> "$IN/shared-$f-repaired.log"; then
        continue
      fi
      rm -f "$IN/shared-$f-repaired.obj"
      note "skipped $f: tmq-metrics input refuses it ($(printf '%s' "$why" | head -1 | cut -c1-120)...) and tmq-repair: $(tail -1 "$IN/shared-$f-repaired.log" | cut -c1-120)"; continue
    fi
    ln -sf "$(cd "$(dirname "$src")" && pwd)/$f.obj" "$IN/shared-$f.obj"
  done
fi
if want plain; then
  # The libcgal-demo meshes (elk, eight, fandisk) ship in libcgal-dev's data archive.
  CGAL_DATA=/usr/share/doc/libcgal-dev/data.tar.gz
  if [ -f "$CGAL_DATA" ] && [ ! -d "$IN/cgal" ]; then
    mkdir -p "$IN/cgal"
    tar -xzf "$CGAL_DATA" -C "$IN/cgal" data/meshes/elk.off data/meshes/eight.off data/meshes/fandisk.off 2>/dev/null || true
  fi
  find_mesh() {
    for d in "$SHARED/data/plain" "$IN/cgal/data/meshes"; do
      [ -f "$d/$1" ] && { echo "$d/$1"; return; }
    done
  }
  # name  file  extra tmq-param options
  while read -r name file opts; do
    [ -n "$name" ] || continue
    [[ "$name" =~ $ONLY ]] || continue
    src=$(find_mesh "$file")
    [ -n "$src" ] || { note "skipped $name: $file not found"; continue; }
    dst=$IN/plain-$name.obj
    if [ ! -s "$dst" ] || [ "$src" -nt "$dst" ]; then
      # shellcheck disable=SC2086
      "$PBIN/tmq-param" "$src" $opts -o "$dst" 2> "$IN/plain-$name.param.log" \
        || { note "tmq-param failed on $name: $(tail -1 "$IN/plain-$name.param.log")"; rm -f "$dst"; }
    fi
  done <<'EOF'
rocker rocker-arm.obj
block block.off
block-feat block.off --feature-angle 40
bunny bunny.off
fertility fertility.obj
elk elk.off
eight eight.off
fandisk fandisk.off
fandisk-feat fandisk.off --feature-angle 40
EOF
fi
if want igm; then
  # Integer-grid maps from tmq-embed's own quad meshes (every quad a unit square).
  for src in "$SHARED/data/seamless/spherer-param.obj" "$IN/gen-icosa-rand.obj"; do
    [ -f "$src" ] || { note "skipped igm of $src: not found"; continue; }
    base=$(basename "$src" .obj)
    d=$IN/igm-$base
    [ -s "$IN/igm-$base.obj" ] && continue
    mkdir -p "$d"
    if "$PBIN/tmq-trace" --alpha 15 "$src" 2>/dev/null | "$PBIN/tmq-quantize" solve - --mesh "$src" 2>/dev/null |
       "$PBIN/tmq-embed" - "$src" --prefix "$d/q" 2>/dev/null; then
      "$BIN/tmq-gen" --from-quads "$d/q-quads.obj" -o "$IN/igm-$base.obj"
      "$BIN/tmq-gen" --from-quads "$d/q-quads.obj" --zero-strips 3 --seed 4 -o "$IN/igm-$base-zero3.obj"
    else
      note "skipped igm of $base: its own pipeline at alpha 15 fails"
    fi
  done
fi

# --- Runs -----------------------------------------------------------------------
run_one() {  # input.obj alpha
  local in=$1 a=$2 name d t0 rc stage msg
  name=$(basename "$in" .obj)
  d=$OUT/runs/$name-a$a
  rm -rf "$d"; mkdir -p "$d"
  t0=$(date +%s.%N)
  stage=ok; rc=0
  timeout "$LIMIT" "$PBIN/tmq-trace" --alpha "$a" --stats "$in" -o "$d/model.tmesh" 2> "$d/trace.err" || { rc=$?; stage=trace; }
  if [ $rc -eq 0 ]; then
    timeout "$LIMIT" "$PBIN/tmq-quantize" solve "$d/model.tmesh" --mesh "$in" --stats -o "$d/quantized.tmesh" \
      2> "$d/quantize.err" || { rc=$?; stage=quantize; }
  fi
  if [ $rc -eq 0 ]; then
    timeout "$LIMIT" "$PBIN/tmq-embed" "$d/quantized.tmesh" "$in" --prefix "$d/P" --stats 2> "$d/embed.err" \
      || { rc=$?; stage=embed; }
  fi
  local t1; t1=$(date +%s.%N)
  if [ "$stage" = ok ]; then
    "$BIN/tmq-metrics" layout --json "$d/P.layout" "$d/P-quads.obj" --tmesh "$d/quantized.tmesh" --input "$in" \
      -o "$d/metrics.json" 2> "$d/metrics.err"
    rc=$?
    [ $rc -eq 0 ] || stage=checks
  fi
  local err=""
  case "$stage" in
    trace|quantize|embed)
      # one process, no early-exiting pipe (under pipefail a SIGPIPE would pick the fallback line)
      err=$(awk '!/: stats: / && tolower($0) ~ /error|refuse|fail|cannot/ {print; exit}' "$d/$stage.err")
      [[ -n $err ]] || err=$(tail -1 "$d/$stage.err") ;;
    checks) err=$(python3 - "$d/metrics.json" <<'PY' 2>/dev/null || tail -1 "$d/metrics.err"
import json, sys
r = json.load(open(sys.argv[1]))
print("; ".join(c["name"] + ": " + c["detail"] for c in r["checks"] if c["status"].lower() == "fail"))
PY
) ;;
  esac
  err=$(printf '%s' "$err" | tr '\n\t,' '   ' | cut -c1-240)
  local P=- BC=- dmax=- msj=- rounds=- rows=-
  if [ -s "$d/metrics.json" ]; then
    read -r P BC dmax msj < <(python3 - "$d/metrics.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
f = lambda v, s="%s": "-" if v is None else s % v
print(f(r.get("patches")), f(r.get("quad_base_complex_patches")), f(r.get("d_max"), "%.3f"), f(r.get("msj_avg"), "%.3f"))
PY
)
  fi
  if [ -s "$d/quantize.err" ]; then
    rounds=$(sed -n 's/.*stats: separation_rounds //p' "$d/quantize.err" | tail -1); rounds=${rounds:--}
    rows=$(sed -n 's/.*stats: separation_rows //p' "$d/quantize.err" | tail -1); rows=${rows:--}
  fi
  printf '%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%.1f,%s\n' "$name" "$a" "$rc" "$stage" "$P" "$BC" "$dmax" "$msj" \
    "$rounds" "$rows" "$(echo "$t1 - $t0" | bc)" "$err" > "$d/row.csv"
  cat "$d/row.csv"
}
export -f run_one
export OUT BIN PBIN LIMIT

ls "$IN"/*.obj 2>/dev/null | while read -r f; do
  n=$(basename "$f" .obj)
  [[ "$n" =~ $ONLY ]] || continue
  # only the inputs of --set (named by the set they come from: gen-, shared-, plain-, igm-)
  want "${n%%-*}" || continue
  for a in ${ALPHAS//,/ }; do echo "$f $a"; done
done > "$OUT/jobs.txt"
note "$(wc -l < "$OUT/jobs.txt") runs, $JOBS at a time"
xargs -P "$JOBS" -L 1 bash -c 'run_one "$0" "$1"' < "$OUT/jobs.txt" > /dev/null

{
  echo "input,alpha,rc,stage,P,P_quads,d_max,msj_avg,rounds,rows,seconds,message"
  while read -r f a; do cat "$OUT/runs/$(basename "$f" .obj)-a$a/row.csv" 2>/dev/null; done < "$OUT/jobs.txt"
} > "$OUT/results.csv"
python3 - "$OUT/results.csv" > "$OUT/results.md" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
ok = sum(r["rc"] == "0" for r in rows)
print(f"{ok} of {len(rows)} runs pass every check\n")
cols = ["input", "alpha", "rc", "stage", "P", "P_quads", "d_max", "msj_avg", "rounds", "rows", "seconds", "message"]
print("| " + " | ".join(cols) + " |")
print("|" + "---|" * len(cols))
for r in rows:
    print("| " + " | ".join(r[c].replace("|", "/") for c in cols) + " |")
PY
head -1 "$OUT/results.md"
