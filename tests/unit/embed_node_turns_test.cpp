// Unit tests of the chord route's third choice of the layout nodes' points
// (node_turns.h): a separatrix along a strip of quantized width 0 that must
// get from one side of it to the other crosses it where its nodes are far
// apart along the strip (a gentle piece), not next to its cone where the
// second choice left it (a turn of 76 degrees at a crossing node: the shared
// block through tmq-param --feature-angle 40 at alpha 35); steep first
// pieces still come first; a choice without sharp turns stays as it is.
#include <gtest/gtest.h>

#include <cmath>

#include "tools/embed/node_points.h"
#include "tools/embed/node_turns.h"

namespace tmq {
namespace {

using embed::GridKey;
using embed::NodePassage;
using embed::NodePath;

std::vector<Vec2> polyline(const NodePath& P, const std::map<int, GridKey>& choice) {
  std::vector<Vec2> pts{P.start};
  for (const NodePassage& p : P.passages) pts.push_back(p.dev[embed::chosen_candidate(p, choice)]);
  if (P.end) pts.push_back(*P.end);
  return pts;
}

// the largest turn (degrees) of the polyline of path P under the choice
double largest_turn(const NodePath& P, const std::map<int, GridKey>& choice) {
  const std::vector<Vec2> pts = polyline(P, choice);
  double worst = 0;
  for (size_t i = 1; i + 1 < pts.size(); ++i) {
    const Vec2 a = pts[i] - pts[i - 1], b = pts[i + 1] - pts[i];
    worst = std::max(worst, std::abs(std::atan2(cross(a, b), dot(a, b))) * 180 / M_PI);
  }
  return worst;
}

// A strip between v = 0 and v = -w quantized to width 0: layout node n at u[n] merges a T-mesh
// node on either side (near: 10 + n at v = 0, far: 20 + n at v = -w). Path 0 leaves a cone at
// (0, 0) along +u and ends at `end` past the far side; path 1 + n crosses the strip at node n
// from (u, 3) to (u, -w - 3). The second choice's result: node 0 on the near side (the first
// piece along the cone's direction), every other node on the far side.
struct Strip {
  std::vector<NodePath> paths;
  std::map<int, GridKey> choice;
};

Strip strip(const std::vector<double>& u, double w, Vec2 end) {
  Strip s;
  NodePath along;
  along.start = {0, 0};
  along.end = end;
  along.start_dir = {1, 0};
  along.end_dir = {1, 0};
  for (int n = 0; n < static_cast<int>(u.size()); ++n) {
    NodePassage p;
    p.node = n;
    p.keys = {{-1 - (10 + n), 0}, {-1 - (20 + n), 0}};
    p.dev = {{u[n], 0}, {u[n], -w}};
    along.passages.push_back(p);
    NodePath cross;
    cross.start = {u[n], 3};
    cross.end = Vec2{u[n], -w - 3};
    cross.start_dir = {0, -1};
    cross.end_dir = {0, -1};
    cross.passages.push_back(p);
    s.paths.push_back(cross);
    s.choice[n] = p.keys[n == 0 ? 0 : 1];
  }
  s.paths.insert(s.paths.begin(), along);
  return s;
}

// the nodes' positions along the strip as on the block (0.26 from the first to the second, the
// widest gap, 2.8, from the seventh to the eighth)
const std::vector<double> kBlock{0.67, 0.93, 1.80, 2.67, 2.90, 3.01, 3.12, 5.90, 6.42, 8.90};

TEST(EmbedNodeTurns, ASeparatrixCrossesAStripOfWidthZeroWhereItsNodesAreFarApart) {
  // (its end on the far side just past the last node: the last piece must stay near +u)
  Strip s = strip(kBlock, 1.03, {9.5, -1.03});
  EXPECT_NEAR(largest_turn(s.paths[0], s.choice), std::atan2(1.03, 0.26) * 180 / M_PI, 1e-9);  // 75.8 degrees
  // the second choice's moves leave it there: one node alone moved to the near side moves the
  // steep piece on
  std::map<int, GridKey> second = s.choice;
  embed::shorten_node_points(s.paths, second, true);
  EXPECT_GT(largest_turn(s.paths[0], second), 45);
  const long moved = embed::straighten_node_points(s.paths, s.choice);
  EXPECT_GE(moved, 1);
  for (int n = 0; n < 10; ++n) EXPECT_EQ(s.choice.at(n), GridKey(-1 - (n < 7 ? 10 + n : 20 + n), 0)) << "node " << n;
  EXPECT_NEAR(largest_turn(s.paths[0], s.choice), std::atan2(1.03, 5.90 - 3.12) * 180 / M_PI, 1e-9);  // 20.3
  for (int n = 1; n <= 10; ++n) EXPECT_EQ(largest_turn(s.paths[n], s.choice), 0) << "path " << n;
  // the rank: no steep end piece, no turn past 45 degrees
  const embed::TurnRank r = embed::turn_rank(s.paths, s.choice, 45);
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.degenerate, 0);
  EXPECT_EQ(r.steep, 0);
  EXPECT_EQ(r.excess, 0);
  // again from the result: nothing moves
  const std::map<int, GridKey> after = s.choice;
  EXPECT_EQ(embed::straighten_node_points(s.paths, s.choice), 0);
  EXPECT_EQ(s.choice, after);
}

TEST(EmbedNodeTurns, WhereEveryCrossingIsSharpItCrossesOnceAtTheWidestGap) {
  // a strip 3 wide, nodes at most 1 apart: every crossing turns by more than 70 degrees
  Strip s = strip({0.5, 1.0, 1.5, 2.5, 3.0, 3.5}, 3, {6, -3.2});
  embed::straighten_node_points(s.paths, s.choice);
  // the first piece stays along the cone's direction (steep pieces first): node 0 near
  EXPECT_EQ(s.choice.at(0), GridKey(-11, 0));
  const std::vector<Vec2> pts = polyline(s.paths[0], s.choice);
  int crossings = 0;
  for (size_t i = 1; i < pts.size(); ++i) crossings += pts[i].v != pts[i - 1].v && std::abs(pts[i].v - pts[i - 1].v) > 1;
  EXPECT_EQ(crossings, 1);
  EXPECT_EQ(s.choice.at(2), GridKey(-13, 0));  // near up to node 2, far from node 3: the gap of 1
  EXPECT_EQ(s.choice.at(3), GridKey(-24, 0));
  EXPECT_EQ(embed::turn_rank(s.paths, s.choice, 45).steep, 0);
}

TEST(EmbedNodeTurns, AChoiceWithoutSharpTurnsStays) {
  // the separatrix ends on the near side: every node near, straight
  Strip s = strip(kBlock, 1.03, {16.5, 0});
  for (int n = 0; n < 10; ++n) s.choice[n] = GridKey(-1 - (10 + n), 0);
  const std::map<int, GridKey> before = s.choice;
  EXPECT_EQ(embed::straighten_node_points(s.paths, s.choice), 0);
  EXPECT_EQ(s.choice, before);
  EXPECT_EQ(embed::turn_rank(s.paths, s.choice, 45).excess, 0);
}

}  // namespace
}  // namespace tmq
