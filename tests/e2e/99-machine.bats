#!/usr/bin/env bats
# Runs last: the whole suite (which writes to /dev/null through -o, as root in
# CI) has left the machine as it found it. `make e2e` runs it alone after the
# other files (bats --jobs over tests/e2e would run it beside them).

@test "machine: /dev/null is still a character device after the suite" {
  [[ -c /dev/null ]] || { echo "/dev/null is now: $(stat -c %F /dev/null)"; false; }
}

@test "machine: no temporary output file was left in the repository" {
  local left
  left=$(cd "$BATS_TEST_DIRNAME/../.." && find . -path ./build -prune -o -path ./build-asan -prune -o -path ./build-fuzz -prune \
    -o -name '*.tmp.*' -print | head -5)
  [[ -z "$left" ]] || { echo "left behind: $left"; false; }
}
