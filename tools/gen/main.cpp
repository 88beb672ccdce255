// tmq-gen: exact synthetic seamless inputs (see tools/gen/generate.h).
#include <CLI/CLI.hpp>

#include <cstdint>
#include <iostream>
#include <string>

#include "formats/cli.h"
#include "formats/cli_app.h"
#include "formats/errors.h"
#include "formats/obj_io.h"
#include "formats/text_io.h"
#include "tools/gen/generate.h"

namespace {

const char* kDescription =
    "tmq-gen: writes an exact seamless parametrization of a synthetic quad mesh as a\n"
    "triangle OBJ (v, vt, f v/vt, l for feature edges). Every quad becomes a rectangle\n"
    "split along its diagonal (a,b,c),(a,c,d): with --widths unit a unit square (an\n"
    "integer-grid map), with --widths random a rectangle of its two strips' widths\n"
    "(k/64, k in [32,128], drawn from --seed): exactly seamless and flip-free, cones\n"
    "no longer on integer iso-lines. A vertex of k quads is a cone of angle k*pi/2.\n"
    "--zero-strips K gives up to K strips (chosen from --seed, never two crossing in a\n"
    "quad, at most half of the quads) width 0: their quads become segments, i.e. zero-area\n"
    "(not folded) UV triangles, as integer-grid maps have them.\n";

const char* kFooter =
    "Families (--n meaning; cones by valence of the integer-grid map):\n"
    "  cube     cells per cube edge; 8 valence-3 cones\n"
    "  torus    cells around the ring, tube n/2 (n >= 3); no cones\n"
    "  icosa    split of each quad of the Catmull-Clark-split icosahedron; 3:20 5:12\n"
    "  genus2   split of each quad of a 3x5 block of cubes with two holes; 3:8 5:16\n"
    "  box      open box (cube without top), cells per edge; 3:4, rim aligned\n"
    "  disk     L-shaped disk of three n x n blocks; boundary corners 1:5 3:1\n"
    "  feature  cube with its 12 sharp edges as feature lines (`l`); 3:8\n"
    "  belt     cube with a closed feature line (`l`) round its middle that passes no cone\n"
    "           (n >= 2; tmq-trace gives it a feature node); 3:8\n"
    "  sphere   Catmull-Clark split of a geodesic sphere of frequency n;\n"
    "           3:20n^2 5:12 6:10n^2-10 (30n^2+2 cones)\n"
    "  pillow   two hexagons glued along the rim, split, cells per quad; 2:6 6:2\n"
    "  fold     two squares of 2n x 2n cells, each folded at a corner, glued at their\n"
    "           rims (triangles, not quads; no --sub/--widths/--zero-strips); 1:2 2:1\n"
    "  slit     2n x 2n cells cut from a side's middle to the centre; boundary\n"
    "           corners 1:6 and 4:1 (the tip of the cut spans 360 degrees)\n"
    "  crease   n x n cells of a flat square folded by 160 degrees along the diagonal\n"
    "           line of triangle edges x - y = floor(n/3) (a sharp fold oblique to the\n"
    "           iso-lines under its one patch); boundary corners 1:4\n"
    "  cones    torus of n x max(1,n/2) blocks of 7x7 quads, one rotated edge\n"
    "           per block: 3:2b 5:2b (b blocks, 4b cones)\n"
    "--sub K additionally splits every quad K x K (same cones, K^2 more faces).\n"
    "Sizes: small ~100-1000 triangles (tests), medium ~10k, large ~200k (benches).\n"
    "Many cones for benches: sphere --n 2 --sub 14 (94080 triangles, 122 cones),\n"
    "sphere --n 5 --sub 2 (12000 triangles, 752 cones), sphere --n 11 (14520, 3632),\n"
    "cones --n 21 (20580 triangles, 840 cones), cones --n 44 (94864, 3872).\n"
    "\n"
    "Examples:\n"
    "  tmq-gen cube --size small -o cube.obj\n"
    "  tmq-gen icosa --n 4 --widths random --seed 7 --verbose > icosa.obj\n"
    "  tmq-gen cube | tmq-trace --alpha 15 - | tmq-quantize solve - | ...\n"
    "\n"
    "--from-quads Q.obj maps a given pure quad mesh the same way (with --widths,\n"
    "--zero-strips): tmq-gen --from-quads P-quads.obj --zero-strips 4 makes an\n"
    "integer-grid map with zero-area triangles from tmq-embed's quad output.\n"
    "\n"
    "Exit codes: 0 ok, 2 usage error, 3 a file cannot be read or written, 4 a bad\n"
    "--from-quads file (line named), 5 not a manifold, oriented quad mesh, 7\n"
    "internal self-check failed (see formats/FORMATS.md).";

}  // namespace

int main(int argc, char** argv) {
  return tmq::run_tool("tmq-gen", [&]() -> int {
    CLI::App app{kDescription, "tmq-gen"};
    app.footer(kFooter);
    app.set_version_flag("--version", tmq::version_string());
    std::string family, size, widths = "unit", output = "-";
    int n = 0, sub = 0, zero_strips = 0, hair_strips = 0, fold_cones = 0, sliver_caps = 0, twist_cones = 0;
    std::uint64_t seed = 1;
    bool verbose = false;
    std::string from_quads;
    auto* family_opt = app.add_option("FAMILY", family,
                   "cube, torus, icosa, genus2, box, disk, feature, sphere, pillow, fold, slit, cones, belt or crease");
    app.add_option("--from-quads", from_quads,
                   "instead of a family: this pure quad mesh (OBJ `v`, `f a b c d`), e.g. tmq-embed's "
                   "--quads-obj output")
        ->excludes(family_opt);
    auto* size_opt = app.add_option("--size", size, "small (default), medium or large")
                         ->check(CLI::IsMember({"small", "medium", "large"}));
    app.add_option("--n", n, "the family's resolution (see below), instead of --size")
        ->check(CLI::PositiveNumber)
        ->excludes(size_opt);
    app.add_option("--sub", sub, "split every quad K x K in addition (default: by size, else 1)")
        ->check(CLI::PositiveNumber);
    app.add_option("--widths", widths, "unit (integer-grid map, default) or random")
        ->check(CLI::IsMember({"unit", "random"}));
    app.add_option("--seed", seed, "seed of the random widths and zero strips (default 1)");
    app.add_option("--zero-strips", zero_strips,
                   "give up to K strips width 0 (zero-area UV triangles; default 0)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--hair-strips", hair_strips,
                   "give up to K strips (chosen as for --zero-strips; not with it) width 2^-21: cones a hair off "
                   "each other's iso-lines, as float-rounded UVs of integer-grid maps have them (default 0)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--fold-cones", fold_cones,
                   "fold the map next to K cones: a regular neighbour of each pushed over it (chosen "
                   "from --seed; the output has folds, for tmq-repair; default 0)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--sliver-caps", sliver_caps,
                   "put a sliver cap on K sharp feature edges (chosen from --seed): a vertex 1% off "
                   "the crease at its middle, one side's triangle split into it and a cap whose "
                   "three edges a dihedral test marks (as CAD triangulations have them), a plain-mesh "
                   "input for tmq-param --no-feature-lines --feature-angle 40 (tmq-trace refuses the "
                   "zero-area UV cap on a feature line); default 0)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--twist-cones", twist_cones,
                   "twist the surface round K cones (chosen from --seed): one patch corner at each spans "
                   "about 240 degrees on the surface (232-246 on the cube and icosa), the parametrization unchanged (default 0)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("-o,--output", output, "output OBJ file, - for stdout (default)");
    app.add_flag("-v,--verbose", verbose, "print counts and cones by valence on stderr");
    if (auto rc = tmq::parse_command_line(app, argc, argv)) return *rc;

    tmq::GenerateOptions opt;
    if (family.empty() && from_quads.empty()) throw tmq::UsageError("give a FAMILY or --from-quads FILE");
    opt.quads_file = from_quads;
    if (!from_quads.empty() && (n > 0 || sub > 0 || !size.empty()))
      throw tmq::UsageError("--from-quads takes no --n, --sub or --size");
    if (from_quads.empty()) opt.family = tmq::parse_family(family);
    if (n > 0) {
      opt.params.n = n;
      opt.params.sub = 1;
    } else {
      opt.params = tmq::size_params(opt.family, tmq::parse_size(size.empty() ? "small" : size));
    }
    if (sub > 0) opt.params.sub = sub;
    opt.widths = widths == "random" ? tmq::WidthMode::random : tmq::WidthMode::unit;
    opt.seed = seed;
    opt.zero_strips = zero_strips;
    opt.hair_strips = hair_strips;
    opt.fold_cones = fold_cones;
    opt.sliver_caps = sliver_caps;
    opt.twist_cones = twist_cones;

    const tmq::GenerateResult result = tmq::generate(opt);
    const std::string summary = tmq::describe_stats(result.stats);
    tmq::ObjWriteOptions wopt;
    wopt.share_identical_uvs = true;
    wopt.comment = "tmq-gen " + tmq::describe_options(opt) + "\n" + summary;
    tmq::write_text_atomically(output,
                               [&](std::ostream& os) { tmq::write_obj(os, result.mesh, wopt); });
    if (verbose) {
      std::cerr << "tmq-gen: " << tmq::describe_options(opt) << "\n";
      size_t pos = 0;
      while (pos < summary.size()) {
        size_t end = summary.find('\n', pos);
        if (end == std::string::npos) end = summary.size();
        std::cerr << "tmq-gen: " << summary.substr(pos, end - pos) << "\n";
        pos = end + 1;
      }
    }
    return 0;
  });
}
