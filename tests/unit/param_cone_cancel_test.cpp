// tmq-param: cone-pair cancellation (tools/param/cone_cancel.h).
#include <gtest/gtest.h>

#include <cmath>

#include "formats/connectivity.h"
#include "formats/errors.h"
#include "tests/unit/param_meshes.h"
#include "tools/param/cone_cancel.h"
#include "tools/param/cones.h"
#include "tools/param/cross_field.h"
#include "tools/param/curvature.h"
#include "tools/param/features.h"
#include "tools/param/frames.h"

namespace tmq {
namespace {

struct Torus {
  int n, m;
  TriMesh mesh;
  Connectivity conn;
  FaceFrames frames;
  CrossField field;
  ConeSet cones;
  int vertex(int i, int j) const { return ((i % n + n) % n) * m + ((j % m + m) % m); }
  // Faces of quad (i, j) of test::torus: (a,b,c) and (a,c,d).
  int face(int i, int j, int k) const { return 2 * (vertex(i, j)) + k; }
};

Torus make_torus(int n, int m, double curvature_weight) {
  Torus t{n, m, test::torus(n, m), {}, {}, {}, {}};
  t.conn = build_connectivity(t.mesh);
  t.frames = compute_face_frames(t.mesh);
  const FieldConstraints none =
      alignment_constraints(t.mesh, t.conn, t.frames, std::vector<char>(t.conn.num_edges(), 0));
  CrossFieldOptions o;
  o.curvature_weight = curvature_weight;
  t.field = compute_cross_field(t.mesh, t.conn, t.frames, none, o);
  t.cones = compute_cones(t.mesh, t.conn, t.frames, t.field.angle);
  return t;
}

// The field's rotation against parallel transport summed along a closed
// sequence of adjacent faces (radians): its holonomy round that loop, up to
// the transport's own (the same for every field).
double holonomy(const Torus& t, const std::vector<double>& angle, const std::vector<int>& loop) {
  double s = 0;
  for (size_t i = 0; i < loop.size(); ++i) {
    const int f = loop[i], g = loop[(i + 1) % loop.size()];
    int across = -1;
    for (int k = 0; k < 3; ++k)
      if (t.conn.twin[3 * f + k] >= 0 && face_of(t.conn.twin[3 * f + k]) == g) across = 3 * f + k;
    EXPECT_GE(across, 0) << "faces " << f << " and " << g << " are not adjacent";
    if (across >= 0) s += field_delta(t.frames, t.conn, angle, across);
  }
  return s;
}

// Round the tube at ring position i, and round the ring at tube position j.
std::vector<int> tube_loop(const Torus& t, int i) {
  std::vector<int> l;
  for (int j = 0; j < t.m; ++j) l.push_back(t.face(i, j, 0)), l.push_back(t.face(i, j, 1));
  return l;
}
std::vector<int> ring_loop(const Torus& t, int j) {
  // (a,c,d) of quad (i, j), then its (a,b,c), which shares the side
  // (i+1,j)-(i+1,j+1) with (a,c,d) of quad (i+1, j).
  std::vector<int> l;
  for (int i = 0; i < t.n; ++i) l.push_back(t.face(i, j, 1)), l.push_back(t.face(i, j, 0));
  return l;
}

TEST(ParamConeCancel, PrescribedPairAppearsAndItsCancellationRestoresTheField) {
  const Torus t = make_torus(24, 8, 1.0);
  ASSERT_EQ(t.cones.num_cones, 0);  // the curvature-aligned torus (param_field_test)
  // A valence-3 / valence-5 pair two ring steps apart on the outer equator.
  std::vector<int> target(t.mesh.num_vertices(), 4);
  const int a = t.vertex(5, 0), b = t.vertex(7, 0);
  target[a] = 3;
  target[b] = 5;
  const FieldWithCones paired = field_with_cones(t.mesh, t.conn, t.frames, t.field.angle, target);
  const ConeSet pc = compute_cones(t.mesh, t.conn, t.frames, paired.angle);
  EXPECT_EQ(pc.num_cones, 2);
  EXPECT_EQ(pc.valence[a], 3);
  EXPECT_EQ(pc.valence[b], 5);
  EXPECT_GT(paired.max_change, 0.01);
  // nearby_cone_pairs finds it within 3 ring steps, not within 1.
  const double step = norm(t.mesh.positions[t.vertex(6, 0)] - t.mesh.positions[t.vertex(5, 0)]);
  EXPECT_TRUE(nearby_cone_pairs(t.mesh, t.conn, pc, 1.5 * step).empty());
  const auto pairs = nearby_cone_pairs(t.mesh, t.conn, pc, 3 * step);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0][0], a);  // the positive index (valence 3) first
  EXPECT_EQ(pairs[0][1], b);
  // Cancelled: no cone left, and the field is the original one again
  // (up to quarter turns), so its holonomy round both handle loops is kept.
  std::vector<int> regular(t.mesh.num_vertices(), 4);
  const FieldWithCones back = field_with_cones(t.mesh, t.conn, t.frames, paired.angle, regular);
  EXPECT_EQ(compute_cones(t.mesh, t.conn, t.frames, back.angle).num_cones, 0);
  double worst = 0;
  for (int f = 0; f < t.mesh.num_faces(); ++f) {
    const double d = back.angle[f] - t.field.angle[f];
    worst = std::max(worst, std::fabs(d - M_PI / 2 * std::round(d / (M_PI / 2))));
  }
  EXPECT_LT(worst, 1e-6);
  for (int i : {0, 6, 13}) {
    EXPECT_NEAR(holonomy(t, back.angle, tube_loop(t, i)), holonomy(t, t.field.angle, tube_loop(t, i)), 1e-9);
  }
  for (int j : {0, 4}) {
    EXPECT_NEAR(holonomy(t, back.angle, ring_loop(t, j)), holonomy(t, t.field.angle, ring_loop(t, j)), 1e-9);
  }
}

TEST(ParamConeCancel, SmoothestTorusFieldLosesAllItsPairs) {
  // The smoothest field of a torus of revolution has cone pairs
  // (param_field_test); with every pair cancelled it has none.
  const Torus t = make_torus(24, 8, 0.0);
  ASSERT_GT(t.cones.num_cones, 0);
  const auto pairs = nearby_cone_pairs(t.mesh, t.conn, t.cones, 1e9);
  EXPECT_EQ(2 * static_cast<int>(pairs.size()), t.cones.num_cones);
  std::vector<int> target = t.cones.valence;
  for (auto [a, b] : pairs) {
    EXPECT_LT(t.cones.valence[a], 4);
    EXPECT_EQ(t.cones.valence[a] + t.cones.valence[b], 8);
    target[a] = target[b] = 4;
  }
  for (double smoothing : {0.0, 1.0}) {
    const FieldWithCones r = field_with_cones(t.mesh, t.conn, t.frames, t.field.angle, target, smoothing);
    const ConeSet c = compute_cones(t.mesh, t.conn, t.frames, r.angle);
    EXPECT_EQ(c.num_cones, 0) << smoothing;
    EXPECT_EQ(c.index_sum, 0);
  }
}

TEST(ParamConeCancel, SmoothingLowersTheEnergyOfTheSameCones) {
  // Prescribing the cones the field already has: smoothing 0 changes nothing,
  // smoothing 1 gives the smoothest field with those cones and the same
  // handle holonomy, whose energy is no higher.
  const Torus t = make_torus(24, 8, 1.0);
  std::vector<int> target(t.mesh.num_vertices(), 4);
  const FieldWithCones same = field_with_cones(t.mesh, t.conn, t.frames, t.field.angle, target, 0.0);
  EXPECT_LT(same.max_change, 1e-9);
  const FieldWithCones smooth = field_with_cones(t.mesh, t.conn, t.frames, t.field.angle, target, 1.0);
  EXPECT_EQ(compute_cones(t.mesh, t.conn, t.frames, smooth.angle).num_cones, 0);
  EXPECT_LE(cross_field_energy(t.mesh, t.conn, t.frames, smooth.angle),
            cross_field_energy(t.mesh, t.conn, t.frames, t.field.angle) + 1e-9);
}

// Area- and |q|-weighted mean squared angle from the field to the nearest
// principal direction.
double misalignment(const Torus& t, const std::vector<double>& angle,
                    const std::vector<std::complex<double>>& q) {
  double s = 0, w = 0;
  for (int f = 0; f < t.mesh.num_faces(); ++f) {
    double a = std::arg(q[f]) / 4 - angle[f];
    a -= M_PI / 2 * std::round(a / (M_PI / 2));
    s += t.frames.area[f] * std::abs(q[f]) * a * a;
    w += t.frames.area[f] * std::abs(q[f]);
  }
  return s / w;
}

TEST(ParamConeCancel, RealignmentKeepsTheConesAndFollowsThePrincipalDirections) {
  // The curvature-aligned torus field turned by a smooth wave round the ring
  // (no cone appears) is re-aligned to the parallels, with no cone added.
  const Torus t = make_torus(24, 8, 1.0);
  std::vector<double> turned = t.field.angle;
  for (int f = 0; f < t.mesh.num_faces(); ++f)
    turned[f] += 0.3 * std::sin(2 * M_PI * (f / (2 * t.m)) / t.n);
  ASSERT_EQ(compute_cones(t.mesh, t.conn, t.frames, turned).num_cones, 0);
  const auto q = principal_direction_field(t.mesh, t.conn, t.frames);
  const std::vector<double> aligned = align_with_cones(t.mesh, t.conn, t.frames, turned, q, 1.0);
  EXPECT_EQ(compute_cones(t.mesh, t.conn, t.frames, aligned).num_cones, 0);
  const double before = misalignment(t, turned, q), after = misalignment(t, aligned, q);
  EXPECT_GT(before, 1e-2);
  EXPECT_LT(after, 0.25 * before);
  // Weight 0: the smoothest field with the same jumps, smoother than the wave.
  const std::vector<double> smooth = align_with_cones(t.mesh, t.conn, t.frames, turned, q, 0.0);
  EXPECT_LT(cross_field_energy(t.mesh, t.conn, t.frames, smooth),
            cross_field_energy(t.mesh, t.conn, t.frames, turned));
}

TEST(ParamConeCancel, HandleLoopsKeepTheNearestQuarterTurnOfTheSmoothestField) {
  // The curvature-aligned torus field twisted by 1.2 rad round the ring (its
  // jump back at ring position 0 is reduced to 1.2 - pi/2, so no cone
  // appears): its holonomy round the ring loop is a quarter turn more than
  // the untwisted field's. Smoothed with no cone (smoothing 1), the default
  // takes the untwisted field's holonomy, the nearest quarter turn to the
  // smoothest field's, and is smoother; --keep-handle-holonomy keeps the twist.
  const Torus t = make_torus(24, 8, 1.0);
  std::vector<double> twisted = t.field.angle;
  for (int f = 0; f < t.mesh.num_faces(); ++f) twisted[f] += 1.2 * (f / (2 * t.m)) / t.n;
  ASSERT_EQ(compute_cones(t.mesh, t.conn, t.frames, twisted).num_cones, 0);
  const double untwisted = holonomy(t, t.field.angle, ring_loop(t, 3));
  ASSERT_NEAR(holonomy(t, twisted, ring_loop(t, 3)) - untwisted, M_PI / 2, 1e-9);
  const std::vector<int> regular(t.mesh.num_vertices(), 4);
  const FieldWithCones nearest = field_with_cones(t.mesh, t.conn, t.frames, twisted, regular, 1.0);
  const FieldWithCones kept =
      field_with_cones(t.mesh, t.conn, t.frames, twisted, regular, 1.0, HandleHolonomy::keep);
  EXPECT_EQ(compute_cones(t.mesh, t.conn, t.frames, nearest.angle).num_cones, 0);
  EXPECT_EQ(compute_cones(t.mesh, t.conn, t.frames, kept.angle).num_cones, 0);
  EXPECT_EQ(nearest.handle_turns, 1);
  EXPECT_EQ(kept.handle_turns, 0);
  for (int j : {0, 3, 6}) {
    const double before = holonomy(t, t.field.angle, ring_loop(t, j));
    EXPECT_NEAR(holonomy(t, nearest.angle, ring_loop(t, j)), before, 1e-6) << j;
    EXPECT_NEAR(holonomy(t, kept.angle, ring_loop(t, j)), before + M_PI / 2, 1e-6) << j;
  }
  for (int i : {0, 11}) {
    EXPECT_NEAR(holonomy(t, nearest.angle, tube_loop(t, i)), holonomy(t, t.field.angle, tube_loop(t, i)),
                1e-6);
  }
  EXPECT_LT(cross_field_energy(t.mesh, t.conn, t.frames, nearest.angle),
            0.95 * cross_field_energy(t.mesh, t.conn, t.frames, kept.angle));
}

TEST(ParamConeCancel, RefusesOpenMeshesAndTargetsThatBreakPoincareHopf) {
  const Torus t = make_torus(12, 6, 1.0);
  std::vector<int> target(t.mesh.num_vertices(), 4);
  target[t.vertex(1, 1)] = 3;  // index sum 1, not 4 chi = 0
  EXPECT_THROW(field_with_cones(t.mesh, t.conn, t.frames, t.field.angle, target), AlgorithmError);
  const TriMesh disk = test::square_disk(4);
  const Connectivity dc = build_connectivity(disk);
  const FaceFrames df = compute_face_frames(disk);
  EXPECT_THROW(field_with_cones(disk, dc, df, std::vector<double>(disk.num_faces(), 0.0),
                                std::vector<int>(disk.num_vertices(), 4)),
               AlgorithmError);
}

}  // namespace
}  // namespace tmq
