// tmq-repair: remove the folded UV triangles of a seamless parametrization by
// local re-solves (tools/repair/fold_repair.h, formats/FORMATS.md "tmq-repair").
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

#include "formats/cli.h"
#include "formats/cli_app.h"
#include "formats/obj_io.h"
#include "formats/text_io.h"
#include "tools/repair/repair_run.h"

namespace {

const char* kDescription =
    "tmq-repair: removes the folded UV triangles (negative signed area) of a seamless\n"
    "parametrization so that tmq-trace accepts it. Each group of folds is re-solved in a\n"
    "small region around it, grown ring by ring until a fold-free solution exists: the\n"
    "region's interior vertices are placed by mean-value weights of the 3D triangles, each\n"
    "neighbour carried into the vertex's chart by the input's transitions, with the region's\n"
    "boundary fixed; where that still folds (cones inside the region), the region is\n"
    "untangled from its folded start (total lifted content, then a fold-free smoothing,\n"
    "--smooth); each triangle's sign is checked exactly. Cones (their UV and holonomy),\n"
    "transitions, seams, boundaries and feature curves are kept; nothing outside the\n"
    "regions changes. One line per region on stderr: faces changed, largest UV change,\n"
    "angle distortion before and after, method, the cones in it (valence in the folded chart>repaired),\n"
    "time.\n"
    "A parametrization whose boundary (or feature) edges are not on iso-lines is first\n"
    "re-aligned (unless --no-align): solved again on its own cross field (the direction of\n"
    "grad u per face, combed by the input's transitions: the input's cones and valences are\n"
    "kept, and checked), each boundary edge snapped to the field axis it follows (corners\n"
    "where the snapped direction turns), with tmq-param's exact seamless solve (Poisson\n"
    "energy, exact seamless and iso-line constraints, flips reduced by stiffening) at the\n"
    "input's scale (sqrt of UV area / 3D area); all UVs change. The input's folds are\n"
    "repaired before (the field is read off the map), those the solve leaves after. One\n"
    "line on stderr says so: edges misaligned before and after, boundary corners, cones,\n"
    "time. An aligned input is not touched by this step.\n";

const char* kFooter =
    "Examples:\n"
    "  tmq-repair duck.obj -o duck-repaired.obj\n"
    "  tmq-repair duck.obj | tmq-trace --alpha 15 - -o duck.tmesh\n"
    "  tmq-repair lilium-param.obj -o lilium-aligned.obj --stats\n"
    "\n"
    "Exit codes: 0 ok (also when there is nothing to repair), 2 usage, 3 I/O, 4 parse,\n"
    "5 topology, 6 a fold that cannot be repaired locally (named with its faces; nothing\n"
    "is written), a boundary that cannot be re-aligned (several components, a map that\n"
    "turns by 45 degrees or more against its transition across an edge; named), or another\n"
    "parametrization defect, 7 internal check failed.";

}  // namespace

int main(int argc, char** argv) {
  return tmq::run_tool("tmq-repair", [&]() -> int {
    CLI::App app{kDescription, "tmq-repair"};
    app.footer(kFooter);
    app.set_version_flag("--version", tmq::version_string());
    std::string input, output = "-";
    tmq::repair::RepairOptions opt;
    bool stats = false, no_weld = false;
    app.add_option("MESH", input, "seamless mesh (OBJ with per-corner UVs), - for stdin")->required();
    app.add_option("-o,--output", output, "repaired OBJ, - for stdout (default)");
    app.add_option("--max-rings", opt.max_rings, "largest region tried, in vertex rings around a fold (default 24)")
        ->check(CLI::Range(1, 1000));
    app.add_option("--min-rings", opt.min_rings, "smallest region tried, in vertex rings around a fold (default 1)")
        ->check(CLI::Range(1, 1000));
    app.add_option("--max-region-faces", opt.max_region_faces,
                   "largest region tried, in faces (default 20000)")
        ->check(CLI::Range(1, 100000000));
    std::string smooth = "conformal";
    app.add_option("--smooth", smooth,
                   "after untangling a region: conformal (default), dirichlet (symmetric Dirichlet) or none")
        ->check(CLI::IsMember({"conformal", "dirichlet", "none"}));
    app.add_option("--smooth-iterations", opt.untangle.smooth_iterations,
                   "iterations of that smoothing per region (default 300)")
        ->check(CLI::Range(0, 1000000));
    app.add_flag("--no-weld", no_weld, "do not merge vertices with equal positions");
    bool no_align = false;
    app.add_flag("--no-align", no_align,
                 "only repair folds: refuse a boundary that is not on iso-lines instead of re-aligning it");
    app.add_flag("--stats", stats, "print counts and the time on stderr");
    if (auto rc = tmq::parse_command_line(app, argc, argv)) return *rc;
    opt.untangle.smoothing = smooth == "none"        ? tmq::repair::Smoothing::none
                             : smooth == "dirichlet" ? tmq::repair::Smoothing::symmetric_dirichlet
                                                     : tmq::repair::Smoothing::conformal;
    opt.align = !no_align;
    tmq::MeshReadOptions ro;
    ro.weld = !no_weld;
    const tmq::repair::RepairRun run = tmq::repair::repair_mesh(tmq::read_mesh_file(input, ro), opt);
    tmq::ObjWriteOptions wo;
    wo.share_identical_uvs = true;
    const std::string base = input.substr(input.find_last_of('/') + 1);
    wo.comment = "tmq-repair: " + (input == "-" ? std::string("stdin") : base) + " with " +
                 (run.realigned ? "re-aligned to iso-lines (" + std::to_string(run.align.misaligned_before) +
                                      " boundary/feature edges were off them) and " : std::string()) +
                 std::to_string(run.before_align.folded_before + run.result.folded_before) +
                 " folded triangles repaired (" + tmq::version_string() + ")";
    tmq::write_text_atomically(output, [&](std::ostream& out) { tmq::write_obj(out, run.mesh, wo); });
    auto print_lines = [](const std::string& lines) {
      size_t b = 0;
      while (b < lines.size()) {
        const size_t e = lines.find('\n', b);
        std::cerr << "tmq-repair: " << lines.substr(b, e - b) << "\n";
        b = e + 1;
      }
    };
    print_lines(tmq::repair::describe_regions(run.before_align, "before re-alignment: "));
    if (run.realigned) std::cerr << "tmq-repair: " << tmq::repair::describe_realignment(run) << "\n";
    print_lines(tmq::repair::describe_regions(run.result, run.realigned ? "after re-alignment: " : ""));
    if (stats)
      std::cerr << "tmq-repair: stats: folded_before "
                << (run.realigned ? run.before_align.folded_before : run.result.folded_before) << "\n"
                << "tmq-repair: stats: folded_after " << run.folded_after << "\n"
                << "tmq-repair: stats: regions " << run.before_align.regions.size() + run.result.regions.size() << "\n"
                << "tmq-repair: stats: repair_ms " << tmq::format_double(run.ms) << "\n";
    if (stats && run.realigned)
      std::cerr << "tmq-repair: stats: misaligned_before " << run.align.misaligned_before << "\n"
                << "tmq-repair: stats: misaligned_after " << run.misaligned_after << "\n"
                << "tmq-repair: stats: boundary_corners " << run.align.corners << "\n"
                << "tmq-repair: stats: cones " << run.align.cones << "\n"
                << "tmq-repair: stats: align_flips " << run.align.flips << "\n"
                << "tmq-repair: stats: align_ms " << tmq::format_double(run.align.ms) << "\n";
    return 0;
  });
}
