#include "tools/quantize/apply.h"

#include "formats/errors.h"

namespace tmq {

void apply_quantization(TMesh& t, const IlpModel& m, const std::vector<long>& x) {
  if (x.size() != m.vars.size() || m.var_of_arc.size() != t.arcs.size())
    throw AlgorithmError("the solution does not match the T-mesh (" + std::to_string(x.size()) + " values for " +
                         std::to_string(m.vars.size()) + " variables)");
  for (size_t a = 0; a < t.arcs.size(); ++a) {
    const long q = m.var_of_arc[a] < 0 ? 0 : x[m.var_of_arc[a]];  // length-0 arcs: q = 0
    if (q < 0) throw AlgorithmError("negative quantization for arc " + std::to_string(a));
    t.arcs[a].q = q;
  }
}

std::vector<long> values_of(const TMesh& t, const IlpModel& m) {
  std::vector<long> x(m.vars.size(), -1);
  for (size_t v = 0; v < m.vars.size(); ++v) {
    long q = -2;
    for (int a : m.vars[v].arcs) {
      const long qa = t.arcs[a].q;
      if (q == -2) q = qa;
      else if (q != qa) q = -1;
    }
    x[v] = q < 0 ? -1 : q;
  }
  return x;
}

}  // namespace tmq
