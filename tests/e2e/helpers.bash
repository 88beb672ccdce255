# Shared by every tests/e2e/*.bats file:   load helpers
#
# Environment (all may be overridden from outside):
#   REPO          the repository root
#   TMQ_BIN       where the tmq-* binaries are (default $REPO/bin); put first on PATH
#   SHARED_DATA   real input data (default $REPO/../shared/data); tests that need it
#                 call require_shared_data, which skips with a message when absent
#   CHECK_SEAMLESS the independent checker (default $REPO/../shared/tools/check_seamless.py)
# Per test: $tmpdir is a fresh empty directory ($BATS_TEST_TMPDIR), removed by bats.
#
# Helpers:
#   run_tool RC CMD [ARGS...]   run with separate stdout ($output) / stderr ($stderr);
#                               if the exit code is not RC, print the command, the
#                               exit code, stdout and stderr, and fail the test
#   require_tool NAME           skip unless $TMQ_BIN/NAME exists
#   require_shared_data [PATH]  skip unless $SHARED_DATA (or $SHARED_DATA/PATH) exists
#   require_check_seamless      skip unless python3 and the checker are there
#   json_value FILE EXPR        print the python expression EXPR evaluated with d =
#                               the parsed JSON of FILE (e.g. 'd[0]["seamless"]')
#   once KEY CMD [ARGS...]      run CMD (a helper of the file, run_tool ...) once per
#                               .bats file for KEY, with $tmpdir its own directory under
#                               $BATS_FILE_TMPDIR; every caller (later, or parallel:
#                               they wait on a lock) then gets a copy of that directory's
#                               files in its own $tmpdir and CMD's $status, $output and
#                               $stderr. A CMD that fails fails its caller and is not kept:
#                               the next caller runs it again. Only for commands whose
#                               files and messages are all a test looks at (they are
#                               deterministic: same input, same bytes); $lines is not
#                               restored.
#
# python3: when python3 on PATH is a version manager's shim (pyenv: ~0.2 s of CPU a
# call), the interpreter it runs is put first on PATH for the run (one symlink in
# $BATS_RUN_TMPDIR/python-bin): the same python, without the shim's cost.

bats_require_minimum_version 1.5.0
bats_load_library bats-support
bats_load_library bats-assert

REPO="${REPO:-$(cd "$BATS_TEST_DIRNAME/../.." && pwd)}"
TMQ_BIN="${TMQ_BIN:-$REPO/bin}"
SHARED_DATA="${SHARED_DATA:-$REPO/../shared/data}"
CHECK_SEAMLESS="${CHECK_SEAMLESS:-$REPO/../shared/tools/check_seamless.py}"
export REPO TMQ_BIN SHARED_DATA CHECK_SEAMLESS
PATH="$TMQ_BIN:$PATH"
tmpdir="${BATS_TEST_TMPDIR:-}"

if [[ -n "${BATS_RUN_TMPDIR:-}" ]]; then
  if [[ ! -e "$BATS_RUN_TMPDIR/python-bin/.resolved" ]] && command -v python3 >/dev/null; then
    # (parallel tests may both get here: each writes the same link, atomically by rename)
    _py=$(python3 -c 'import sys; print(sys.executable)' 2>/dev/null) || _py=
    mkdir -p "$BATS_RUN_TMPDIR/python-bin"
    if [[ -x "$_py" && "$_py" != "$(command -v python3)" ]]; then
      ln -sfn "$_py" "$BATS_RUN_TMPDIR/python-bin/python3.$$"
      mv -f "$BATS_RUN_TMPDIR/python-bin/python3.$$" "$BATS_RUN_TMPDIR/python-bin/python3"
    fi
    touch "$BATS_RUN_TMPDIR/python-bin/.resolved"
    unset _py
  fi
  [[ -e "$BATS_RUN_TMPDIR/python-bin/python3" ]] && PATH="$BATS_RUN_TMPDIR/python-bin:$PATH"
fi

run_tool() {
  local expected=$1
  shift
  run --separate-stderr "$@"
  if [[ "$status" -ne "$expected" ]]; then
    {
      echo "command:   $*"
      echo "exit code: $status (expected $expected)"
      echo "--- stdout (${#output} bytes) ---"
      if ((${#output} > 4000)); then echo "${output:0:4000}"; echo "[... truncated]"; else echo "$output"; fi
      echo "--- stderr ---"
      echo "$stderr"
      echo "---"
    } >&2
    return 1
  fi
}

require_tool() {
  [[ -x "$TMQ_BIN/$1" ]] || skip "$1 not built (no $TMQ_BIN/$1)"
}

require_shared_data() {
  local p="$SHARED_DATA${1:+/$1}"
  [[ -e "$p" ]] || skip "shared data not found at $p"
}

require_check_seamless() {
  command -v python3 >/dev/null || skip "python3 not found (needed by check_seamless.py)"
  [[ -f "$CHECK_SEAMLESS" ]] || skip "checker not found at $CHECK_SEAMLESS"
}

json_value() {
  python3 -c 'import json, sys
d = json.load(open(sys.argv[1]))
v = eval(sys.argv[2])
print(json.dumps(v, sort_keys=True) if isinstance(v, (dict, list, bool)) or v is None else v)' "$1" "$2"
}

once() {
  local key=$1 base="$BATS_FILE_TMPDIR/once" lock
  shift
  [[ "$key" =~ ^[A-Za-z0-9._-]+$ ]] || fail "once: bad key '$key'"
  mkdir -p "$base"
  exec {lock}>"$base/$key.lock"
  if command -v flock >/dev/null; then flock "$lock"; fi
  if [[ ! -e "$base/$key.done" ]]; then
    rm -rf "${base:?}/$key"
    mkdir -p "$base/$key"
    # in this shell, as in the test: CMD's first failure ends the test here, the
    # lock released with it, nothing kept
    once_run "$base/$key" "$@"
    touch "$base/$key.done"
  fi
  exec {lock}>&-
  # shellcheck disable=SC1090
  source "$base/$key.vars"
  cp -a "$base/$key/." "$tmpdir/"
}

once_run() {
  local tmpdir=$1
  shift
  "$@"
  printf 'status=%q output=%q stderr=%q\n' "${status-}" "${output-}" "${stderr-}" >"$tmpdir.vars"
}
