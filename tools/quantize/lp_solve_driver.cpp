#include "tools/quantize/lp_solve_driver.h"

#include <lpsolve/lp_lib.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "formats/errors.h"
#include "formats/timing.h"

namespace tmq {

const char* to_string(SolveStatus s) {
  switch (s) {
    case SolveStatus::optimal: return "optimal";
    case SolveStatus::suboptimal: return "suboptimal";
    case SolveStatus::infeasible: return "infeasible";
    case SolveStatus::unbounded: return "unbounded";
    case SolveStatus::no_solution: return "no_solution";
    case SolveStatus::numerical: return "numerical";
  }
  return "?";
}

namespace {

struct LpDeleter {
  void operator()(lprec* lp) const { delete_lp(lp); }
};

// Runs `f` with file descriptor 2 redirected into a temporary file and returns
// what was written there (lp_solve's parser reports errors on stderr).
template <class F>
std::string capture_stderr(F&& f) {
  std::fflush(stderr);
  std::FILE* cap = std::tmpfile();
  const int saved = cap ? ::dup(2) : -1;
  if (!cap || saved < 0 || ::dup2(::fileno(cap), 2) < 0) {
    if (cap) std::fclose(cap);
    if (saved >= 0) ::close(saved);
    f();  // cannot capture: let the messages through
    return {};
  }
  f();
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  std::string out;
  std::rewind(cap);
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, cap)) > 0) out.append(buf, n);
  std::fclose(cap);
  return out;
}

// "syntax error on line 3\n" -> ("syntax error", 3).
std::pair<std::string, long> parse_message(const std::string& captured) {
  std::string msg = captured;
  while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
  // Keep the last non-empty line (the parser's own report).
  if (size_t nl = msg.rfind('\n'); nl != std::string::npos) msg = msg.substr(nl + 1);
  long line = 0;
  const std::string key = " on line ";
  if (size_t p = msg.rfind(key); p != std::string::npos) {
    line = std::strtol(msg.c_str() + p + key.size(), nullptr, 10);
    msg = msg.substr(0, p);
  }
  return {msg, line};
}

// The abort function's state: the deadline and the progress lines.
struct Watch {
  Clock::time_point start, deadline, next_progress;
  bool has_deadline = false;
  const SolveOptions* options = nullptr;
};

int __WINAPI abort_or_report(lprec* lp, void* handle) {
  Watch& w = *static_cast<Watch*>(handle);
  const Clock::time_point now = Clock::now();
  if (w.options->progress && now >= w.next_progress) {
    SolveProgress p;
    p.seconds = std::chrono::duration<double>(now - w.start).count();
    p.nodes = static_cast<long>(get_total_nodes(lp));
    if (get_solutioncount(lp) > 0) p.incumbent = get_working_objective(lp);
    if (std::isfinite(lp->real_solution) && std::fabs(lp->real_solution) < get_infinite(lp)) p.bound = lp->real_solution;
    w.options->progress(p);
    w.next_progress = now + std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double>(w.options->progress_every));
  }
  return w.has_deadline && now >= w.deadline ? TRUE : FALSE;
}

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

// read_lp on `text`; ParseError with lp_solve's message and line.
std::unique_ptr<lprec, LpDeleter> parse_lp(const std::string& text, const std::string& file_name) {
  std::unique_ptr<lprec, LpDeleter> lp;
  std::string messages = capture_stderr([&] {
    // fmemopen needs a non-empty buffer; an empty file is a parse error anyway.
    const std::string body = text.empty() ? std::string("\n") : text;
    std::FILE* f = ::fmemopen(const_cast<char*>(body.data()), body.size(), "r");
    if (!f) return;
    std::string name = "tmq";
    lp.reset(read_lp(f, CRITICAL, name.data()));
    std::fclose(f);
  });
  if (!lp) {
    auto [msg, line] = parse_message(messages);
    if (msg.empty()) msg = "lp_solve cannot read this model";
    throw ParseError("not a valid lp_solve LP model: " + msg + " (lp_solve's LP format; see formats/FORMATS.md)",
                     file_name, line);
  }
  return lp;
}

// The model in lp as plain arrays; `strict`: UsageError for what only
// lp_solve solves (for probing, such rows are kept by their main side).
LinearProgram to_program(lprec* lp, const std::string& file_name, bool strict) {
  LinearProgram p;
  const int ncols = get_Ncolumns(lp), nrows = get_Nrows(lp);
  const double inf = get_infinite(lp), dinf = std::numeric_limits<double>::infinity();
  auto real = [&](double v) { return v >= inf ? dinf : v <= -inf ? -dinf : v; };
  p.maximize = is_maxim(lp);
  p.row_names.reserve(nrows);
  p.row_lower.assign(nrows, -dinf);
  p.row_upper.assign(nrows, dinf);
  for (int i = 1; i <= nrows; ++i) {
    p.row_names.push_back(get_row_name(lp, i));
    const double rh = get_rh(lp, i);
    const int type = get_constr_type(lp, i);
    // (get_rh_range is the width lo..hi: 0 for an equality, infinite for a plain row.)
    if (strict && type != EQ && std::fabs(get_rh_range(lp, i)) < inf)
      throw UsageError(file_name + ": row " + p.row_names.back() +
                       " is a range row (R: lo <= ... <= hi); only --solver lp_solve solves those");
    if (type == EQ) p.row_lower[i - 1] = p.row_upper[i - 1] = rh;
    else if (type == GE) p.row_lower[i - 1] = rh;
    else if (type == LE) p.row_upper[i - 1] = rh;
  }
  std::vector<REAL> column(nrows + 1);
  std::vector<int> nz(nrows + 1);
  p.col_start.push_back(0);
  for (int j = 1; j <= ncols; ++j) {
    p.col_names.push_back(get_col_name(lp, j));
    if (strict && (is_semicont(lp, j) || is_SOS_var(lp, j)))
      throw UsageError(file_name + ": column " + p.col_names.back() +
                       " is semi-continuous or in an SOS; only --solver lp_solve solves those");
    p.col_lower.push_back(real(get_lowbo(lp, j)));
    p.col_upper.push_back(real(get_upbo(lp, j)));
    p.integer.push_back(is_int(lp, j) ? 1 : 0);
    double cost = 0;
    const int n = get_columnex(lp, j, column.data(), nz.data());
    for (int k = 0; k < n; ++k) {
      if (nz[k] == 0) cost = column[k];
      else {
        p.row_index.push_back(nz[k] - 1);
        p.value.push_back(column[k]);
      }
    }
    p.cost.push_back(cost);
    p.col_start.push_back(static_cast<int>(p.row_index.size()));
  }
  return p;
}

}  // namespace

double relative_gap(double incumbent, double bound) {
  if (!std::isfinite(incumbent) || !std::isfinite(bound)) return std::numeric_limits<double>::quiet_NaN();
  return std::fabs(incumbent - bound) / std::max(1.0, std::fabs(incumbent));
}

LinearProgram read_lp_program(const std::string& text, const std::string& file_name) {
  auto lp = parse_lp(text, file_name);
  return to_program(lp.get(), file_name, true);
}

SolveResult solve_lp_text(const std::string& text, const std::string& file_name, const SolveOptions& options) {
  SolveResult r;
  auto t0 = Clock::now();
  std::unique_ptr<lprec, LpDeleter> lp = parse_lp(text, file_name);
  r.parse_ms = ms_since(t0);
  set_verbose(lp.get(), CRITICAL);
  set_outputfile(lp.get(), const_cast<char*>(""));  // nothing on stdout
  Watch watch;
  watch.options = &options;
  watch.start = Clock::now();
  watch.next_progress = watch.start + seconds(options.progress_after);
  if (options.time_limit > 0) {
    set_timeout(lp.get(), static_cast<long>(std::ceil(options.time_limit)));
    watch.has_deadline = true;
    watch.deadline = watch.start + seconds(options.time_limit);
  }
  if (watch.has_deadline || options.progress) put_abortfunc(lp.get(), abort_or_report, &watch);
  r.n_rows = get_Nrows(lp.get());
  const int ncols = get_Ncolumns(lp.get());
  auto t1 = Clock::now();
  const int ret = solve(lp.get());
  r.solve_ms = ms_since(t1);
  r.lp_status = ret;
  r.lp_status_text = get_statustext(lp.get(), ret);
  switch (ret) {
    case OPTIMAL: r.status = SolveStatus::optimal; break;
    case SUBOPTIMAL:
    case PROCBREAK:
    case FEASFOUND: r.status = SolveStatus::suboptimal; break;
    case INFEASIBLE:
    case NOFEASFOUND: r.status = SolveStatus::infeasible; break;
    case UNBOUNDED: r.status = SolveStatus::unbounded; break;
    case USERABORT:
    case TIMEOUT: r.status = SolveStatus::no_solution; break;
    case NOMEMORY: throw Error(ExitCode::internal, "lp_solve ran out of memory solving the model", file_name);
    default: r.status = SolveStatus::numerical; break;
  }
  r.nodes = static_cast<long>(get_total_nodes(lp.get()));
  if (r.status == SolveStatus::infeasible && options.probe)
    r.probe_violations = probe_violations(to_program(lp.get(), file_name, false), options.probe());
  r.names.reserve(ncols);
  for (int j = 1; j <= ncols; ++j) r.names.push_back(get_col_name(lp.get(), j));
  if (r.has_values()) {
    r.objective = get_objective(lp.get());
    if (r.status == SolveStatus::suboptimal && std::isfinite(lp->real_solution) &&
        std::fabs(lp->real_solution) < get_infinite(lp.get()))
      r.bound = lp->real_solution;
    REAL* v = nullptr;
    if (!get_ptr_variables(lp.get(), &v) || !v) {
      r.status = SolveStatus::numerical;
    } else {
      r.values.assign(v, v + ncols);
    }
  }
  return r;
}

}  // namespace tmq
