#include "tools/quantize/separation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "formats/errors.h"
#include "formats/text_io.h"
#include "tools/embed/separatrix_displacement.h"

namespace tmq {

namespace {

// The row for separatrix s (by index), or a row with no terms when an equal
// one was made before (`seen`). Throws when no variable can separate its ends.
IlpRow make_row(const TMesh& t, const IlpModel& m, const embed::PatchFrames& frames, const embed::CoarseQuadMesh& cq,
                const embed::BaseSeparatrix& s, const std::string& reason,
                std::set<std::vector<std::pair<int, long>>>& seen) {
  using namespace tmq::embed;
  const SeparatrixDisplacement d = separatrix_displacement(t, frames, cq, s, true);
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
                           std::to_string(d.to_node) + " (" + reason + ")";
  if (!(d.exact.v != 0) || row.terms.empty())
    throw AlgorithmError(what + ": its displacement across depends on no variable of the ILP, "
                         "no quantization can separate its ends across");
  std::vector<std::pair<int, long>> key;
  for (const IlpTerm& x : row.terms) key.push_back({x.var, x.coef});
  if (!seen.insert(key).second) row.terms.clear();
  row.equality = false;
  row.rhs = 1;
  row.from_node = d.from_node;
  row.to_node = d.to_node;
  row.along = d.exact.u;
  row.across = d.exact.v;
  return row;
}

std::string row_name(int index, const IlpRow& r) {
  return "S" + std::to_string(index) + "_n" + std::to_string(r.from_node) + "_n" + std::to_string(r.to_node);
}

}  // namespace

SeparationCheck separation_rows(const TMesh& t, const embed::QuantizedLayout& layout, const IlpModel& m, double alpha,
                                int round, int first_index) {
  using namespace tmq::embed;
  const PatchFrames& frames = layout.frames;
  const CoarseQuadMesh& cq = layout.cq;
  const BaseComplex& bc = layout.bc;
  const double tan_alpha = tan_degrees(alpha);
  SeparationCheck out;
  std::set<std::vector<std::pair<int, long>>> seen;
  for (const BaseSeparatrix& s : bc.separatrices) {
    if (s.kind != SeparatrixKind::interior) continue;
    ++out.separatrices;
    const SeparatrixDisplacement d = separatrix_displacement(t, frames, cq, s, false);
    out.d_max = std::max(out.d_max, d.degrees());
    if (d.exact.u > 0 && within_alpha(std::abs(d.exact.v), d.exact.u, tan_alpha)) continue;
    IlpRow row = make_row(t, m, frames, cq, s,
                          "deviates " + format_double(d.degrees()) + " degrees, more than alpha = " + format_double(alpha),
                          seen);
    if (row.terms.empty()) continue;
    row.name = row_name(first_index + static_cast<int>(out.rows.size()), row);
    row.round = round;
    out.rows.push_back(std::move(row));
  }
  return out;
}

std::vector<IlpRow> embedding_rows(const TMesh& t, const embed::QuantizedLayout& layout, const IlpModel& m,
                                   const std::vector<int>& separatrices, const std::string& reason, int round,
                                   int first_index) {
  using namespace tmq::embed;
  const BaseComplex& bc = layout.bc;
  std::set<std::vector<std::pair<int, long>>> seen;
  std::vector<IlpRow> out;
  for (int separatrix : separatrices) {
    if (separatrix < 0 || separatrix >= static_cast<int>(bc.separatrices.size()) ||
        bc.separatrices[separatrix].kind != SeparatrixKind::interior)
      throw AlgorithmError("tmq-embed named separatrix " + std::to_string(separatrix) +
                           ", which is no separatrix between two singularities of this layout: a bug, please report");
    IlpRow row = make_row(t, m, layout.frames, layout.cq, bc.separatrices[separatrix], reason, seen);
    if (row.terms.empty()) continue;
    row.name = row_name(first_index + static_cast<int>(out.size()), row);
    row.round = round;
    row.embedding = reason;
    out.push_back(std::move(row));
  }
  return out;
}

}  // namespace tmq
