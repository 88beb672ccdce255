// The feature graph's rules 3-4 (tools/param/crease_strips.h): a crease
// detected twice along a strip of slivers keeps one chain; a gap where the
// detection fell just below the threshold is bridged.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "formats/connectivity.h"
#include "formats/mesh.h"
#include "tools/param/feature_graph.h"
#include "tools/param/features.h"
#include "tools/param/frames.h"

namespace tmq {
namespace {

// A right-angled crease along x, its edge cut off by a chamfer of width w:
// the plane z = 0 (y <= 0) meets the chamfer in line A = (i, 0, 0), i = 0..n,
// at t = 42 degrees (by default); the chamfer meets the plane y = w cos t
// (z up) in line B = (j + 1/2, w cos t, w sin t), j = 0..n-1, at 90 - t. The chamfer
// is one strip of slivers between A and B (the staggered vertices of a CAD
// mesh).
struct Chamfer {
  TriMesh mesh;
  Connectivity conn;
  FaceFrames frames;
  int n = 8;
  int a(int i) const { return i; }
  int b(int j) const { return n + 1 + j; }
  int edge(int p, int q) const {
    for (int h = 0; h < 3 * mesh.num_faces(); ++h)
      if (mesh.faces[face_of(h)][h % 3] == p && mesh.faces[face_of(h)][(h % 3 + 1) % 3] == q)
        return conn.edge_of[h];
    for (int h = 0; h < 3 * mesh.num_faces(); ++h)
      if (mesh.faces[face_of(h)][h % 3] == q && mesh.faces[face_of(h)][(h % 3 + 1) % 3] == p)
        return conn.edge_of[h];
    ADD_FAILURE() << "no edge " << p << "-" << q;
    return 0;
  }
  explicit Chamfer(double w, double t = 42) {
    const double c = std::cos(t * M_PI / 180), s = std::sin(t * M_PI / 180);
    for (int i = 0; i <= n; ++i) mesh.positions.push_back({double(i), 0, 0});           // A
    for (int j = 0; j < n; ++j) mesh.positions.push_back({j + 0.5, w * c, w * s});      // B
    const int p1 = static_cast<int>(mesh.positions.size());  // rows y = -1, -2 of z = 0
    for (int r = 1; r <= 2; ++r)
      for (int i = 0; i <= n; ++i) mesh.positions.push_back({double(i), -double(r), 0});
    const int p2 = static_cast<int>(mesh.positions.size());  // rows z = w s + 1, + 2
    for (int r = 1; r <= 2; ++r)
      for (int j = 0; j < n; ++j) mesh.positions.push_back({j + 0.5, w * c, w * s + r});
    auto face = [&](int x, int y, int z, Vec3 out) {
      const Vec3 nrm = cross(mesh.positions[y] - mesh.positions[x], mesh.positions[z] - mesh.positions[x]);
      if (dot(nrm, out) >= 0)
        mesh.faces.push_back({x, y, z});
      else
        mesh.faces.push_back({x, z, y});
    };
    const Vec3 down{0, 0, -1}, side{0, 1, 0}, chamfer{0, s, -c};
    auto row1 = [&](int r, int i) { return r == 0 ? a(i) : p1 + (r - 1) * (n + 1) + i; };
    auto row2 = [&](int r, int j) { return r == 0 ? b(j) : p2 + (r - 1) * n + j; };
    for (int r = 0; r < 2; ++r)
      for (int i = 0; i < n; ++i) {
        face(row1(r, i), row1(r, i + 1), row1(r + 1, i + 1), down);
        face(row1(r, i), row1(r + 1, i + 1), row1(r + 1, i), down);
      }
    for (int r = 0; r < 2; ++r)
      for (int j = 0; j + 1 < n; ++j) {
        face(row2(r, j), row2(r, j + 1), row2(r + 1, j + 1), side);
        face(row2(r, j), row2(r + 1, j + 1), row2(r + 1, j), side);
      }
    for (int i = 0; i < n; ++i) face(a(i), a(i + 1), b(i), chamfer);
    for (int j = 0; j + 1 < n; ++j) face(b(j), a(j + 1), b(j + 1), chamfer);
    conn = build_connectivity(mesh);
    frames = compute_face_frames(mesh);
  }
  std::vector<char> detect(double angle = 40) const {
    FeatureOptions o;
    o.feature_angle_deg = angle;
    return detect_feature_edges(mesh, conn, frames, o);
  }
  FeatureGraphCleaning clean(const std::vector<char>& fe, double feature_angle = 40,
                             double spur = 2) const {
    FeatureGraphOptions o;
    o.spur_length = spur;
    o.feature_angle_deg = feature_angle;
    return clean_feature_graph(mesh, conn, frames, fe, o);
  }
  int count(const std::vector<char>& fe) const {
    int k = 0;
    for (char c : fe) k += c != 0;
    return k;
  }
};

TEST(ParamCreaseStrips, ChamferDetectedTwiceKeepsTheChainThatRunsPastTheStrip) {
  const Chamfer g(0.01);  // 0.01 wide, the strip distance 0.05 * 2
  const std::vector<char> fe = g.detect();
  ASSERT_EQ(g.count(fe), 2 * g.n - 1);  // A's 8 edges and B's 7
  const FeatureGraphCleaning r = g.clean(fe);
  // B lies inside the strip, A leaves it at both ends: B goes, though its
  // dihedral angles (48) are the larger
  EXPECT_EQ(r.strips, 1);
  EXPECT_EQ(r.parallel_edges, g.n - 1);
  EXPECT_EQ(r.spur_edges, 0);
  EXPECT_EQ(r.bridged_edges, 0);
  EXPECT_EQ(r.dropped, g.n - 1);
  for (int i = 0; i < g.n; ++i) EXPECT_TRUE(r.feature[g.edge(g.a(i), g.a(i + 1))]) << i;
  EXPECT_EQ(g.count(r.feature), g.n);
  for (const FeatureGraphChange& c : r.changes) {
    EXPECT_EQ(c.rule, FeatureGraphChange::Rule::parallel);
    EXPECT_FALSE(c.added);
    EXPECT_NE(c.reason.find("detected twice along a strip of slivers"), std::string::npos) << c.reason;
    EXPECT_NE(c.reason.find("fewer places (0 vs 2)"), std::string::npos) << c.reason;
  }
  // the same bytes on a second run
  EXPECT_EQ(g.clean(fe).feature, r.feature);
}

TEST(ParamCreaseStrips, PieceInsideTheStripGoesNotTheChainThatLeavesIt) {
  // A only from a(1) to a(5) (inside the strip), B whole: A lies inside, B
  // leaves the strip at both ends; A goes (though its dihedral is the smaller
  // here too), nothing to join.
  const Chamfer g(0.01);
  std::vector<char> fe(g.conn.num_edges(), 0);
  for (int i = 1; i < 5; ++i) fe[g.edge(g.a(i), g.a(i + 1))] = 1;
  for (int j = 0; j + 1 < g.n; ++j) fe[g.edge(g.b(j), g.b(j + 1))] = 1;
  const FeatureGraphCleaning r = g.clean(fe);
  EXPECT_EQ(r.strips, 1);
  EXPECT_EQ(r.parallel_edges, 4);
  for (int j = 0; j + 1 < g.n; ++j) EXPECT_TRUE(r.feature[g.edge(g.b(j), g.b(j + 1))]) << j;
  EXPECT_EQ(g.count(r.feature), g.n - 1);
}

TEST(ParamCreaseStrips, OverlappingDeadEndsSideBySideBecomeOneCrease) {
  // A from a(0) to a(5), B from b(4) to b(7) (b(4) at x 4.5, beside A's last
  // edge; a(5) at x 5 beside B's first edge): A's last edge a4-a5 (42 degrees,
  // B's first 48) goes, B's end b(4) is joined to a(4) instead.
  const Chamfer g(0.01);
  std::vector<char> fe(g.conn.num_edges(), 0);
  for (int i = 0; i < 5; ++i) fe[g.edge(g.a(i), g.a(i + 1))] = 1;
  for (int j = 4; j + 1 < g.n; ++j) fe[g.edge(g.b(j), g.b(j + 1))] = 1;
  const FeatureGraphCleaning r = g.clean(fe);
  EXPECT_EQ(r.strips, 1);
  EXPECT_EQ(r.parallel_edges, 1);
  EXPECT_EQ(r.bridged_edges, 1);
  EXPECT_FALSE(r.feature[g.edge(g.a(4), g.a(5))]);
  EXPECT_TRUE(r.feature[g.edge(g.a(4), g.b(4))]);
  EXPECT_EQ(g.count(r.feature), 8);
  for (const FeatureGraphChange& c : r.changes)
    EXPECT_NE(c.reason.find("overlap side by side"), std::string::npos) << c.reason;
}

TEST(ParamCreaseStrips, WhereTheDroppedChainLeavesTheStripTheKeptEndIsJoinedToIt) {
  // A from a(3) to a(8) (48 degrees), B from b(0) to b(6) (42 degrees): each
  // leaves the strip once (a6-a7, b2-b3), so the smaller dihedral decides: B's
  // run b3..b6 goes, and its edge b2-b3 where it leaves the strip; A's end a(3)
  // is joined to b(2): one crease b0 - b1 - b2 - a3 - ... - a8.
  const Chamfer g(0.01, 48);
  std::vector<char> fe(g.conn.num_edges(), 0);
  for (int i = 3; i < g.n; ++i) fe[g.edge(g.a(i), g.a(i + 1))] = 1;
  for (int j = 0; j < 6; ++j) fe[g.edge(g.b(j), g.b(j + 1))] = 1;
  const FeatureGraphCleaning r = g.clean(fe);
  EXPECT_EQ(r.strips, 1);
  EXPECT_EQ(r.parallel_edges, 4);
  EXPECT_EQ(r.bridged_edges, 1);
  EXPECT_EQ(r.spur_edges, 0);
  EXPECT_TRUE(r.feature[g.edge(g.a(3), g.b(2))]);
  for (int j = 2; j < 6; ++j) EXPECT_FALSE(r.feature[g.edge(g.b(j), g.b(j + 1))]) << j;
  for (int j = 0; j < 2; ++j) EXPECT_TRUE(r.feature[g.edge(g.b(j), g.b(j + 1))]) << j;
  for (int i = 3; i < g.n; ++i) EXPECT_TRUE(r.feature[g.edge(g.a(i), g.a(i + 1))]) << i;
  EXPECT_EQ(g.count(r.feature), 8);
  bool joined = false;
  for (const FeatureGraphChange& c : r.changes)
    joined |= c.added && c.reason.find("left the strip") != std::string::npos;
  EXPECT_TRUE(joined);
}

TEST(ParamCreaseStrips, ChainsFartherApartThanTheStripDistanceStay) {
  const Chamfer g(0.3);  // wider than 0.05 * 2
  const std::vector<char> fe = g.detect();
  const FeatureGraphCleaning r = g.clean(fe);
  EXPECT_EQ(r.strips, 0);
  EXPECT_EQ(r.feature, fe);
  // with no spur length (no target edge) the rule is off
  const Chamfer t(0.01);
  EXPECT_EQ(t.clean(t.detect(), 40, 0).strips, 0);
}

TEST(ParamCreaseStrips, GapJustBelowTheThresholdIsBridged) {
  const Chamfer g(0.3);
  std::vector<char> fe(g.conn.num_edges(), 0);
  // chain B only, with a gap of one edge (its dihedral, 48 degrees, counted as
  // if just below a threshold of 50)
  for (int j = 0; j + 1 < g.n; ++j)
    if (j != 3) fe[g.edge(g.b(j), g.b(j + 1))] = 1;
  const FeatureGraphCleaning r = g.clean(fe, 50);
  EXPECT_EQ(r.bridged_edges, 1);
  EXPECT_EQ(r.dropped, 0);
  EXPECT_TRUE(r.feature[g.edge(g.b(3), g.b(4))]);
  ASSERT_EQ(r.changes.size(), 1u);
  EXPECT_TRUE(r.changes[0].added);
  EXPECT_EQ(r.changes[0].rule, FeatureGraphChange::Rule::bridge);
  // below 0.8 of the feature angle (48 < 0.8 * 65): no bridge
  EXPECT_EQ(g.clean(fe, 65).bridged_edges, 0);
  // no feature angle (`l` lines only): no bridge
  EXPECT_EQ(g.clean(fe, 0).bridged_edges, 0);
  // a gap of four edges is longer than a bridge
  std::vector<char> wide = fe;
  for (int j = 1; j < 3; ++j) wide[g.edge(g.b(j), g.b(j + 1))] = 0;
  wide[g.edge(g.b(4), g.b(5))] = 0;
  EXPECT_EQ(g.clean(wide, 50).bridged_edges, 0);
}

}  // namespace
}  // namespace tmq
