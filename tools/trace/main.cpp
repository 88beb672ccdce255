// tmq-trace: seamless parametrization -> motorcycle graph / T-mesh (paper, Section 3).
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>

#include "formats/cli.h"
#include "formats/cli_app.h"
#include "formats/obj_io.h"
#include "formats/seamless.h"
#include "formats/text_io.h"
#include "formats/tmesh.h"
#include "tools/trace/motorcycle_graph.h"

int main(int argc, char** argv) {
  CLI::App app{
      "tmq-trace: trace the motorcycle graph of a seamless parametrization and write its T-mesh.\n\n"
      "From every cone and boundary corner one motorcycle runs along each iso-direction. A trace does not\n"
      "stop at its first crash: it stops at the first crossing after which it has crossed, on each side,\n"
      "an earlier trace whose origin lies within ALPHA of its own direction (paper, Section 3). Boundary\n"
      "sides are traces of their own. All decisions are exact (symbolic perturbation).\n\n"
      "Example:\n"
      "  tmq-gen cube | tmq-trace --alpha 15 - -o cube.tmesh\n"
      "  tmq-trace --alpha 5 --stats horse.obj | tmq-quantize solve - -o horse-q.tmesh\n",
      "tmq-trace"};
  std::string input, output = "-";
  tmq::trace::TraceOptions opt;
  bool stats = false, no_weld = false;
  app.add_option("--alpha,-a", opt.alpha, "angle bound in degrees, in [1, 45]")
      ->required()
      ->check(CLI::Range(tmq::kAlphaMin, tmq::kAlphaMax));
  app.add_option("input", input, "seamless mesh (OBJ with per-corner UVs), '-' for stdin")->required();
  app.add_option("-o,--output", output, "T-mesh output file, '-' for stdout (default)");
  app.add_option("--cap-factor", opt.cap_factor,
                 "safety cap: a trace longer than this many UV bounding-box diagonals ends at its next "
                 "crossing, with a warning (default 1000)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--stats", stats, "print counts and timings on stderr");
  app.add_flag("--no-weld", no_weld, "do not merge vertices with identical positions");
  app.set_version_flag("--version", tmq::version_string());
  app.footer("Exit codes: 0 ok, 2 usage, 3 I/O, 4 parse, 5 topology, 6 parametrization, 7 algorithm check failed.\n"
             "Format of the output: formats/FORMATS.md, section T-mesh.");
  if (auto rc = tmq::parse_command_line(app, argc, argv)) return *rc;
  return tmq::run_tool("tmq-trace", [&] {
    tmq::MeshReadOptions ro;
    ro.weld = !no_weld;
    tmq::SeamlessMesh mesh = tmq::make_seamless_mesh(tmq::read_mesh_file(input, ro));
    tmq::trace::TraceStats st;
    tmq::TMesh t = tmq::trace::build_tmesh(mesh, opt, &st);
    for (size_t i = 0; i < st.warnings.size() && i < 10; ++i) tmq::warn("tmq-trace", st.warnings[i]);
    if (st.warnings.size() > 10)
      tmq::warn("tmq-trace", "... and " + std::to_string(st.warnings.size() - 10) + " more traces ended by the cap");
    tmq::write_text_atomically(output, [&](std::ostream& o) { tmq::write_tmesh(o, t); });
    if (stats) {
      std::cerr << "tmq-trace: cones " << st.cones << ", corners " << st.corners << ", traces "
                << st.motorcycles + st.boundary_traces + st.feature_traces << " (" << st.motorcycles << " motorcycles, "
                << st.boundary_traces << " boundary, " << st.feature_traces << " feature), nodes " << st.nodes << ", arcs " << st.arcs << ", patches "
                << st.patches << ", face visits " << st.segments << ", capped " << st.capped << "\n"
                << "tmq-trace: time trace " << tmq::format_double(st.trace_ms) << " ms, build "
                << tmq::format_double(st.build_ms) << " ms\n";
    }
    return 0;
  });
}
