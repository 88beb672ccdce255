#include "tools/quantize/linear_program.h"

#include <unordered_map>

namespace tmq {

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
