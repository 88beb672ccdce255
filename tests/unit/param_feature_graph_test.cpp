// The feature graph cleaned as curves (tools/param/feature_graph.h): sliver
// caps, creases drawn twice through a sliver, the spurs that leaves.
#include <gtest/gtest.h>

#include <algorithm>

#include "formats/connectivity.h"
#include "formats/mesh.h"
#include "tools/param/feature_graph.h"
#include "tools/param/frames.h"

namespace tmq {
namespace {

struct Graph {
  TriMesh mesh;
  Connectivity conn;
  FaceFrames frames;
  std::vector<char> feature;

  void build() {
    conn = build_connectivity(mesh);
    frames = compute_face_frames(mesh);
    feature.assign(conn.num_edges(), 0);
  }
  int edge(int a, int b) const {
    for (int h = 0; h < 3 * mesh.num_faces(); ++h)
      if (mesh.faces[face_of(h)][h % 3] == a && mesh.faces[face_of(h)][(h % 3 + 1) % 3] == b)
        return conn.edge_of[h];
    ADD_FAILURE() << "no edge " << a << "-" << b;
    return 0;
  }
  void mark(std::initializer_list<std::pair<int, int>> edges) {
    for (auto [a, b] : edges) feature[edge(a, b)] = 1;
  }
  FeatureGraphCleaning clean(double spur = 0, double sliver = kDefaultSliverAngle) const {
    FeatureGraphOptions o;
    o.sliver_angle_deg = sliver;
    o.spur_length = spur;
    return clean_feature_graph(mesh, conn, frames, feature, o);
  }
};

// A crease along the x axis, f - a - c - g, where a sliver cap (a, c, b) with
// b 0.01 above the line sits on it: all three edges of the cap are features.
Graph cap_on_a_crease() {
  Graph g;
  //             a          b              c          d          e           f           g
  g.mesh.positions = {{0, 0, 0}, {1, 0.01, 0}, {2, 0, 0}, {1, 1, 0}, {1, -1, 0}, {-1, 0, 0}, {3, 0, 0}};
  g.mesh.faces = {{0, 2, 1}, {0, 4, 2}, {0, 1, 3}, {1, 2, 3},  // the cap, below, above
                  {5, 0, 3}, {5, 4, 0}, {2, 6, 3}, {2, 4, 6}};  // the crease continues both ways
  g.build();
  g.mark({{5, 0}, {0, 1}, {1, 2}, {2, 0}, {2, 6}});
  return g;
}

TEST(ParamFeatureGraph, SliverCapKeepsItsLongEdgeWhenNoCurveLeavesAtTheObtuseCorner) {
  const Graph g = cap_on_a_crease();
  const FeatureGraphCleaning r = g.clean();
  ASSERT_EQ(r.changes.size(), 2u);
  EXPECT_EQ(r.caps, 1);
  for (const auto& c : r.changes) {
    EXPECT_EQ(c.rule, FeatureGraphChange::Rule::cap);
    EXPECT_EQ(c.face, 0);
    EXPECT_NE(c.reason.find("face 0"), std::string::npos) << c.reason;
  }
  EXPECT_FALSE(r.feature[g.edge(0, 1)]);
  EXPECT_FALSE(r.feature[g.edge(1, 2)]);
  for (auto [a, b] : {std::pair{5, 0}, {2, 0}, {2, 6}}) EXPECT_TRUE(r.feature[g.edge(a, b)]);
  // with the cleaning off, nothing changes
  EXPECT_EQ(g.clean(0, 0).feature, g.feature);
  EXPECT_TRUE(g.clean(0, 0).changes.empty());
}

TEST(ParamFeatureGraph, SliverCapLosesItsLongEdgeWhereACurveMeetsTheObtuseCorner) {
  Graph g = cap_on_a_crease();
  g.mark({{1, 3}});  // a crease from b up to d
  const FeatureGraphCleaning r = g.clean();
  ASSERT_EQ(r.changes.size(), 1u);
  EXPECT_EQ(r.changes[0].edge, g.edge(2, 0));
  for (auto [a, b] : {std::pair{5, 0}, {0, 1}, {1, 2}, {2, 6}, {1, 3}}) EXPECT_TRUE(r.feature[g.edge(a, b)]);
}

TEST(ParamFeatureGraph, TriangleBetweenThreeCreasesIsNoCap) {
  // a well-shaped triangle whose three edges are features is left alone
  Graph g;
  g.mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 0.8, 0}, {0.5, -0.8, 0.3}, {1.2, 0.8, 0.3}, {-0.2, 0.8, 0.3}};
  g.mesh.faces = {{0, 1, 2}, {1, 0, 3}, {2, 1, 4}, {0, 2, 5}};
  g.build();
  g.mark({{0, 1}, {1, 2}, {2, 0}});
  const FeatureGraphCleaning r = g.clean(10);
  EXPECT_TRUE(r.changes.empty());
  EXPECT_EQ(r.feature, g.feature);
}

// Two feature edges v-p and v-q meeting at about 2.9 degrees in the sliver
// (v, q, p); the crease comes in along x - v. With `lift`, u (above the
// sliver) is raised, so that the edge v-p has the larger dihedral angle.
Graph doubled_crease(double lift) {
  Graph g;
  //                  v          p              q               u             w           r          x
  g.mesh.positions = {{0, 0, 0}, {2, 0.05, 0}, {2, -0.05, 0}, {1, 1, lift}, {1, -1, 0}, {3, 0, 0}, {-1, 0, 0}};
  g.mesh.faces = {{0, 2, 1}, {0, 1, 3}, {0, 4, 2}, {2, 5, 1},
                  {1, 5, 3}, {2, 4, 5}, {6, 0, 3}, {6, 4, 0}};
  g.build();
  return g;
}

TEST(ParamFeatureGraph, DoubledCreaseDropsTheEdgeToADeadEnd) {
  Graph g = doubled_crease(0);
  g.mark({{6, 0}, {0, 1}, {0, 2}, {2, 5}});  // p (1) is a dead end, q (2) continues to r
  const FeatureGraphCleaning r = g.clean();
  ASSERT_EQ(r.changes.size(), 1u);
  EXPECT_EQ(r.doubled, 1);
  EXPECT_EQ(r.changes[0].rule, FeatureGraphChange::Rule::doubled);
  EXPECT_EQ(r.changes[0].edge, g.edge(0, 1));
  EXPECT_NE(r.changes[0].reason.find("dead end"), std::string::npos) << r.changes[0].reason;
  EXPECT_TRUE(r.feature[g.edge(0, 2)]);
  EXPECT_TRUE(r.feature[g.edge(2, 5)]);
  // a wider sliver angle threshold is needed to see it as doubled: 2 degrees is not enough
  EXPECT_TRUE(g.clean(0, 2).changes.empty());
}

TEST(ParamFeatureGraph, DoubledCreaseDropsTheEdgeWithTheLargerDihedral) {
  for (bool up : {false, true}) {
    Graph g = doubled_crease(0.5);
    if (!up) {  // the same, mirrored: w (below) raised instead of u
      g.mesh.positions[3].z = 0;
      g.mesh.positions[4].z = 0.5;
      g.build();
    }
    g.mark({{6, 0}, {0, 1}, {0, 2}, {1, 5}, {2, 5}});  // both continue to r
    // at v the raised side's edge goes; p-r and q-r then meet at 5.7 degrees at r, and the
    // one to the dead end goes: one curve x - v - r is left
    const FeatureGraphCleaning r = g.clean();
    ASSERT_EQ(r.changes.size(), 2u) << up;
    EXPECT_EQ(r.doubled, 2);
    EXPECT_EQ(r.changes[0].edge, up ? g.edge(0, 1) : g.edge(2, 0)) << r.changes[0].reason;
    EXPECT_NE(r.changes[0].reason.find("dihedral"), std::string::npos) << r.changes[0].reason;
    EXPECT_EQ(r.changes[1].edge, up ? g.edge(1, 5) : g.edge(2, 5)) << r.changes[1].reason;
    EXPECT_NE(r.changes[1].reason.find("dead end"), std::string::npos) << r.changes[1].reason;
    const int kept = up ? 2 : 1;  // q or p
    EXPECT_TRUE(r.feature[g.edge(6, 0)]);
    EXPECT_TRUE(r.feature[g.edge(0, kept)] || r.feature[g.edge(kept, 0)]);
    EXPECT_TRUE(r.feature[g.edge(kept, 5)]);
  }
}

TEST(ParamFeatureGraph, SpurLeftByADoubledCreaseGoesWhenShort) {
  Graph g = doubled_crease(0.5);
  g.mark({{6, 0}, {0, 1}, {0, 2}, {2, 5}, {1, 3}});  // p continues to u, q to r
  // v-p (larger dihedral) goes; p - u (about 1.5 long) is then a spur
  const FeatureGraphCleaning kept = g.clean(1.0);
  ASSERT_EQ(kept.changes.size(), 1u);
  EXPECT_TRUE(kept.feature[g.edge(1, 3)]);
  const FeatureGraphCleaning gone = g.clean(2.0);
  ASSERT_EQ(gone.changes.size(), 2u);
  EXPECT_EQ(gone.spur_edges, 1);
  EXPECT_EQ(gone.changes[1].rule, FeatureGraphChange::Rule::spur);
  EXPECT_EQ(gone.changes[1].edge, g.edge(1, 3));
  EXPECT_FALSE(gone.feature[g.edge(1, 3)]);
  EXPECT_TRUE(gone.feature[g.edge(6, 0)]);
  EXPECT_TRUE(gone.feature[g.edge(0, 2)]);
}

TEST(ParamFeatureGraph, Deterministic) {
  const Graph g = cap_on_a_crease();
  const FeatureGraphCleaning a = g.clean(1), b = g.clean(1);
  EXPECT_EQ(a.feature, b.feature);
  ASSERT_EQ(a.changes.size(), b.changes.size());
  for (size_t i = 0; i < a.changes.size(); ++i) EXPECT_EQ(a.changes[i].reason, b.changes[i].reason);
}

}  // namespace
}  // namespace tmq
