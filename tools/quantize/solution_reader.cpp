#include "tools/quantize/solution_reader.h"

#include <cmath>
#include <map>
#include <set>
#include <string_view>

#include "formats/errors.h"
#include "formats/text_io.h"

namespace tmq {

const char* to_string(SolutionFormat f) {
  switch (f) {
    case SolutionFormat::lp_solve: return "lp_solve";
    case SolutionFormat::cbc: return "cbc";
    case SolutionFormat::plain: return "plain";
  }
  return "?";
}

namespace {

std::vector<std::string_view> lines_of(const std::string& text) {
  std::vector<std::string_view> out;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    out.push_back(std::string_view(text).substr(pos, end - pos));
    pos = end + 1;
  }
  return out;
}

[[noreturn]] void fail(const std::string& file, long line, const std::string& msg) { throw ParseError(msg, file, line); }

double number(std::string_view tok, const std::string& file, long line) {
  double v;
  if (!parse_double(tok, v) || !std::isfinite(v)) fail(file, line, "'" + std::string(tok) + "' is not a finite number");
  return v;
}

// lp_solve's status messages (lp_solve.c of lp_solve 5.5) that mean "no values".
void lp_solve_status(std::string_view line, const std::string& file, long no, SolutionFile& s) {
  auto outcome = [&](ExitCode code, const std::string& what) {
    throw Error(code, "the solver reports: \"" + std::string(line) + "\" (line " + std::to_string(no) + "): " + what, file);
  };
  if (line == "This problem is infeasible")
    outcome(ExitCode::infeasible,
            "no quantization satisfies the rows; for an LP emitted from a valid T-mesh this cannot happen "
            "(the all-positive baseline is feasible): check the hand-edited rows");
  if (line == "This problem is unbounded")
    outcome(ExitCode::unbounded, "the objective has no minimum; was the objective sense or a cost sign edited?");
  if (line == "Timeout" || line == "User aborted")
    outcome(ExitCode::no_solution, "stopped before any feasible solution was found; allow more time");
  if (line == "Numerical failure encountered" || line == "The B&B routine failed" || line == "Out of memory")
    outcome(ExitCode::numerical, "no usable solution");
  if (line == "Suboptimal solution" || line.starts_with("The model is sub-optimal")) {
    s.suboptimal = true;
    s.status = std::string(line);
  }
}

SolutionFile read_lp_solve(const std::vector<std::string_view>& lines, const std::string& file) {
  SolutionFile s;
  s.format = SolutionFormat::lp_solve;
  long last_block = -1;
  for (size_t i = 0; i < lines.size(); ++i) {
    std::string_view l = trim_blanks(lines[i]);
    if (l == "Actual values of the variables:") last_block = static_cast<long>(i);
  }
  // Status lines before the final block (or anywhere, when there is no block).
  for (size_t i = 0; i < lines.size(); ++i) {
    if (last_block >= 0 && static_cast<long>(i) > last_block) break;
    lp_solve_status(trim_blanks(lines[i]), file, static_cast<long>(i) + 1, s);
  }
  for (size_t i = static_cast<size_t>(last_block) + 1; i < lines.size(); ++i) {
    std::string_view l = trim_blanks(lines[i]);
    if (l.empty() || l.starts_with("Actual values of the constraints") || l.starts_with("Dual value")) break;
    const long no = static_cast<long>(i) + 1;
    auto tok = split_fields(l);
    if (tok.size() != 2) fail(file, no, "expected 'name value' in lp_solve's variables block, found '" + std::string(l) + "'");
    NamedValue v{std::string(tok[0]), number(tok[1], file, no), no, false};
    // lp_solve prints values with %g: 6 significant digits, so an exponent
    // form may hide digits of a large integer.
    v.rounded_print = tok[1].find_first_of("eE") != std::string_view::npos;
    s.values.push_back(std::move(v));
  }
  return s;
}

bool is_cbc_status(std::string_view l) {
  for (std::string_view p : {"Optimal", "Stopped", "Infeasible", "Integer infeasible", "Unbounded", "Timed out"})
    if (l.starts_with(p) && l.find("objective value") != std::string_view::npos) return true;
  return l.starts_with("Infeasible") || l.starts_with("Integer infeasible") || l.starts_with("Unbounded");
}

SolutionFile read_cbc(const std::vector<std::string_view>& lines, size_t first, const std::string& file) {
  SolutionFile s;
  s.format = SolutionFormat::cbc;
  std::string_view status = trim_blanks(lines[first]);
  s.status = std::string(status);
  const long no = static_cast<long>(first) + 1;
  auto outcome = [&](ExitCode code, const std::string& what) {
    throw Error(code, "CBC reports: \"" + s.status + "\" (line " + std::to_string(no) + "): " + what, file);
  };
  if (status.starts_with("Infeasible") || status.starts_with("Integer infeasible"))
    outcome(ExitCode::infeasible, "no quantization satisfies the rows; for an LP emitted from a valid T-mesh this "
                                  "cannot happen: check the hand-edited rows");
  if (status.starts_with("Unbounded")) outcome(ExitCode::unbounded, "the objective has no minimum");
  if (!status.starts_with("Optimal")) {
    if (status.find("objective value") == std::string_view::npos)
      outcome(ExitCode::no_solution, "stopped before any feasible solution was found");
    s.suboptimal = true;
  }
  for (size_t i = first + 1; i < lines.size(); ++i) {
    std::string_view l = trim_blanks(lines[i]);
    if (l.empty()) continue;
    const long n = static_cast<long>(i) + 1;
    auto tok = split_fields(l);
    if (!tok.empty() && tok[0] == "**") tok.erase(tok.begin());  // CBC marks infeasible values
    long long idx;
    if (tok.size() != 4 || !parse_int(tok[0], idx))
      fail(file, n, "expected 'index name value reduced-cost' in CBC's solution, found '" + std::string(l) + "'");
    if (idx == 0 && !s.values.empty()) s.values.clear();  // that was the rows' block
    s.values.push_back({std::string(tok[1]), number(tok[2], file, n), n, false});
  }
  s.omits_zeros = true;
  return s;
}

SolutionFile read_plain(const std::string& text, const std::string& file) {
  SolutionFile s;
  s.format = SolutionFormat::plain;
  LineReader r(text, file);
  while (r.next()) {
    r.expect_count(2);
    s.values.push_back({std::string(r.tokens()[0]), r.real(1), r.line_number(), false});
  }
  if (s.values.empty()) fail(file, 0, "no 'name value' lines: not a solution (lp_solve -S3 output, CBC solution or plain list)");
  return s;
}

}  // namespace

SolutionFile read_solution(const std::string& text, const std::string& file) {
  auto lines = lines_of(text);
  bool lp_solve_like = false;
  for (std::string_view l : lines) {
    std::string_view t = trim_blanks(l);
    if (t == "Actual values of the variables:" || t == "This problem is infeasible" || t == "This problem is unbounded" ||
        t == "Timeout" || t == "Numerical failure encountered" || t == "The B&B routine failed" ||
        t.starts_with("Value of objective function:")) {
      lp_solve_like = true;
      break;
    }
  }
  if (lp_solve_like) {
    SolutionFile s = read_lp_solve(lines, file);
    if (s.values.empty()) fail(file, 0, "lp_solve's output has no \"Actual values of the variables:\" block with values");
    return s;
  }
  for (size_t i = 0; i < lines.size(); ++i) {
    std::string_view t = trim_blanks(lines[i]);
    if (t.empty()) continue;
    if (is_cbc_status(t)) return read_cbc(lines, i, file);
    break;
  }
  return read_plain(text, file);
}

std::vector<long> variable_values(const IlpModel& m, const std::vector<NamedValue>& values, const std::string& file,
                                  std::vector<std::string>* unknown, bool missing_is_zero) {
  std::map<std::string, int> index;
  for (size_t v = 0; v < m.vars.size(); ++v) index[m.vars[v].name] = static_cast<int>(v);
  std::vector<long> x(m.vars.size(), -1);
  std::vector<long> seen_at(m.vars.size(), -1);
  auto where = [&](long line) { return line > 0 ? " (line " + std::to_string(line) + ")" : std::string(); };
  auto arcs_of = [&](int v) {
    std::string s;
    const auto& arcs = m.vars[v].arcs;
    for (size_t i = 0; i < arcs.size() && i < 8; ++i) s += (i ? " " : "") + std::to_string(arcs[i]);
    if (arcs.size() > 8) s += " ...";
    return s;
  };
  // qgp: the deviation columns e_a<k> are the model's, but no quantization
  std::set<std::string> auxiliary;
  for (const DeviationTerm& d : m.deviation) auxiliary.insert(d.name);
  for (const NamedValue& nv : values) {
    auto it = index.find(nv.name);
    if (it == index.end() && auxiliary.count(nv.name)) continue;
    if (it == index.end()) {
      if (unknown) unknown->push_back(nv.name + where(nv.line));
      continue;
    }
    const int v = it->second;
    if (seen_at[v] >= 0)
      throw ParseError("variable " + nv.name + " is given twice" + where(seen_at[v]) + " and" + where(nv.line), file,
                       nv.line);
    seen_at[v] = nv.line;
    const double r = std::round(nv.value);
    if (std::fabs(nv.value - r) > 1e-6)
      throw ParseError("variable " + nv.name + " (arcs " + arcs_of(v) + ") has the non-integral value " +
                           format_double(nv.value) + ": the quantization must be integral (solve with the int section)",
                       file, nv.line);
    if (r < 0)
      throw ParseError("variable " + nv.name + " (arcs " + arcs_of(v) + ") is negative (" + format_double(nv.value) +
                           "): quantizations are >= 0",
                       file, nv.line);
    if (nv.rounded_print && r >= 1e6)
      throw ParseError("variable " + nv.name + " = " + format_double(nv.value) +
                           " was printed by lp_solve with 6 significant digits only, so its exact value is lost; "
                           "use tmq-quantize solve --lp FILE.lp instead",
                       file, nv.line);
    if (r > 1e15) throw ParseError("variable " + nv.name + " is too large (" + format_double(nv.value) + ")", file, nv.line);
    x[v] = static_cast<long>(r);
  }
  for (size_t v = 0; v < m.vars.size(); ++v)
    if (x[v] < 0 && missing_is_zero) x[v] = 0;
    else if (x[v] < 0)
      throw ParseError("variable " + m.vars[v].name + " (arcs " + arcs_of(static_cast<int>(v)) +
                           ") has no value: every variable of the model must be given",
                       file);
  return x;
}

std::vector<NamedValue> named_values(const SolveResult& r) {
  std::vector<NamedValue> out;
  for (size_t i = 0; i < r.names.size() && i < r.values.size(); ++i) out.push_back({r.names[i], r.values[i], 0, false});
  return out;
}

}  // namespace tmq
