// tmq-param: a seamless parametrization of a plain triangle mesh
// (see tools/param/param.h and formats/FORMATS.md, "tmq-param").
#include <CLI/CLI.hpp>

#include <iostream>
#include <sstream>
#include <string>

#include "formats/cli.h"
#include "formats/cli_app.h"
#include "formats/errors.h"
#include "formats/obj_io.h"
#include "formats/text_io.h"
#include "formats/tmesh.h"
#include "tools/param/param.h"

namespace {

const char* kDescription =
    "tmq-param: computes a seamless parametrization of a plain triangle mesh and\n"
    "writes it as an OBJ with per-corner UVs (v, vt, f v/vt, l for feature edges)\n"
    "that tmq-trace accepts. Per connected component: a smooth cross field\n"
    "(power field, aligned to the boundary and to feature edges; on closed components\n"
    "without feature edges softly to the principal curvature directions, so that\n"
    "iso-lines close round cylinder-like parts instead of winding round them; the\n"
    "curvature measured over a ball of one target edge length), its cones (on closed\n"
    "components nearby pairs of opposite index cancelled radius by radius, the field\n"
    "recomputed with the other cones prescribed, a stage kept only when its field\n"
    "reaches its cones and its solution folds no more), a cut graph, and the MIQ\n"
    "Poisson energy with exact seamless constraints (rotations from the field,\n"
    "translations continuous: seamless, not integer), boundary and feature edges on\n"
    "iso-lines, flips reduced by local stiffening.\n";

const char* kFooter =
    "Scale: the UV unit is the target edge length (default 2.5% of the bounding-box\n"
    "diagonal); --scale S instead maps one model unit to S UV units.\n"
    "Features: edges with a dihedral angle above --feature-angle DEG (0 = off, the\n"
    "default) and the `l` lines of an OBJ input (unless --no-feature-lines), cleaned\n"
    "as curves (--sliver-angle): a crease drawn twice through sliver triangles keeps\n"
    "one edge, a sliver cap with three feature edges loses its long edge; a crease\n"
    "detected twice along a strip of slivers (two nearly parallel chains closer than\n"
    "5% of the target edge) keeps one chain, and a gap of up to 3 edges where a\n"
    "crease's dihedral fell just below the angle (>= 0.8 of it) is bridged\n"
    "(--no-crease-strips: not these two); the spurs this leaves shorter than one\n"
    "target edge go (each change under --stats). A feature edge that would fold as an\n"
    "iso-line is released, and so is then a crease left shorter than one target edge\n"
    "with two loose ends (a fold-over sliver, no layout arc that short).\n"
    "\n"
    "Examples:\n"
    "  tmq-param bunny.off -o bunny.obj --stats\n"
    "  tmq-param fandisk.off --feature-angle 40 -o fandisk.obj\n"
    "  tmq-param --alpha 15 --stats rocker-arm.obj -o rocker.obj   # cone set chosen by its\n"
    "    layout at alpha 15 (each candidate traced and quantized, listed under --stats)\n"
    "  tmq-param rocker-arm.obj -o rocker.obj && tmq-trace --alpha 15 rocker.obj |\n"
    "    tmq-quantize solve - | tmq-embed - rocker.obj --prefix rocker --stats\n"
    "\n"
    "Exit codes: 0 ok, 2 usage error, 3 file cannot be read/written, 4 malformed\n"
    "input, 5 non-manifold / non-orientable / degenerate mesh, 7 internal check\n"
    "failed, 8 output written but flipped triangles remain (count and faces on\n"
    "stderr). See formats/FORMATS.md.";

}  // namespace

int main(int argc, char** argv) {
  return tmq::run_tool("tmq-param", [&]() -> int {
    CLI::App app{kDescription, "tmq-param"};
    app.footer(kFooter);
    app.set_version_flag("--version", tmq::version_string());
    std::string input, output = "-";
    tmq::ParamOptions opt;
    bool stats = false, no_lines = false, no_weld = false, no_strips = false;
    app.add_option("MESH", input, "input mesh: .obj, .off or .ply (- = OBJ on stdin)")
        ->required();
    app.add_option("-o,--output", output, "output OBJ file, - for stdout (default)");
    auto* el = app.add_option("--edge-length", opt.edge_length,
                              "target edge length in model units (default: 2.5% of the "
                              "bounding-box diagonal)")
                   ->check(CLI::PositiveNumber);
    app.add_option("--scale", opt.scale, "UV units per model unit (instead of --edge-length)")
        ->check(CLI::PositiveNumber)
        ->excludes(el);
    app.add_option("--curvature-weight", opt.curvature_weight,
                   "weight of the alignment to principal curvature directions (default " +
                       tmq::format_double(tmq::kDefaultCurvatureWeight) +
                       " on closed components without feature edges, else 0; 0 = the smoothest field only)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--curvature-scale", opt.curvature_scale,
                   "radius of the curvature estimate in target edge lengths (default " +
                       tmq::format_double(tmq::kDefaultCurvatureScale) + "; 0 = per vertex)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--curvature-exponent", opt.curvature_exponent,
                   "alignment weight |k1 - k2|^P (default 1)")
        ->check(CLI::Range(0.0, 10.0));
    auto* cancel_opt = app.add_option("--cancel-cones", opt.cancel_cones,
                   "on closed components without feature edges, cancel pairs of cones of "
                   "opposite index within this many target edge lengths (default " +
                       tmq::format_double(tmq::kDefaultCancelCones) + ", with --alpha " +
                       tmq::format_double(tmq::kDefaultSelectCancelCones) + "; 0 = off)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--cancel-step", opt.cancel_step,
                   "the cancellation's radius grows by this many target edge lengths per stage; "
                   "a stage is kept only when its field reaches its cones and its solution folds "
                   "no more (default " +
                       tmq::format_double(tmq::kDefaultCancelStep) + "; 0 = one stage)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--cancel-smoothing", opt.cancel_smoothing,
                   "after a cancellation, 1 = the smoothest field with the remaining cones, "
                   "0 = the one closest to the field before (default 1)")
        ->check(CLI::Range(0.0, 1.0));
    app.add_flag("--keep-handle-holonomy", opt.keep_handle_holonomy,
                 "after a cancellation, keep the field's rotation round each handle loop as it "
                 "was, instead of the nearest whole quarter turn to what the remaining cones "
                 "need (which leaves the least twist round the handles: less shear)");
    auto* alpha_opt = app.add_option("--alpha", opt.select_alpha,
                   "choose the cone set by the layout it gives at this alpha (degrees, [1, 45]): "
                   "the field with all its cones and each stage of the cancellation that kept a "
                   "pair are traced and quantized as tmq-trace --alpha A | tmq-quantize solve "
                   "--mesh would, and the one whose layout has the fewest patches is written "
                   "(ties: fewer cones, then the smaller radius; each under --stats)")
        ->check(CLI::Range(tmq::kAlphaMin, tmq::kAlphaMax));
    app.add_flag("--alpha-each-trial", opt.select_each_trial,
                 "with --alpha: lay out every trial of the cancellation and keep it only when its "
                 "layout is the best so far (fewer patches, or as many with fewer cones; a stage "
                 "refused as a whole is retried pair by pair; slower)")
        ->needs(alpha_opt);
    app.add_flag("--alpha-both-holonomies", opt.select_both_holonomies,
                 "with --alpha: lay out the cancellation's stages a second time with the other "
                 "choice of the handle loops' holonomy (--keep-handle-holonomy or not), each one "
                 "more candidate; with --align-each-stage their alignments too (slower)")
        ->needs(alpha_opt);
    auto* align_opt = app.add_option("--align-cones", opt.align_cones_deg,
                   "after the solve, make pairs of cones whose iso-line nearly passes the other "
                   "(atan(|across| / along) <= DEG, degrees in (0, 45)) share it exactly and solve "
                   "again; kept when it folds no more, else the best aligned half, down to none "
                   "(default 0 = off; an experiment, pairs under --stats)")
        ->check(CLI::Range(0.0, 44.999));
    app.add_option("--align-distance", opt.align_distance,
                   "with --align-cones: the largest distance along the iso-line, in target edge "
                   "lengths (default " +
                       tmq::format_double(tmq::kDefaultAlignDistance) + ")")
        ->check(CLI::PositiveNumber)
        ->needs(align_opt);
    auto* each_stage_opt = app.add_flag("--align-each-stage", opt.align_each_stage,
                 "with --alpha and --align-cones: align the solution of every candidate cone set "
                 "(the field with all its cones and each stage), each aligned solution one more "
                 "candidate, instead of only the chosen one (slower)")
        ->needs(align_opt)
        ->needs(alpha_opt);
    app.add_option("--align-rounds", opt.align_rounds,
                   "with --align-each-stage: align each aligned candidate again, on the pairs "
                   "found on it, up to N rounds, each one more candidate (default 1)")
        ->check(CLI::Range(1, 10))
        ->needs(each_stage_opt);
    app.add_flag("--no-early-rejection{false}", opt.reject_aligned_early,
                 "with --alpha and --align-cones: lay out every aligned candidate to the end of its "
                 "separation rounds, instead of stopping at the first solution with more patches "
                 "than the best candidate so far (slower; the same choice where the rounds never "
                 "lower the patches)")
        ->needs(align_opt)
        ->needs(alpha_opt);
    app.add_option("--realign", opt.realign,
                   "after a cancellation, re-align the field to the principal directions "
                   "with its cones kept, at this multiple of the curvature weight (default 0 = off)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--feature-angle", opt.feature_angle_deg,
                   "dihedral angle in degrees above which an edge is a sharp feature "
                   "(default 0 = off)")
        ->check(CLI::Range(0.0, 179.999));
    app.add_option("--sliver-angle", opt.sliver_angle_deg,
                   "feature graph cleaning: two feature edges of one face meeting at less than "
                   "DEG degrees are one crease drawn twice, a face with three feature edges and "
                   "an angle over 180 - DEG a sliver cap (default " +
                       tmq::format_double(tmq::kDefaultSliverAngle) + "; 0 = no cleaning)")
        ->check(CLI::Range(0.0, 59.999));
    app.add_flag("--no-crease-strips", no_strips,
                 "feature graph cleaning without its sliver-strip rules: keep both chains of a "
                 "crease detected twice along a strip of slivers, bridge no gaps");
    app.add_flag("--no-feature-lines", no_lines, "ignore the `l` lines of an OBJ input");
    app.add_option("--stiffening-rounds", opt.stiffening_rounds,
                   "re-solves of the flip-removal loop (default 10, 0 = none)")
        ->check(CLI::Range(0, 1000));
    app.add_option("--cone-metric", opt.cone_metric,
                   "scale the Poisson energy's target per face by the flat metric of the "
                   "field's cones (the linearized conformal scale, cone_metric.h) at this "
                   "strength, 1 = full (default 0 = one scale everywhere)")
        ->check(CLI::Range(0.0, 1.0));
    app.add_option("--conformal-iterations", opt.conformal_iterations,
                   "after each solve (and each alignment's), this many local-global steps "
                   "towards the most nearly conformal map with the same constraints "
                   "(conformal_refine.h; default 0 = none)")
        ->check(CLI::Range(0, 100));
    std::string refine_target = "similarity";
    app.add_option("--conformal-target", refine_target,
                   "what those steps move each face towards: 'similarity' (the nearest "
                   "rotation and scale: a conformal map) or 'orthogonal' (the nearest "
                   "Jacobian whose u- and v-lines meet at right angles, their spacings free "
                   "within a ratio of 2: the constraints' strain goes into stretch instead "
                   "of shear; default similarity)")
        ->check(CLI::IsMember({"similarity", "orthogonal"}));
    app.add_flag("--no-weld", no_weld, "do not merge vertices with equal positions");
    app.add_flag("--stats", stats, "print statistics and times per stage on stderr");
    if (auto rc = tmq::parse_command_line(app, argc, argv)) return *rc;
    opt.use_feature_lines = !no_lines;
    opt.refine_target =
        refine_target == "orthogonal" ? tmq::RefineTarget::orthogonal : tmq::RefineTarget::similarity;
    if (opt.select_alpha > 0 && cancel_opt->count() == 0) opt.cancel_cones = tmq::kDefaultSelectCancelCones;
    opt.crease_strips = !no_strips;
    tmq::MeshReadOptions ro;
    ro.weld = !no_weld;
    tmq::TriMesh mesh = tmq::read_mesh_file(input, ro);
    mesh.uvs.clear();
    const tmq::ParamResult res = tmq::parametrize(mesh, opt);
    tmq::ObjWriteOptions wo;
    wo.share_identical_uvs = true;
    const std::string base = input.substr(input.find_last_of('/') + 1);
    wo.comment = "tmq-param: seamless parametrization of " +
                 (input == "-" ? std::string("stdin") : base) + " (" + tmq::version_string() + ")";
    tmq::write_text_atomically(output,
                               [&](std::ostream& out) { tmq::write_obj(out, res.mesh, wo); });
    if (stats)
      std::cerr << "tmq-param: statistics\n"
                << tmq::format_param_stats(res.stats) << tmq::format_param_stats_lines(res.stats);
    if (res.stats.cusps > 0)
      tmq::warn("tmq-param", std::to_string(res.stats.cusps) +
                                 " boundary sector(s) of <= 0 quarter turns left (cusps): they fold");
    if (!res.flipped.empty()) {
      std::ostringstream msg;
      msg << res.flipped.size() << " parametric triangle(s) flipped or degenerate (output written to "
          << output << "): faces";
      for (size_t i = 0; i < res.flipped.size() && i < 20; ++i)
        msg << " " << res.flipped[i];
      if (res.flipped.size() > 20) msg << " ...";
      msg << "; try --stiffening-rounds 30, a larger --edge-length, or remesh the input";
      std::cerr << "tmq-param: error: " << msg.str() << "\n";
      return static_cast<int>(tmq::ExitCode::flawed_output);
    }
    return 0;
  });
}
