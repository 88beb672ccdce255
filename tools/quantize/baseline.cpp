#include "tools/quantize/baseline.h"

#include <cmath>
#include <map>
#include <sstream>

#include "formats/errors.h"
#include "tools/quantize/lp_solve_driver.h"

namespace tmq {

std::vector<long> baseline_quantization(const IlpModel& m) {
  std::vector<long> ones(m.vars.size(), 1);
  bool consistent = true;
  for (const IlpRow& r : m.rows)
    if (r.kind == RowKind::consistency && !row_satisfied(r, ones)) consistent = false;
  if (consistent) return ones;
  std::ostringstream lp;
  lp << "/* baseline (paper Section 5.1): consistent, every q >= 1 */\nmin: ";
  for (const IlpVariable& v : m.vars) lp << " +" << v.name;
  lp << ";\n";
  for (const IlpRow& r : m.rows) {
    if (r.kind != RowKind::consistency) continue;
    lp << r.name << ":";
    for (const IlpTerm& x : r.terms) lp << " " << (x.coef >= 0 ? "+" : "") << x.coef << " " << m.vars[x.var].name;
    lp << " = " << r.rhs << ";\n";
  }
  for (const IlpVariable& v : m.vars) lp << v.name << " >= 1;\n";  // bounds
  lp << "int";
  for (size_t i = 0; i < m.vars.size(); ++i) lp << (i ? "," : " ") << m.vars[i].name;
  lp << ";\n";
  SolveResult r = solve_lp_text(lp.str(), "(baseline)", SolveOptions{});
  if (r.status != SolveStatus::optimal)
    throw AlgorithmError(std::string("no consistent quantization with every arc >= 1 exists (lp_solve: ") +
                         r.lp_status_text + "): the T-mesh is broken");
  std::map<std::string, double> by_name;
  for (size_t i = 0; i < r.names.size(); ++i) by_name[r.names[i]] = r.values[i];
  std::vector<long> x(m.vars.size());
  for (size_t v = 0; v < m.vars.size(); ++v) x[v] = std::lround(by_name.at(m.vars[v].name));
  return x;
}

}  // namespace tmq
