#include "tools/quantize/linear_program.h"

#include "tools/quantize/qgp_objective.h"

#include <algorithm>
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
  // qgp: the continuous deviation columns e after the q's (the objective
  // names them in this order)
  for (const DeviationTerm& d : m.deviation) {
    p.col_names.push_back(d.name);
    p.cost.push_back(static_cast<double>(d.weight));
  }
  const size_t nc = p.col_names.size();
  p.col_lower.assign(nc, 0);
  p.col_upper.assign(nc, inf);
  p.integer.assign(nc, 0);
  std::fill(p.integer.begin(), p.integer.begin() + static_cast<long>(nv), 1);
  // The writer's sections: consistency, then the trace rows, then separation.
  std::vector<const IlpRow*> rows;
  for (int section = 0; section < 3; ++section)
    for (const IlpRow& r : m.rows) {
      const int s = r.kind == RowKind::consistency ? 0 : r.kind == RowKind::separation ? 2 : 1;
      if (s == section) rows.push_back(&r);
    }
  std::vector<std::vector<std::pair<int, double>>> col(nc);
  for (size_t i = 0; i < rows.size(); ++i) {
    const IlpRow& r = *rows[i];
    p.row_names.push_back(r.name);
    p.row_lower.push_back(static_cast<double>(r.rhs));
    p.row_upper.push_back(r.equality ? static_cast<double>(r.rhs) : inf);
    for (const IlpTerm& t : r.terms) col[t.var].push_back({static_cast<int>(i), static_cast<double>(t.coef)});
  }
  // qgp: the deviation rows last, as the writer puts them
  for (size_t k = 0; k < m.deviation.size(); ++k) {
    const DeviationTerm& d = m.deviation[k];
    const int e = static_cast<int>(nv + k);
    for (const DeviationRow& r : deviation_rows(d)) {
      const int i = p.num_rows();
      p.row_names.push_back(r.name);
      p.row_lower.push_back(r.rhs);
      p.row_upper.push_back(inf);
      if (r.q_coef != 0) col[d.var].push_back({i, r.q_coef});
      col[e].push_back({i, 1.0});
    }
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
