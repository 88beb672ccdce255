// tmq-metrics: measurements of the pipeline's inputs and outputs.
// Each mode is a subcommand whose logic lives in its own library file
// (tools/metrics/<mode>_report.{h,cpp}); this file only parses options.
//   input   a seamless mesh before the pipeline (input_report.h)
//   tmesh   a T-mesh from tmq-trace / tmq-quantize (tmesh_report.h)
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>

#include "formats/cli.h"
#include "formats/text_io.h"
#include "tools/metrics/input_report.h"
#include "tools/metrics/tmesh_report.h"

namespace {

const char* kDescription =
    "tmq-metrics: measures the pipeline's inputs and outputs.\n"
    "Modes (subcommands):\n"
    "  input MESH.obj     is this seamless mesh usable?\n"
    "  tmesh FILE.tmesh   statistics and checks of a T-mesh (quantized or not)";

const char* kFooter =
    "Examples:\n"
    "  tmq-metrics input model.obj\n"
    "  tmq-metrics input --json model.obj | jq .cones_by_valence\n"
    "  tmq-gen cube | tmq-metrics input -\n"
    "  tmq-gen cube | tmq-trace --alpha 15 - | tmq-metrics tmesh -\n"
    "  tmq-param plain.off -o m.obj && tmq-metrics input m.obj && tmq-trace m.obj ...\n"
    "Exit codes (formats/FORMATS.md): 0 ok, 2 usage, 3 i/o, 4 parse, 5 topology,\n"
    "6 parametrization (not seamless, folds, unaligned boundary, missing UVs),\n"
    "7 a check of a quantized T-mesh failed (consistency or validity).";

const char* kInputFooter =
    "Prints counts, components with Euler characteristic and genus, boundary loops,\n"
    "feature edges (`l` lines), cones and boundary corners by valence (from the UV\n"
    "angle sums), the seam residual before and after sanitization, the sanitization\n"
    "grid and how far any UV moved, folded/degenerate UV triangles, and the boundary\n"
    "alignment; then a verdict. Defects are also printed on stderr as errors, and the\n"
    "exit code is that of the first one (6 for UV defects): 0 means the pipeline can\n"
    "use the file.\n"
    "Example: tmq-metrics input --json horse.obj";

}  // namespace

int main(int argc, char** argv) {
  return tmq::run_tool("tmq-metrics", [&]() -> int {
    CLI::App app{kDescription, "tmq-metrics"};
    app.footer(kFooter);
    app.set_version_flag("--version", tmq::version_string());
    app.require_subcommand(1);

    // --- input
    CLI::App* input = app.add_subcommand("input", "report on a seamless mesh (OBJ with v/vt; - = stdin)");
    input->footer(kInputFooter);
    std::string in_path, in_output = "-";
    bool in_json = false, in_no_weld = false;
    tmq::InputReportOptions in_opt;
    input->add_option("MESH", in_path, "seamless mesh: .obj (f v/vt), - for stdin")->required();
    input->add_flag("--json", in_json, "print the report as JSON");
    input->add_flag("--no-weld", in_no_weld, "do not merge vertices with exactly equal positions");
    input->add_flag("--allow-folds", in_opt.seamless.allow_folds,
                    "report folded/degenerate UV triangles without refusing the mesh");
    input->add_flag("--allow-unaligned-boundary", in_opt.seamless.allow_unaligned_boundary,
                    "report boundary/feature edges off the iso-lines without refusing");
    input->add_option("--seam-tolerance", in_opt.seamless.seam_tolerance,
                      "largest accepted seam residual, relative to the UV extent (default 1e-5)")
        ->check(CLI::PositiveNumber);
    input->add_option("--boundary-tolerance", in_opt.seamless.boundary_tolerance,
                      "largest accepted boundary misalignment, relative to the UV extent (default 1e-5)")
        ->check(CLI::PositiveNumber);
    input->add_option("-o,--output", in_output, "report file, - for stdout (default)");

    // --- tmesh
    CLI::App* tm = app.add_subcommand("tmesh", "statistics and checks of a T-mesh file (- = stdin)");
    tm->footer(
        "Reads the T-mesh with all invariant checks of its reader (exit 4 naming the line or element),\n"
        "prints nodes by kind, cones by valence, traces by kind and stop reason, arcs, patches, V - E + F;\n"
        "for a quantized T-mesh also the independent consistency check (opposite patch sides of equal\n"
        "q-sum) and validity check (no two cones/corners joined by zero-length arcs or collapsed\n"
        "patches), exit 7 if either fails.\n"
        "Example: tmq-trace --alpha 15 horse.obj | tmq-metrics tmesh --json -");
    std::string tm_path, tm_output = "-";
    bool tm_json = false;
    tm->add_option("TMESH", tm_path, "T-mesh file, - for stdin")->required();
    tm->add_flag("--json", tm_json, "print the report as JSON");
    tm->add_option("-o,--output", tm_output, "report file, - for stdout (default)");

    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      const int rc = app.exit(e);
      return rc == 0 ? 0 : 2;
    }

    if (input->parsed()) {
      in_opt.weld = !in_no_weld;
      const tmq::InputReport report = tmq::make_input_report(in_path, in_opt);
      tmq::write_text_atomically(in_output, [&](std::ostream& out) {
        if (in_json) tmq::write_input_report_json(out, report);
        else tmq::write_input_report_text(out, report);
      });
      for (const auto& d : report.defects)
        std::cerr << "tmq-metrics: error: " << report.file << ": " << d.message << "\n";
      return report.exit_code;
    }
    if (tm->parsed()) {
      const tmq::TMeshReport report = tmq::make_tmesh_report(tm_path);
      tmq::write_text_atomically(tm_output, [&](std::ostream& out) {
        if (tm_json) tmq::write_tmesh_report_json(out, report);
        else tmq::write_tmesh_report_text(out, report);
      });
      for (const auto& d : report.defects) std::cerr << "tmq-metrics: error: " << report.file << ": " << d << "\n";
      return report.exit_code;
    }
    return 2;
  });
}
