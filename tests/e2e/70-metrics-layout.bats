#!/usr/bin/env bats
# tmq-metrics layout / table / render / image: the paper's Table 1 row of a run, its
# guarantee checks, run tables, and pictures. Numbers are compared with
# computations made here (python, from the files), not with the tool's own.

load helpers

FIX="$REPO/tests/fixtures/layout"

setup() {
  require_tool tmq-metrics
}

# png_info FILE [X,Y ...]: "width height non_white_fraction distinct_colours
# non_white_border_pixels", then per X,Y its "r g b"; decoded here with python's
# zlib (independent of libpng): 8-bit RGB/RGBA, filters 0-4.
png_info() {
  # (whole rows at once where the filter allows: bytewise sums of rows as big integers,
  # the Sub filter's running sums by doubling; Average and Paeth byte by byte)
  python3 - "$@" <<'EOF'
import struct, sys, zlib
data = open(sys.argv[1], 'rb').read()
assert data[:8] == b'\x89PNG\r\n\x1a\n', 'not a PNG'
pos, idat, w = 8, b'', None
while pos < len(data):
    n, kind = struct.unpack('>I4s', data[pos:pos + 8])
    body = data[pos + 8:pos + 8 + n]
    if kind == b'IHDR':
        w, h, depth, ctype = struct.unpack('>IIBB', body[:10])
    elif kind == b'IDAT':
        idat += body
    pos += 12 + n
assert depth == 8 and ctype in (2, 6), (depth, ctype)
bpp = 3 if ctype == 2 else 4
raw = zlib.decompress(idat)
stride = w * bpp
# bytewise sums mod 256 of whole rows at once (big integers, no carry between bytes)
LO = int.from_bytes(b'\x7f' * stride, 'big')
HI = int.from_bytes(b'\x80' * stride, 'big')
MASK = (1 << (8 * stride)) - 1
def add(x, y):
    return ((x & LO) + (y & LO)) ^ ((x ^ y) & HI)
def unfilter(f, cur, prev):
    if f == 0:
        return cur
    if f == 2:
        return add(int.from_bytes(cur, 'big'), int.from_bytes(prev, 'big')).to_bytes(stride, 'big')
    if f == 1:  # prefix sums per channel: doubling steps of bpp, 2 bpp, 4 bpp ... bytes
        x, k = int.from_bytes(cur, 'big'), bpp
        while k < stride:
            x = add(x, (x >> (8 * k)) & MASK)
            k *= 2
        return x.to_bytes(stride, 'big')
    line = bytearray(cur)
    for i in range(stride):
        a = line[i - bpp] if i >= bpp else 0
        b = prev[i]
        if f == 3:
            line[i] = (line[i] + (a + b) // 2) & 255
        else:
            c = prev[i - bpp] if i >= bpp else 0
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
    return bytes(line)
prev = bytes(stride)
white = 0
border = 0
colours = set()
rows = []
WHITE = (255, 255, 255)
for y in range(h):
    f = raw[y * (stride + 1)]
    assert f <= 4, f
    line = unfilter(f, raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)], prev)
    px = list(zip(line[0::bpp], line[1::bpp], line[2::bpp]))
    colours.update(px)
    white += px.count(WHITE)
    edge = px if y in (0, h - 1) else [px[0], px[-1]] if w > 1 else [px[0]]
    border += len(edge) - edge.count(WHITE)
    rows.append(line)
    prev = line
print(w, h, '%.4f' % (1 - white / (w * h)), len(colours), border)
for xy in sys.argv[2:]:
    x, y = map(int, xy.split(','))
    print(*rows[y][x * bpp:x * bpp + 3])
EOF
}

# msj_python QUADS.obj: mean over quads of the minimum corner scaled Jacobian,
# with the quad normal from its diagonals (the definition in formats/FORMATS.md).
msj_python() {
  python3 - "$1" <<'EOF'
import math, sys
V, Q = [], []
for line in open(sys.argv[1]):
    t = line.split()
    if not t: continue
    if t[0] == 'v': V.append(tuple(map(float, t[1:4])))
    elif t[0] == 'f': Q.append([int(c.split('/')[0]) - 1 for c in t[1:]])
sub = lambda a, b: tuple(x - y for x, y in zip(a, b))
cross = lambda a, b: (a[1]*b[2]-a[2]*b[1], a[2]*b[0]-a[0]*b[2], a[0]*b[1]-a[1]*b[0])
dot = lambda a, b: sum(x * y for x, y in zip(a, b))
norm = lambda a: math.sqrt(dot(a, a))
total = 0
for q in Q:
    p = [V[i] for i in q]
    n = cross(sub(p[2], p[0]), sub(p[3], p[1]))
    n = tuple(x / norm(n) for x in n)
    total += min(dot(cross(sub(p[(i+1)%4], p[i]), sub(p[(i+3)%4], p[i])), n) /
                 (norm(sub(p[(i+1)%4], p[i])) * norm(sub(p[(i+3)%4], p[i]))) for i in range(4))
print('%.12f' % (total / len(Q)))
EOF
}

close_to() {  # close_to A B TOL
  python3 -c 'import sys; a, b, t = map(float, sys.argv[1:]); sys.exit(0 if abs(a - b) <= t else 1)' "$1" "$2" "$3" ||
    fail "$1 is not within $3 of $2"
}

@test "layout: hand-built layout, #P and d known, MSJ against an independent computation" {
  cp "$FIX"/grid.obj "$FIX"/two-patch.layout "$FIX"/two-patch-quads.obj "$tmpdir/"
  run_tool 0 tmq-metrics layout "$tmpdir/two-patch.layout" "$tmpdir/two-patch-quads.obj"
  assert_line --regexp '^#P +2$'
  assert_line --regexp '^#quads +8$'
  assert_line --regexp '^check d from the input parametrization +pass'
  assert_line --regexp '^verdict +all checks pass'
  run_tool 0 tmq-metrics layout --json "$tmpdir/two-patch.layout" "$tmpdir/two-patch-quads.obj" -o "$tmpdir/r.json"
  [[ $(json_value "$tmpdir/r.json" 'd["patches"]') == 2 ]]
  [[ $(json_value "$tmpdir/r.json" 'd["d_recomputed"]') == true ]]
  # The separatrix runs from (2,0) to (2.5,2): d = atan(0.5 / 2).
  close_to "$(json_value "$tmpdir/r.json" 'd["d_max"]')" "$(python3 -c 'import math; print(math.degrees(math.atan(0.25)))')" 1e-9
  close_to "$(json_value "$tmpdir/r.json" 'd["d_mean"]')" 14.036243467926479 1e-9
  close_to "$(json_value "$tmpdir/r.json" 'd["msj_avg"]')" "$(msj_python "$tmpdir/two-patch-quads.obj")" 1e-12
  [[ $(json_value "$tmpdir/r.json" 'd["corners"]') == 4 ]]
  [[ $(json_value "$tmpdir/r.json" 'd["all_pass"]') == true ]]
  [[ $(json_value "$tmpdir/r.json" '[c["status"] for c in d["checks"] if c["name"] == "consistency"][0]') == skipped ]]
}

@test "layout: a hand edit of d, alpha or a quad is caught (exit 7, named on stderr)" {
  cp "$FIX"/grid.obj "$FIX"/two-patch-quads.obj "$tmpdir/"
  # d of separatrix 4 edited to 3 degrees: the polyline says 14.04.
  awk '/^separatrices /{s=1} /^arcs /{s=0} s && $1 == "4" { $5 = 3 } {print}' "$FIX/two-patch.layout" > "$tmpdir/d.layout"
  run_tool 7 tmq-metrics layout "$tmpdir/d.layout"
  assert_line --regexp '^check d from the input parametrization +FAIL: separatrix 4'
  [[ "$stderr" == *"check d from the input parametrization failed"* ]]
  # alpha 10 < d_max.
  sed 's/^alpha 15$/alpha 10/' "$FIX/two-patch.layout" > "$tmpdir/a.layout"
  run_tool 7 tmq-metrics layout "$tmpdir/a.layout"
  assert_line --regexp '^check d_max <= alpha +FAIL'
  # A quad turned into a non-convex one (vertex 5 moved across the diagonal).
  sed 's/^v 1.125 1 0$/v 0.2 0.2 0/' "$tmpdir/two-patch-quads.obj" > "$tmpdir/bad-quads.obj"
  run_tool 7 tmq-metrics layout "$FIX/two-patch.layout" "$tmpdir/bad-quads.obj"
  assert_line --regexp '^check no inverted quad +FAIL: [0-9]+ inverted quads, e.g. face [0-9]+ \(line [0-9]+\)'
}

@test "layout: errors: broken layout (exit 4 with line), missing files (exit 3)" {
  sed 's/^nodes 6$/nodes 7/' "$FIX/two-patch.layout" > "$tmpdir/broken.layout"
  run_tool 4 tmq-metrics layout "$tmpdir/broken.layout"
  [[ "$stderr" == *"broken.layout:"* ]]
  run_tool 3 tmq-metrics layout "$tmpdir/none.layout"
  run_tool 3 tmq-metrics layout "$FIX/two-patch.layout" --tmesh "$tmpdir/none.tmesh"
  run_tool 2 tmq-metrics layout "$FIX/two-patch.layout" --stats "$tmpdir/none.stats"
}

@test "layout: a real run, numbers agree with the tools' own (variables, times, d)" {
  require_tool tmq-gen
  require_tool tmq-trace
  require_tool tmq-quantize
  require_tool tmq-embed
  cd "$tmpdir"
  run_tool 0 tmq-gen icosa --n 3 --widths random --seed 1 -o m.obj
  tmq-trace --alpha 40 --stats m.obj -o m.tmesh 2> trace.stats
  tmq-quantize solve --stats m.tmesh -o q.tmesh 2> quantize.stats
  tmq-embed --stats q.tmesh m.obj -o m.layout 2> embed.stats || fail "tmq-embed failed on the icosa: $(cat embed.stats)"
  run_tool 0 tmq-metrics layout --json m.layout --stats trace.stats --stats quantize.stats -o r.json
  [[ $(json_value r.json 'd["all_pass"]') == true ]]
  [[ $(json_value r.json 'd["model"]') == m ]]
  [[ $(json_value r.json 'd["cones"]') == 32 ]]
  [[ $(json_value r.json 'd["faces"]') == 1080 ]]
  [[ $(json_value r.json 'd["alpha"]') == 40 ]]
  # #variables counted from the T-mesh = the ILP's variables (tmq-quantize --stats).
  [[ $(json_value r.json 'd["variables"]') == "$(awk '$3 == "variables" {print $4}' quantize.stats)" ]]
  [[ $(json_value r.json 'd["traces"]') == "$(awk '$3 == "traces" {print $4}' quantize.stats)" ]]
  [[ $(json_value r.json 'd["arcs"]') == "$(awk '$3 == "arcs" {print $4}' quantize.stats)" ]]
  # #P and d from the layout = tmq-embed's own counts; d recomputed from the input mesh.
  [[ $(json_value r.json 'd["patches"]') == "$(awk '$3 == "patches" {print $4}' embed.stats)" ]]
  close_to "$(json_value r.json 'd["d_max"]')" "$(awk '$3 == "d_max" {print $4}' embed.stats)" 1e-9
  # t_MCG = trace + build, t_ILP = solve_ms, as printed by the tools.
  close_to "$(json_value r.json 'd["t_mcg_ms"]')" "$(awk '/time trace/ { gsub(",", ""); printf "%.17g\n", $4 + $7 }' trace.stats)" 1e-9
  close_to "$(json_value r.json 'd["t_ilp_ms"]')" "$(awk '$3 == "solve_ms" {print $4}' quantize.stats)" 1e-9
  # The T-mesh and layout files hold no times: the same input gives the same bytes.
  tmq-trace --alpha 40 m.obj -o m2.tmesh
  cmp m.tmesh m2.tmesh
  tmq-embed q.tmesh m.obj -o m2.layout
  cmp m.layout m2.layout
}

# sphere_run ALPHA: the shared sphere through tmq-trace, tmq-quantize solve and tmq-embed at
# ALPHA into $tmpdir/sALPHA.layout, tmq-metrics layout --json into sALPHA.json; once per file
# (helpers.bash: once), the two tests below share the runs at 5 and 35.
sphere_run() {
  once "sphere-$1" sphere_pipe "$1"
}
sphere_pipe() {
  local s="$SHARED_DATA/seamless/spherer-param.obj"
  tmq-trace --alpha "$1" "$s" -o "$tmpdir/s.tmesh"
  tmq-quantize solve "$tmpdir/s.tmesh" -o "$tmpdir/q.tmesh"
  tmq-embed "$tmpdir/q.tmesh" "$s" -o "$tmpdir/s$1.layout"
  run_tool 0 tmq-metrics layout --json "$tmpdir/s$1.layout" -o "$tmpdir/s$1.json"
}

@test "layout: the shared sphere at alpha 5, 15, 35: all checks pass, fewer patches for larger alpha" {
  require_shared_data seamless/spherer-param.obj
  require_tool tmq-trace
  require_tool tmq-quantize
  require_tool tmq-embed
  cd "$tmpdir"
  local prev=1000000 a p
  for a in 5 15 35; do
    sphere_run $a
    [[ $(json_value s$a.json 'd["all_pass"]') == true ]]
    [[ $(json_value s$a.json 'd["d_recomputed"]') == true ]]
    [[ $(json_value s$a.json 'd["cones"]') == 8 ]]
    p=$(json_value s$a.json 'd["patches"]')
    ((p < prev)) || fail "alpha $a: $p patches, not fewer than $prev"
    prev=$p
  done
  run_tool 0 tmq-metrics table s5.json s15.json s35.json --format csv
  [[ ${#lines[@]} == 4 ]]
}

@test "layout: density of the shared sphere: spiralling separatrices at alpha 5, none at 35" {
  require_shared_data seamless/spherer-param.obj
  require_tool tmq-trace
  require_tool tmq-quantize
  require_tool tmq-embed
  cd "$tmpdir"
  local a
  for a in 5 35; do
    sphere_run $a
  done
  # alpha 35: 13 patches, every separatrix crosses any other at most once, none is long.
  [[ $(json_value s35.json 'd["patches"]') == 13 ]]
  [[ $(json_value s35.json 'd["wrapping_separatrices"]') == 0 ]]
  [[ $(json_value s35.json 'd["max_pair_crossings"]') == 1 ]]
  [[ $(json_value s35.json 'd["long_separatrices"]') == 0 ]]
  # alpha 5: all 12 separatrices wrap (one pair crosses 11 times) and every patch is one
  # cell: every grid line of the quantization lies on a separatrix.
  [[ $(json_value s5.json 'd["wrapping_separatrices"]') == 12 ]]
  [[ $(json_value s5.json 'd["max_pair_crossings"]') == 11 ]]
  [[ $(json_value s5.json 'd["cells"]') == "$(json_value s5.json 'd["patches"]')" ]]
  (($(json_value s5.json 'd["longest_separatrix_arcs"]') > 10))
  (($(json_value s5.json 'd["long_separatrices"]') > 0))
  # The bound is an option; the text report names the same figures.
  run_tool 0 tmq-metrics layout s5.layout --long-separatrix 1000
  [[ $output == *"long separatrices"*"0 of 12 with more than 1000 arcs"* ]]
  [[ $output == *"wrapping separatrices"*"12 cross one separatrix more than once (most crossings of one pair 11)"* ]]
  run_tool 2 tmq-metrics layout s5.layout --long-separatrix 0
}

@test "table: text, markdown, CSV and JSON of several runs; run directories" {
  cp "$FIX"/grid.obj "$FIX"/two-patch.layout "$FIX"/two-patch-quads.obj "$tmpdir/"
  mkdir "$tmpdir/run1"
  run_tool 0 tmq-metrics layout --json "$tmpdir/two-patch.layout" "$tmpdir/two-patch-quads.obj" --model GRID -o "$tmpdir/run1/metrics.json"
  run_tool 0 tmq-metrics layout --json "$tmpdir/two-patch.layout" -o "$tmpdir/r2.json"
  run_tool 0 tmq-metrics table "$tmpdir/run1" "$tmpdir/r2.json" --format csv
  assert_line --index 0 'model,faces,cones,alpha,traces,arcs,variables,patches,d_mean,d_max,msj_avg,t_mcg_ms,t_ilp_ms,quads,checks_failed,source'
  [[ ${lines[1]} == GRID,16,0,15,,,,2,14.0362434679*,*,0.98*,,,8,0,*run1/metrics.json ]]
  [[ ${lines[2]} == grid,16,0,15,,,,2,*,,,,,0,*r2.json ]]   # model: the input's base name
  run_tool 0 tmq-metrics table "$tmpdir/run1" "$tmpdir/r2.json"
  assert_line --index 0 --regexp '^Model +#Faces +#Cones +alpha +#Traces +#Arcs +#Vars +#P +d_mean +d_max +MSJ_avg +t_MCG +t_ILP +#Quads +checks$'
  assert_line --index 1 --regexp '^GRID +16 +0 +15° +- +- +- +2 +14\.0° +14\.0° +0\.98[0-9] +- +- +8 +pass'
  run_tool 0 tmq-metrics table "$tmpdir/run1" --format markdown
  assert_line --index 1 --regexp '^\|:-+\|'
  run_tool 0 tmq-metrics table "$tmpdir/run1" "$tmpdir/r2.json" --format json -o "$tmpdir/t.json"
  [[ $(json_value "$tmpdir/t.json" 'len(d)') == 2 ]]
  [[ $(json_value "$tmpdir/t.json" 'd[0]["quads"]') == 8 ]]
  [[ $(json_value "$tmpdir/t.json" 'd[1]["msj_avg"]') == null ]]
  # Errors: a directory without metrics.json (3), a broken report (4, with its line), a bad format (2).
  mkdir "$tmpdir/empty"
  run_tool 3 tmq-metrics table "$tmpdir/empty"
  printf '{\n  "model": "x",\n  "faces": oops\n}\n' > "$tmpdir/bad.json"
  run_tool 4 tmq-metrics table "$tmpdir/bad.json"
  [[ "$stderr" == *"bad.json:3:"* ]]
  run_tool 2 tmq-metrics table "$tmpdir/r2.json" --format html
}

@test "render layout: PNG of the requested size, not blank, patches in several colours" {
  command -v python3 >/dev/null || skip "python3 not found"
  cp "$FIX"/grid.obj "$FIX"/two-patch.layout "$FIX"/two-patch-quads.obj "$tmpdir/"
  run_tool 0 tmq-metrics render layout "$tmpdir/two-patch.layout" "$tmpdir/two-patch-quads.obj" --size 320x240 --view 0,0,1 -o "$tmpdir/q.png"
  read -r w h frac ncol border < <(png_info "$tmpdir/q.png")
  [[ $w == 320 && $h == 240 ]] || fail "size ${w}x$h"
  close_to "$frac" 0.6 0.35   # the flat rectangle fills most of the frame
  ((ncol >= 4)) || fail "only $ncol colours"   # two patch colours, curves, text
  # Without quads: the input surface, coloured by the regions the curves cut.
  run_tool 0 tmq-metrics render layout "$tmpdir/two-patch.layout" --size 200x100 --view 0,0,1 --no-text -o "$tmpdir/s.png"
  read -r w h frac ncol border < <(png_info "$tmpdir/s.png")
  [[ $w == 200 && $h == 100 ]]
  run_tool 0 tmq-metrics image "$tmpdir/s.png" --min-coverage 0.3
  assert_line --regexp '^size +200 x 100$'
  # The two patches have different colours: sample the middle of each. The 4 x 2
  # rectangle is framed at 45 pixels per unit from (10, 5): (1, 1) -> (55, 50),
  # (3, 1) -> (145, 50); the separatrix crosses y = 1 at x = 2.25 (pixel 111).
  local left right
  left=$(png_info "$tmpdir/s.png" 55,50 | sed -n 2p)
  right=$(png_info "$tmpdir/s.png" 145,50 | sed -n 2p)
  [[ "$left" != "255 255 255" && "$right" != "255 255 255" ]] || fail "background at a patch: $left / $right"
  [[ "$left" != "$right" ]] || fail "both patches have colour $left"
  # Same input, same bytes.
  run_tool 0 tmq-metrics render layout "$tmpdir/two-patch.layout" --size 200x100 --view 0,0,1 --no-text -o "$tmpdir/s2.png"
  cmp "$tmpdir/s.png" "$tmpdir/s2.png"
}

@test "render tmesh: the T-mesh over the surface; view and size options" {
  require_tool tmq-gen
  require_tool tmq-trace
  command -v python3 >/dev/null || skip "python3 not found"
  cd "$tmpdir"
  tmq-gen icosa --widths random -o m.obj
  tmq-trace --alpha 15 m.obj -o m.tmesh
  run_tool 0 tmq-metrics render tmesh m.tmesh -o t.png
  read -r w h frac ncol border < <(png_info t.png)
  [[ $w == 1200 && $h == 900 ]] || fail "default size ${w}x$h"
  close_to "$frac" 0.45 0.3
  ((ncol > 100)) || fail "only $ncol colours"
  run_tool 0 tmq-metrics render tmesh m.tmesh m.obj --size 300x500 --azimuth 90 --elevation 30 --supersample 1 -o t2.png
  read -r w h frac ncol border < <(png_info t2.png)
  [[ $w == 300 && $h == 500 ]]
  ((border == 0)) || fail "$border non-white pixels on the border: the model is not framed"
  close_to "$frac" 0.35 0.3
  run_tool 2 tmq-metrics render tmesh m.tmesh --size 10x10 -o x.png
  run_tool 2 tmq-metrics render tmesh m.tmesh --size big -o x.png
  run_tool 2 tmq-metrics render tmesh m.tmesh --view 0,0,0 -o x.png
  run_tool 2 tmq-metrics render tmesh m.tmesh --view 1,0,0 --azimuth 3 -o x.png
  run_tool 2 tmq-metrics render tmesh m.tmesh --background red -o x.png
  # A T-mesh from stdin names no mesh: say so.
  tmq-trace --alpha 15 - < m.obj > p.tmesh
  run_tool 2 tmq-metrics render tmesh p.tmesh -o x.png
  [[ "$stderr" == *"second argument"* ]]
  [[ ! -e x.png ]]
}

@test "image: pixel statistics; a blank picture fails --min-coverage (exit 8)" {
  command -v python3 >/dev/null || skip "python3 not found"
  # A 64 x 48 white PNG written here with zlib.
  python3 - "$tmpdir/blank.png" <<'EOF'
import struct, sys, zlib
w, h = 64, 48
raw = b''.join(b'\x00' + b'\xff' * (3 * w) for _ in range(h))
def chunk(k, b): return struct.pack('>I', len(b)) + k + b + struct.pack('>I', zlib.crc32(k + b) & 0xffffffff)
open(sys.argv[1], 'wb').write(b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, 2, 0, 0, 0)) +
                              chunk(b'IDAT', zlib.compress(raw)) + chunk(b'IEND', b''))
EOF
  run_tool 0 tmq-metrics image "$tmpdir/blank.png"
  assert_line --regexp '^size +64 x 48$'
  assert_line --regexp '^non-background +0 pixels'
  run_tool 8 tmq-metrics image "$tmpdir/blank.png" --min-coverage 0.01
  echo "not a png" > "$tmpdir/x.png"
  run_tool 4 tmq-metrics image "$tmpdir/x.png"
}
