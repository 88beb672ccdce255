#!/usr/bin/env bats
# Walks every tool found in $TMQ_BIN (tmq-*), so a new tool is covered as soon
# as it is built, and every subcommand its --help lists (CLI11 "SUBCOMMANDS:").
# Conventions checked (see formats/FORMATS.md, "Exit codes"):
#   --help      exit 0, prints "Usage"
#   --version   exit 0, prints the tmq version
#   an unknown option             exit 2 with "tmq-<tool>: error: ..." on stderr
#   no arguments at all           exit 2 with a message (every tool needs its
#                                 input named; "-" is how to ask for stdin)

load helpers

# The tools, one path per line; fails the test when there is none.
tools() {
  local found=0 t
  for t in "$TMQ_BIN"/tmq-*; do
    [[ -x "$t" && -f "$t" ]] || continue
    echo "$t"
    found=1
  done
  ((found)) || { echo "no tmq-* tools in $TMQ_BIN (run make first)" >&2; return 1; }
}

# Subcommand names listed in the tool's --help, one per line.
subcommands() {
  # The first "Subcommands:" section only (a footer may repeat the word); names
  # are on lines indented by exactly two blanks; the section ends at a blank line.
  "$1" --help </dev/null | awk 'toupper($0) ~ /^SUBCOMMANDS:/ {s = 1; next}
                               s && (!NF || /^[^ ]/) {exit}
                               s && /^  [^ ]/ {print $1}'
}

# Every tool and every "tool subcommand", one per line (words separated by blanks).
commands() {
  local t s
  for t in $(tools); do
    echo "$t"
    for s in $(subcommands "$t"); do echo "$t $s"; done
  done
}

@test "there is at least one tool, and tmq-gen is one of them" {
  run tools
  assert_success
  assert_output --partial "/tmq-gen"
}

@test "every tool and subcommand: --help exits 0 and prints Usage" {
  local c
  while read -r -a c; do
    run_tool 0 "${c[@]}" --help </dev/null
    [[ "$output" == *Usage* ]] || fail "'${c[*]} --help' does not print Usage: $output"
  done < <(commands)
}

@test "every tool: --version exits 0 and prints the tmq version" {
  local t
  for t in $(tools); do
    run_tool 0 "$t" --version
    [[ "$output" == "tmq "* ]] || fail "'$t --version' printed '$output'"
  done
}

@test "every tool and subcommand: an unknown option exits 2 with a message" {
  local c
  while read -r -a c; do
    run_tool 2 timeout 20 "${c[@]}" --no-such-option-xyz </dev/null
    [[ "$stderr" == "$(basename "${c[0]}"): error: "* ]] ||
      fail "'${c[*]} --no-such-option-xyz' exits 2 but its message is not 'tmq-<tool>: error: ...': $stderr"
  done < <(commands)
}

@test "every tool and subcommand: a missing required argument exits 2 with a message" {
  local c
  while read -r -a c; do
    run_tool 2 timeout 20 "${c[@]}" </dev/null
    [[ "$stderr" == "$(basename "${c[0]}"): error: "* ]] ||
      fail "'${c[*]}' without arguments exits 2 but its message is not 'tmq-<tool>: error: ...': $stderr"
  done < <(commands)
}
