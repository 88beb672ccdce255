// Unit tests of tmq-embed's fold blocks (fold_block.h): the quads at an interior
// node of valence 1, on tmq-gen fold (two valence-1 cones, each the corner of a
// 1 x 1 patch whose two sides there are one arc), and the independent count of
// tmq-metrics layout's base complex check on them (quad_base_complex.h).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "formats/layout.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/embed/embed.h"
#include "tools/embed/fold_block.h"
#include "tools/embed/quad_pipeline.h"
#include "tools/metrics/quad_base_complex.h"
#include "tests/unit/gen_models.h"

namespace tmq {
namespace {

struct Fold {
  SeamlessMesh mesh;
  embed::EmbedResult embedded;
};

Fold fold_layout() {
  Fold f{test::generated_mesh(Family::fold, 1), {}};
  TMesh t = test::igm_quantized(f.mesh);
  f.embedded = embed::embed_layout(t, f.mesh, {});
  return f;
}

PolygonMesh polygon_mesh(const embed::QuadMesh& q) {
  PolygonMesh m;
  m.positions = q.positions;
  for (const auto& f : q.quads) m.faces.push_back({f[0], f[1], f[2], f[3]});
  return m;
}

TEST(EmbedFoldBlock, FoundAtEveryCornerAtAValenceOneCone) {
  const Fold f = fold_layout();
  const Layout& L = f.embedded.layout;
  const std::vector<embed::FoldCorner> folds = embed::find_fold_corners(L);
  ASSERT_EQ(folds.size(), 2u);
  std::set<int> nodes;
  for (const embed::FoldCorner& c : folds) {
    const LayoutPatch& P = L.patches[c.patch];
    EXPECT_EQ(P.corners[c.corner], c.node);
    EXPECT_EQ(L.nodes[c.node].kind, LayoutNodeKind::cone);
    EXPECT_EQ(L.nodes[c.node].valence, 1);
    // its two sides there: one arc, once each way
    EXPECT_EQ(P.sides[(c.corner + 3) % 4].back().arc, P.sides[c.corner].front().arc);
    nodes.insert(c.node);
  }
  EXPECT_EQ(nodes.size(), 2u);  // one corner per cone
  EXPECT_EQ(embed::fold_min_resolution(L, folds), 2);
  EXPECT_EQ(embed::fold_min_resolution(L, {}), 1);
}

TEST(EmbedFoldBlock, CellsAreTheTwoByTwoAtTheCornerInItsFrame) {
  LayoutPatch P;
  P.width = 2, P.height = 3;
  const int k = 2;  // a 4 x 6 grid
  const std::array<long, 2> origin[4] = {{0, 0}, {2, 0}, {2, 4}, {0, 4}};  // the 2 x 2 cells at each corner
  for (int c = 0; c < 4; ++c) {
    std::set<std::array<long, 2>> cells;
    for (int a = 0; a <= 1; ++a)
      for (int b = 0; b <= 1; ++b) {
        const auto cell = embed::fold_cell(P, c, k, a, b);
        EXPECT_GE(cell[0], origin[c][0]);
        EXPECT_LE(cell[0], origin[c][0] + 1);
        EXPECT_GE(cell[1], origin[c][1]);
        EXPECT_LE(cell[1], origin[c][1] + 1);
        cells.insert(cell);
      }
    EXPECT_EQ(cells.size(), 4u) << "corner " << c;
    // cell (0, 0) of the frame touches the corner
    const auto c00 = embed::fold_cell(P, c, k, 0, 0);
    const long ci = c == 1 || c == 2 ? 2 * k - 1 : 0, cj = c >= 2 ? 3 * k - 1 : 0;
    EXPECT_EQ(c00, (std::array<long, 2>{ci, cj})) << "corner " << c;
  }
}

TEST(EmbedFoldBlock, TheFoldsQuadMeshHasTwoQuadsAtEachValenceOneCone) {
  const Fold f = fold_layout();
  const Layout& L = f.embedded.layout;
  for (long target : {1L, 32L, 200L, 800L}) {  // k = 2 (raised from 1), 2, 5, 10
    SCOPED_TRACE("target quads " + std::to_string(target));
    embed::QuadOptions qo;
    qo.target_quads = target;
    embed::QuadStats st;
    const embed::QuadOutputs out = embed::make_quad_mesh(f.mesh, f.embedded, qo, &st);
    const embed::QuadMesh& q = out.quads;
    ASSERT_GE(st.k, 2);
    EXPECT_EQ(st.fold_blocks, 2);
    // each block: 4 grid cells become 3 quads, 2 vertices (p, q) go and w comes
    long cells = 0;
    for (const LayoutPatch& P : L.patches) cells += P.width * P.height * st.k * st.k;
    EXPECT_EQ(static_cast<long>(q.quads.size()), cells - 2);
    // a closed quad mesh: every directed edge once, its twin once; V - E + F = 2 (a sphere)
    std::map<std::pair<int, int>, int> directed;
    std::vector<int> valence(q.positions.size(), 0);
    for (const auto& quad : q.quads)
      for (int c = 0; c < 4; ++c) {
        ++directed[{quad[c], quad[(c + 1) % 4]}];
        ++valence[quad[c]];
      }
    for (const auto& [e, n] : directed) {
      EXPECT_EQ(n, 1);
      EXPECT_EQ(directed.count({e.second, e.first}), 1u);
    }
    EXPECT_EQ(static_cast<long>(q.positions.size()) - static_cast<long>(directed.size() / 2) +
                  static_cast<long>(q.quads.size()),
              2);
    for (int v = 0; v < static_cast<int>(valence.size()); ++v) EXPECT_GT(valence[v], 0) << "vertex " << v;
    // no inverted quad, the blocks' quads too (the worst of the fold's quads are its grid cells
    // next to the blocks, round the sharp cones)
    for (size_t i = 0; i < q.quads.size(); ++i) EXPECT_GT(q.min_scaled_jacobian[i], 0) << "quad " << i;
    for (int n = 0; n < static_cast<int>(L.nodes.size()); ++n) {
      if (L.nodes[n].valence != 1) continue;
      // vertex n is node n: 2 quads, sharing one vertex w of 3 quads, and the edge to the
      // separatrix's sample 2 grid steps on
      ASSERT_EQ(valence[n], 2) << "node " << n;
      std::vector<int> at;
      for (size_t i = 0; i < q.quads.size(); ++i)
        for (int c = 0; c < 4; ++c)
          if (q.quads[i][c] == n) at.push_back(static_cast<int>(i));
      ASSERT_EQ(at.size(), 2u);
      int shared3 = 0, w = -1;
      for (int v : q.quads[at[0]])
        if (v != n && valence[v] == 3)
          for (int u : q.quads[at[1]])
            if (u == v) ++shared3, w = v;
      ASSERT_EQ(shared3, 1) << "node " << n;
      // the block's 3 quads (those at w) are good quads
      for (size_t i = 0; i < q.quads.size(); ++i)
        for (int c = 0; c < 4; ++c)
          if (q.quads[i][c] == w) {
            EXPECT_GT(q.min_scaled_jacobian[i], 0.5) << "node " << n << " quad " << i;
          }
    }
    // the quads' base complex, from the quads alone: the pairs counted as the layout's nodes of
    // valence 1 give its 2 patches; counted on their own, each pair adds separatrices
    std::vector<Vec3> valence1;
    for (const LayoutNode& n : L.nodes)
      if (n.kind == LayoutNodeKind::cone && n.valence == 1) valence1.push_back(n.at.x);
    ASSERT_EQ(valence1.size(), 2u);
    const QuadBaseComplex with = quad_base_complex(polygon_mesh(q), valence1);
    ASSERT_TRUE(with.manifold) << with.problem;
    EXPECT_EQ(with.fold_blocks, 2);
    EXPECT_EQ(with.irregular_vertices, 3);  // two fold pairs and the valence-2 cone
    EXPECT_EQ(with.patches, static_cast<long>(L.patches.size()));
    const QuadBaseComplex without = quad_base_complex(polygon_mesh(q));
    EXPECT_EQ(without.fold_blocks, 0);
    EXPECT_EQ(without.irregular_vertices, 5);
    EXPECT_GT(without.patches, static_cast<long>(L.patches.size()));
    // a pair not at a node of valence 1 is not identified
    const QuadBaseComplex elsewhere = quad_base_complex(polygon_mesh(q), {Vec3{5, 5, 5}});
    EXPECT_EQ(elsewhere.fold_blocks, 0);
    EXPECT_EQ(elsewhere.patches, without.patches);
  }
}

}  // namespace
}  // namespace tmq
