#include "tools/quantize/baseline.h"

#include <cmath>
#include <map>
#include <sstream>

#include "formats/errors.h"
#include "tools/quantize/cbc_library.h"
#include "tools/quantize/lp_solve_driver.h"

namespace tmq {

namespace {

// With the CBC library (as `solve`): lp_solve took 82 s on the two programs of
// tmq-gen cones --n 44 (12.9k variables).
std::map<std::string, double> solve_aux(const std::string& lp, const char* what) {
  SolveResult r = solve_with_cbc_library(read_lp_program(lp, what), SolveOptions{});
  if (r.status != SolveStatus::optimal)
    throw AlgorithmError(std::string(what) + ": CBC: " + r.lp_status_text + " (a broken T-mesh?)");
  std::map<std::string, double> by_name;
  for (size_t i = 0; i < r.names.size(); ++i) by_name[r.names[i]] = r.values[i];
  return by_name;
}

// Consistency rows over the variables with keep[v], as LP text.
void consistency_rows(std::ostream& lp, const IlpModel& m, const std::vector<char>& keep) {
  for (const IlpRow& r : m.rows) {
    if (r.kind != RowKind::consistency) continue;
    std::ostringstream terms;
    for (const IlpTerm& x : r.terms)
      if (keep[x.var]) terms << " " << (x.coef >= 0 ? "+" : "") << x.coef << " " << m.vars[x.var].name;
    if (terms.str().empty()) continue;
    lp << r.name << ":" << terms.str() << " = " << r.rhs << ";\n";
  }
}

}  // namespace

std::vector<long> baseline_quantization(const IlpModel& m, std::vector<int>* forced_zero) {
  if (forced_zero) forced_zero->clear();
  std::vector<long> ones(m.vars.size(), 1);
  bool consistent = true;
  for (const IlpRow& r : m.rows)
    if (r.kind == RowKind::consistency && !row_satisfied(r, ones)) consistent = false;
  if (consistent) return ones;

  // (1) The support of the cone of consistent q >= 0.
  std::vector<char> keep(m.vars.size(), 1);
  {
    std::ostringstream lp;
    lp << "/* support of the consistent quantizations */\nmax:";
    for (size_t v = 0; v < m.vars.size(); ++v) lp << " +t" << v;
    lp << ";\n";
    consistency_rows(lp, m, keep);
    for (size_t v = 0; v < m.vars.size(); ++v) lp << "S" << v << ": t" << v << " - " << m.vars[v].name << " <= 0;\n";
    for (size_t v = 0; v < m.vars.size(); ++v) lp << "t" << v << " <= 1;\n";
    std::map<std::string, double> x = solve_aux(lp.str(), "(baseline: support)");
    for (size_t v = 0; v < m.vars.size(); ++v) {
      keep[v] = x["t" + std::to_string(v)] > 0.5;
      if (!keep[v] && forced_zero) forced_zero->push_back(static_cast<int>(v));
    }
  }
  // (2) The smallest integral consistent quantization on that support.
  std::ostringstream lp;
  lp << "/* baseline (paper Section 5.1): consistent, every q >= 1 that may be positive */\nmin:";
  for (size_t v = 0; v < m.vars.size(); ++v)
    if (keep[v]) lp << " +" << m.vars[v].name;
  lp << ";\n";
  consistency_rows(lp, m, keep);
  std::string ints;
  for (size_t v = 0; v < m.vars.size(); ++v)
    if (keep[v]) {
      lp << m.vars[v].name << " >= 1;\n";  // a bound
      ints += (ints.empty() ? " " : ",") + m.vars[v].name;
    }
  if (!ints.empty()) lp << "int" << ints << ";\n";
  std::map<std::string, double> by_name = solve_aux(lp.str(), "(baseline)");
  std::vector<long> x(m.vars.size(), 0);
  for (size_t v = 0; v < m.vars.size(); ++v)
    if (keep[v]) x[v] = std::lround(by_name.at(m.vars[v].name));
  return x;
}

}  // namespace tmq
