#!/usr/bin/env bats
# tmq-quantize end to end:
#  * the hand-made T-meshes in tests/fixtures/tmesh/: emit (lp_solve -parse_only,
#    same bytes), solve, the hand-edit round trip (emit, edit, lp_solve -S4,
#    apply), MPS through lp_solve and CBC, every solver outcome's exit code;
#  * trace -> quantize on every tmq-gen family and on the shared spherer and
#    horse inputs (skipped until tmq-trace is built / without the data), and
#    the problem size over alpha (paper Section 5.2, Fig. 4).

load helpers

FIX="$REPO/tests/fixtures/tmesh"

setup() {
  require_tool tmq-quantize
}

# The q column of the arcs section of a T-mesh file, one value per line.
arc_q() {
  awk '$1 == "arcs" {n = $2; getline; next} n > 0 && $1 !~ /^#/ {print $7; n--}' "$1"
}

# The value of a --stats line "tmq-quantize: stats: KEY VALUE" in $stderr.
stat_of() { stat_value quantize "$1"; }


# The exit code of a solve of fixture FILE: tjunction.tmesh and two-cones.tmesh
# are drawn by hand with cones whose valence does not match the cells around
# them (a valence-3 cone with 4), so the layout of any quantization of them
# cannot be built; solve writes the T-mesh and says so (exit 8).
solve_rc() {
  case "$(basename "$1")" in
    tjunction.tmesh | two-cones.tmesh) echo 8 ;;
    *) echo 0 ;;
  esac
}

@test "quantize emit: every fixture gives an LP that lp_solve parses, same bytes twice" {
  local f
  for f in "$FIX"/*.tmesh; do
    run_tool 0 tmq-quantize emit "$f" -o "$tmpdir/a.lp"
    run_tool 0 tmq-quantize emit "$f" -o "$tmpdir/b.lp"
    cmp "$tmpdir/a.lp" "$tmpdir/b.lp"
    run lp_solve -S1 -parse_only "$tmpdir/a.lp"
    [[ "$status" -eq 0 ]] || fail "lp_solve -parse_only rejects the LP of $f: $output"
    grep -q '^min: ' "$tmpdir/a.lp"
    grep -q '^int$' "$tmpdir/a.lp"
  done
}

@test "quantize emit: names point back to the T-mesh, --stats counts the rows" {
  run_tool 0 tmq-quantize emit "$FIX/tjunction.tmesh" --stats
  assert_line --regexp '^P1_u: \+q_a1 -q_a5 -q_a6 = 0;$'
  assert_line --regexp '^T4_valid: \+q_a6 >= 1;$'
  assert_line --partial 'q_a0, /* arcs 0 7 15 20 */'
  [[ "$(stat_of variables)" == 7 ]]
  [[ "$(stat_of rows_consistency)" == 1 ]]
  [[ "$(stat_of rows_validity)" == 5 ]]
  [[ "$(stat_of rows_layout)" == 6 ]]
}

@test "quantize emit --alpha: may raise alpha (fewer layout rows, same variables), never lower it" {
  run_tool 0 tmq-quantize emit "$FIX/two-cones.tmesh" --stats -o "$tmpdir/discard.out"
  local vars15 rows15
  vars15=$(stat_of variables) rows15=$(stat_of rows)
  run_tool 0 tmq-quantize emit "$FIX/two-cones.tmesh" --alpha 35 --stats -o "$tmpdir/discard.out"
  [[ "$(stat_of variables)" == "$vars15" ]]
  (($(stat_of rows) < rows15)) || fail "alpha 35 has $(stat_of rows) rows, alpha 15 $rows15"
  run_tool 2 tmq-quantize emit "$FIX/two-cones.tmesh" --alpha 10
  [[ "$stderr" == *"below the alpha the T-mesh was traced with (15)"* ]] || fail "$stderr"
}

@test "quantize solve: every fixture, optimal, q on every arc, stdout is only the T-mesh" {
  local f
  for f in "$FIX"/*.tmesh; do
    run_tool "$(solve_rc "$f")" tmq-quantize solve "$f" --stats
    [[ "${lines[0]}" == "tmesh 1" && "${lines[-1]}" == "end" ]] || fail "stdout is not just a T-mesh for $f"
    [[ "$(stat_of status)" == optimal ]]
    echo "$output" >"$tmpdir/q.tmesh"
    ! arc_q "$tmpdir/q.tmesh" | grep -qv '^[0-9][0-9]*$' || fail "an arc of $f has no q"
    # a quantized T-mesh is valid input again (re-quantized: same result)
    run_tool "$(solve_rc "$f")" tmq-quantize solve "$tmpdir/q.tmesh" -o "$tmpdir/q2.tmesh"
    cmp "$tmpdir/q.tmesh" "$tmpdir/q2.tmesh"
  done
}

@test "quantize baseline: every fixture, every arc >= 1, consistent (Section 5.1)" {
  local f
  for f in "$FIX"/{single-patch,strip-2x1,two-cones,tjunction,cube-like}.tmesh; do
    run_tool 0 tmq-quantize baseline "$f" -o "$tmpdir/b.tmesh" --stats
    ! arc_q "$tmpdir/b.tmesh" | grep -qv '^[1-9][0-9]*$' || fail "an arc of $f has q < 1 in the baseline"
  done
  # the T-junction makes all-ones inconsistent: the baseline widens the wide patch
  run_tool 0 tmq-quantize baseline "$FIX/tjunction.tmesh" -o "$tmpdir/b.tmesh"
  arc_q "$tmpdir/b.tmesh" | grep -qx 2
}

@test "quantize baseline: zero-length arcs are fixed to 0, the rest of the baseline is >= 1 (traced open box)" {
  run_tool 0 tmq-quantize baseline "$FIX/box-spiral.tmesh" -o "$tmpdir/b.tmesh" --stats
  # arcs of parametric length 0 are no variables (q = 0), so nothing else needs forcing
  [[ "$(stat_of baseline_forced_zero)" == 0 ]] || fail "$stderr"
  # the 8 arcs of length 0 (head-on traces) are exactly the arcs with q = 0
  awk '$1 == "arcs" {n = $2; getline; next} n > 0 && $1 !~ /^#/ {print $5, $7; n--}' "$tmpdir/b.tmesh" >"$tmpdir/lq"
  [[ "$(awk '$2 == 0' "$tmpdir/lq" | wc -l)" == 8 ]]
  [[ "$(awk '$2 == 0 && $1 != 0' "$tmpdir/lq" | wc -l)" == 0 ]]
  run_tool 0 tmq-quantize solve "$FIX/box-spiral.tmesh" -o "$tmpdir/q.tmesh"
}

@test "quantize solve: known optima of the fixtures" {
  local f want
  for f in single-patch:3 strip-2x1:4 tjunction:14 two-cones:21 cube-like:12; do
    want=${f#*:}
    run_tool "$(solve_rc "${f%%:*}.tmesh")" tmq-quantize solve "$FIX/${f%%:*}.tmesh" --stats -o "$tmpdir/discard.out"
    [[ "$(stat_of objective)" == "$want" ]] || fail "${f%%:*}: objective $(stat_of objective), expected $want"
  done
  # alpha 35 lets the two cones share an iso-line: one strip less
  run_tool 8 tmq-quantize solve "$FIX/two-cones.tmesh" --alpha 35 --stats -o "$tmpdir/discard.out"
  [[ "$(stat_of objective)" == 17 ]]
}

@test "quantize: hand-edit round trip (emit, change a bound, lp_solve -S4, apply)" {
  run_tool 0 tmq-quantize emit "$FIX/two-cones.tmesh" -o "$tmpdir/m.lp"
  # q_a0 stands for the arcs 0 ... (its comment in the int section); force it to 3
  sed -i 's|^int$|/* hand edit */\nq_a0 >= 3;\n\nint|' "$tmpdir/m.lp"
  lp_solve -S4 "$tmpdir/m.lp" >"$tmpdir/m.sol"
  grep -q '^q_a0  *3$' "$tmpdir/m.sol"
  run_tool 0 tmq-quantize apply "$FIX/two-cones.tmesh" "$tmpdir/m.sol" -o "$tmpdir/q.tmesh" --stats
  [[ "$(stat_of solution_format)" == lp_solve ]]
  local arcs
  arcs=$(sed -n 's|^  q_a0, /\* arcs \(.*\) \*/$|\1|p' "$tmpdir/m.lp")
  [[ -n "$arcs" ]]
  mapfile -t q < <(arc_q "$tmpdir/q.tmesh")
  for a in $arcs; do
    [[ "${q[$a]}" == 3 ]] || fail "arc $a has q ${q[$a]}, expected 3"
  done
  # the same edited LP through solve --lp gives the same T-mesh
  run_tool 0 tmq-quantize solve "$FIX/two-cones.tmesh" --lp "$tmpdir/m.lp" -o "$tmpdir/q2.tmesh"
  cmp "$tmpdir/q.tmesh" "$tmpdir/q2.tmesh"
  # and a plain "name value" list too
  sed -n '/^Actual values of the variables:/,/^$/p' "$tmpdir/m.sol" | sed '1d' >"$tmpdir/plain.sol"
  run_tool 0 tmq-quantize apply "$FIX/two-cones.tmesh" "$tmpdir/plain.sol" -o "$tmpdir/q3.tmesh"
  cmp "$tmpdir/q.tmesh" "$tmpdir/q3.tmesh"
}

@test "quantize: MPS export solves to the same optimum with lp_solve and CBC" {
  run_tool 0 tmq-quantize emit "$FIX/tjunction.tmesh" -o "$tmpdir/m.lp" --mps "$tmpdir/m.mps"
  run lp_solve -S1 -fmps "$tmpdir/m.mps"
  [[ "$output" == *"Value of objective function: 14.0"* ]] || fail "$output"
  command -v cbc >/dev/null || skip "cbc not installed (Debian coinor-cbc)"
  cbc "$tmpdir/m.mps" solve solu "$tmpdir/cbc.sol" >/dev/null
  head -1 "$tmpdir/cbc.sol" | grep -q '^Optimal - objective value 14'
  run_tool 0 tmq-quantize apply "$FIX/tjunction.tmesh" "$tmpdir/cbc.sol" -o "$tmpdir/cbc.tmesh" --stats
  [[ "$(stat_of solution_format)" == cbc ]]
  run_tool 8 tmq-quantize solve "$FIX/tjunction.tmesh" -o "$tmpdir/lps.tmesh"
  cmp "$tmpdir/cbc.tmesh" "$tmpdir/lps.tmesh"
}

@test "quantize solve: CBC library (default), lp_solve and the CBC program give the same T-mesh, nothing on stdout but it" {
  local f s
  for f in "$FIX"/*.tmesh; do
    run_tool "$(solve_rc "$f")" tmq-quantize solve "$f" --stats
    [[ "${lines[0]}" == "tmesh 1" && "${lines[-1]}" == "end" ]] || fail "stdout is not just a T-mesh for $f"
    [[ "$(stat_of solver)" == cbc && "$(stat_of status)" == optimal ]] || fail "$f: $stderr"
    echo "$output" >"$tmpdir/cbc.tmesh"
    for s in lp_solve cbc-program; do
      [[ $s == cbc-program ]] && ! command -v cbc >/dev/null && continue
      run_tool "$(solve_rc "$f")" tmq-quantize solve "$f" --solver $s -o "$tmpdir/$s.tmesh"
      cmp "$tmpdir/cbc.tmesh" "$tmpdir/$s.tmesh" || fail "$f: --solver $s differs from the default"
    done
  done
  run_tool 2 tmq-quantize solve "$FIX/single-patch.tmesh" --solver cbc-program --lp "$FIX/../../../README.md"
  run_tool 2 tmq-quantize solve "$FIX/single-patch.tmesh" --solver glpk
}

@test "quantize solve: the same T-mesh twice gives the same bytes (CBC library, one thread)" {
  run_tool 0 tmq-quantize solve "$FIX/cube-like.tmesh" -o "$tmpdir/a.tmesh"
  run_tool 0 tmq-quantize solve "$FIX/cube-like.tmesh" -o "$tmpdir/b.tmesh"
  cmp "$tmpdir/a.tmesh" "$tmpdir/b.tmesh"
}

@test "quantize solve --lp: parse error of a hand-edited LP -> 4 with the line" {
  run_tool 0 tmq-quantize emit "$FIX/single-patch.tmesh" -o "$tmpdir/m.lp"
  local n
  n=$(grep -n '^T0_end:' "$tmpdir/m.lp" | cut -d: -f1)
  sed -i 's|^T0_end: .*|T0_end: +q_a0 >= ;|' "$tmpdir/m.lp"
  run_tool 4 tmq-quantize solve "$FIX/single-patch.tmesh" --lp "$tmpdir/m.lp" -o "$tmpdir/out.tmesh"
  [[ "$stderr" == "tmq-quantize: error: $tmpdir/m.lp:$n: not a valid lp_solve LP model: syntax error"* ]] || fail "$stderr"
  [[ ! -e "$tmpdir/out.tmesh" ]]
}

@test "quantize solve --lp: infeasible -> 10 naming the edited row; unbounded -> 11" {
  run_tool 0 tmq-quantize emit "$FIX/single-patch.tmesh" -o "$tmpdir/m.lp"
  sed 's|^int$|EDIT_cap: +q_a0 <= 0;\n\nint|' "$tmpdir/m.lp" >"$tmpdir/inf.lp"
  run_tool 10 tmq-quantize solve "$FIX/single-patch.tmesh" --lp "$tmpdir/inf.lp" -o "$tmpdir/out.tmesh"
  [[ "$stderr" == *"infeasible"* && "$stderr" == *"EDIT_cap"* ]] || fail "$stderr"
  [[ ! -e "$tmpdir/out.tmesh" ]]
  sed 's|^min: |max: |' "$tmpdir/m.lp" >"$tmpdir/unb.lp"
  run_tool 11 tmq-quantize solve "$FIX/single-patch.tmesh" --lp "$tmpdir/unb.lp"
  [[ "$stderr" == *"unbounded"* ]] || fail "$stderr"
}

# Appends to the fixture's LP a block lp_solve cannot finish quickly: an
# equality knapsack 2 sum(x) (+ z) = 41 over binaries (z = 1 is found at once;
# proving that no solution with z = 0 exists takes exponential time).
hard_lp() {
  local with_z=$1 obj="" row="" bounds="" decl="" i
  for ((i = 0; i < 40; i++)); do
    obj+=" +1.$((100 + i * 37 % 101)) x$i"
    row+=" +2 x$i"
    bounds+="x$i <= 1;\\n"
    decl+=",x$i"
  done
  if ((with_z)); then obj+=" +1000 z" row+=" +z" bounds+="z <= 1;\\n" decl+=",z"; fi
  sed -e "s|^min: |min:$obj |" -e "s|^int\$|HARD:$row = 41;\\n${bounds}int ${decl#,};\\n\\nint|" \
    "$tmpdir/m.lp" >"$tmpdir/hard.lp"
}

@test "quantize solve --time-limit: incumbent -> 9 with output, none -> 12 without" {
  run_tool 0 tmq-quantize emit "$FIX/single-patch.tmesh" -o "$tmpdir/m.lp"
  hard_lp 1
  run lp_solve -S1 -parse_only "$tmpdir/hard.lp"
  [[ "$status" -eq 0 ]] || fail "test LP does not parse: $output"
  local s
  for s in cbc lp_solve; do
    hard_lp 1
    run_tool 9 tmq-quantize solve "$FIX/single-patch.tmesh" --solver $s --lp "$tmpdir/hard.lp" --time-limit 0.5 \
      -o "$tmpdir/sub.tmesh"
    [[ "$stderr" == *"time limit (0.5 s) reached"*"bound "*", gap "*"%"* ]] || fail "$s: $stderr"
    [[ "$stderr" == *"are no variable of this T-mesh"* ]] || fail "$stderr"
    [[ -s "$tmpdir/sub.tmesh" ]]
    hard_lp 0
    # (CBC may also prove 2 sum(x) = 41 infeasible at once: 10)
    run --separate-stderr tmq-quantize solve "$FIX/single-patch.tmesh" --solver $s --lp "$tmpdir/hard.lp" \
      --time-limit 0.5 -o "$tmpdir/none.tmesh"
    [[ $status -eq 12 && "$stderr" == *"no feasible solution was found within the time limit"* ]] ||
      [[ $s == cbc && $status -eq 10 ]] || fail "$s: exit $status: $stderr"
    [[ ! -e "$tmpdir/none.tmesh" ]]
  done
}

@test "quantize apply: solver outcomes and bad solutions" {
  printf '\nThis problem is infeasible\n' >"$tmpdir/inf.sol"
  run_tool 10 tmq-quantize apply "$FIX/single-patch.tmesh" "$tmpdir/inf.sol"
  printf 'q_a0 1\n' >"$tmpdir/missing.sol"
  run_tool 4 tmq-quantize apply "$FIX/single-patch.tmesh" "$tmpdir/missing.sol" -o "$tmpdir/x.tmesh"
  [[ "$stderr" == *"q_a1 (arcs 1 3) has no value"* ]] || fail "$stderr"
  printf 'q_a0 1\nq_a1 0.5\n' >"$tmpdir/frac.sol"
  run_tool 4 tmq-quantize apply "$FIX/single-patch.tmesh" "$tmpdir/frac.sol"
  [[ "$stderr" == "tmq-quantize: error: $tmpdir/frac.sol:2: variable q_a1"*"non-integral"* ]] || fail "$stderr"
  [[ ! -e "$tmpdir/x.tmesh" ]]
  # all zero: consistent, but the four corners coincide -> written, exit 8
  printf 'q_a0 0\nq_a1 0\n' >"$tmpdir/zero.sol"
  run_tool 8 tmq-quantize apply "$FIX/single-patch.tmesh" "$tmpdir/zero.sol" -o "$tmpdir/zero.tmesh"
  [[ "$stderr" == *"coincide (invalid, with 2 more singular node(s))"* && "$stderr" == *"violates 4 row(s)"* ]] || fail "$stderr"
  [[ -s "$tmpdir/zero.tmesh" ]]
}

@test "quantize: a T-mesh without arcs is written unchanged" {
  printf 'tmesh 1\ninput -\nmesh 0 0\nalpha 15\nnodes 0\ntraces 0\ncrossings 0\narcs 0\npatches 0\nend\n' >"$tmpdir/e.tmesh"
  run_tool 0 tmq-quantize emit "$tmpdir/e.tmesh" -o "$tmpdir/e.lp"
  run lp_solve -S1 -parse_only "$tmpdir/e.lp"
  [[ "$status" -eq 0 ]]
  for sub in solve baseline; do
    run_tool 0 tmq-quantize "$sub" "$tmpdir/e.tmesh" -o "$tmpdir/o.tmesh"
    [[ "$stderr" == *"no arcs: nothing to quantize"* ]] || fail "$stderr"
    run_tool 0 tmq-quantize emit "$tmpdir/o.tmesh" -o "$tmpdir/discard.out"
  done
}

@test "quantize: usage errors exit 2" {
  run_tool 2 tmq-quantize
  run_tool 2 tmq-quantize emit
  run_tool 2 tmq-quantize solve "$FIX/single-patch.tmesh" --time-limit -1
  run_tool 2 tmq-quantize frobnicate "$FIX/single-patch.tmesh"
  run_tool 3 tmq-quantize solve "$tmpdir/does-not-exist.tmesh"
  # the ablation without layout rows needs the separation rounds and the emitted ILP
  run_tool 2 tmq-quantize solve "$FIX/single-patch.tmesh" --no-layout-rows --max-rounds 0
  [[ "$stderr" == *"--no-layout-rows"*"--max-rounds 0"* ]] || fail "$stderr"
  run_tool 2 tmq-quantize solve "$FIX/single-patch.tmesh" --no-layout-rows --lp "$tmpdir/x.lp"
}

@test "quantize --objective qgp: LP parses, no layout rows, lp_solve, CBC and the MPS agree, same bytes" {
  # the fixture's layout rows: 3 of motorcycles, 3 of boundary traces (kept by qgp: alpha 0)
  run_tool 0 tmq-quantize emit "$FIX/tjunction.tmesh" --stats -o "$tmpdir/paper.lp"
  [[ "$(stat_of rows_layout)" == 6 ]] || fail "$stderr"
  run_tool 0 tmq-quantize emit "$FIX/tjunction.tmesh" --objective qgp --edge-length 0.4 --stats -o "$tmpdir/q.lp" \
    --mps "$tmpdir/q.mps"
  [[ "$(stat_of rows_layout)" == 3 && "$(stat_of objective_kind)" == qgp && "$(stat_of edge_length)" == 0.4 ]] ||
    fail "$stderr"
  ! grep -A1 'motorcycle from' "$tmpdir/q.lp" | grep -q '_layout:' || fail "a motorcycle has a layout row"
  [[ "$(stat_of deviation_columns)" -gt 0 ]]
  run lp_solve -S1 -parse_only "$tmpdir/q.lp"
  [[ "$status" -eq 0 ]] || fail "lp_solve -parse_only rejects the QGP LP: $output"
  grep -q '^E_a0_lo: +e_a0 -q_a0 >= -' "$tmpdir/q.lp"
  grep -q '^E_a0_hi: +e_a0 +q_a0 >= ' "$tmpdir/q.lp"
  run_tool 0 tmq-quantize emit "$FIX/tjunction.tmesh" --objective qgp --edge-length 0.4 -o "$tmpdir/q2.lp"
  cmp "$tmpdir/q.lp" "$tmpdir/q2.lp"
  # the objective: CBC library, lp_solve and the MPS through lp_solve
  run_tool 8 tmq-quantize solve "$FIX/tjunction.tmesh" --objective qgp --edge-length 0.4 --stats -o "$tmpdir/cbc.tmesh"
  local obj
  obj=$(stat_of objective)
  run_tool 8 tmq-quantize solve "$FIX/tjunction.tmesh" --objective qgp --edge-length 0.4 --solver lp_solve \
    -o "$tmpdir/lps.tmesh" --stats
  [[ "$(stat_of objective)" == "$obj" ]] || fail "lp_solve: $(stat_of objective), CBC: $obj"
  run lp_solve -S3 -fmps "$tmpdir/q.mps"
  [[ "$output" == *"Value of objective function: "* ]] || fail "$output"
  awk -v want="$obj" '/Value of objective function:/ { got = $NF } END { d = got - want; exit !(d * d < 1e-12) }' \
    <<<"$output" || fail "MPS objective differs from $obj: $output"
  # apply takes the lp_solve output with its e_a<k> columns silently
  lp_solve -S4 "$tmpdir/q.lp" >"$tmpdir/q.sol"
  run_tool 0 tmq-quantize apply "$FIX/tjunction.tmesh" "$tmpdir/q.sol" --objective qgp --edge-length 0.4 --stats \
    -o "$tmpdir/apply.tmesh"
  [[ "$stderr" != *"no variable of this T-mesh"* ]] || fail "$stderr"
  [[ "$(stat_of objective)" == "$obj" ]] || fail "apply: $(stat_of objective), solve: $obj"
}

@test "quantize --objective qgp: a finer edge length gives larger q; usage errors" {
  run_tool 0 tmq-quantize solve "$FIX/cube-like.tmesh" --objective qgp --edge-length 2 -o "$tmpdir/coarse.tmesh"
  run_tool 0 tmq-quantize solve "$FIX/cube-like.tmesh" --objective qgp --edge-length 0.25 -o "$tmpdir/fine.tmesh"
  local c f
  c=$(arc_q "$tmpdir/coarse.tmesh" | awk '{ s += $1 } END { print s }')
  f=$(arc_q "$tmpdir/fine.tmesh" | awk '{ s += $1 } END { print s }')
  ((f > c)) || fail "sum of q: $f at L 0.25, $c at L 2"
  run_tool 2 tmq-quantize solve "$FIX/cube-like.tmesh" --objective qgp
  run_tool 2 tmq-quantize solve "$FIX/cube-like.tmesh" --edge-length 1
  run_tool 2 tmq-quantize solve "$FIX/cube-like.tmesh" --objective qgp --edge-length 0
  run_tool 2 tmq-quantize solve "$FIX/cube-like.tmesh" --objective qgp --edge-length 1e-300
  assert_stderr_contains() { [[ "$stderr" == *"$1"* ]] || fail "stderr lacks '$1': $stderr"; }
  assert_stderr_contains "choose a larger edge length"
  run_tool 2 tmq-quantize solve "$FIX/cube-like.tmesh" --objective qgp --edge-length 1 --alpha 30
  run_tool 2 tmq-quantize solve "$FIX/cube-like.tmesh" --objective frobnicate --edge-length 1
}

# ---- with the tracer ---------------------------------------------------------

# trace_and_quantize NAME OBJ ALPHA: traces OBJ, checks emit/parse_only and
# solve; leaves $tmpdir/NAME.tmesh, NAME.q.tmesh and the solve stats in $stderr.
trace_and_quantize() {
  local name=$1 obj=$2 alpha=$3
  run_tool 0 tmq-trace --alpha "$alpha" "$obj" -o "$tmpdir/$name.tmesh"
  run_tool 0 tmq-quantize emit "$tmpdir/$name.tmesh" -o "$tmpdir/$name.lp"
  run lp_solve -S1 -parse_only "$tmpdir/$name.lp"
  [[ "$status" -eq 0 ]] || fail "lp_solve -parse_only rejects the LP of $name: $output"
  # the all-positive baseline of Section 5.1 satisfies every row and passes the checks
  run_tool 0 tmq-quantize baseline "$tmpdir/$name.tmesh" -o "$tmpdir/$name.base.tmesh"
  run_tool 0 tmq-quantize solve "$tmpdir/$name.tmesh" -o "$tmpdir/$name.q.tmesh" --stats
}

@test "trace -> quantize: every tmq-gen family, unit and random widths" {
  require_tool tmq-trace
  require_tool tmq-gen
  local fam w
  for fam in cube torus icosa genus2 box disk feature sphere; do
    for w in unit random; do
      run_tool 0 tmq-gen "$fam" --size small --widths "$w" --seed 3 -o "$tmpdir/g.obj"
      if [[ $fam == torus ]]; then  # no cones: no motorcycle graph, nothing to quantize
        run_tool 6 tmq-trace --alpha 15 "$tmpdir/g.obj"
        continue
      fi
      trace_and_quantize "$fam-$w" "$tmpdir/g.obj" 15
      [[ "$(stat_of status)" == optimal ]] || fail "$fam $w: $(stat_of status)"
    done
  done
}

@test "trace -> quantize --no-layout-rows (ablation): validity rows only, the separation rounds keep d_max <= alpha" {
  require_tool tmq-trace
  require_tool tmq-gen
  require_tool tmq-embed
  require_tool tmq-metrics
  run_tool 0 tmq-gen icosa --n 3 --widths random --seed 7 -o "$tmpdir/i.obj"
  run_tool 0 tmq-trace --alpha 15 "$tmpdir/i.obj" -o "$tmpdir/i.tmesh"
  run_tool 0 tmq-quantize solve "$tmpdir/i.tmesh" --stats -o "$tmpdir/i.q.tmesh"
  (($(stat_of rows_layout) > 0)) || fail "the paper's ILP has no layout rows here: $stderr"
  run_tool 0 tmq-quantize solve "$tmpdir/i.tmesh" --no-layout-rows --stats -o "$tmpdir/n.q.tmesh"
  [[ "$(stat_of rows_layout)" == 0 && "$(stat_of status)" == optimal ]] || fail "$stderr"
  (($(stat_of rows_validity) > 0)) || fail "$stderr"
  run_tool 0 tmq-embed "$tmpdir/n.q.tmesh" "$tmpdir/i.obj" -o "$tmpdir/n.layout"
  run_tool 0 tmq-metrics layout --json "$tmpdir/n.layout" -o "$tmpdir/n.json"
  [[ $(json_value "$tmpdir/n.json" 'd["all_pass"]') == true ]] || fail "$(cat "$tmpdir/n.json")"
  python3 -c "import json,sys; sys.exit(0 if json.load(open(sys.argv[1]))['d_max'] <= 15 else 1)" "$tmpdir/n.json" ||
    fail "d_max above 15: $(cat "$tmpdir/n.json")"
}

@test "trace -> quantize: shared spherer and horse inputs" {
  require_tool tmq-trace
  local f
  for f in spherer-param horsers-param-rot-seamless_2018 horsers-param-full-seamless_2018; do
    require_shared_data "seamless/$f.obj"
    trace_and_quantize "$f" "$SHARED_DATA/seamless/$f.obj" 15
    [[ "$(stat_of status)" == optimal ]] || fail "$f: $(stat_of status)"
  done
}

@test "trace -> quantize: #variables ~ 1.3 x #traces and about independent of alpha (Section 5.2, Fig. 4)" {
  require_tool tmq-trace
  require_tool tmq-gen
  local input a vars traces arcs min max
  run_tool 0 tmq-gen sphere --n 2 --widths random --seed 5 -o "$tmpdir/s.obj"
  for input in "$tmpdir/s.obj" "$SHARED_DATA/seamless/horsers-param-rot-seamless_2018.obj"; do
    [[ -e "$input" ]] || continue
    min=1000000000 max=0
    local first_arcs="" last_arcs=""
    for a in 35 15 5; do
      run_tool 0 tmq-trace --alpha "$a" "$input" -o "$tmpdir/a.tmesh"
      run_tool 0 tmq-quantize emit "$tmpdir/a.tmesh" -o "$tmpdir/discard.out" --stats
      vars=$(stat_of variables) traces=$(stat_of traces) arcs=$(stat_of arcs)
      echo "# $(basename "$input") alpha $a: $traces traces, $arcs arcs, $vars variables" >&3
      ((vars <= 3 * traces / 2 + 4)) || fail "alpha $a: $vars variables for $traces traces (bound 3/2 n)"
      ((vars < min)) && min=$vars
      ((vars > max)) && max=$vars
      [[ -n "$first_arcs" ]] || first_arcs=$arcs
      last_arcs=$arcs
    done
    # the arcs grow as alpha shrinks, the variables stay within 25 %
    ((last_arcs > first_arcs)) || fail "arcs did not grow from alpha 35 ($first_arcs) to 5 ($last_arcs)"
    ((4 * max <= 5 * min)) || fail "variables vary from $min to $max over alpha"
  done
}
