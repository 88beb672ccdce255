# Step runner shared by scripts/demo.sh and scripts/bench.sh (source it).
#
# A step is one string with four fields separated by " | ":
#   NAME | NEEDS-COMMAND | INPUT FILES | SHELL COMMAND
# NEEDS-COMMAND  a tool, optionally with a subcommand ("tmq-metrics input"). The
#                step is reported "not yet available" (not a failure) when the tool
#                is not built in $TMQ_BIN or its --help does not list the subcommand.
# INPUT FILES    blank-separated files (relative to the work directory) that earlier
#                steps produce; if one is missing the step is skipped (the step that
#                should have made it failed or is not available yet).
# SHELL COMMAND  run by bash in the work directory, $TMQ_BIN first on PATH, stdout and
#                stderr into logs/NN-NAME.log. A non-zero exit is a failure: the log's
#                tail is printed and the script will exit non-zero.
#
# run_steps WORKDIR STEP...   runs the steps in order, prints one line per step, and
#                             returns 0 iff no step that could run failed. It sets
#                             STEPS_OK, STEPS_FAILED, STEPS_UNAVAILABLE, STEPS_SKIPPED.

: "${TMQ_BIN:?set TMQ_BIN before sourcing steps.bash}"

# The subcommands a tool's --help lists (CLI11 "Subcommands:" section).
# The help is read whole first: awk's early exit would otherwise kill the tool with
# SIGPIPE, which fails the pipeline under pipefail at random.
tool_subcommands() {
  local help
  help=$("$TMQ_BIN/$1" --help 2>/dev/null </dev/null) || true
  awk 'toupper($0) ~ /^SUBCOMMANDS:/ {s = 1; next} s && (!NF || /^[^ ]/) {exit}
         s && /^  [^ ]/ {print $1}' <<<"$help"
}

have_command() {
  local tool=$1 sub=${2:-}
  [[ -x "$TMQ_BIN/$tool" ]] || return 1
  [[ -z "$sub" ]] && return 0
  local subs
  subs=$(tool_subcommands "$tool")
  grep -qx -- "$sub" <<<"$subs"
}

trim() { local s=$1; s=${s#"${s%%[![:space:]]*}"}; echo "${s%"${s##*[![:space:]]}"}"; }

run_steps() {
  local workdir=$1
  shift
  STEPS_OK=0 STEPS_FAILED=0 STEPS_UNAVAILABLE=0 STEPS_SKIPPED=0
  mkdir -p "$workdir/logs"
  local i=0 step name needs inputs cmd f missing log start end rc
  for step in "$@"; do
    i=$((i + 1))
    IFS='|' read -r name needs inputs cmd <<<"$step"
    name=$(trim "$name") needs=$(trim "$needs") inputs=$(trim "$inputs") cmd=$(trim "$cmd")
    # shellcheck disable=SC2086
    if ! have_command $needs; then
      printf '  %-22s not yet available: %s is not built\n' "$name" "$needs"
      STEPS_UNAVAILABLE=$((STEPS_UNAVAILABLE + 1))
      continue
    fi
    missing=
    for f in $inputs; do [[ -e "$workdir/$f" ]] || missing+=" $f"; done
    if [[ -n "$missing" ]]; then
      printf '  %-22s skipped: needs%s (from an earlier step)\n' "$name" "$missing"
      STEPS_SKIPPED=$((STEPS_SKIPPED + 1))
      continue
    fi
    log="$workdir/logs/$(printf '%02d' "$i")-${name// /-}.log"
    start=$EPOCHREALTIME
    (cd "$workdir" && PATH="$TMQ_BIN:$PATH" bash -c "set -euo pipefail; $cmd") >"$log" 2>&1
    rc=$?
    end=$EPOCHREALTIME
    if ((rc == 0)); then
      printf '  %-22s ok (%s s)\n' "$name" "$(awk -v s="$start" -v e="$end" 'BEGIN {printf "%.2f", e - s}')"
      STEPS_OK=$((STEPS_OK + 1))
    else
      printf '  %-22s FAILED (exit %d): %s\n' "$name" "$rc" "$cmd"
      printf '  %-22s log %s, last lines:\n' "" "$log"
      tail -n 15 "$log" | sed 's/^/      | /'
      STEPS_FAILED=$((STEPS_FAILED + 1))
    fi
  done
  echo "  -- $STEPS_OK ok, $STEPS_FAILED failed, $STEPS_UNAVAILABLE not yet available, $STEPS_SKIPPED skipped"
  ((STEPS_FAILED == 0))
}
