// tmq-embed: quantized T-mesh + seamless mesh -> conforming quad layout on the
// surface (paper, Section 6), written as a layout file and OBJ curves.
#include <CLI/CLI.hpp>
#include <iostream>

#include "formats/cli.h"
#include "formats/layout.h"
#include "formats/obj_io.h"
#include "formats/seamless.h"
#include "formats/text_io.h"
#include "formats/tmesh.h"
#include "tools/embed/embed.h"
#include "tools/embed/outputs.h"

int main(int argc, char** argv) {
  CLI::App app{
      "tmq-embed: make the quantized T-mesh an explicit conforming quad layout on the surface.\n\n"
      "The quantization's coarse quad mesh gives the layout combinatorially (zero arcs collapsed, T-junctions\n"
      "extended: its base complex); every separatrix is then embedded as the straight segment in the input\n"
      "parametrization along its homotopy class, traced exactly through the triangles. Checks: every patch\n"
      "four-sided, no T-junction, arcs meet only at nodes, cones = irregular nodes, d_max <= alpha (exit 7).\n\n"
      "Example:\n"
      "  tmq-gen cube > cube.obj\n"
      "  tmq-trace --alpha 15 cube.obj | tmq-quantize solve - | tmq-embed - cube.obj -o cube.layout --curves-obj cube-curves.obj\n",
      "tmq-embed"};
  std::string tmesh_path, mesh_path, output = "-", curves_obj, prefix;
  bool stats = false, no_weld = false;
  double alpha = 0;
  app.add_option("tmesh", tmesh_path, "quantized T-mesh (tmq-quantize solve), '-' for stdin")->required();
  app.add_option("mesh", mesh_path, "the seamless mesh it was traced from (OBJ)")->required();
  app.add_option("-o,--output", output, "layout file, '-' for stdout (default)");
  app.add_option("--curves-obj", curves_obj, "write the layout curves as OBJ polylines ('l')");
  app.add_option("--prefix", prefix, "write PREFIX.layout and PREFIX-curves.obj (instead of -o / --curves-obj)");
  app.add_option("--alpha", alpha, "bound for d_max in degrees (default: the T-mesh's alpha)")->check(CLI::Range(0.0, 45.0));
  app.add_flag("--stats", stats, "print counts and timings on stderr");
  app.add_flag("--no-weld", no_weld, "do not merge vertices with identical positions");
  app.set_version_flag("--version", tmq::version_string());
  app.footer("Exit codes: 0 ok, 2 usage, 3 I/O, 4 parse, 5 topology, 6 parametrization, 7 a layout check failed\n"
             "(nothing is written). Formats: formats/FORMATS.md, sections Layout and tmq-embed outputs.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  if (!prefix.empty()) {
    output = prefix + ".layout";
    if (curves_obj.empty()) curves_obj = prefix + "-curves.obj";
  }
  return tmq::run_tool("tmq-embed", [&] {
    if (tmesh_path == "-" && mesh_path == "-") throw tmq::UsageError("the T-mesh and the mesh cannot both be stdin");
    tmq::TMesh t = tmq::read_tmesh(tmq::read_text_file(tmesh_path), tmesh_path);
    tmq::MeshReadOptions ro;
    ro.weld = !no_weld;
    tmq::SeamlessMesh mesh = tmq::make_seamless_mesh(tmq::read_mesh_file(mesh_path, ro));
    if (alpha > 0 && alpha < t.alpha)
      throw tmq::UsageError("--alpha " + tmq::format_double(alpha) + " is below the alpha the T-mesh was traced with (" +
                            tmq::format_double(t.alpha) + ")");
    tmq::embed::EmbedOptions opt;
    opt.alpha = alpha;
    tmq::embed::EmbedStats st;
    tmq::embed::EmbedResult r = tmq::embed::embed_layout(t, mesh, opt, &st);
    r.layout.tmesh = tmesh_path;
    r.layout.input = mesh_path;
    tmq::write_text_atomically(output, [&](std::ostream& o) { tmq::write_layout(o, r.layout); });
    if (!curves_obj.empty())
      tmq::write_text_atomically(curves_obj, [&](std::ostream& o) { tmq::embed::write_curves_obj(o, r.layout); });
    if (stats) {
      auto D = tmq::format_double;
      std::cerr << "tmq-embed: stats: cells " << st.cells << "\n"
                << "tmq-embed: stats: patches " << st.patches << "\n"
                << "tmq-embed: stats: separatrices " << st.separatrices << "\n"
                << "tmq-embed: stats: nodes " << st.nodes << "\n"
                << "tmq-embed: stats: crossings " << st.crossings << "\n"
                << "tmq-embed: stats: arcs " << st.arcs << "\n"
                << "tmq-embed: stats: d_max " << D(st.d_max) << "\n"
                << "tmq-embed: stats: d_mean " << D(st.d_mean) << "\n"
                << "tmq-embed: stats: combinatorial_ms " << D(st.combinatorial_ms) << "\n"
                << "tmq-embed: stats: embedding_ms " << D(st.embedding_ms) << "\n";
    }
    return 0;
  });
}
