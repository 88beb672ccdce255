#include "tools/quantize/linear_program.h"

#include <limits>
#include <unordered_map>

namespace tmq {

LinearProgram linear_program_of(const IlpModel& m) {
  const double inf = std::numeric_limits<double>::infinity();
  LinearProgram p;
  const size_t nv = m.vars.size();
  for (const IlpVariable& v : m.vars) {
    p.col_names.push_back(v.name);
    p.cost.push_back(v.cost);
  }
  p.col_lower.assign(nv, 0);
  p.col_upper.assign(nv, inf);
  p.integer.assign(nv, 1);
  // The writer's sections: consistency, then the trace rows, then separation.
  std::vector<const IlpRow*> rows;
  for (int section = 0; section < 3; ++section)
    for (const IlpRow& r : m.rows) {
      const int s = r.kind == RowKind::consistency ? 0 : r.kind == RowKind::separation ? 2 : 1;
      if (s == section) rows.push_back(&r);
    }
  std::vector<std::vector<std::pair<int, double>>> col(nv);
  for (size_t i = 0; i < rows.size(); ++i) {
    const IlpRow& r = *rows[i];
    p.row_names.push_back(r.name);
    p.row_lower.push_back(static_cast<double>(r.rhs));
    p.row_upper.push_back(r.equality ? static_cast<double>(r.rhs) : inf);
    for (const IlpTerm& t : r.terms) col[t.var].push_back({static_cast<int>(i), static_cast<double>(t.coef)});
  }
  p.col_start.push_back(0);
  for (const auto& c : col) {
    for (const auto& [row, v] : c) {
      p.row_index.push_back(row);
      p.value.push_back(v);
    }
    p.col_start.push_back(static_cast<int>(p.row_index.size()));
  }
  return p;
}

std::vector<std::string> probe_violations(const LinearProgram& lp,
                                          const std::vector<std::pair<std::string, double>>& probe) {
  std::unordered_map<std::string, int> col;
  for (int j = 0; j < lp.num_cols(); ++j) col.emplace(lp.col_names[j], j);
  std::vector<double> x(lp.num_cols(), 0.0);
  for (const auto& [name, v] : probe)
    if (auto it = col.find(name); it != col.end()) x[it->second] = v;
  const double tol = 1e-9;
  std::vector<std::string> out;
  std::vector<double> activity(lp.num_rows(), 0.0);
  for (int j = 0; j < lp.num_cols(); ++j) {
    if (x[j] < lp.col_lower[j] - tol || x[j] > lp.col_upper[j] + tol) out.push_back("bounds of " + lp.col_names[j]);
    for (int k = lp.col_start[j]; k < lp.col_start[j + 1]; ++k) activity[lp.row_index[k]] += lp.value[k] * x[j];
  }
  for (int i = 0; i < lp.num_rows(); ++i)
    if (activity[i] < lp.row_lower[i] - tol || activity[i] > lp.row_upper[i] + tol) out.push_back(lp.row_names[i]);
  return out;
}

}  // namespace tmq
