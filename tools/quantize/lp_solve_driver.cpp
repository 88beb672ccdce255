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

struct Deadline {
  Clock::time_point at;
};

int __WINAPI abort_at_deadline(lprec*, void* handle) {
  return Clock::now() >= static_cast<Deadline*>(handle)->at ? TRUE : FALSE;
}

std::vector<std::string> probe_violations(lprec* lp, const std::vector<std::pair<std::string, double>>& probe) {
  const int ncols = get_Ncolumns(lp), nrows = get_Nrows(lp);
  std::vector<double> x(ncols + 1, 0.0);
  for (const auto& [name, value] : probe) {
    int j = get_nameindex(lp, const_cast<char*>(name.c_str()), FALSE);
    if (j >= 1 && j <= ncols) x[j] = value;
  }
  std::vector<std::string> out;
  const double tol = 1e-9;
  for (int j = 1; j <= ncols; ++j)
    if (x[j] < get_lowbo(lp, j) - tol || x[j] > get_upbo(lp, j) + tol)
      out.push_back(std::string("bounds of ") + get_col_name(lp, j));
  std::vector<REAL> row(ncols + 1);
  for (int i = 1; i <= nrows; ++i) {
    if (!get_row(lp, i, row.data())) continue;
    double a = 0;
    for (int j = 1; j <= ncols; ++j) a += row[j] * x[j];
    const int type = get_constr_type(lp, i);
    const double rh = get_rh(lp, i);
    bool bad = false;  // (a range row R: lo <= ... <= hi is checked on its main side only)
    if (type == EQ) bad = std::fabs(a - rh) > tol;
    else if (type == GE) bad = a < rh - tol;
    else if (type == LE) bad = a > rh + tol;
    if (bad) out.push_back(get_row_name(lp, i));
  }
  return out;
}

}  // namespace

SolveResult solve_lp_text(const std::string& text, const std::string& file_name, const SolveOptions& options) {
  SolveResult r;
  auto t0 = Clock::now();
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
  r.parse_ms = ms_since(t0);
  if (!lp) {
    auto [msg, line] = parse_message(messages);
    if (msg.empty()) msg = "lp_solve cannot read this model";
    throw ParseError("not a valid lp_solve LP model: " + msg + " (lp_solve's LP format; see formats/FORMATS.md)",
                     file_name, line);
  }
  set_verbose(lp.get(), CRITICAL);
  set_outputfile(lp.get(), const_cast<char*>(""));  // nothing on stdout
  Deadline deadline{};
  if (options.time_limit > 0) {
    set_timeout(lp.get(), static_cast<long>(std::ceil(options.time_limit)));
    deadline.at = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.time_limit));
    put_abortfunc(lp.get(), abort_at_deadline, &deadline);
  }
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
  if (r.status == SolveStatus::infeasible && options.probe)
    r.probe_violations = probe_violations(lp.get(), options.probe());
  r.names.reserve(ncols);
  for (int j = 1; j <= ncols; ++j) r.names.push_back(get_col_name(lp.get(), j));
  if (r.has_values()) {
    r.objective = get_objective(lp.get());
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
