#include "tools/embed/length_form.h"

namespace tmq::embed {
namespace {

std::array<long, 2> rot(std::array<long, 2> c, int r) {
  switch (((r % 4) + 4) % 4) {
    case 0: return c;
    case 1: return {-c[1], c[0]};
    case 2: return {-c[0], -c[1]};
    default: return {c[1], -c[0]};
  }
}

std::array<long, 2> dir_of_side(int s) { return rot({1, 0}, s); }

}  // namespace

void LengthForm::add(int arc, long cu, long cv) {
  if (cu == 0 && cv == 0) return;
  auto [it, fresh] = terms.try_emplace(arc, std::array<long, 2>{cu, cv});
  if (fresh) return;
  it->second[0] += cu;
  it->second[1] += cv;
  if (it->second[0] == 0 && it->second[1] == 0) terms.erase(it);
}

LengthForm& LengthForm::operator+=(const LengthForm& o) {
  for (const auto& [a, c] : o.terms) add(a, c[0], c[1]);
  return *this;
}

LengthForm& LengthForm::operator-=(const LengthForm& o) {
  for (const auto& [a, c] : o.terms) add(a, -c[0], -c[1]);
  return *this;
}

LengthForm LengthForm::rotated(int r) const {
  LengthForm out;
  for (const auto& [a, c] : terms) out.terms.emplace_hint(out.terms.end(), a, rot(c, r));
  return out;
}

Vec2 LengthForm::eval(const std::vector<double>& length) const {
  Vec2 x{0, 0};
  for (const auto& [a, c] : terms) {
    x.u += static_cast<double>(c[0]) * length[a];
    x.v += static_cast<double>(c[1]) * length[a];
  }
  return x;
}

std::array<long, 2> LengthForm::eval(const std::vector<long>& length) const {
  std::array<long, 2> x{0, 0};
  for (const auto& [a, c] : terms) {
    x[0] += c[0] * length[a];
    x[1] += c[1] * length[a];
  }
  return x;
}

LengthForm FormTransition::apply(const LengthForm& p) const {
  LengthForm out = p.rotated(r);
  out += t;
  return out;
}

FormTransition FormTransition::then(const FormTransition& b) const {
  FormTransition out;
  out.r = (r + b.r) % 4;
  out.t = t.rotated(b.r);
  out.t += b.t;
  return out;
}

FormTransition FormTransition::inverse() const {
  FormTransition out;
  out.r = (4 - r) % 4;
  out.t -= t.rotated(out.r);
  return out;
}

LengthForm corner_form(const TMesh& t, int p, int k) {
  LengthForm out;
  const TPatch& patch = t.patches[p];
  k &= 3;
  if (k == 1 || k == 2)
    for (const HalfArc& h : patch.sides[0]) out.add(h.arc, 1, 0);
  if (k == 2 || k == 3)
    for (const HalfArc& h : patch.sides[1]) out.add(h.arc, 0, 1);
  return out;
}

LengthForm side_point_form(const TMesh& t, int p, int s, int index, bool at_end) {
  LengthForm out = corner_form(t, p, s);
  const auto e = dir_of_side(s);
  const auto& side = t.patches[p].sides[s];
  const int upto = index + (at_end ? 1 : 0);
  for (int i = 0; i < upto; ++i) out.add(side[i].arc, e[0], e[1]);
  return out;
}

LengthForm arc_end_form(const TMesh& t, const PatchFrames& f, int arc, bool left, int node) {
  const ArcSide& as = left ? f.left[arc] : f.right[arc];
  const bool at_from = t.arcs[arc].from == node;
  // the left half-arc runs from -> to, the right one to -> from
  const bool at_end = left ? !at_from : at_from;
  return side_point_form(t, as.patch, as.side, as.index, at_end);
}

FormTransition across_form(const TMesh& t, const PatchFrames& f, int arc, bool from_left) {
  const Transition& a = from_left ? f.face_to_left[arc] : f.face_to_right[arc];
  const Transition& b = from_left ? f.face_to_right[arc] : f.face_to_left[arc];
  const int from = t.arcs[arc].from;
  FormTransition out;
  out.r = ((b.r - a.r) % 4 + 4) % 4;
  out.t = arc_end_form(t, f, arc, !from_left, from);
  out.t -= arc_end_form(t, f, arc, from_left, from).rotated(out.r);
  return out;
}

std::vector<double> parametric_lengths(const TMesh& t) {
  std::vector<double> l(t.arcs.size());
  for (size_t a = 0; a < t.arcs.size(); ++a) l[a] = t.arcs[a].length;
  return l;
}

std::vector<long> quantized_lengths(const TMesh& t) {
  std::vector<long> l(t.arcs.size());
  for (size_t a = 0; a < t.arcs.size(); ++a) l[a] = t.arcs[a].q;
  return l;
}

}  // namespace tmq::embed
