#include "tools/embed/separatrix_displacement.h"

#include <cmath>
#include <string>

#include "formats/errors.h"
#include "formats/text_io.h"

namespace tmq::embed {
namespace {

FormTransition chain_transition(const TMesh& t, const PatchFrames& f, const int* code, const int* end) {
  FormTransition T;
  for (; code != end; ++code) T = T.then(across_form(t, f, *code / 2, *code % 2 == 1));
  return T;
}

}  // namespace

double SeparatrixDisplacement::degrees() const {
  if (!(exact.u > 0)) return 90;
  return std::atan2(std::abs(exact.v), exact.u) * 180 / M_PI;
}

SeparatrixDisplacement separatrix_displacement(const TMesh& t, const PatchFrames& f, const CoarseQuadMesh& cq,
                                               const BaseSeparatrix& s, bool with_form) {
  SeparatrixDisplacement d;
  d.from_node = cq.vertex_singular[s.from];
  d.to_node = cq.vertex_singular[s.to];
  const int h1 = s.halfedges.front(), hm = s.halfedges.back(), hb = CoarseQuadMesh::next(hm);
  const int r = h1 % 4;
  Transition T;
  for (size_t i = 0; i + 1 < s.halfedges.size(); ++i) T = T.then(cq.transition[CoarseQuadMesh::next(s.halfedges[i])]);
  const Vec2 D = T.inverse().apply(cq.singular_position[hb]) - cq.singular_position[h1];
  d.exact = rotate(D, -r);
  if (!with_form) return d;

  auto position = [&](int h) {
    const std::vector<int>& chain = cq.singular_chain.at(h);
    const int a = chain[0] / 2, node = cq.vertex_singular[cq.from(h)];
    LengthForm p = arc_end_form(t, f, a, chain[0] % 2 == 1, node);
    return chain_transition(t, f, chain.data() + 1, chain.data() + chain.size()).apply(p);
  };
  FormTransition TF;
  for (size_t i = 0; i + 1 < s.halfedges.size(); ++i) {
    const int g = CoarseQuadMesh::next(s.halfedges[i]);
    TF = TF.then(chain_transition(t, f, cq.crossed.data() + cq.crossed_start[g], cq.crossed.data() + cq.crossed_start[g + 1]));
  }
  LengthForm F = TF.inverse().apply(position(hb));
  F -= position(h1);
  d.form = F.rotated(-r);

  // self-checks: the form's value at the parametric lengths is the exact displacement,
  // at the quantization it is the separatrix's length along and 0 across
  const Vec2 x = d.form.eval(parametric_lengths(t));
  const auto q = d.form.eval(quantized_lengths(t));
  const double scale = 1 + std::abs(d.exact.u) + std::abs(d.exact.v);
  const auto name = [&]() {
    return "separatrix from node " + std::to_string(d.from_node) + " to node " + std::to_string(d.to_node);
  };
  if (std::abs(x.u - d.exact.u) > 1e-9 * scale || std::abs(x.v - d.exact.v) > 1e-9 * scale)
    throw AlgorithmError(name() + ": its displacement as a form in the arc lengths gives (" + format_double(x.u) + ", " +
                         format_double(x.v) + "), the development (" + format_double(d.exact.u) + ", " +
                         format_double(d.exact.v) + "): a bug, please report");
  if (q[0] != static_cast<long>(s.halfedges.size()) || q[1] != 0)
    throw AlgorithmError(name() + ": its quantized displacement is (" + std::to_string(q[0]) + ", " +
                         std::to_string(q[1]) + "), not (" + std::to_string(s.halfedges.size()) +
                         ", 0) as its " + std::to_string(s.halfedges.size()) + " edges: a bug, please report");
  return d;
}

}  // namespace tmq::embed
