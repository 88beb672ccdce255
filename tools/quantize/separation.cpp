#include "tools/quantize/separation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "formats/errors.h"
#include "formats/text_io.h"
#include "tools/embed/base_complex.h"
#include "tools/embed/coarse_quad_mesh.h"
#include "tools/embed/patch_frames.h"
#include "tools/embed/separatrix_displacement.h"

namespace tmq {

SeparationCheck separation_rows(const TMesh& t, const IlpModel& m, double alpha, int round, int first_index) {
  using namespace tmq::embed;
  const PatchFrames frames = build_patch_frames(t);
  const CoarseQuadMesh cq = build_coarse_quad_mesh(t, frames);
  const BaseComplex bc = build_base_complex(cq);
  const double tan_alpha = tan_degrees(alpha);
  SeparationCheck out;
  std::set<std::vector<std::pair<int, long>>> seen;
  for (const BaseSeparatrix& s : bc.separatrices) {
    if (s.kind != SeparatrixKind::interior) continue;
    ++out.separatrices;
    SeparatrixDisplacement d = separatrix_displacement(t, frames, cq, s, false);
    out.d_max = std::max(out.d_max, d.degrees());
    if (d.exact.u > 0 && within_alpha(std::abs(d.exact.v), d.exact.u, tan_alpha)) continue;
    d = separatrix_displacement(t, frames, cq, s, true);
    const long sign = d.exact.v > 0 ? 1 : -1;
    std::map<int, long> coefs;
    for (const auto& [arc, c] : d.form.terms) {
      const int v = m.var_of_arc[arc];
      if (v >= 0 && c[1] != 0) coefs[v] += sign * c[1];
    }
    IlpRow row;
    row.kind = RowKind::separation;
    for (const auto& [v, c] : coefs)
      if (c != 0) row.terms.push_back({v, c});
    const std::string what = "the separatrix from node " + std::to_string(d.from_node) + " to node " +
                             std::to_string(d.to_node) + " deviates " + format_double(d.degrees()) +
                             " degrees (more than alpha = " + format_double(alpha) + ")";
    if (!(d.exact.v != 0) || row.terms.empty())
      throw AlgorithmError(what + ", and its displacement across depends on no variable of the ILP: "
                           "no quantization can separate its ends across");
    std::vector<std::pair<int, long>> key;
    for (const IlpTerm& x : row.terms) key.push_back({x.var, x.coef});
    if (!seen.insert(key).second) continue;
    row.name = "S" + std::to_string(first_index + static_cast<int>(out.rows.size())) + "_n" +
               std::to_string(d.from_node) + "_n" + std::to_string(d.to_node);
    row.equality = false;
    row.rhs = 1;
    row.from_node = d.from_node;
    row.to_node = d.to_node;
    row.along = d.exact.u;
    row.across = d.exact.v;
    row.round = round;
    out.rows.push_back(std::move(row));
  }
  return out;
}

}  // namespace tmq
