// tmq-quantize: the quantization ILP of a T-mesh (paper Sections 4-5):
// emit it as an LP file, solve it with lp_solve, or apply a solution.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "formats/cli.h"
#include "formats/cli_app.h"
#include "formats/errors.h"
#include "formats/obj_io.h"
#include "formats/seamless.h"
#include "formats/quantization_check.h"
#include "formats/text_io.h"
#include "formats/timing.h"
#include "formats/tmesh.h"
#include "tools/quantize/apply.h"
#include "tools/quantize/ilp_builder.h"
#include "tools/quantize/lp_writer.h"
#include "tools/quantize/mps_writer.h"
#include "tools/quantize/quantize.h"

namespace {

const char* kTool = "tmq-quantize";

const char* kDescription =
    "tmq-quantize: the integer program of the T-mesh quantization (paper, Sections 4-5).\n"
    "One integer variable per class of arcs that consistency forces equal, consistency\n"
    "rows where a patch side has several arcs, one >= 1 row per trace (its shortest\n"
    "validity/layout prefix; alpha = 0 for boundary and feature traces), objective\n"
    "sum of l_perp * q. The LP file is lp_solve's LP format, readable and editable.\n"
    "--objective qgp --edge-length L: the QGP baseline of the paper's Section 7.1\n"
    "instead (minimise the sum over arcs of |q - length / L|, no layout rows).\n";

const char* kFooter =
    "Subcommands:\n"
    "  emit  IN.tmesh [-o OUT.lp] [--mps OUT.mps]   write the ILP (LP text; MPS for CBC, GLPK, ...)\n"
    "  solve IN.tmesh [-o OUT.tmesh] [--mesh MESH.obj] [--lp EDITED.lp] [--time-limit S]\n"
    "        [--solver cbc|lp_solve|cbc-program] [--write-lp SOLVED.lp] [--no-layout-rows]\n"
    "                                               solve (CBC library by default) and write the\n"
    "                                               quantized T-mesh (q on every arc); then build\n"
    "                                               the solution's layout and, while a separatrix\n"
    "                                               deviates more than alpha (with --mesh: or has no\n"
    "                                               straight segment in its homotopy class, where\n"
    "                                               tmq-embed's default run refuses it too), add a\n"
    "                                               separation row S<k>_n<from>_n<to> and solve again\n"
    "  apply IN.tmesh SOLUTION [-o OUT.tmesh]       quantize with a solution computed elsewhere:\n"
    "                                               `lp_solve -S3 FILE.lp` output, a CBC solution\n"
    "                                               file, or plain `name value` lines\n"
    "  baseline IN.tmesh [-o OUT.tmesh]             the all-positive baseline of Section 5.1 (every\n"
    "                                               arc >= 1, consistent): feasible for every row,\n"
    "                                               a valid but dense layout (checked)\n"
    "\n"
    "Examples:\n"
    "  tmq-gen cube > cube.obj\n"
    "  tmq-trace --alpha 15 cube.obj | tmq-quantize solve - --mesh cube.obj -o cube.q.tmesh\n"
    "  tmq-quantize emit cube.tmesh -o cube.lp        # edit cube.lp by hand, then:\n"
    "  lp_solve -S3 cube.lp > cube.sol && tmq-quantize apply cube.tmesh cube.sol -o cube.q.tmesh\n"
    "  tmq-quantize emit cube.tmesh --mps cube.mps -o cube.lp\n"
    "  tmq-quantize solve cube.tmesh --objective qgp --edge-length 0.5 -o cube.qgp.tmesh\n"
    "  cbc cube.mps solve solu cube.sol && tmq-quantize apply cube.tmesh cube.sol -o cube.q.tmesh\n"
    "\n"
    "Every output is checked (formats/quantization_check.h): opposite patch sides have equal\n"
    "q-sums, and no two cones/corners coincide (no zero-length connection between them).\n"
    "\n"
    "Exit codes: 0 optimal, 2 usage, 3 I/O, 4 parse error (T-mesh, LP or solution, with line),\n"
    "7 check failed on an emitted model (a bug), 8 output written but inconsistent or invalid\n"
    "(hand-edited LP or solution), 9 time limit hit: best solution written (sub-optimal),\n"
    "10 infeasible, 11 unbounded, 12 time limit hit without any solution, 13 numerical\n"
    "failure (see formats/FORMATS.md).";

using tmq::Clock;
using tmq::ms_since;

std::string ms(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", x);
  return buf;
}

void stat(const std::string& key, const std::string& value) {
  std::cerr << kTool << ": stats: " << key << " " << value << "\n";
}

void model_stats(const tmq::IlpModel& m) {
  using tmq::RowKind;
  stat("arcs", std::to_string(m.n_arcs));
  stat("traces", std::to_string(m.n_traces));
  stat("patches", std::to_string(m.n_patches));
  stat("alpha", tmq::format_double(m.alpha));
  stat("objective_kind", tmq::to_string(m.objective));
  if (m.objective == tmq::Objective::qgp) {
    stat("edge_length", tmq::format_double(m.edge_length));
    stat("deviation_columns", std::to_string(m.deviation.size()));
  }
  stat("variables", std::to_string(m.vars.size()));
  stat("rows", std::to_string(m.rows.size()));
  stat("rows_consistency", std::to_string(m.count(RowKind::consistency)));
  stat("rows_validity", std::to_string(m.count(RowKind::validity)));
  stat("rows_layout", std::to_string(m.count(RowKind::layout)));
  stat("rows_end", std::to_string(m.count(RowKind::end)));
  stat("rows_separation", std::to_string(m.count(RowKind::separation)));
  stat("traces_without_row", std::to_string(m.traces_without_row));
  stat("consistency_cancelled", std::to_string(m.dropped_consistency));
}

tmq::TMesh load(const std::string& path) { return tmq::read_tmesh(tmq::read_text_file(path), path); }

// Prints the defects; returns whether the quantization is consistent and valid.
bool report_check(const tmq::TMesh& t, const tmq::QuantizationReport& r) {
  for (const std::string& line : tmq::describe_defects(t, r)) tmq::warn(kTool, line);
  return r.ok();
}

void warn_unknown(const std::vector<std::string>& unknown, const std::string& where) {
  if (unknown.empty()) return;
  std::string s;
  for (size_t i = 0; i < unknown.size() && i < 5; ++i) s += (i ? ", " : "") + unknown[i];
  if (unknown.size() > 5) s += ", ...";
  tmq::warn(kTool, std::to_string(unknown.size()) + " name(s) in " + where +
                       " are no variable of this T-mesh and were ignored: " + s);
}

void warn_violated(const tmq::IlpModel& m, const std::vector<int>& rows) {
  if (rows.empty()) return;
  std::string s;
  for (size_t i = 0; i < rows.size() && i < 8; ++i) s += (i ? ", " : "") + m.rows[rows[i]].name;
  if (rows.size() > 8) s += ", ...";
  tmq::warn(kTool, "the solution violates " + std::to_string(rows.size()) +
                       " row(s) of the ILP emitted for this T-mesh (hand edit?): " + s);
}

}  // namespace

int main(int argc, char** argv) {
  return tmq::run_tool(kTool, [&]() -> int {
    CLI::App app{kDescription, kTool};
    app.footer(kFooter);
    app.set_version_flag("--version", tmq::version_string());
    app.require_subcommand(1);

    std::string input, output = "-", mps, lp_in, lp_out, solution;
    double alpha = 0, time_limit = 0;
    bool stats = false;

    auto* emit = app.add_subcommand("emit", "write the ILP as an lp_solve LP file (and optionally MPS)");
    emit->add_option("IN", input, "T-mesh file (.tmesh), - for stdin")->required();
    emit->add_option("-o,--output", output, "LP file to write, - for stdout (default)");
    emit->add_option("--mps", mps, "also write the model as free MPS to this file");
    emit->add_option("--alpha", alpha, "angle bound in degrees, in [1, 45], at least the T-mesh's (default: the T-mesh's)")
        ->check(CLI::Range(tmq::kAlphaMin, tmq::kAlphaMax));
    emit->add_flag("--stats", stats, "print sizes and timings on stderr");

    auto* solve = app.add_subcommand("solve", "solve the ILP (CBC library by default) and write the quantized T-mesh");
    solve->add_option("IN", input, "T-mesh file (.tmesh), - for stdin")->required();
    solve->add_option("-o,--output", output, "quantized T-mesh to write, - for stdout (default)");
    solve->add_option("--alpha", alpha, "angle bound in degrees, in [1, 45], at least the T-mesh's (default: the T-mesh's)")
        ->check(CLI::Range(tmq::kAlphaMin, tmq::kAlphaMax));
    solve->add_option("--time-limit", time_limit,
                      "seconds (fractions allowed, wall clock); on time-out the best solution is written with its gap "
                      "(exit 9); solves over 3 s print progress on stderr")
        ->check(CLI::PositiveNumber);
    solve->add_option("--lp", lp_in, "solve this (hand-edited) LP file instead of the emitted one");
    std::string solver = "cbc";
    solve->add_option("--solver", solver,
                      "cbc (the CBC library, default; in a child process, solved again without preprocessing if CBC aborts), lp_solve (the lp_solve library; slow on "
                      "large T-meshes) or cbc-program (runs the cbc program on the MPS export); all solve the "
                      "same LP text")
        ->check(CLI::IsMember({"cbc", "lp_solve", "cbc-program"}));
    solve->add_option("--write-lp", lp_out, "also write the solved LP text (with its separation rows) to this file");
    std::string mesh_path;
    solve->add_option("--mesh", mesh_path,
                      "the seamless mesh the T-mesh was traced from: also separate the ends of separatrices that "
                      "cannot be embedded as a straight segment in their homotopy class, where tmq-embed's default run "
                      "(layout and quad mesh) refuses the solution too (that run also checks a layout embedded straight but "
                      "with a patch corner reflex on the surface between its separatrices' iso-lines)");
    int max_rounds = 50;
    solve->add_option("--max-rounds", max_rounds, "at most this many separation rounds (default 50; 0: solve the paper's ILP only, the layout is not checked)")
        ->check(CLI::NonNegativeNumber);
    bool no_layout_rows = false;
    solve->add_flag("--no-layout-rows", no_layout_rows,
                    "ablation: no layout rows (4) for motorcycle traces, only validity rows (as at alpha 45); "
                    "only the separation rounds bound the deviation by alpha (not with --max-rounds 0 or --lp)");
    solve->add_flag("--stats", stats, "print sizes and timings on stderr");

    auto* apply = app.add_subcommand("apply", "write the T-mesh quantized by a solution computed elsewhere");
    apply->add_option("IN", input, "T-mesh file (.tmesh), - for stdin")->required();
    apply->add_option("SOLUTION", solution, "lp_solve -S3/-S4 output, CBC solution file or `name value` lines")
        ->required();
    apply->add_option("-o,--output", output, "quantized T-mesh to write, - for stdout (default)");
    apply->add_flag("--stats", stats, "print sizes on stderr");

    auto* base = app.add_subcommand("baseline", "write the all-positive baseline quantization of Section 5.1");
    base->add_option("IN", input, "T-mesh file (.tmesh), - for stdin")->required();
    base->add_option("-o,--output", output, "quantized T-mesh to write, - for stdout (default)");
    base->add_flag("--stats", stats, "print sizes and timings on stderr");

    std::string objective = "paper";
    double edge_length = 0;
    for (CLI::App* sub : {emit, solve, apply}) {
      sub->add_option("--objective", objective,
                      "paper (Equation 5 with the layout rows, default) or qgp (the QGP baseline of Section 7.1: "
                      "minimise the sum over arcs of |q - length / L|, no layout rows for motorcycles; needs "
                      "--edge-length)")
          ->check(CLI::IsMember({"paper", "qgp"}));
      sub->add_option("--edge-length", edge_length, "qgp: the target edge length L in parametric units (> 0)")
          ->check(CLI::PositiveNumber);
    }

    if (auto rc = tmq::parse_command_line(app, argc, argv)) return *rc;
    if (input == "-" && solution == "-") throw tmq::UsageError("IN and SOLUTION cannot both be stdin");
    tmq::IlpOptions ilp;
    if (alpha > 0) ilp.alpha = alpha;
    if (no_layout_rows) {
      if (max_rounds == 0 || !lp_in.empty())
        throw tmq::UsageError("--no-layout-rows leaves the deviation to the separation rounds: it needs them "
                              "(not --max-rounds 0) and the emitted ILP (not --lp)");
      ilp.layout_rows = false;
    }
    if (objective == "qgp") {
      if (edge_length <= 0) throw tmq::UsageError("--objective qgp needs --edge-length L (parametric units, > 0)");
      ilp.objective = tmq::Objective::qgp;
      ilp.edge_length = edge_length;
    } else if (edge_length > 0) {
      throw tmq::UsageError("--edge-length is for --objective qgp only");
    }

    auto t0 = Clock::now();
    tmq::TMesh t = load(input);
    const double read_ms = ms_since(t0);

    if (*emit) {
      auto t1 = Clock::now();
      tmq::IlpModel m = tmq::build_ilp(t, ilp, input);
      const double build_ms = ms_since(t1);
      auto t2 = Clock::now();
      tmq::OutputSet out;  // the LP and the MPS file, both or none
      out.add(output, [&](std::ostream& o) { tmq::write_lp_text(o, m, t); });
      if (!mps.empty()) out.add(mps, [&](std::ostream& o) { tmq::write_mps_text(o, m); });
      out.commit();
      const double write_ms = ms_since(t2);
      if (stats) {
        model_stats(m);
        stat("read_ms", ms(read_ms));
        stat("build_ms", ms(build_ms));
        stat("write_ms", ms(write_ms));
      }
      return 0;
    }

    if (t.arcs.empty()) {
      // Nothing to quantize (no cones, no corners: no motorcycle graph).
      tmq::warn(kTool, "the T-mesh has no arcs: nothing to quantize; it is written unchanged");
      tmq::write_text_atomically(output, [&](std::ostream& o) { tmq::write_tmesh(o, t); });
      return 0;
    }

    if (*base) {
      const tmq::BaselineRun run = tmq::run_baseline(t, input, ilp);
      tmq::write_text_atomically(output, [&](std::ostream& o) { tmq::write_tmesh(o, t); });
      if (stats) {
        model_stats(run.model);
        stat("baseline_ms", ms(run.baseline_ms));
        stat("baseline_forced_zero", std::to_string(run.forced_zero.size()));
        stat("objective", tmq::format_double(tmq::objective_value(run.model, run.x)));
      }
      return 0;
    }

    if (*apply) {
      const tmq::ApplyRun run = tmq::run_apply(t, input, ilp, tmq::read_text_file(solution), solution);
      warn_unknown(run.unknown, solution);
      warn_violated(run.model, run.violated_rows);
      const tmq::QuantizationReport& rep = run.report;
      const bool ok = report_check(t, rep);
      tmq::write_text_atomically(output, [&](std::ostream& o) { tmq::write_tmesh(o, t); });
      if (stats) {
        model_stats(run.model);
        stat("solution_format", tmq::to_string(run.solution.format));
        stat("objective", tmq::format_double(tmq::objective_value(run.model, run.x)));
      }
      if (!ok) {
        tmq::warn(kTool, "the quantization is " + std::string(rep.consistent() ? "" : "inconsistent") +
                             (rep.consistent() || rep.valid() ? "" : " and ") + (rep.valid() ? "" : "invalid") +
                             "; output written anyway (exit 8)");
        return static_cast<int>(tmq::ExitCode::flawed_output);
      }
      if (run.solution.suboptimal) {
        tmq::warn(kTool, "the solver reports a sub-optimal solution (\"" + run.solution.status +
                             "\"); output written (exit 9)");
        return static_cast<int>(tmq::ExitCode::suboptimal);
      }
      return 0;
    }

    // solve
    tmq::QuantizeOptions qo;
    qo.ilp = ilp;
    qo.solve.time_limit = time_limit;
    qo.solver = solver == "lp_solve" ? tmq::Solver::lp_solve
                : solver == "cbc-program" ? tmq::Solver::cbc_program
                                          : tmq::Solver::cbc;
    qo.solve.progress = [](const tmq::SolveProgress& p) {
      char buf[200];
      auto num = [](double x) { return std::isnan(x) ? std::string("none") : tmq::format_double(x); };
      std::snprintf(buf, sizeof buf, "%.1f s, %ld nodes", p.seconds, p.nodes);
      std::string line = std::string("solving: ") + buf + ", incumbent " + num(p.incumbent) + ", bound " + num(p.bound);
      const double gap = tmq::relative_gap(p.incumbent, p.bound);
      if (!std::isnan(gap)) {
        std::snprintf(buf, sizeof buf, ", gap %.2f%%", 100 * gap);
        line += buf;
      }
      std::cerr << kTool << ": " << line << std::endl;
    };
    qo.max_rounds = max_rounds;
    qo.lp_text = !lp_out.empty();
    std::optional<tmq::SeamlessMesh> mesh;
    if (!mesh_path.empty()) {
      if (mesh_path == "-" && input == "-") throw tmq::UsageError("IN and --mesh cannot both be stdin");
      mesh.emplace(tmq::make_seamless_mesh(tmq::read_mesh_file(mesh_path)));
      qo.mesh = &*mesh;
    }
    std::string edited;
    if (!lp_in.empty()) edited = tmq::read_text_file(lp_in);
    tmq::QuantizeRun run = tmq::run_quantize(t, input, qo, lp_in.empty() ? nullptr : &edited, lp_in);
    for (const std::string& note : run.solver_notes) tmq::warn(kTool, note);
    // --write-lp and -o are committed together; when the solve fails, the LP
    // that failed is still written (the thing to inspect), and no T-mesh.
    tmq::OutputSet out;
    if (!lp_out.empty()) out.add(lp_out, [&](std::ostream& o) { o << run.lp_text; });
    if (stats) {
      model_stats(run.model);
      stat("read_ms", ms(read_ms));
      stat("build_ms", ms(run.build_ms));
      stat("lp_write_ms", ms(run.write_ms));
      stat("lp_parse_ms", ms(run.result.parse_ms));
      stat("solve_ms", ms(run.total_solve_ms));
      stat("separation_rounds", std::to_string(run.rounds));
      stat("separation_rows", std::to_string(run.separation_rows));
      stat("separation_rows_embedding", std::to_string(run.embedding_rows));
      if (!run.embedding_check.empty()) stat("embedding_check", run.embedding_check);
      if (run.d_max >= 0) stat("separatrix_d_max", tmq::format_double(run.d_max));
      stat("separation_ms", ms(run.separation_ms));
      for (size_t k = 0; k < run.round_log.size(); ++k) {
        const tmq::SeparationRound& r = run.round_log[k];
        stat("round_" + std::to_string(k),
             "objective " + tmq::format_double(r.objective) + ", d_max " + tmq::format_double(r.d_max) + ", solve_ms " +
                 ms(r.solve_ms) + ", check_ms " + ms(r.check_ms) + ", rows " + std::to_string(r.rows) +
                 (r.rows ? std::string(r.embedding ? " (embedding, " : " (deviation, ") + r.first_row + (r.rows > 1 ? ", ...)" : ")")
                         : std::string()));
      }
      stat("solver", solver);
      stat("status", tmq::to_string(run.result.status));
      if (run.applied) stat("objective", tmq::format_double(tmq::objective_value(run.model, tmq::values_of(t, run.model))));
    }
    const tmq::ExitCode code = tmq::exit_code(run.result.status);
    if (!run.applied) {
      out.commit();
      throw tmq::Error(code, tmq::describe_outcome(run, time_limit), run.lp_name);
    }
    warn_unknown(run.unknown_columns, run.lp_name);
    if (run.edited) warn_violated(run.model, run.violated_model_rows);
    if (!run.layout_problem.empty())
      tmq::warn(kTool, std::string("separation rounds stopped: the layout of the quantization ") +
                           (run.layout_built ? "is built, but no route of tmq-embed embeds it and no separation row "
                                               "applies ("
                                             : "cannot be built (") +
                           run.layout_problem + "); tmq-embed will refuse this T-mesh; output written (exit 8)");
    const bool ok = report_check(t, run.report);
    if (!ok && !run.edited)
      throw tmq::AlgorithmError("the solution of the emitted ILP fails the quantization check (see above): "
                                "a bug in tmq-quantize or a T-mesh the ILP construction does not cover; "
                                "no output written");
    out.add(output, [&](std::ostream& o) { tmq::write_tmesh(o, t); });
    out.commit();
    if (!run.layout_problem.empty()) return static_cast<int>(tmq::ExitCode::flawed_output);
    if (!ok) {
      tmq::warn(kTool, "the quantization of the edited LP fails the check (see above); output written anyway (exit 8)");
      return static_cast<int>(tmq::ExitCode::flawed_output);
    }
    if (run.result.status == tmq::SolveStatus::suboptimal) {
      tmq::warn(kTool, tmq::describe_outcome(run, time_limit));
      return static_cast<int>(code);
    }
    return 0;
  });
}
