#include "tools/param/stepwise_cancel.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>
#include <utility>

#include "formats/errors.h"
#include "tools/param/cone_cancel.h"

namespace tmq {

StepwiseCancelResult cancel_stepwise(
    const TriMesh& mesh, const Connectivity& conn, const ConeSet& cones,
    const StepwiseCancelOptions& options,
    const std::function<std::vector<double>(const std::vector<int>&)>& field_for,
    const std::function<bool(const std::vector<double>&)>& accept,
    const StepwiseCancelCallbacks& callbacks) {
  StepwiseCancelResult out;
  if (!(options.max_radius > 0)) return out;
  const int nv = mesh.num_vertices();
  // Every candidate pair within the largest radius: (distance, positive, negative).
  const std::vector<std::tuple<double, int, int>> candidates =
      cone_pair_candidates(mesh, conn, cones, options.max_radius);
  if (candidates.empty()) return out;
  const double step =
      options.step > 0 && options.step < options.max_radius ? options.step : options.max_radius;
  const int num_stages = static_cast<int>(std::ceil(options.max_radius / step - 1e-9));
  std::vector<char> used(nv, 0);
  std::set<std::pair<int, int>> refused;
  std::vector<int> target = cones.valence;  // with every kept pair cancelled
  // One trial: the kept pairs and `extra` cancelled; true when kept.
  auto attempt = [&](const std::vector<std::array<int, 2>>& extra) {
    std::vector<int> t = target;
    for (auto [a, b] : extra) t[a] = t[b] = 4;
    ++out.trials;
    bool ok = false;
    try {
      ok = accept(field_for(t));
    } catch (const AlgorithmError&) {
      ok = false;
    }
    if (!ok) {
      ++out.refused;
      return false;
    }
    target = std::move(t);
    for (auto [a, b] : extra) {
      used[a] = used[b] = 1;
      out.pairs.push_back({a, b});
    }
    return true;
  };
  for (int k = 1; k <= num_stages; ++k) {
    const double radius = k == num_stages ? options.max_radius : k * step;
    size_t end = 0;
    while (end < candidates.size() && std::get<0>(candidates[end]) <= radius) ++end;
    // The stage's pairs: greedy over every candidate within the radius (a
    // nearer one whose cones were free only now is proposed too).
    std::vector<std::array<int, 2>> fresh;
    std::vector<char> taken = used;
    for (size_t i = 0; i < end; ++i) {
      auto [d, a, b] = candidates[i];
      if (taken[a] || taken[b] || refused.count({a, b})) continue;
      taken[a] = taken[b] = 1;
      fresh.push_back({a, b});
    }
    if (fresh.empty()) {
      if (end == candidates.size()) break;  // every candidate seen, none left to propose
      continue;
    }
    ++out.stages;
    if (callbacks.stage_begins) callbacks.stage_begins(radius);
    const size_t kept_before = out.pairs.size();
    if (!attempt(fresh)) {
      if (fresh.size() == 1) {
        refused.insert({fresh[0][0], fresh[0][1]});
      } else {
        for (const auto& p : fresh) {
          if (used[p[0]] || used[p[1]]) continue;
          if (!attempt({p})) refused.insert({p[0], p[1]});
        }
      }
    }
    if (callbacks.after_stage && out.pairs.size() > kept_before)
      callbacks.after_stage(radius, static_cast<int>(out.pairs.size()));
  }
  out.refused_pairs = static_cast<int>(refused.size());
  return out;
}

}  // namespace tmq
