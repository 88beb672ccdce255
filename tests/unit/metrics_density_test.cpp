// tmq-metrics layout's density measures (tools/metrics/layout_density.h) on
// hand-built torus layouts whose separatrices, crossings and strips are known:
// an n x m grid of patches whose rows close after a twist of t rows, so that
// the row separatrices spiral round the torus gcd(t, m) times fewer.
#include <gtest/gtest.h>

#include <numeric>

#include "formats/errors.h"
#include "formats/layout.h"
#include "tools/metrics/layout_density.h"

namespace tmq {
namespace {

// Nodes (i, j), i < n, j < m, all crossings. Row arcs (i, j) -> (i + 1, j), the
// last one of a row to (0, j + twist); column arcs (i, j) -> (i, j + 1) (mod m).
// Arc lengths: row arcs 2 cells, column arcs 1. Separatrices: the chains of
// row arcs (gcd(twist, m) of them, n m / gcd arcs each) and the n columns.
Layout torus_layout(int n, int m, int twist) {
  Layout L;
  auto node = [&](int i, int j) { return ((j % m + m) % m) * n + i; };
  for (int k = 0; k < n * m; ++k) L.nodes.push_back({LayoutNodeKind::crossing, 4, -1, {}});
  auto row_arc = [&](int i, int j) { return node(i, j); };             // arc id of the row arc from (i, j)
  auto col_arc = [&](int i, int j) { return n * m + node(i, j); };     // from (i, j) to (i, j + 1)
  L.arcs.resize(2 * n * m);
  auto right = [&](int i, int j) { return i + 1 < n ? node(i + 1, j) : node(0, j + twist); };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      L.arcs[row_arc(i, j)].from = node(i, j), L.arcs[row_arc(i, j)].to = right(i, j);
      L.arcs[row_arc(i, j)].length = 2;
      L.arcs[col_arc(i, j)].from = node(i, j), L.arcs[col_arc(i, j)].to = node(i, j + 1);
      L.arcs[col_arc(i, j)].length = 1;
    }
  // Row separatrices: follow the row arcs from each unvisited node.
  std::vector<char> used(n * m, 0);
  for (int start = 0; start < n * m; ++start) {
    if (used[start]) continue;
    LayoutSeparatrix s;
    s.from = s.to = start;
    for (int a = start; !used[a]; a = L.arcs[a].to) {
      used[a] = 1;
      L.arcs[a].separatrix = static_cast<int>(L.separatrices.size());
      s.arcs.push_back(a);
    }
    L.separatrices.push_back(s);
  }
  for (int i = 0; i < n; ++i) {
    LayoutSeparatrix s;
    s.from = s.to = node(i, 0);
    for (int j = 0; j < m; ++j) {
      L.arcs[col_arc(i, j)].separatrix = static_cast<int>(L.separatrices.size());
      s.arcs.push_back(col_arc(i, j));
    }
    L.separatrices.push_back(s);
  }
  // Patch (i, j): corners (i, j), right(i, j), above that, (i, j + 1).
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      LayoutPatch p;
      p.width = 2, p.height = 1;
      const int r = right(i, j);
      p.corners = {node(i, j), r, L.arcs[n * m + r].to, node(i, j + 1)};
      p.sides[0] = {{row_arc(i, j), true}};
      p.sides[1] = {{n * m + r, true}};
      p.sides[2] = {{row_arc(i, j + 1), false}};
      p.sides[3] = {{col_arc(i, j), false}};
      L.patches.push_back(p);
    }
  return L;
}

TEST(MetricsDensity, UntwistedTorusHasNoWrappingSeparatrix) {
  const Layout L = torus_layout(3, 4, 0);
  const LayoutDensity d = measure_layout_density(L);
  EXPECT_EQ(d.separatrices, 4 + 3);
  EXPECT_EQ(d.longest_arcs, 4);  // a column: 4 arcs (rows have 3)
  EXPECT_EQ(d.max_cells, 6);     // a row: 3 arcs of 2 cells
  EXPECT_EQ(d.wrapping_separatrices, 0);
  EXPECT_EQ(d.max_pair_crossings, 1);
  EXPECT_EQ(d.long_separatrices, 0);
  EXPECT_EQ(d.cells, 3 * 4 * 2);  // 12 patches of 2 x 1
  EXPECT_EQ(d.strips, 3 + 4);  // one per column and one per row
  EXPECT_EQ(d.closed_strips, 7);
  EXPECT_EQ(d.longest_strip, 4);
  EXPECT_EQ(d.self_crossing_strips, 0);
}

TEST(MetricsDensity, TwistedTorusSpirals) {
  // Twist 1 on 4 rows: one row separatrix of 12 arcs, crossing every column 4 times.
  const Layout L = torus_layout(3, 4, 1);
  const LayoutDensity d = measure_layout_density(L, 10);
  EXPECT_EQ(d.separatrices, 1 + 3);
  EXPECT_EQ(d.longest, 0);
  EXPECT_EQ(d.longest_arcs, 12);
  EXPECT_EQ(d.longest_cells, 24);
  EXPECT_EQ(d.long_separatrices, 1);
  EXPECT_EQ(d.wrapping_separatrices, 4);  // the spiral and the three columns it crosses 4 times
  EXPECT_EQ(d.max_pair_crossings, 4);
  EXPECT_EQ(d.strips, 3 + 1);            // the columns, and one row strip through all 12 patches
  EXPECT_EQ(d.longest_strip, 12);
  EXPECT_EQ(d.arcs_per_separatrix[0], 12);
  // Twist 2 on 4 rows: two spirals of 6 arcs, each crossing each column twice.
  const LayoutDensity d2 = measure_layout_density(torus_layout(3, 4, 2), 5);
  EXPECT_EQ(d2.separatrices, 2 + 3);
  EXPECT_EQ(d2.longest_arcs, 6);
  EXPECT_EQ(d2.long_separatrices, 2);
  EXPECT_EQ(d2.max_pair_crossings, 2);
  EXPECT_EQ(d2.wrapping_separatrices, 5);
  EXPECT_EQ(d2.longest_strip, 6);
}

TEST(MetricsDensity, BoundaryAndBadBound) {
  Layout L = torus_layout(2, 2, 0);
  L.separatrices[0].kind = SeparatrixKind::boundary;  // not counted
  const LayoutDensity d = measure_layout_density(L);
  EXPECT_EQ(d.separatrices, 2 + 2 - 1);
  EXPECT_EQ(d.arcs_per_separatrix[0], 0);
  EXPECT_THROW(measure_layout_density(L, 0), UsageError);
  L.patches[0].sides[0][0].arc = 99;
  EXPECT_THROW(measure_layout_density(L), AlgorithmError);
}

}  // namespace
}  // namespace tmq
