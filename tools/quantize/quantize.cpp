#include "tools/quantize/quantize.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "formats/text_io.h"
#include "formats/timing.h"
#include "tools/quantize/apply.h"
#include "tools/quantize/baseline.h"
#include "tools/quantize/cbc_driver.h"
#include "tools/quantize/cbc_library.h"
#include "tools/quantize/lp_writer.h"
#include "tools/quantize/mps_writer.h"
#include "tools/quantize/separation.h"
#include "tools/embed/embed.h"
#include "tools/embed/embed_run.h"
#include "tools/quantize/solution_reader.h"

namespace tmq {

namespace {

// tmq-embed's run in the embedding check tries the chord route in at most this many rounds whose
// solution it refuses (embed::EmbedOptions::chord_fallback).
constexpr int kChordRounds = 3;

std::string name_list(const std::vector<std::string>& names, size_t limit) {
  std::string s;
  for (size_t i = 0; i < names.size() && i < limit; ++i) s += (i ? ", " : "") + names[i];
  if (names.size() > limit) s += ", ... (" + std::to_string(names.size() - limit) + " more)";
  return s;
}

}  // namespace

const char* to_string(Solver s) {
  switch (s) {
    case Solver::cbc: return "cbc";
    case Solver::lp_solve: return "lp_solve";
    case Solver::cbc_program: return "cbc-program";
  }
  return "?";
}

ExitCode exit_code(SolveStatus s) {
  switch (s) {
    case SolveStatus::optimal: return ExitCode::ok;
    case SolveStatus::suboptimal: return ExitCode::suboptimal;
    case SolveStatus::infeasible: return ExitCode::infeasible;
    case SolveStatus::unbounded: return ExitCode::unbounded;
    case SolveStatus::no_solution: return ExitCode::no_solution;
    case SolveStatus::numerical: return ExitCode::numerical;
  }
  return ExitCode::internal;
}

QuantizeRun run_quantize(TMesh& t, const std::string& source_name, const QuantizeOptions& options,
                         const std::string* edited_lp, const std::string& edited_name) {
  QuantizeRun run;
  if (edited_lp && options.solver == Solver::cbc_program)
    throw UsageError("--lp is solved with the CBC library or lp_solve only; for the CBC program convert it (lp_solve -S1 -parse_only FILE.lp "
                     "-wfmps FILE.mps), run cbc FILE.mps solve solu FILE.sol and use tmq-quantize apply");
  auto t0 = Clock::now();
  run.model = build_ilp(t, options.ilp, source_name);
  run.build_ms = ms_since(t0);
  if (edited_lp) {
    run.lp_text = *edited_lp;
    run.lp_name = edited_name;
    run.edited = true;
  } else {
    run.lp_name = "(emitted LP of " + (source_name.empty() ? std::string("-") : source_name) + ")";
  }
  // The LP text of the model, unless nobody needs it.
  const bool need_text = options.lp_text || options.solver != Solver::cbc;
  auto write_text = [&]() {
    if (run.edited || !need_text) return;
    auto t1 = Clock::now();
    std::ostringstream lp;
    write_lp_text(lp, run.model, t);
    run.lp_text = lp.str();
    run.write_ms += ms_since(t1);
  };
  write_text();
  SolveOptions so = options.solve;
  if (!so.probe) {
    // For infeasibility reports: the rows the all-positive baseline violates.
    const IlpModel* m = &run.model;
    so.probe = [m]() {
      std::vector<long> base;
      try {
        base = baseline_quantization(*m);
      } catch (const Error&) {
        base.assign(m->vars.size(), 1);
      }
      std::vector<std::pair<std::string, double>> p;
      for (size_t v = 0; v < base.size(); ++v) p.push_back({m->vars[v].name, static_cast<double>(base[v])});
      return p;
    };
  }
  auto solve_once = [&]() {
    if (options.solver == Solver::cbc) {
      auto t = Clock::now();
      const LinearProgram p = run.edited ? read_lp_program(run.lp_text, run.lp_name) : linear_program_of(run.model);
      const double parse_ms = ms_since(t);
      run.result = solve_with_cbc_library(p, so);
      run.result.parse_ms = parse_ms;
    } else if (options.solver == Solver::cbc_program) {
      std::ostringstream mps;
      write_mps_text(mps, run.model);
      std::vector<std::string> columns;
      for (const IlpVariable& v : run.model.vars) columns.push_back(v.name);
      run.lp_name = "(MPS of " + (source_name.empty() ? std::string("-") : source_name) + ", solved by CBC)";
      run.result = solve_mps_with_cbc(mps.str(), columns, so, options.cbc_program);
    } else {
      run.result = solve_lp_text(run.lp_text, run.lp_name, so);
    }
    run.total_solve_ms += run.result.solve_ms;
    if (!run.result.solver_note.empty())
      run.solver_notes.push_back((run.rounds > 0 ? "separation round " + std::to_string(run.rounds) + ": " : std::string()) +
                                 run.result.solver_note);
    if (!run.result.has_values()) return false;
    std::vector<long> x = variable_values(run.model, named_values(run.result), run.lp_name, &run.unknown_columns);
    run.violated_model_rows = violated_rows(run.model, x);
    apply_quantization(t, run.model, x);
    run.applied = true;
    run.report = check_quantization(t);
    return true;
  };
  if (!solve_once()) return run;
  if (run.edited || options.max_rounds == 0) return run;
  int refused_rounds = 0;  // rounds whose solution tmq-embed's run refused
  while (run.result.status == SolveStatus::optimal && run.report.ok()) {
    auto t2 = Clock::now();
    embed::QuantizedLayout layout;
    try {
      layout = embed::build_quantized_layout(t);
    } catch (const AlgorithmError& e) {
      run.separation_ms += ms_since(t2);
      run.layout_problem = e.what();
      break;
    }
    // this round's log: the solution's figures now, its checks' below
    SeparationRound log;
    log.objective = run.result.objective;
    log.solve_ms = run.result.solve_ms;
    log.patches = static_cast<long>(layout.bc.patches.size());
    if (options.continue_rounds) {
      if (!options.continue_rounds(log)) {
        run.separation_ms += ms_since(t2);
        run.stopped = true;
        run.stopped_patches = log.patches;
        run.layout_problem = "stopped by the caller after " + std::to_string(run.rounds) +
                             " separation rounds, at a solution with " + std::to_string(log.patches) + " patches";
        break;
      }
    }
    // qgp bounds no deviation: only separatrices deviating more than 45
    // degrees from their quantized direction (which no layout can embed) and
    // what tmq-embed cannot embed are separated; d_max is measured all the same
    const bool qgp = run.model.objective == Objective::qgp;
    SeparationCheck c = separation_rows(t, layout, run.model, qgp ? kAlphaMax : run.model.alpha, run.rounds + 1,
                                        static_cast<int>(run.separation_rows));
    run.d_max = c.d_max;
    long pending_embedding_rows = 0;  // of c.rows, for the embedding (counted once they are added)
    if (c.rows.empty() && options.mesh) {
      // The straight embedding without the corner split first (cheap, and what the rows are
      // made from). Where it refuses the solution, what tmq-embed runs by default (corner split,
      // the subdivided retry, the quad mesh with its inverted-quad check): when that gives the
      // layout and its quads, the quantization needs no row for the embedding.
      std::vector<IlpRow> rows;
      std::string problem;
      bool refused = false;
      try {
        embed::EmbedOptions eo;
        eo.alpha = qgp ? kAlphaMax : run.model.alpha;
        embed::EmbedStats es;
        embed::embed_layout(t, layout, *options.mesh, eo, &es);
        if (es.chart_reflex_corners == 0) {
          run.embedding_check = "straight";
        } else {
          // a patch corner reflex on the surface between its separatrices' iso-lines: no row
          // separates it, and the layout is valid, but its quads are not (the elk by tmq-param
          // --align-cones 20 --curvature-weight 0.005 at alpha 15: 227.7 degrees at a cone next
          // to another, accepted here and refused by tmq-embed): tmq-embed's route decides
          refused = true;
          problem = es.chart_reflex_corner + (es.chart_reflex_corners > 1 ? " (and " +
                    std::to_string(es.chart_reflex_corners - 1) + " more such corners)" : std::string()) +
                    ", which no convex quad fills (the parametrization's own: no separatrix to separate)";
        }
      } catch (const embed::SeparatrixError& e) {
        refused = true;
        // The rows are made only here, but wanted only when tmq-embed's run refuses the solution
        // too: a separatrix whose ends no quantization can separate (its displacement across
        // depends on no variable: coinciding traces) is no reason to stop before that run, which
        // may embed it another way (the chord route).
        try {
          rows = embedding_rows(t, layout, run.model, e.separatrices, e.reason, run.rounds + 1,
                                static_cast<int>(run.separation_rows));
          if (rows.empty()) problem = e.what();
        } catch (const AlgorithmError& f) {
          problem = f.what();
        }
      } catch (const AlgorithmError& e) {
        refused = true;
        problem = e.what();
      }
      if (refused) {
        bool embeds = false;
        try {
          embed::EmbedOptions full;
          full.alpha = run.model.alpha;
          full.split_corners = true;
          // the chord route costs a finer mesh and its quads each round: not tried again once it
          // failed in kChordRounds rounds (the rocker arm at alpha 5: 4.5 s a round, 50 rounds)
          full.chord_fallback = refused_rounds < kChordRounds;
          const embed::QuadOptions quads;  // tmq-embed's default density
          embed::run_embed(t, *options.mesh, full, &quads);
          embeds = true;
        } catch (const Error& e) {
          // tmq-embed refuses it too: the rows (or the problem) of the straight embedding
          ++refused_rounds;
          if (!problem.empty()) problem += "; tmq-embed's run: " + std::string(e.what());
        }
        run.embedding_check = embeds ? "tmq-embed" : "refused";
        if (!embeds) {
          pending_embedding_rows = static_cast<long>(rows.size());
          c.rows = std::move(rows);
          if (!problem.empty()) run.layout_problem = problem, run.layout_built = true;
        }
      }
    }
    run.separation_ms += ms_since(t2);
    log.check_ms = ms_since(t2);
    log.d_max = c.d_max;
    log.rows = static_cast<long>(c.rows.size());
    log.embedding = !c.rows.empty() && !c.rows[0].embedding.empty();
    if (!c.rows.empty()) log.first_row = c.rows[0].name;
    run.round_log.push_back(log);
    if (c.rows.empty()) break;
    if (run.rounds >= options.max_rounds)
      throw AlgorithmError(
          "after " + std::to_string(run.rounds) + " separation rounds (" + std::to_string(run.separation_rows) +
          " rows, " + std::to_string(run.embedding_rows) +
          " of them for separatrices tmq-embed could not embed) a separatrix still needs one (" + c.rows[0].name +
          " would be the next row" + (c.rows[0].embedding.empty() ? "" : ", again for the embedding") +
          "; alpha = " + format_double(run.model.alpha) + "; the objective rose from " +
          format_double(run.round_log.front().objective) + " to " + format_double(run.round_log.back().objective) +
          "); allow more with --max-rounds; no output written");
    ++run.rounds;
    run.separation_rows += static_cast<long>(c.rows.size());
    run.embedding_rows += pending_embedding_rows;
    for (IlpRow& r : c.rows) run.model.rows.push_back(std::move(r));
    write_text();
    if (!solve_once()) return run;
  }
  return run;
}

ApplyRun run_apply(TMesh& t, const std::string& source_name, const IlpOptions& options,
                   const std::string& solution_text, const std::string& solution_name) {
  ApplyRun run;
  run.model = build_ilp(t, options, source_name);
  run.solution = read_solution(solution_text, solution_name);
  run.x = variable_values(run.model, run.solution.values, solution_name, &run.unknown, run.solution.omits_zeros);
  run.violated_rows = violated_rows(run.model, run.x);
  apply_quantization(t, run.model, run.x);
  run.report = check_quantization(t);
  return run;
}

BaselineRun run_baseline(TMesh& t, const std::string& source_name, const IlpOptions& options) {
  BaselineRun run;
  run.model = build_ilp(t, options, source_name);
  const auto t0 = Clock::now();
  run.x = baseline_quantization(run.model, &run.forced_zero);
  run.baseline_ms = ms_since(t0);
  const std::vector<int> bad = violated_rows(run.model, run.x);
  if (!bad.empty())
    throw AlgorithmError("the baseline violates row " + run.model.rows[bad[0]].name + " (and " +
                         std::to_string(bad.size() - 1) + " more): a bug, please report");
  apply_quantization(t, run.model, run.x);
  const QuantizationReport rep = check_quantization(t);
  if (!rep.ok()) {
    std::string defects;
    for (const std::string& d : describe_defects(t, rep)) defects += "; " + d;
    throw AlgorithmError("the baseline quantization fails the check" + defects + ": a bug, please report");
  }
  return run;
}

std::string describe_outcome(const QuantizeRun& run, double time_limit) {
  const SolveResult& r = run.result;
  const std::string limit = time_limit > 0 ? format_double(time_limit) + " s" : "no limit";
  switch (r.status) {
    case SolveStatus::optimal: return "optimal";
    case SolveStatus::suboptimal: {
      std::string gap = "gap not known";
      const double g = relative_gap(r.objective, r.bound);
      if (!std::isnan(g)) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.3g%%", 100 * g);
        gap = "bound " + format_double(r.bound) + ", gap " + buf;
      }
      return "time limit (" + limit + ") reached: the best solution found so far (objective " +
             format_double(r.objective) + ", " + gap +
             ") is written but not proven optimal; allow more time with --time-limit";
    }
    case SolveStatus::infeasible: {
      std::string s = "the ILP is infeasible (solver: " + r.lp_status_text + "). ";
      if (run.edited)
        s += "The all-positive baseline of Section 5.1 satisfies every row emitted for a valid T-mesh, so a hand edit "
             "made it infeasible";
      else
        s += "This should not happen for a valid T-mesh: the all-positive baseline of Section 5.1 satisfies every "
             "row; please report it with the T-mesh";
      if (!r.probe_violations.empty())
        s += "; rows the baseline violates: " + name_list(r.probe_violations, 10);
      else
        s += "; the baseline violates no single row, so look at combinations of rows (e.g. T<trace>_* rows whose "
             "variables consistency rows P<patch>_* force to 0)";
      return s;
    }
    case SolveStatus::unbounded:
      return "the ILP is unbounded (solver: " + r.lp_status_text +
             "): with non-negative costs it cannot be; was the objective sense (min:) or a cost sign edited?";
    case SolveStatus::no_solution:
      return "no feasible solution was found within the time limit (" + limit + "; solver: " + r.lp_status_text +
             "); the ILP always has one (Section 5.1): allow more time, or solve the MPS export with another solver";
    case SolveStatus::numerical:
      return "the solver failed numerically (" + r.lp_status_text +
             "); try the other solver (--solver lp_solve|cbc), or any solver on the MPS export (tmq-quantize emit "
             "--mps FILE.mps), and apply its solution";
  }
  return "?";
}

}  // namespace tmq
