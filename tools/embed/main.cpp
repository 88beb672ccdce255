// tmq-embed: quantized T-mesh + seamless mesh -> conforming quad layout on the
// surface (paper, Section 6), written as a layout file and OBJ curves.
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <string>
#include <string_view>

#include "formats/cli.h"
#include "formats/cli_app.h"
#include "formats/errors.h"
#include "formats/layout.h"
#include "formats/obj_io.h"
#include "formats/seamless.h"
#include "formats/text_io.h"
#include "formats/tmesh.h"
#include "tools/embed/embed.h"
#include "tools/embed/outputs.h"
#include "tools/embed/embed_run.h"
#include "tools/embed/quad_pipeline.h"

int main(int argc, char** argv) {
  CLI::App app{
      "tmq-embed: make the quantized T-mesh an explicit conforming quad layout on the surface.\n\n"
      "The quantization's coarse quad mesh gives the layout combinatorially (zero arcs collapsed, T-junctions\n"
      "extended: its base complex); every separatrix is then embedded as the straight segment in the input\n"
      "parametrization along its homotopy class, traced exactly through the triangles (bent through a mesh\n"
      "vertex next to a cone the segment passes on the wrong side; one ending on the boundary follows its\n"
      "iso-line, or where that misses the boundary arc the layout ends it on, goes straight to a point of\n"
      "that arc, with the deviation of that displacement; where a patch corner at a cone spans 170\n"
      "degrees or more on the surface, separatrix ends there are moved onto other mesh edges of the cone,\n"
      "with the same deviation (bent round cones the moved piece would pass on the wrong side), and where\n"
      "it is still that wide the separatrices round the cone are redrawn through a map of a disk round it\n"
      "onto itself that turns the ends to split the surface angle in proportion to the chart angles (same\n"
      "crossings, same deviation); ends that would share a cone's edge\n"
      "of UV length 0 (a strip of width 0) leave the cone on its two sides instead, back on their old lines\n"
      "right after the strip (their other ends unchanged); where that or the quad\n"
      "mesh fails, all of it is repeated on the input subdivided 1 to 4 once, and the layout written on the\n"
      "input; where that fails too, by the chord route: every separatrix through the grid points where it\n"
      "meets the T-mesh arcs, made vertices of a finer mesh, straight inside each T-mesh patch, so no straight\n"
      "segment in its homotopy class is needed); where that fails too, every edge at a cone with another\n"
      "singular vertex too close for the disk is split near the cone (the same parametrization) and the\n"
      "chord route is tried again with those points made vertices too, and last the straight route on the input with only those points made vertices. Checks: every patch four-sided, its corners at cones convex\n"
      "on the surface, no T-junction, arcs meet only at nodes, cones = irregular nodes, d_max <= alpha, and\n"
      "with a quad output no inverted quad (exit 7; at a cone of valence 1 the patch corner's 2 x 2 grid cells\n"
      "are written as 3 quads round a new vertex, since no quad vertex of valence 1 is valid: a fold block).\n"
      "A separatrix that fails the first two is named:\n"
      "tmq-quantize solve --mesh MESH separates its ends and solves again.\n\n"
      "Example:\n"
      "  tmq-gen icosa > icosa.obj\n"
      "  tmq-trace --alpha 15 icosa.obj | tmq-quantize solve - --mesh icosa.obj | tmq-embed - icosa.obj --prefix icosa --stats\n"
      "  (writes icosa.layout, icosa-curves.obj, icosa-quads.obj, icosa-split.ply)\n",
      "tmq-embed"};
  std::string tmesh_path, mesh_path, output = "-", curves_obj, prefix, quads_obj, ply;
  long quads = 0;
  std::string edge_length;  // as given; its number and whether it ends in % (edge_share) below
  double edge_value = 0;
  bool edge_share = false;
  bool stats = false, no_weld = false, chord_route = false, chart_param = false, param_dirichlet = false,
       keep_layout = false;
  int relax_passes = 0, param_reweights = tmq::embed::LayoutParamEnergy{}.reweights;
  double alpha = 0;
  app.add_option("tmesh", tmesh_path, "quantized T-mesh (tmq-quantize solve), '-' for stdin")->required();
  app.add_option("mesh", mesh_path, "the seamless mesh it was traced from (OBJ)")->required();
  app.add_option("-o,--output", output, "layout file, '-' for stdout (default)");
  app.add_option("--curves-obj", curves_obj, "write the layout curves as OBJ polylines ('l')");
  app.add_option("--quads-obj", quads_obj, "write the layout-aligned quad mesh as OBJ (groups patch_<id>)");
  app.add_option("--ply", ply, "write the mesh split along the layout as PLY, coloured per patch");
  app.add_option("--prefix", prefix,
                 "write PREFIX.layout, PREFIX-curves.obj, PREFIX-quads.obj and PREFIX-split.ply "
                 "(each unless given explicitly)");
  auto* oq = app.add_option("--quads", quads, "quad mesh density: about N quads (default: half the input's triangles; a quad inverted as sampled is mended by moving its corners on the surface, and finer, with a warning, where that fails)")
                 ->check(CLI::PositiveNumber);
  app.add_option("--edge-length", edge_length,
                 "quad mesh density: about this 3D edge length, or with a % sign that share of the input's "
                 "bounding-box diagonal (1%: about the density of the paper's quad meshes, whose MSJ_avg its "
                 "tables give) (inverted quads mended, else finer, as for --quads)")
      ->check([&](const std::string& s) -> std::string {  // parsed once, here
        edge_share = !s.empty() && s.back() == '%';
        if (!tmq::parse_double(edge_share ? std::string_view(s).substr(0, s.size() - 1) : std::string_view(s),
                               edge_value) ||
            !(edge_value > 0) || !std::isfinite(edge_value))
          return "must be a positive number, or one followed by % (got '" + s + "')";
        return {};
      })
      ->excludes(oq);
  app.add_option("--alpha", alpha, "bound for d_max in degrees, in [1, 45] (default: the T-mesh's alpha)")
      ->check(CLI::Range(tmq::kAlphaMin, tmq::kAlphaMax));
  app.add_flag("--stats", stats, "print counts and timings on stderr");
  app.add_flag("--chord-route", chord_route,
               "embed by the chord route at once (every separatrix a chain of straight chords of the T-mesh "
               "patches), not only where the straight route fails");
  app.add_flag("--chart-param", chart_param,
               "map every patch onto its rectangle on its own (mean-value weights of the chart, each arc spread by its "
               "UV arc length), not by the parametrization of the whole layout optimized for the quads");
  auto* rw = app.add_option("--param-reweights", param_reweights,
                             "of the layout's optimized parametrization: its energy (su |grad u|^2 + sv |grad v|^2 per "
                             "triangle, weights from the patch's aspect on the surface, so that a grid's spacing costs "
                             "nothing and only its angles do) reweighted N times towards each triangle's own aspect, one "
                             "more solve each (default " + std::to_string(param_reweights) + ")")
                 ->check(CLI::Range(0, tmq::embed::kMaxReweights));
  app.add_flag("--param-dirichlet", param_dirichlet,
               "of the layout's optimized parametrization: the plain Dirichlet energy (weights 1, no reweighting)")
      ->excludes(rw);
  app.add_option("--relax-passes", relax_passes,
                 "relax the separatrices on the surface in up to N passes (default 0: off): each arc redrawn as a level "
                 "line of the cotangent-harmonic map of its two patches where that samples better quads there, a pass "
                 "kept only if the quads' MSJ_avg rises and their minimum does not fall (same nodes, crossings, homotopy "
                 "classes and d); costs several "
                 "times the quad mesh's time")
      ->check(CLI::Range(0, 10));
  app.add_flag("--keep-layout", keep_layout,
               "where no route gives a quad mesh without inverted quads but one embeds the layout: write that "
               "layout (and --curves-obj) as a run without --quads-obj / --ply would, no quad mesh or PLY, and "
               "exit 8 with the quad mesh's error as a warning (default: exit 7, nothing written)");
  app.add_flag("--no-weld", no_weld, "do not merge vertices with identical positions");
  app.set_version_flag("--version", tmq::version_string());
  app.footer("Exit codes: 0 ok, 2 usage, 3 I/O, 4 parse, 5 topology, 6 parametrization, 7 a layout check failed\n"
             "(nothing is written), 8 with --keep-layout: the layout written, no quad mesh. Formats: formats/FORMATS.md, sections Layout and tmq-embed outputs.");
  if (auto rc = tmq::parse_command_line(app, argc, argv)) return *rc;
  if (!prefix.empty()) {
    if (output == "-") output = prefix + ".layout";
    if (curves_obj.empty()) curves_obj = prefix + "-curves.obj";
    if (quads_obj.empty()) quads_obj = prefix + "-quads.obj";
    if (ply.empty()) ply = prefix + "-split.ply";
  }
  return tmq::run_tool("tmq-embed", [&] {
    if (tmesh_path == "-" && mesh_path == "-") throw tmq::UsageError("the T-mesh and the mesh cannot both be stdin");
    tmq::TMesh t = tmq::read_tmesh(tmq::read_text_file(tmesh_path), tmesh_path);
    if (!t.quantized())
      throw tmq::ParseError("the T-mesh is not quantized (its arcs have no q): run tmq-quantize solve on it first", tmesh_path);
    tmq::MeshReadOptions ro;
    ro.weld = !no_weld;
    tmq::SeamlessMesh mesh = tmq::make_seamless_mesh(tmq::read_mesh_file(mesh_path, ro));
    if (alpha > 0 && alpha < t.alpha)
      throw tmq::UsageError("--alpha " + tmq::format_double(alpha) + " is below the alpha the T-mesh was traced with (" +
                            tmq::format_double(t.alpha) + ")");
    tmq::embed::EmbedOptions opt;
    opt.alpha = alpha;
    opt.split_corners = true;
    opt.chord_route_only = chord_route;
    // the quad mesh first: an inverted quad is an error and nothing is written
    const bool want_quads = !quads_obj.empty() || !ply.empty();
    tmq::embed::QuadOptions qopt;
    qopt.target_quads = quads;
    if (!edge_length.empty()) {
      qopt.edge_length = edge_share ? edge_value / 100 * tmq::embed::bounding_box_diagonal(mesh) : edge_value;
      if (!(qopt.edge_length > 0))
        throw tmq::UsageError("--edge-length " + edge_length + ": the mesh's bounding box has no extent");
    }
    qopt.optimize_param = !chart_param;
    qopt.relax_passes = relax_passes;
    qopt.param_energy.patch_aspect = !param_dirichlet;
    qopt.param_energy.reweights = param_dirichlet ? 0 : param_reweights;
    qopt.keep_layout = keep_layout;
    tmq::embed::EmbedRun run = tmq::embed::run_embed(t, mesh, opt, want_quads ? &qopt : nullptr);
    // --keep-layout where only the quads failed: the layout alone, as without quad outputs
    const bool no_quads = !run.quads_failed.empty();
    if (no_quads)
      tmq::warn("tmq-embed", "no quad mesh (" + quads_obj + (quads_obj.empty() || ply.empty() ? "" : ", ") + ply +
                                 " not written; the layout written, --keep-layout): " + run.quads_failed);
    const bool with_quads = want_quads && !no_quads;
    tmq::embed::EmbedResult& r = run.embedded;
    const tmq::embed::EmbedStats& st = run.stats;
    const tmq::embed::QuadStats& qs = run.quad_stats;
    const tmq::embed::QuadOutputs& qo = run.quads;
    r.layout.tmesh = tmesh_path;
    r.layout.input = mesh_path;
    if (run.subdivisions > 0)
      tmq::warn("tmq-embed", "embedded on the input subdivided " + std::to_string(run.subdivisions) +
                                 " time(s) (1 to 4 at the edge midpoints, the same parametrization): on the input, " +
                                 run.subdivided_because);
    if (run.chord_route && !chord_route)
      tmq::warn("tmq-embed", "embedded by the chord route (every separatrix a chain of straight chords of the T-mesh "
                             "patches, on the input with their " + std::to_string(run.chord_points) +
                             " grid points made vertices" +
                             (run.ring_points > 0 ? " and " + std::to_string(run.ring_points) +
                                                        " points on the edges at cones with another singular vertex close by"
                                                  : std::string()) +
                             (run.chord_ends_along ? std::string("; the layout nodes' points chosen for first and last pieces along "
                                                                 "the separatrices' directions at their cones, as by length the chord route failed")
                                                   : std::string()) +
                             (run.chord_turns ? std::string(", and so that no separatrix turns by more than 45 degrees at a "
                                                            "node where it can avoid it (a node also between its grid points across a strip of quantized "
                                                            "width 0), as without that it failed too")
                                              : std::string()) +
                             "): the straight route failed: " + run.chord_because);
    if (!run.ring_because.empty())
      tmq::warn("tmq-embed", "embedded by the straight route on the input with " + std::to_string(run.ring_points) +
                                 " points on the edges at cones with another singular vertex close by made vertices "
                                 "(room for the corner bends there): " + run.ring_because);
    if (with_quads) {
      if (qs.flipped_triangles > 0)
        tmq::warn("tmq-embed", std::to_string(qs.flipped_triangles) +
                                   " triangles of the patch maps are flipped (the quads are checked and fine)");
      if (qs.k > qs.k_asked)
        tmq::warn("tmq-embed", "quad resolution raised from " + std::to_string(qs.k_asked) + " to " +
                                   std::to_string(qs.k) + " per unit: at " + std::to_string(qs.k_asked) + ", " +
                                   qs.raised_because);
    }
    // all outputs or none (formats/output.h)
    tmq::OutputSet out;
    out.add(output, [&](std::ostream& o) { tmq::write_layout(o, r.layout); });
    if (with_quads && !quads_obj.empty()) out.add(quads_obj, [&](std::ostream& o) { tmq::embed::write_quads_obj(o, qo.quads); });
    if (with_quads && !ply.empty()) out.add(ply, [&](std::ostream& o) { tmq::embed::write_split_ply(o, qo.split); });
    if (!curves_obj.empty()) out.add(curves_obj, [&](std::ostream& o) { tmq::embed::write_curves_obj(o, r.layout); });
    out.commit();
    if (stats) {
      auto D = tmq::format_double;
      std::cerr << "tmq-embed: stats: cells " << st.cells << "\n"
                << "tmq-embed: stats: patches " << st.patches << "\n"
                << "tmq-embed: stats: separatrices " << st.separatrices << "\n"
                << "tmq-embed: stats: nodes " << st.nodes << "\n"
                << "tmq-embed: stats: crossings " << st.crossings << "\n"
                << "tmq-embed: stats: bent_separatrices " << st.bent << "\n"
                << "tmq-embed: stats: boundary_ends_moved " << st.boundary_ends_moved << "\n"
                << "tmq-embed: stats: split_corner_ends " << st.split_ends << "\n"
                << "tmq-embed: stats: subdivisions " << run.subdivisions << "\n"
                << "tmq-embed: stats: chord_route " << (run.chord_route ? 1 : 0) << "\n"
                << "tmq-embed: stats: chord_points " << run.chord_points << "\n"
                << "tmq-embed: stats: chord_ends_along " << (run.chord_ends_along ? 1 : 0) << "\n"
                << "tmq-embed: stats: chord_turns " << (run.chord_turns ? 1 : 0) << "\n"
                << "tmq-embed: stats: ring_points " << run.ring_points << "\n"
                << "tmq-embed: stats: arcs " << st.arcs << "\n"
                << "tmq-embed: stats: d_max " << D(st.d_max) << "\n"
                << "tmq-embed: stats: d_mean " << D(st.d_mean) << "\n"
                << "tmq-embed: stats: combinatorial_ms " << D(st.combinatorial_ms) << "\n"
                << "tmq-embed: stats: embedding_ms " << D(st.embedding_ms) << "\n";
      if (with_quads)
        std::cerr << "tmq-embed: stats: quad_resolution " << qs.k << "\n"
                  << "tmq-embed: stats: quad_resolution_asked " << qs.k_asked << "\n"
                  << "tmq-embed: stats: quads " << qs.quads << "\n"
                  << "tmq-embed: stats: quad_vertices " << qs.vertices << "\n"
                  << "tmq-embed: stats: split_faces " << qs.split_faces << "\n"
                  << "tmq-embed: stats: msj_avg " << D(qs.msj_avg) << "\n"
                  << "tmq-embed: stats: msj_min " << D(qs.msj_min) << "\n"
                  << "tmq-embed: stats: flipped_map_triangles " << qs.flipped_triangles << "\n"
                  << "tmq-embed: stats: inverted_sampled " << qs.inverted_sampled << "\n"
                  << "tmq-embed: stats: mended_vertices " << qs.mended_vertices << "\n"
                  << "tmq-embed: stats: fold_blocks " << qs.fold_blocks << "\n"
                  << "tmq-embed: stats: split_ms " << D(qs.split_ms) << "\n"
                  << "tmq-embed: stats: param_unknowns " << qs.param_unknowns << "\n"
                  << "tmq-embed: stats: param_arcs_blended " << qs.param_arcs_blended << "\n"
                  << "tmq-embed: stats: param_patches_blended " << qs.param_patches_blended << "\n"
                  << "tmq-embed: stats: param_reweights " << qs.param_reweights << "\n"
                  << "tmq-embed: stats: param_orthogonality " << D(qs.param_orthogonality) << "\n"
                  << "tmq-embed: stats: param_weighted_kept " << qs.param_weighted_kept << "\n"
                  << "tmq-embed: stats: param_ms " << D(qs.param_ms) << "\n"
                  << "tmq-embed: stats: sample_ms " << D(qs.sample_ms) << "\n"
                  << "tmq-embed: stats: relax_passes_kept " << run.relax.passes_kept << "\n"
                  << "tmq-embed: stats: relax_arcs_moved " << run.relax.arcs_moved << "\n"
                  << "tmq-embed: stats: relax_msj_before " << D(run.relax.msj_before) << "\n"
                  << "tmq-embed: stats: relax_ms " << D(run.relax.ms) << "\n";
    }
    return no_quads ? static_cast<int>(tmq::ExitCode::flawed_output) : 0;
  });
}
