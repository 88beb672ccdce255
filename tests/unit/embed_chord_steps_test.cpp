// Unit tests of the chord route's steps (chord_route.h): which of a separatrix's
// grid points are waypoints (chord_stops.h), and the candidates of a layout
// node (chord_nodes.h). The whole route and its grid points: embed_chord_route_test.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/embed/chord_grid.h"
#include "tools/embed/chord_nodes.h"
#include "tools/embed/chord_stops.h"
#include "tools/embed/quantized_layout.h"
#include "tools/quantize/quantize.h"
#include "tools/trace/motorcycle_graph.h"
#include "tests/unit/gen_models.h"

namespace tmq {
namespace {

using Kept = std::vector<size_t>;

TEST(EmbedChordWaypoints, APointOnTheLineBetweenItsNeighboursIsNoWaypoint) {
  // (1, 0) is on the way from the start to (2, 0); (2, 1) on the way from (2, 0) to the end
  const std::vector<Vec2> dev{{1, 0}, {2, 0}, {2, 1}};
  EXPECT_EQ(embed::chord_waypoints({0, 0}, Vec2{2, 2}, dev, {1, 0}, {0, 1}), (Kept{1}));
  // to the boundary: no end, so the last grid point stays where its piece begins
  EXPECT_EQ(embed::chord_waypoints({0, 0}, std::nullopt, dev, {1, 0}, {0, 1}), (Kept{1, 2}));
  // a point back on the line (a turn of 180 degrees) is no point between its neighbours
  EXPECT_EQ(embed::chord_waypoints({0, 0}, std::nullopt, {{2, 0}, {1, 0}}, {1, 0}, {}), (Kept{0, 1}));
  // all on one straight line: none
  EXPECT_EQ(embed::chord_waypoints({0, 0}, Vec2{3, 0}, {{1, 0}, {2, 0}}, {1, 0}, {1, 0}), Kept{});
}

TEST(EmbedChordWaypoints, SteepFirstAndLastPointsAreSkippedButNotTheLastOneLeft) {
  // (0, 1) leaves the start at 90 degrees and (3, 1.5) at 26.6 to the start's direction (1, 0):
  // both skipped; (6, 1) is 9.5 degrees off
  const std::vector<Vec2> dev{{0, 1}, {3, 1.5}, {6, 1}};
  EXPECT_EQ(embed::chord_waypoints({0, 0}, Vec2{10, 0}, dev, {1, 0}, {1, 0}), (Kept{2}));
  // with no direction at the start, none is steep
  EXPECT_EQ(embed::chord_waypoints({0, 0}, Vec2{10, 0}, dev, {0, 0}, {1, 0}), (Kept{0, 1, 2}));
  // the end reached from (2, 1) along (0, 2), 90 degrees off its direction (1, 0): skipped
  EXPECT_EQ(embed::chord_waypoints({0, 0}, Vec2{2, 3}, {{1, 0}, {2, 1}}, {1, 0}, {1, 0}), (Kept{0}));
  // every point steep: the last one left stays
  EXPECT_EQ(embed::chord_waypoints({0, 0}, Vec2{-5, 5}, {{0, 1}, {-1, 3}}, {1, 0}, {1, 0}), (Kept{1}));
}

// Every passage of a separatrix through a layout node sees the node's candidates alike (the chord
// route's choice takes one key for all of them), each key once, with a default among them; on
// tmq-gen cones at alpha 45 quantized by the ILP (bends at grid points).
TEST(EmbedChordNodes, EveryPassageOfALayoutNodeSeesTheSameCandidatesOnce) {
  const SeamlessMesh M = test::generated_mesh(Family::cones, 3);
  bool ok = false;
  TMesh t = test::ilp_quantized(M, 45, &ok);
  ASSERT_TRUE(ok);
  const embed::QuantizedLayout l = embed::build_quantized_layout(t);
  const embed::ChordGrid grid(t, l, M);
  const embed::FeatureUnits fu = embed::feature_units(t, l.cq);
  EXPECT_TRUE(std::all_of(fu.arc.begin(), fu.arc.end(), [](int a) { return a < 0; }));  // no feature arcs
  std::map<int, std::set<embed::GridKey>> seen;  // per layout node: its candidates' keys
  long passages = 0;
  for (const embed::BaseSeparatrix& sp : l.bc.separatrices)
    for (size_t i = 1; i < sp.halfedges.size(); ++i) {
      const int h = sp.halfedges[i], v = l.cq.from(h);
      const int node = l.bc.vertex_node[v];
      if (node < 0) continue;
      size_t pick = 99;
      const std::vector<embed::GridView> views = embed::vertex_views(l, grid, fu, h, sp.halfedges[i - 1], &pick);
      ASSERT_FALSE(views.empty()) << "layout node " << node;
      EXPECT_LT(pick, views.size());
      std::set<embed::GridKey> keys;
      for (const embed::GridView& x : views) {
        EXPECT_TRUE(keys.insert(x.key).second) << "layout node " << node << ": a key twice";
        EXPECT_GE(x.at.face, 0);
      }
      const auto [it, first] = seen.emplace(node, keys);
      if (!first) {
        EXPECT_EQ(it->second, keys) << "layout node " << node;
      }
      ++passages;
    }
  EXPECT_GT(passages, 0);
  EXPECT_GT(seen.size(), 0u);
}

}  // namespace
}  // namespace tmq
