// Unit tests of the chord route's choice of a layout node's point among the
// grid points merged into it (node_points.h): a separatrix along a strip of
// quantized width 0, its nodes picked on alternate sides of the strip (the
// zig-zag of the shared rocker arm at alpha 5), keeps to one side after the
// choice; a node whose candidates give the same lengths keeps its default;
// no node goes onto the point of its neighbour along a separatrix (coinciding
// traces, tmq-gen cones --n 14 at alpha 45), nor past a side of a piece's
// patch that holds none of its points while another candidate is not.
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

// Two layout nodes A (0) and B (1) of a separatrix from (0, 0) to (6, 0): A merges grid points at
// u = 2 and 3, B at u = 3 and 4 (T-mesh nodes of two coinciding traces at u = 3, in different
// layout nodes). A separatrix across each, from (3, -3) to (3, 3), pulls both onto u = 3, where
// the piece between them has length 0 (the cells between them no width on the surface).
struct Coincide {
  std::vector<NodePath> paths;
  std::map<int, GridKey> choice;
};

Coincide coincide() {
  Coincide c;
  NodePath along;
  along.start = {0, 0};
  along.end = Vec2{6, 0};
  NodePassage a, b;
  a.node = 0, a.keys = {{-1 - 10, 0}, {-1 - 11, 0}}, a.dev = {{2, 0}, {3, 0}};
  b.node = 1, b.keys = {{-1 - 12, 0}, {-1 - 13, 0}}, b.dev = {{3, 0}, {4, 0}};
  along.passages = {a, b};
  c.paths.push_back(along);
  for (const NodePassage& p : {a, b}) {
    NodePath cross;
    cross.start = {3, -3};
    cross.end = Vec2{3, 3};
    cross.passages = {p};
    c.paths.push_back(cross);
  }
  c.choice[0] = a.keys[1];  // both on u = 3
  c.choice[1] = b.keys[0];
  return c;
}

TEST(EmbedNodePoints, NoNodeGoesOntoThePointOfTheNodeBeforeOrAfterIt) {
  Coincide c = coincide();
  EXPECT_EQ(embed::shorten_node_points(c.paths, c.choice), 1);
  // A (first by id) leaves u = 3 for u = 2: the separatrix runs 0, 2, 3, 6, every piece of length > 0
  EXPECT_EQ(c.choice.at(0), GridKey(-1 - 10, 0));
  EXPECT_EQ(c.choice.at(1), GridKey(-1 - 12, 0));
  EXPECT_NEAR(length(c.paths[0], c.choice), 6, 1e-12);
  EXPECT_EQ(embed::shorten_node_points(c.paths, c.choice), 0);
  // started with A on u = 2 and B on u = 3 (no piece of length 0), the shorter crossing of A
  // (onto u = 3) is not taken either
  Coincide d = coincide();
  d.choice[0] = d.paths[0].passages[0].keys[0];
  EXPECT_EQ(embed::shorten_node_points(d.paths, d.choice), 0);
  EXPECT_EQ(d.choice.at(0), GridKey(-1 - 10, 0));
}

TEST(EmbedNodePoints, WhereEveryCandidateIsOnTheNeighboursPointNothingMoves) {
  Coincide c = coincide();
  // both candidates of both nodes on u = 3: no choice avoids the piece of length 0 (the chord
  // route refuses it, naming the two nodes)
  for (int k : {0, 1}) c.paths[0].passages[k].dev = {{3, 0}, {3, 0}};
  for (int k : {1, 2}) c.paths[k].passages[0].dev = {{3, 0}, {3, 0}};
  const std::map<int, GridKey> before = c.choice;
  EXPECT_EQ(embed::shorten_node_points(c.paths, c.choice), 0);
  EXPECT_EQ(c.choice, before);
}

// A piece in a 1 x 6 patch (the bottom side from u = 0 to 1) to a layout node that merges its
// bottom side's point at u = 0.5 with one further along that line, at u = 2 (a strip of width 0
// in the input below, whose other side's grid point is there): past side 1 (u = W), which holds
// no point of the node; a point across a strip of positive width below (v = -1.5) is beyond
// side 0, which holds one.
TEST(EmbedNodePoints, APointPastASideHoldingNoneOfTheNodesPointsIsOffThePatch) {
  EXPECT_EQ(embed::beyond_free_side(1, 6, {{0.5, 0}, {2, 0}}), (std::vector<char>{0, 1}));
  EXPECT_EQ(embed::beyond_free_side(1, 6, {{0.5, 0}, {0.5, -1.5}}), (std::vector<char>{0, 0}));
  EXPECT_EQ(embed::beyond_free_side(1, 6, {{0.5, 0}, {0.5, 7}}), (std::vector<char>{0, 1}));
  // a node at the corner (1, 1) of a 1 x 1 patch merging a 2 x 1 patch of quantized size 0 past
  // it: beyond sides 1 and 2 (both hold the corner) or past the corner, none off
  EXPECT_EQ(embed::beyond_free_side(1, 1, {{1, 2}, {1, 1}, {3, 1}, {3, 2}}), (std::vector<char>{0, 0, 0, 0}));
  // the same seen from the patch whose corner (0, 0) it is
  EXPECT_EQ(embed::beyond_free_side(1, 1, {{0, 0}, {-1, 0}, {-1, -2}, {0, -2}}), (std::vector<char>{0, 0, 0, 0}));
  // with only the bottom side held, past the corner (beyond sides 0 and 1) is off
  EXPECT_EQ(embed::beyond_free_side(2, 2, {{1, 0}, {3, -1}}), (std::vector<char>{0, 1}));
  // within the roundings of the transitions (1e-9 of the patch's size): on the side
  EXPECT_EQ(embed::beyond_free_side(1, 6, {{0.5, -1e-12}, {1 + 1e-12, 3}}), (std::vector<char>{0, 0}));
}

TEST(EmbedNodePoints, ACandidateWhosePieceLeavesItsPatchIsTakenOnlyWhenEveryOneDoes) {
  // one separatrix from (0, 6) to (0, -3) through node 0: of its candidates, (0, 0) is the
  // shorter, but a piece to it leaves its patch (off 1); (0.5, 0) is on the patch's side
  NodePath P;
  P.start = {0, 6};
  P.end = Vec2{0, -3};
  NodePassage p;
  p.node = 0;
  p.keys = {{-1 - 1, 0}, {-1 - 2, 0}};
  p.dev = {{0.5, 0}, {0, 0}};
  p.off = {0, 1};
  P.passages = {p};
  std::map<int, GridKey> choice{{0, p.keys[1]}};
  std::vector<NodePath> paths{P};
  EXPECT_EQ(embed::shorten_node_points(paths, choice), 1);
  EXPECT_EQ(choice.at(0), p.keys[0]);
  // both off: the shorter
  paths[0].passages[0].off = {1, 1};
  EXPECT_EQ(embed::shorten_node_points(paths, choice), 1);
  EXPECT_EQ(choice.at(0), p.keys[1]);
  // no marks at all (off empty): the shorter
  paths[0].passages[0].off.clear();
  choice[0] = p.keys[0];
  EXPECT_EQ(embed::shorten_node_points(paths, choice), 1);
  EXPECT_EQ(choice.at(0), p.keys[1]);
}

// A separatrix from (1, 0) to (3, 4), leaving and reaching its cones along +v, through layout
// nodes 0 and 1 that each merge two points of a strip of quantized width 0: u = 1 or 3, at v = 2
// and v = 3 (tmq-gen cones --n 16 at alpha 45). Through (1, 2) and (1, 3) it reaches its end along
// (2, 1), 63 degrees off +v; through (1, 2) and (3, 3) it is as long and leaves and reaches both
// cones along +v. By length alone the default stays; with the directions given, the second.
TEST(EmbedNodePoints, WithTheDirectionsAtTheConesTheFirstAndLastPiecesKeepNearThem) {
  NodePath P;
  P.start = {1, 0};
  P.end = Vec2{3, 4};
  NodePassage a, b;
  a.node = 0, a.keys = {{-1 - 10, 0}, {-1 - 11, 0}}, a.dev = {{1, 2}, {3, 2}};
  b.node = 1, b.keys = {{-1 - 12, 0}, {-1 - 13, 0}}, b.dev = {{1, 3}, {3, 3}};
  P.passages = {a, b};
  std::vector<NodePath> paths{P};
  std::map<int, GridKey> choice{{0, a.keys[0]}, {1, b.keys[0]}};
  EXPECT_EQ(embed::shorten_node_points(paths, choice), 0);  // equal lengths: no move
  EXPECT_EQ(choice.at(1), b.keys[0]);
  paths[0].start_dir = {0, 1};
  paths[0].end_dir = {0, 1};
  EXPECT_EQ(embed::shorten_node_points(paths, choice), 1);
  EXPECT_EQ(choice.at(0), a.keys[0]);
  EXPECT_EQ(choice.at(1), b.keys[1]);
  EXPECT_NEAR(length(paths[0], choice), 3 + std::sqrt(5.0), 1e-12);
  EXPECT_EQ(embed::shorten_node_points(paths, choice), 0);
}

// A separatrix from (1, 4) to (-8, 1) along a strip of quantized width 0 between v = 1 and v = 4
// (tmq-gen cones --n 18 at alpha 35, separatrix 72): its nodes 0 .. 5 at u = 0, -1.5, -3, -4.5, -6,
// -7 each merge a point on either side; nodes 2 and 3 sit on v = 1, the others on v = 4. Each of
// nodes 2 and 3 alone is as long on either side (the other one holds it there), so single moves
// leave the zig-zag; moved in pairs, the separatrix crosses the strip once.
TEST(EmbedNodePoints, PairsOfNodesMoveTogetherOffAZigZag) {
  NodePath P;
  P.start = {1, 4};
  P.end = Vec2{-8, 1};
  const double u[6] = {0, -1.5, -3, -4.5, -6, -7};
  std::map<int, GridKey> choice;
  for (int n = 0; n < 6; ++n) {
    NodePassage p;
    p.node = n;
    p.keys = {{-1 - (10 + n), 0}, {-1 - (20 + n), 0}};
    p.dev = {{u[n], 1}, {u[n], 4}};
    P.passages.push_back(p);
    choice[n] = p.keys[n == 2 || n == 3 ? 0 : 1];
  }
  std::vector<NodePath> paths{P};
  const double zigzag = length(P, choice);
  std::map<int, GridKey> single = choice;
  embed::shorten_node_points(paths, single);
  EXPECT_EQ(single.at(2), P.passages[2].keys[0]);  // still on v = 1
  EXPECT_EQ(single.at(3), P.passages[3].keys[0]);
  EXPECT_NEAR(length(P, single), zigzag, 1e-12);
  EXPECT_GT(embed::shorten_node_points(paths, choice, true), 0);
  // one crossing of the strip, on a piece 1.5 long (the crossing costs sqrt(l^2 + 9) - l, less on
  // a longer piece): v = 4 down to u = -4.5, then v = 1
  long crossings = 0;
  for (int n = 0; n < 6; ++n) {
    const double v = P.passages[n].dev[embed::chosen_candidate(P.passages[n], choice)].v;
    const double before = n == 0 ? 4.0 : P.passages[n - 1].dev[embed::chosen_candidate(P.passages[n - 1], choice)].v;
    crossings += v != before;
  }
  EXPECT_EQ(crossings, 1);
  EXPECT_NEAR(length(P, choice), 1 + 4.5 + std::sqrt(1.5 * 1.5 + 9) + 2, 1e-12);
  EXPECT_LT(length(P, choice), zigzag - 1);
  EXPECT_EQ(embed::shorten_node_points(paths, choice, true), 0);
}

// The one rank of layout nodes' points (shorten_node_points, and node_turns.h's TurnRank):
// lexicographic; excess and length compared exactly with a gain of 0 (the dynamic programming of
// straighten_node_points), within the gain otherwise (its moves, and the pair moves here).
TEST(EmbedNodeRank, CountsComeFirstThenExcessAndLengthBeyondTheGain) {
  embed::NodeRank a, b;
  a.off = 1, b.degenerate = 1;
  EXPECT_TRUE(a.less(b, 0));  // a piece of length 0 before any number off their patch
  EXPECT_FALSE(b.less(a, 0));
  b = a, b.steep = 1, a.excess = 50;
  EXPECT_TRUE(a.less(b, 1e-9));  // then the steep ends, before the turns
  b = a, b.excess = 50 + 1e-12, b.length = -1;
  EXPECT_TRUE(a.less(b, 0));       // exact: the smaller excess
  EXPECT_FALSE(a.less(b, 1e-9));   // within the gain: the length decides
  EXPECT_TRUE(b.less(a, 1e-9));
  b = a, b.length = a.length + 5e-10;
  EXPECT_TRUE(a.less(b, 0));
  EXPECT_FALSE(a.less(b, 1e-9));
  EXPECT_FALSE(a.less(a, 0));  // strict
  // ok before all else
  b.ok = false, b.degenerate = -5;
  EXPECT_TRUE(a.better_than(b, 1e-9));
  EXPECT_FALSE(b.better_than(a, 1e-9));
  // sums both ways, ok where both are
  embed::NodeRank r;
  r += a, r += b, r -= b;
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.off, a.off);
  EXPECT_EQ(r.excess, a.excess);
  EXPECT_EQ(r.degenerate, a.degenerate);
}

}  // namespace
}  // namespace tmq
