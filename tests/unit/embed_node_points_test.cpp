// Unit tests of the chord route's choice of a layout node's point among the
// grid points merged into it (node_points.h): a separatrix along a strip of
// quantized width 0, its nodes picked on alternate sides of the strip (the
// zig-zag of the shared rocker arm at alpha 5), keeps to one side after the
// choice; a node whose candidates give the same lengths keeps its default.
#include <gtest/gtest.h>

#include <cmath>

#include "tools/embed/node_points.h"

namespace tmq {
namespace {

using embed::GridKey;
using embed::NodePassage;
using embed::NodePath;

// the largest turn (degrees) of the polyline of path P under the choice
double largest_turn(const NodePath& P, const std::map<int, GridKey>& choice) {
  std::vector<Vec2> pts{P.start};
  for (const NodePassage& p : P.passages) pts.push_back(p.dev[embed::chosen_candidate(p, choice)]);
  if (P.end) pts.push_back(*P.end);
  double worst = 0;
  for (size_t i = 1; i + 1 < pts.size(); ++i) {
    const Vec2 a = pts[i] - pts[i - 1], b = pts[i + 1] - pts[i];
    worst = std::max(worst, std::abs(std::atan2(cross(a, b), dot(a, b))) * 180 / M_PI);
  }
  return worst;
}

double length(const NodePath& P, const std::map<int, GridKey>& choice) {
  Vec2 at = P.start;
  double l = 0;
  for (const NodePassage& p : P.passages) {
    const Vec2 x = p.dev[embed::chosen_candidate(p, choice)];
    l += norm(x - at);
    at = x;
  }
  return P.end ? l + norm(*P.end - at) : l;
}

// A strip of parametric width 1 between v = 0 and v = 1, quantized to width 0: layout nodes
// 0 .. 3 at u = 2, 4, 6, 8 each merge a T-mesh node on either side (lower: node 10 + n, upper:
// node 20 + n). Path 0 runs along the strip from (0, 0) to (10, 0); path 1 + n crosses it at node n
// from (u, -3) to (u, 4). The default picks alternate sides (upper at nodes 0 and 2).
struct Strip {
  std::vector<NodePath> paths;
  std::map<int, GridKey> choice;
};

Strip strip() {
  Strip s;
  NodePath along;
  along.start = {0, 0};
  along.end = Vec2{10, 0};
  for (int n = 0; n < 4; ++n) {
    const double u = 2.0 * (n + 1);
    NodePassage p;
    p.node = n;
    p.keys = {{-1 - (10 + n), 0}, {-1 - (20 + n), 0}};
    p.dev = {{u, 0}, {u, 1}};
    along.passages.push_back(p);
    NodePath cross;
    cross.start = {u, -3};
    cross.end = Vec2{u, 4};
    cross.passages.push_back(p);
    s.paths.push_back(cross);
    s.choice[n] = p.keys[n % 2 == 0 ? 1 : 0];
  }
  s.paths.insert(s.paths.begin(), along);
  return s;
}

TEST(EmbedNodePoints, ASeparatrixAlongAStripOfWidthZeroKeepsToOneSideOfIt) {
  Strip s = strip();
  EXPECT_NEAR(largest_turn(s.paths[0], s.choice), 2 * std::atan(0.5) * 180 / M_PI, 1e-9);  // the zig-zag: 53.1 degrees
  EXPECT_NEAR(length(s.paths[0], s.choice), 2 + 4 * std::sqrt(5.0), 1e-12);
  const long moves = embed::shorten_node_points(s.paths, s.choice);
  EXPECT_EQ(moves, 2);
  for (int n = 0; n < 4; ++n) EXPECT_EQ(s.choice.at(n), GridKey(-1 - (10 + n), 0)) << "node " << n;
  EXPECT_EQ(largest_turn(s.paths[0], s.choice), 0);
  EXPECT_NEAR(length(s.paths[0], s.choice), 10, 1e-12);
  // the separatrices across the strip: as long as before, straight
  for (int n = 1; n <= 4; ++n) {
    EXPECT_NEAR(length(s.paths[n], s.choice), 7, 1e-12);
    EXPECT_EQ(largest_turn(s.paths[n], s.choice), 0);
  }
  // again from the result: nothing moves
  EXPECT_EQ(embed::shorten_node_points(s.paths, s.choice), 0);
}

TEST(EmbedNodePoints, WithoutASeparatrixAlongTheStripEveryNodeKeepsItsDefault) {
  Strip s = strip();
  s.paths.erase(s.paths.begin());  // only the crossing ones: both candidates on their lines
  const std::map<int, GridKey> before = s.choice;
  EXPECT_EQ(embed::shorten_node_points(s.paths, s.choice), 0);
  EXPECT_EQ(s.choice, before);
}

TEST(EmbedNodePoints, AFixedPassageHasOneCandidateAndANodeWithoutAChoiceNone) {
  NodePassage fixed;
  fixed.keys = {{3, 1}};
  fixed.dev = {{1, 2}};
  EXPECT_EQ(embed::chosen_candidate(fixed, {}), 0);
  NodePassage node = fixed;
  node.node = 5;
  EXPECT_EQ(embed::chosen_candidate(node, {}), -1);
  EXPECT_EQ(embed::chosen_candidate(node, {{5, {3, 1}}}), 0);
  EXPECT_EQ(embed::chosen_candidate(node, {{5, {4, 1}}}), -1);
}

}  // namespace
}  // namespace tmq
