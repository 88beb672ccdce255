#!/usr/bin/env bash
# Runs every libFuzzer target built by `make fuzz` for FUZZ_SECONDS (default 60)
# each, seeded from the test fixtures, and prints per target the executions per
# second, the coverage and whether anything was found. Findings (crash-*, leak-*,
# timeout-*, oom-* inputs) are kept in out/fuzz/<target>/ : turn each into a
# fixture under tests/fixtures/ with a test. Exit 1 when any target found one.
# Usage: scripts/fuzz.sh FUZZ_BIN_DIR
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${1:?usage: fuzz.sh FUZZ_BIN_DIR}
SECONDS_EACH=${FUZZ_SECONDS:-60}
OUT=out/fuzz
FIX=tests/fixtures

seeds() {  # the fixture files a target starts from
  case "$1" in
    fuzz_seamless_obj) ls $FIX/mesh/*.obj $FIX/layout/*.obj $FIX/robust/*.obj ;;
    fuzz_plain_mesh)   # the first byte picks the reader: 0 OBJ, 1 OFF, 2 PLY
      for f in $FIX/mesh/ok-disk.obj $FIX/mesh/quad.obj; do echo "0:$f"; done
      for f in $FIX/robust/*.off; do echo "1:$f"; done
      for f in $FIX/robust/*.ply; do echo "2:$f"; done ;;
    fuzz_tmesh)        ls $FIX/tmesh/*.tmesh $FIX/robust/*.tmesh ;;
    fuzz_layout)       ls $FIX/layout/*.layout ;;
    fuzz_solution)     ls $FIX/solution/* ;;
    fuzz_png)          ls $FIX/robust/*.png ;;
  esac
}

rc=0
printf '%-20s %10s %8s %8s %s\n' target "exec/s" cov ft result
for exe in "$BIN"/fuzz_*; do
  [[ -x "$exe" && "$exe" != *.* ]] || continue  # the targets, not their .d files
  t=$(basename "$exe")
  work="$OUT/$t"
  rm -rf "$work"
  mkdir -p "$work/corpus"
  i=0
  while read -r s; do
    i=$((i + 1))
    if [[ "$s" == ?:* ]]; then
      { printf "\\x0${s%%:*}"; cat "${s#*:}"; } >"$work/corpus/seed-$i"
    else
      cp "$s" "$work/corpus/seed-$i"
    fi
  done < <(seeds "$t")
  set +e
  "$exe" "$work/corpus" -max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -print_final_stats=1 -artifact_prefix="$work/" >"$work/log" 2>&1
  status=$?
  set -e
  execs=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$work/log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$work/log" | tail -1 | cut -d' ' -f2)
  ft=$(grep -o 'ft: [0-9]*' "$work/log" | tail -1 | cut -d' ' -f2)
  findings=$(find "$work" -maxdepth 1 -name 'crash-*' -o -maxdepth 1 -name 'leak-*' -o -maxdepth 1 -name 'timeout-*' \
    -o -maxdepth 1 -name 'oom-*' | wc -l)
  if ((status != 0 || findings > 0)); then
    result="FOUND $findings (exit $status, see $work/log)"
    rc=1
  else
    result="clean"
  fi
  printf '%-20s %10s %8s %8s %s\n' "$t" "${execs:-?}" "${cov:-?}" "${ft:-?}" "$result"
done
exit $rc
