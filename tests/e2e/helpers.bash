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
#   require_tool NAME...        skip unless $TMQ_BIN/NAME exists, for each NAME
#   require_pipe_tools [NAME...] require_tool for the README pipe's tmq-trace, tmq-quantize,
#                               tmq-embed, tmq-metrics and each NAME
#   require_shared_data [PATH]  skip unless $SHARED_DATA (or $SHARED_DATA/PATH) exists
#   require_check_seamless      skip unless python3 and the checker are there
#   json_value FILE EXPR        print the python expression EXPR evaluated with d =
#                               the parsed JSON of FILE (e.g. 'd[0]["seamless"]')
#   stat_value TOOL KEY         print VALUE of the --stats line "tmq-TOOL: stats: KEY VALUE"
#                               in $stderr (nothing when there is none)
#   quantize_by_length          filter a T-mesh (stdin to stdout): each arc's q set to its
#                               length, a quantization with no ILP
#   readme_pipe MESH ALPHA PREFIX [OPTIONS...]
#                               the README pipe on MESH: tmq-trace --alpha ALPHA | tmq-quantize
#                               solve - --mesh MESH | tmq-embed - MESH --prefix PREFIX OPTIONS,
#                               exit 0 (of the pipe's last stage); $stderr: every stage's
#   trace_solve MESH ALPHA OUT [OPTIONS...]
#                               tmq-trace --alpha ALPHA MESH -o OUT.tmesh, then tmq-quantize
#                               solve OUT.tmesh --mesh MESH --stats OPTIONS -o OUT.q.tmesh, each
#                               exit 0 (OUT a path, e.g. $tmpdir/r); $stderr: tmq-quantize's
#   trace_solve_no_rows MESH ALPHA OUT [OPTIONS...]
#                               trace_solve, and fail unless solve --mesh added no separation
#                               row for the embedding (separation_rows_embedding 0): tmq-embed
#                               took the ILP's first solution
#   layout_passes PREFIX [OPTIONS...]
#                               tmq-metrics layout PREFIX.layout PREFIX-quads.obj OPTIONS, exit 0,
#                               and its line "verdict  all checks pass" ($output: the report)
#   embeds_same_again QTMESH MESH PREFIX [OPTIONS...]
#                               tmq-embed QTMESH MESH --prefix $tmpdir/again OPTIONS, exit 0, and
#                               fail unless its .layout, -quads.obj and -curves.obj have the
#                               bytes of PREFIX's (same input, same bytes)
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
  local t
  for t in "$@"; do
    [[ -x "$TMQ_BIN/$t" ]] || skip "$t not built (no $TMQ_BIN/$t)"
  done
}

require_pipe_tools() {
  require_tool tmq-trace tmq-quantize tmq-embed tmq-metrics "$@"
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

stat_value() {
  sed -n "s/^tmq-$1: stats: $2 //p" <<<"$stderr"
}

quantize_by_length() {
  awk '$1 == "arcs" {n = $2; print; next} n > 0 && $1 !~ /^#/ {$7 = $5; n--} {print}'
}

readme_pipe() {
  # (the paths as arguments of bash -c, not spliced into its script)
  run_tool 0 bash -c 'm=$1 a=$2 p=$3; shift 3
tmq-trace --alpha "$a" "$m" | tmq-quantize solve - --mesh "$m" | tmq-embed - "$m" --prefix "$p" "$@"' readme_pipe "$@"
}

trace_solve() {
  local mesh=$1 alpha=$2 out=$3
  shift 3
  run_tool 0 tmq-trace --alpha "$alpha" "$mesh" -o "$out.tmesh"
  run_tool 0 tmq-quantize solve "$out.tmesh" --mesh "$mesh" --stats "$@" -o "$out.q.tmesh"
}

trace_solve_no_rows() {
  trace_solve "$@"
  local rows
  rows=$(stat_value quantize separation_rows_embedding)
  [[ "$rows" == 0 ]] || fail "$1 at alpha $2: separation_rows_embedding '$rows': $stderr"
}

layout_passes() {
  local prefix=$1
  shift
  run_tool 0 tmq-metrics layout "$prefix.layout" "$prefix-quads.obj" "$@"
  assert_line --regexp '^verdict +all checks pass$'
}

embeds_same_again() {
  local q=$1 mesh=$2 prefix=$3 x
  shift 3
  run_tool 0 tmq-embed "$q" "$mesh" --prefix "$tmpdir/again" "$@"
  for x in .layout -quads.obj -curves.obj; do
    cmp -s "$prefix$x" "$tmpdir/again$x" || fail "$(basename "$prefix")$x differs on a second run"
  done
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
