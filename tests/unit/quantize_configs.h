// Small T-meshes for the quantization tests (see quantize_tmesh_builder.h).
// Coordinates are exact (multiples of 1/2), so every length is exact.
#pragma once
#include "tests/unit/quantize_tmesh_builder.h"

namespace tmq::test {

// [0,2]x[0,1]: one patch, four corners, four boundary traces of one arc each.
inline TMesh single_patch(double alpha = 15) {
  PlanarTMesh b;
  add_rectangle(b, 2, 1, {});
  return b.build(alpha);
}

// [0,2]x[0,1] split by a feature trace from (1,0) to (1,1): two patches.
inline TMesh strip_2x1(double alpha = 15) {
  PlanarTMesh b;
  int f0 = b.node(1, 0), f1 = b.node(1, 1);
  add_rectangle(b, 2, 1, {{{1, 0}, f0}, {{1, 1}, f1}});
  b.trace(TraceKind::feature, {f0, f1}, StopReason::extent);
  return b.build(alpha);
}

// [0,4]x[0,3] with cones A = (1,1) and B = (3,2), each tracing its full
// horizontal and vertical line to the boundary: a conforming 3x3 grid.
// Traces: 0-3 boundary (bottom, right, top, left), 4 A+u, 5 A+v, 6 A-u, 7 A-v,
// 8 B+u, 9 B+v, 10 B-u, 11 B-v. atan(1/2) = 26.6 deg between A and B.
struct TwoCones {
  TMesh t;
  int a = -1, b = -1;  // cone nodes
};
inline TwoCones two_cones(double alpha) {
  PlanarTMesh p;
  TwoCones r;
  r.a = p.node(1, 1, NodeKind::cone, 5);
  r.b = p.node(3, 2, NodeKind::cone, 3);
  int x12 = p.node(1, 2), x31 = p.node(3, 1);
  int b10 = p.node(1, 0), b30 = p.node(3, 0), b41 = p.node(4, 1), b42 = p.node(4, 2);
  int b13 = p.node(1, 3), b33 = p.node(3, 3), b01 = p.node(0, 1), b02 = p.node(0, 2);
  add_rectangle(p, 4, 3,
                {{{1, 0}, b10}, {{3, 0}, b30}, {{4, 1}, b41}, {{4, 2}, b42}, {{1, 3}, b13}, {{3, 3}, b33},
                 {{0, 1}, b01}, {{0, 2}, b02}});
  p.trace(TraceKind::motorcycle, {r.a, x31, b41}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {r.a, x12, b13}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {r.a, b01}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {r.a, b10}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {r.b, b42}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {r.b, b33}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {r.b, x12, b02}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {r.b, x31, b30}, StopReason::boundary);
  r.t = p.build(alpha);
  return r;
}

// [0,3]x[0,2] with cones A = (1,1) and B = (2,1) on one iso-line: A's +u trace
// runs into B (an `end` row), B has no -u trace (it would run on the same arc).
// Trace 4 is A+u.
inline TwoCones aligned_cones(double alpha) {
  PlanarTMesh p;
  TwoCones r;
  r.a = p.node(1, 1, NodeKind::cone, 3);
  r.b = p.node(2, 1, NodeKind::cone, 3);
  int b10 = p.node(1, 0), b20 = p.node(2, 0), b31 = p.node(3, 1);
  int b12 = p.node(1, 2), b22 = p.node(2, 2), b01 = p.node(0, 1);
  add_rectangle(p, 3, 2, {{{1, 0}, b10}, {{2, 0}, b20}, {{3, 1}, b31}, {{1, 2}, b12}, {{2, 2}, b22}, {{0, 1}, b01}});
  p.trace(TraceKind::motorcycle, {r.a, r.b}, StopReason::criterion);
  p.trace(TraceKind::motorcycle, {r.a, b12}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {r.a, b01}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {r.a, b10}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {r.b, b31}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {r.b, b22}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {r.b, b20}, StopReason::boundary);
  r.t = p.build(alpha);
  return r;
}

// [0,4]x[0,2], cones A = (1,1), B = (3,1.5); B's -v trace ends on A's +u trace
// at (3,1): a T-junction, so the patch [1,4]x[0,1] has one arc at the bottom
// and two at the top (one consistency row).
inline TwoCones tjunction(double alpha) {
  PlanarTMesh p;
  TwoCones r;
  r.a = p.node(1, 1, NodeKind::cone, 3);
  r.b = p.node(3, 1.5, NodeKind::cone, 5);
  int t31 = p.node(3, 1), x115 = p.node(1, 1.5);
  int b10 = p.node(1, 0), b41 = p.node(4, 1), b415 = p.node(4, 1.5), b12 = p.node(1, 2), b32 = p.node(3, 2);
  int b01 = p.node(0, 1), b015 = p.node(0, 1.5);
  add_rectangle(p, 4, 2,
                {{{1, 0}, b10}, {{4, 1}, b41}, {{4, 1.5}, b415}, {{1, 2}, b12}, {{3, 2}, b32}, {{0, 1}, b01},
                 {{0, 1.5}, b015}});
  p.trace(TraceKind::motorcycle, {r.a, t31, b41}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {r.a, x115, b12}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {r.a, b01}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {r.a, b10}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {r.b, b415}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {r.b, b32}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {r.b, x115, b015}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {r.b, t31}, StopReason::criterion);
  r.t = p.build(alpha);
  return r;
}

// [0,3]x[0,2], two feature traces x = 1 and x = 2 (bottom to top); cones
// A = (0.5,1) and B = (2.5,1) whose +u / -u traces end on them at L = (1,1)
// and R = (2,1). The middle patch [1,2]x[0,2] has two arcs on each long side.
struct FeaturePair {
  TMesh t;
  int a = -1, b = -1, l = -1, r = -1;
};
inline FeaturePair feature_pair(double alpha = 15) {
  PlanarTMesh p;
  FeaturePair f;
  f.a = p.node(0.5, 1, NodeKind::cone, 3);
  f.b = p.node(2.5, 1, NodeKind::cone, 3);
  f.l = p.node(1, 1);
  f.r = p.node(2, 1);
  int b05 = p.node(0.5, 0), b10 = p.node(1, 0), b20 = p.node(2, 0), b25 = p.node(2.5, 0);
  int t05 = p.node(0.5, 2), t10 = p.node(1, 2), t20 = p.node(2, 2), t25 = p.node(2.5, 2);
  int l01 = p.node(0, 1), r31 = p.node(3, 1);
  add_rectangle(p, 3, 2,
                {{{0.5, 0}, b05}, {{1, 0}, b10}, {{2, 0}, b20}, {{2.5, 0}, b25}, {{0.5, 2}, t05}, {{1, 2}, t10},
                 {{2, 2}, t20}, {{2.5, 2}, t25}, {{0, 1}, l01}, {{3, 1}, r31}});
  p.trace(TraceKind::feature, {b10, f.l, t10}, StopReason::extent);
  p.trace(TraceKind::feature, {b20, f.r, t20}, StopReason::extent);
  p.trace(TraceKind::motorcycle, {f.a, f.l}, StopReason::criterion);
  p.trace(TraceKind::motorcycle, {f.a, t05}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {f.a, l01}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {f.a, b05}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {f.b, r31}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {f.b, t25}, StopReason::boundary);
  p.trace(TraceKind::motorcycle, {f.b, f.r}, StopReason::criterion);
  p.trace(TraceKind::motorcycle, {f.b, b25}, StopReason::boundary);
  f.t = p.build(alpha);
  return f;
}

// The unit cube as a closed T-mesh: 8 valence-3 cones, 12 arcs (its edges),
// each a trace from cone to cone, 6 patches (its faces). Not planar.
inline TMesh cube_like(double alpha = 15) {
  TMesh t;
  t.input = "test-cube";
  t.alpha = alpha;
  auto vid = [](int x, int y, int z) { return x + 2 * y + 4 * z; };
  for (int i = 0; i < 8; ++i) {
    TNode n;
    n.kind = NodeKind::cone;
    n.valence = 3;
    n.vertex = i;
    n.face = 0;
    n.bary = {1, 0, 0};
    t.nodes.push_back(n);
  }
  // Edges: from the vertex with the lower index along +x, +y or +z.
  std::map<std::pair<int, int>, int> arc_of;
  for (int a = 0; a < 8; ++a)
    for (int axis = 0; axis < 3; ++axis) {
      if (a & (1 << axis)) continue;
      int b = a | (1 << axis);
      TArc arc;
      arc.trace = static_cast<int>(t.traces.size());
      arc.from = a;
      arc.to = b;
      arc.length = 1;
      arc.lperp = 1;  // half of 1 on each of its two faces
      arc.face = 0;
      arc_of[{a, b}] = static_cast<int>(t.arcs.size());
      TTrace tr;
      tr.kind = TraceKind::motorcycle;
      tr.origin = a;
      tr.end = b;
      tr.stop = StopReason::criterion;
      tr.length = 1;
      tr.arcs = {static_cast<int>(t.arcs.size())};
      t.arcs.push_back(arc);
      t.traces.push_back(tr);
    }
  auto half = [&](int a, int b) {
    auto it = arc_of.find({a, b});
    if (it != arc_of.end()) return HalfArc{it->second, true};
    return HalfArc{arc_of.at({b, a}), false};
  };
  // Faces, counter-clockwise seen from outside.
  const int faces[6][4] = {
      {vid(0, 0, 0), vid(0, 1, 0), vid(1, 1, 0), vid(1, 0, 0)},  // z = 0
      {vid(0, 0, 1), vid(1, 0, 1), vid(1, 1, 1), vid(0, 1, 1)},  // z = 1
      {vid(0, 0, 0), vid(1, 0, 0), vid(1, 0, 1), vid(0, 0, 1)},  // y = 0
      {vid(0, 1, 0), vid(0, 1, 1), vid(1, 1, 1), vid(1, 1, 0)},  // y = 1
      {vid(0, 0, 0), vid(0, 0, 1), vid(0, 1, 1), vid(0, 1, 0)},  // x = 0
      {vid(1, 0, 0), vid(1, 1, 0), vid(1, 1, 1), vid(1, 0, 1)},  // x = 1
  };
  for (const auto& f : faces) {
    TPatch p;
    for (int s = 0; s < 4; ++s) p.sides[s] = {half(f[s], f[(s + 1) % 4])};
    p.width = p.height = 1;
    t.patches.push_back(p);
  }
  check_tmesh(t);
  return t;
}

}  // namespace tmq::test
