#include "tools/quantize/qgp_objective.h"

#include <cmath>
#include <algorithm>
#include <map>
#include <utility>

#include "formats/errors.h"
#include "formats/text_io.h"

namespace tmq {

void add_qgp_objective(const TMesh& t, double edge_length, IlpModel& m) {
  if (!(edge_length > 0) || !std::isfinite(edge_length))
    throw UsageError("--objective qgp needs --edge-length L > 0 (the target edge length in parametric units), got " +
                     format_double(edge_length));
  m.edge_length = edge_length;
  for (IlpVariable& v : m.vars) v.cost = 0;
  for (size_t vi = 0; vi < m.vars.size(); ++vi) {
    // arcs of the class by length (ascending arc ids within each)
    std::map<double, std::pair<int, long>> by_length;  // length -> (first arc, count)
    for (int a : m.vars[vi].arcs) {
      auto [it, fresh] = by_length.try_emplace(t.arcs[a].length, a, 0);
      ++it->second.second;
    }
    std::vector<DeviationTerm> terms;
    for (const auto& [length, first_count] : by_length) {
      DeviationTerm d;
      d.var = static_cast<int>(vi);
      d.arc = first_count.first;
      d.length = length;
      // rounded to a multiple of 1/1024: then every number of the three rows
      // is a short exact decimal, which lp_solve's LP parser (it keeps about 12
      // significant digits) reads back as the same double
      d.target = std::round(length / edge_length * kQgpTargetScale) / kQgpTargetScale;
      d.weight = first_count.second;
      d.name = "e_a" + std::to_string(d.arc);
      if (!(d.target <= kMaxQgpTarget))
        throw UsageError("--edge-length " + format_double(edge_length) + " gives arc " + std::to_string(d.arc) +
                         " (parametric length " + format_double(length) + ") the target q " +
                         format_double(d.target) + ", above " + format_double(kMaxQgpTarget) +
                         ": choose a larger edge length");
      terms.push_back(std::move(d));
    }
    std::sort(terms.begin(), terms.end(), [](const DeviationTerm& a, const DeviationTerm& b) { return a.arc < b.arc; });
    for (DeviationTerm& d : terms) m.deviation.push_back(std::move(d));
  }
}

std::vector<DeviationRow> deviation_rows(const DeviationTerm& d) {
  const std::string base = "E_a" + std::to_string(d.arc);
  const double f = std::floor(d.target), frac = d.target - f, c = 1 - 2 * frac;
  return {{base + "_lo", -1, -d.target}, {base + "_hi", 1, d.target}, {base + "_mid", -c, frac - c * f}};
}

double qgp_objective_value(const IlpModel& m, const std::vector<long>& x) {
  double s = 0;
  for (const DeviationTerm& d : m.deviation)
    s += static_cast<double>(d.weight) * std::abs(static_cast<double>(x[d.var]) - d.target);
  return s;
}

}  // namespace tmq
