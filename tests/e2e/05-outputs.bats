#!/usr/bin/env bats
# The output writer of every tool (formats/output.h, FORMATS.md "Conventions"):
#  * devices, FIFOs and /dev/stdout are written through, never replaced
#    (run as root, a rename onto /dev/null would replace the system's /dev/null);
#  * a symbolic link is followed, its target replaced, the link kept;
#  * a read-only file, a directory and an empty path are refused (exit 3),
#    the file unchanged;
#  * several outputs of one run: all or none;
#  * no temporary file is left behind.

load helpers

setup() {
  require_tool tmq-gen
}

@test "outputs: -o /dev/null writes through; /dev/null stays a character device" {
  [[ -c /dev/null ]] || skip "/dev/null is not a character device before the test"
  run_tool 0 tmq-gen cube -o /dev/null
  [[ -c /dev/null ]] || fail "/dev/null was replaced by $(stat -c %F /dev/null)"
  [[ -z "$(ls -A /dev | grep '^null\.tmp')" ]] || fail "a temporary file was left in /dev"
}

@test "outputs: a FIFO is written through and stays a FIFO" {
  tmq-gen cube -o "$tmpdir/want.obj"
  mkfifo "$tmpdir/pipe"
  cat "$tmpdir/pipe" >"$tmpdir/got.obj" &
  local reader=$!
  run_tool 0 tmq-gen cube -o "$tmpdir/pipe"
  wait "$reader"
  [[ -p "$tmpdir/pipe" ]] || fail "the FIFO was replaced"
  cmp "$tmpdir/want.obj" "$tmpdir/got.obj"
}

@test "outputs: /dev/stdout and - keep the shell's redirection (>> appends)" {
  tmq-gen cube -o "$tmpdir/want.obj"
  echo "first line" >"$tmpdir/log"
  tmq-gen cube -o /dev/stdout >>"$tmpdir/log"
  tmq-gen cube -o - >>"$tmpdir/log"
  [[ "$(head -n 1 "$tmpdir/log")" == "first line" ]]
  cmp <(cat "$tmpdir/want.obj" "$tmpdir/want.obj") <(tail -n +2 "$tmpdir/log")
}

@test "outputs: a symbolic link is followed; the link stays, its target gets the bytes" {
  mkdir "$tmpdir/real"
  echo old >"$tmpdir/real/cube.obj"
  ln -s real/cube.obj "$tmpdir/link.obj"
  run_tool 0 tmq-gen cube -o "$tmpdir/link.obj"
  [[ -L "$tmpdir/link.obj" ]] || fail "the link was replaced by a file"
  tmq-gen cube -o "$tmpdir/want.obj"
  cmp "$tmpdir/want.obj" "$tmpdir/real/cube.obj"
}

@test "outputs: a read-only file is refused with exit 3 and left as it was" {
  mkdir "$tmpdir/w"
  echo keep >"$tmpdir/w/ro.obj"
  chmod 444 "$tmpdir/w/ro.obj"
  run_tool 3 tmq-gen cube -o "$tmpdir/w/ro.obj"
  [[ "$stderr" == "tmq-gen: error: $tmpdir/w/ro.obj: the file is read-only"* ]] || fail "message: $stderr"
  [[ "$(cat "$tmpdir/w/ro.obj")" == keep ]]
  [[ "$(ls -A "$tmpdir/w")" == ro.obj ]] || fail "left behind: $(ls -A "$tmpdir/w")"
}

@test "outputs: a directory and an empty path are refused with exit 3, naming them" {
  run_tool 3 tmq-gen cube -o "$tmpdir"
  [[ "$stderr" == "tmq-gen: error: $tmpdir: is a directory"* ]] || fail "message: $stderr"
  run_tool 3 tmq-gen cube -o ''
  [[ "$stderr" == "tmq-gen: error: '': the output path is empty"* ]] || fail "message: $stderr"
  run_tool 3 tmq-gen cube -o "$tmpdir/no/such/folder/cube.obj"
  [[ "$stderr" == "tmq-gen: error: $tmpdir/no/such/folder/cube.obj: cannot create"* ]] || fail "message: $stderr"
}

@test "outputs: tmq-embed writes its layout, quads and curves all or none" {
  require_tool tmq-trace
  require_tool tmq-quantize
  require_tool tmq-embed
  tmq-gen icosa -o "$tmpdir/icosa.obj"
  tmq-trace --alpha 15 "$tmpdir/icosa.obj" | tmq-quantize solve - -o "$tmpdir/q.tmesh"
  echo old >"$tmpdir/out.layout"
  # the quads go to a folder that does not exist: nothing is replaced
  run_tool 3 tmq-embed "$tmpdir/q.tmesh" "$tmpdir/icosa.obj" -o "$tmpdir/out.layout" \
    --curves-obj "$tmpdir/curves.obj" --quads-obj "$tmpdir/missing/quads.obj"
  [[ "$(cat "$tmpdir/out.layout")" == old ]] || fail "the layout was replaced although the run failed"
  [[ ! -e "$tmpdir/curves.obj" ]] || fail "the curves were written although the run failed"
  run_tool 0 tmq-embed "$tmpdir/q.tmesh" "$tmpdir/icosa.obj" -o "$tmpdir/out.layout" \
    --curves-obj "$tmpdir/curves.obj" --quads-obj "$tmpdir/quads.obj"
  grep -q '^layout 1$' "$tmpdir/out.layout"
  [[ -s "$tmpdir/curves.obj" && -s "$tmpdir/quads.obj" ]]
  [[ -z "$(ls -A "$tmpdir" | grep '\.tmp\.')" ]] || fail "temporary files left: $(ls -A "$tmpdir")"
}

@test "outputs: tmq-quantize emit -o X --mps Y writes both or none" {
  require_tool tmq-quantize
  echo old >"$tmpdir/m.lp"
  run_tool 3 tmq-quantize emit "$REPO/tests/fixtures/tmesh/two-cones.tmesh" -o "$tmpdir/m.lp" --mps "$tmpdir/missing/m.mps"
  [[ "$(cat "$tmpdir/m.lp")" == old ]] || fail "the LP was replaced although the MPS could not be written"
  run_tool 0 tmq-quantize emit "$REPO/tests/fixtures/tmesh/two-cones.tmesh" -o "$tmpdir/m.lp" --mps "$tmpdir/m.mps"
  grep -q '^min:' "$tmpdir/m.lp"
  [[ -s "$tmpdir/m.mps" ]]
}
