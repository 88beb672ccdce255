#!/usr/bin/env bats
# tmq-trace end to end: every tmq-gen family, the shared real inputs, pipes,
# determinism, refusals.

load helpers

setup() {
  require_tool tmq-trace tmq-gen
}

# count of a section in a T-mesh file: section_count FILE KEYWORD
section_count() { awk -v k="$2" '$1 == k && NF == 2 { print $2; exit }' "$1"; }

@test "trace: every tmq-gen family with cones or corners, unit and random widths, alpha 5/15/35" {
  for fam in cube icosa genus2 box disk sphere feature; do
    for w in unit random; do
      run_tool 0 tmq-gen "$fam" --widths "$w" --seed 5 -o "$tmpdir/$fam-$w.obj"
      for a in 5 15 35; do
        run_tool 0 tmq-trace --alpha "$a" "$tmpdir/$fam-$w.obj" -o "$tmpdir/$fam-$w-$a.tmesh"
        head -1 "$tmpdir/$fam-$w-$a.tmesh" | grep -qx 'tmesh 1'
        [[ $(section_count "$tmpdir/$fam-$w-$a.tmesh" patches) -gt 0 ]]
      done
      # the number of traces does not depend on alpha
      t5=$(section_count "$tmpdir/$fam-$w-5.tmesh" traces)
      t35=$(section_count "$tmpdir/$fam-$w-35.tmesh" traces)
      [[ "$t5" -eq "$t35" ]]
      a5=$(section_count "$tmpdir/$fam-$w-5.tmesh" arcs)
      a35=$(section_count "$tmpdir/$fam-$w-35.tmesh" arcs)
      [[ "$a5" -ge "$a35" ]]
    done
  done
}

# cone_starts FILE: "valence:traces" per cone node of a T-mesh (how many
# motorcycles start at it), one per line
cone_starts() {
  awk '/^nodes /{s="n"; next} /^traces /{s="t"; next} /^crossings /{s=""}
       s == "n" && $2 == "cone" {val[$1] = $3}
       s == "t" && $2 == "motorcycle" {n[$3]++}
       END {for (c in val) print val[c] ":" n[c] + 0}' "$1" | sort
}

# every cone of valence k starts exactly k traces
check_cone_starts() {
  local bad
  bad=$(cone_starts "$1" | awk -F: '$1 != $2')
  [[ -z "$bad" ]] || fail "$1: cones (valence:traces) $bad"
  [[ -n "$(cone_starts "$1")" ]] || fail "$1: no cones"
}

@test "trace: zero-width strips (zero-area UV triangles) are traced through; valence-k cones start k traces" {
  require_tool tmq-metrics
  for fam in cube icosa genus2 sphere pillow; do
    for w in unit random; do
      run_tool 0 tmq-gen "$fam" --widths "$w" --zero-strips 3 --seed 5 -o "$tmpdir/$fam-$w.obj"
      for a in 5 15 45; do
        run_tool 0 tmq-trace --alpha "$a" "$tmpdir/$fam-$w.obj" -o "$tmpdir/$fam-$w-$a.tmesh"
        check_cone_starts "$tmpdir/$fam-$w-$a.tmesh"
        # the T-mesh passes its own checks again when read (patches are rectangles)
        run_tool 0 tmq-metrics tmesh "$tmpdir/$fam-$w-$a.tmesh"
      done
    done
  done
  run_tool 0 tmq-trace --alpha 15 "$REPO/tests/fixtures/mesh/zero-strip-cube.obj" -o "$tmpdir/z.tmesh"
  check_cone_starts "$tmpdir/z.tmesh"
  [[ $(section_count "$tmpdir/z.tmesh" traces) -eq 24 ]]
}

@test "trace: cones of valence 1, 2 and 6 (fold, pillow) start 1, 2 and 6 traces; a boundary corner of valence 4 (slit) 3" {
  require_tool tmq-metrics
  for spec in "fold --n 1" "fold --n 3" "pillow --n 1" "pillow --n 3" "sphere --n 2"; do
    run_tool 0 tmq-gen $spec -o "$tmpdir/m.obj"
    for a in 5 25 45; do
      run_tool 0 tmq-trace --alpha "$a" "$tmpdir/m.obj" -o "$tmpdir/m.tmesh"
      check_cone_starts "$tmpdir/m.tmesh"
      run_tool 0 tmq-metrics tmesh "$tmpdir/m.tmesh"
    done
  done
  # the tip of the slit: a boundary corner of valence 4 starts 3 traces
  run_tool 0 tmq-gen slit -o "$tmpdir/s.obj"
  run_tool 0 tmq-trace --alpha 15 "$tmpdir/s.obj" -o "$tmpdir/s.tmesh"
  local corners
  corners=$(awk '/^nodes /{s="n"; next} /^traces /{s="t"; next} /^crossings /{s=""}
           s == "n" && $2 == "corner" {val[$1] = $3}
           s == "t" && $2 == "motorcycle" {n[$3]++}
           END {for (c in val) print val[c] ":" n[c] + 0}' "$tmpdir/s.tmesh" | sort | tr '\n' ' ')
  [[ "$corners" == "1:0 1:0 1:0 1:0 1:0 1:0 4:3 " ]] || fail "corners (valence:traces): $corners"
  run_tool 0 tmq-gen fold --n 2 -o "$tmpdir/f.obj"
  run_tool 0 tmq-trace --alpha 15 "$tmpdir/f.obj" -o "$tmpdir/f.tmesh"
  run cone_starts "$tmpdir/f.tmesh"
  assert_output "$(printf '1:1\n1:1\n2:2')"
}

@test "trace: a strip of width 0 that reaches the boundary or crosses a feature curve is refused (6), naming the edge" {
  run_tool 6 tmq-trace --alpha 15 "$REPO/tests/fixtures/mesh/zero-strip-disk.obj" -o "$tmpdir/d.tmesh"
  [[ "$stderr" == *"boundary edge 1-2 has UV length 0"* ]] || fail "$stderr"
  [[ ! -e "$tmpdir/d.tmesh" ]]
  # and one across a feature curve (the feature cube with zero strips)
  run_tool 0 tmq-gen feature --zero-strips 3 --seed 5 -o "$tmpdir/f.obj"
  run_tool 6 tmq-trace --alpha 15 "$tmpdir/f.obj" -o "$tmpdir/f.tmesh"
  [[ "$stderr" == *"feature edge "*" has UV length 0 (a strip of width 0 across a feature curve)"* ]] || fail "$stderr"
  [[ ! -e "$tmpdir/f.tmesh" ]]
}

@test "trace: the cube gives 8 cones, 24 traces, 6 faces plus 12 zero-width strips at every alpha" {
  run_tool 0 tmq-gen cube --n 3 -o "$tmpdir/cube.obj"
  for a in 5 15 35; do
    run_tool 0 tmq-trace --alpha "$a" --stats "$tmpdir/cube.obj" -o "$tmpdir/cube.tmesh"
    [[ "$stderr" == *"cones 8,"* ]]
    [[ "$stderr" == *"traces 24 "* ]]
    [[ "$stderr" == *"patches 18,"* ]]
    # 6 patches of 3 x 3
    run awk '/^patches /{p=1; next} p && $1 != "end" && $2 == 3 && $3 == 3 {n++} END {print n+0}' "$tmpdir/cube.tmesh"
    assert_output 6
  done
}

@test "trace: reads stdin and writes stdout (a pipe), byte-identical across runs" {
  tmq-gen icosa --widths random --seed 2 | tmq-trace --alpha 15 - > "$tmpdir/a.tmesh"
  tmq-gen icosa --widths random --seed 2 | tmq-trace --alpha 15 - > "$tmpdir/b.tmesh"
  [[ -s "$tmpdir/a.tmesh" ]]
  cmp "$tmpdir/a.tmesh" "$tmpdir/b.tmesh"
}

@test "trace: shared spherer and horse (rot and full): traces fixed, arcs grow as alpha shrinks" {
  require_shared_data seamless/horsers-param-rot-seamless_2018.obj
  for f in spherer-param horsers-param-rot-seamless_2018 horsers-param-full-seamless_2018 horsers-param-rot-seamless_2025; do
    prev=0
    for a in 35 15 5; do
      run_tool 0 tmq-trace --alpha "$a" "$SHARED_DATA/seamless/$f.obj" -o "$tmpdir/$f-$a.tmesh"
      arcs=$(section_count "$tmpdir/$f-$a.tmesh" arcs)
      traces=$(section_count "$tmpdir/$f-$a.tmesh" traces)
      case $f in
        spherer*) [[ "$traces" -eq 24 ]] ;;
        *) [[ "$traces" -eq 168 ]] ;;   # 26 x 3 + 18 x 5
      esac
      [[ "$arcs" -gt "$prev" ]]
      prev=$arcs
    done
  done
  # the horse printed with 6 digits traces to the same T-mesh sizes as the 2018 one
  for a in 5 15 35; do
    [[ $(section_count "$tmpdir/horsers-param-rot-seamless_2025-$a.tmesh" arcs) -eq \
       $(section_count "$tmpdir/horsers-param-rot-seamless_2018-$a.tmesh" arcs) ]]
  done
}

@test "trace: refuses inputs it cannot take, with the foundation's messages and codes" {
  run_tool 0 tmq-gen torus -o "$tmpdir/torus.obj"
  run_tool 6 tmq-trace --alpha 15 "$tmpdir/torus.obj" -o "$tmpdir/t.tmesh"
  [[ "$stderr" == *"no cones"* ]]
  [[ ! -e "$tmpdir/t.tmesh" ]]
  run_tool 2 tmq-trace --alpha 50 "$tmpdir/torus.obj"
  run_tool 2 tmq-trace --alpha 0 "$tmpdir/torus.obj"
  run_tool 3 tmq-trace --alpha 15 "$tmpdir/does-not-exist.obj"
  require_shared_data seamless/duck_miq_4_param.obj
  run_tool 6 tmq-trace --alpha 15 "$SHARED_DATA/seamless/duck_miq_4_param.obj" -o "$tmpdir/d.tmesh"
  [[ "$stderr" == *"folded"* ]]
  run_tool 6 tmq-trace --alpha 15 "$SHARED_DATA/seamless/lilium-param.obj" -o "$tmpdir/l.tmesh"
  [[ "$stderr" == *"not aligned"* ]]
  [[ ! -e "$tmpdir/d.tmesh" && ! -e "$tmpdir/l.tmesh" ]]
}

@test "trace: the safety cap ends runaway traces at their next crossing, with warnings" {
  require_shared_data seamless/horsers-param-rot-seamless_2018.obj
  run_tool 0 tmq-trace --alpha 5 --cap-factor 0.05 --stats "$SHARED_DATA/seamless/horsers-param-rot-seamless_2018.obj" -o "$tmpdir/cap.tmesh"
  [[ "$stderr" == *"warning: trace "*"reached the safety cap"* ]]
  [[ "$stderr" == *"more traces ended by the cap"* ]]
  [[ "$stderr" == *"capped 168"* ]]
  run awk '/^traces /{t=1; next} /^crossings /{t=0} t && $5 == "cap" {n++} END {print n+0}' "$tmpdir/cap.tmesh"
  assert_output 168
  run_tool 2 tmq-trace --alpha 5 --cap-factor 0 "$SHARED_DATA/seamless/horsers-param-rot-seamless_2018.obj"
}
