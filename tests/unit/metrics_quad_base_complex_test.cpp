// The independent patch count of tmq-metrics layout: the base complex of a
// quad mesh from its faces alone.
#include <gtest/gtest.h>

#include "tools/metrics/quad_base_complex.h"

namespace tmq {
namespace {

// An n x m grid of unit quads over the cells `keep` says, vertices (i, j).
PolygonMesh grid(int n, int m, bool (*keep)(int, int)) {
  PolygonMesh g;
  for (int j = 0; j <= m; ++j)
    for (int i = 0; i <= n; ++i) g.positions.push_back(Vec3{double(i), double(j), 0.0});
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i)
      if (keep(i, j)) g.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return g;
}

// A cube whose faces are split k x k: 8 valence-3 vertices, 6 patches.
PolygonMesh split_cube(int k) {
  PolygonMesh c;
  std::vector<std::array<int, 3>> keys;
  auto vertex = [&](int x, int y, int z) {
    for (size_t i = 0; i < keys.size(); ++i)
      if (keys[i] == std::array<int, 3>{x, y, z}) return static_cast<int>(i);
    keys.push_back({x, y, z});
    c.positions.push_back(Vec3{double(x), double(y), double(z)});
    return static_cast<int>(keys.size() - 1);
  };
  // Each face: origin o, axes a, b (a x b points outwards).
  struct F { std::array<int, 3> o, a, b; };
  const F faces[6] = {{{0, 0, 0}, {0, 1, 0}, {1, 0, 0}}, {{0, 0, k}, {1, 0, 0}, {0, 1, 0}},
                      {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}}, {{0, k, 0}, {0, 0, 1}, {1, 0, 0}},
                      {{0, 0, 0}, {0, 0, 1}, {0, 1, 0}}, {{k, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  for (const F& f : faces)
    for (int j = 0; j < k; ++j)
      for (int i = 0; i < k; ++i) {
        auto p = [&](int s, int t) {
          return vertex(f.o[0] + s * f.a[0] + t * f.b[0], f.o[1] + s * f.a[1] + t * f.b[1],
                        f.o[2] + s * f.a[2] + t * f.b[2]);
        };
        c.faces.push_back({p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1)});
      }
  return c;
}

TEST(QuadBaseComplex, RegularDiskIsOnePatch) {
  const QuadBaseComplex r = quad_base_complex(grid(3, 2, [](int, int) { return true; }));
  ASSERT_TRUE(r.manifold) << r.problem;
  EXPECT_EQ(r.quads, 6);
  EXPECT_EQ(r.irregular_vertices, 4);  // the four corners
  EXPECT_EQ(r.patches, 1);
}

TEST(QuadBaseComplex, ReflexBoundaryCornerSplitsTheLShape) {
  // Cells (0,0), (1,0), (0,1): the vertex (1,1) is on the boundary with 3 quads.
  const QuadBaseComplex r = quad_base_complex(grid(2, 2, [](int i, int j) { return i == 0 || j == 0; }));
  ASSERT_TRUE(r.manifold) << r.problem;
  EXPECT_EQ(r.patches, 3);
  // A 4 x 4 L: its two separatrices from the reflex corner cut it into 3 rectangles.
  const QuadBaseComplex big = quad_base_complex(grid(4, 4, [](int i, int j) { return i < 2 || j < 2; }));
  EXPECT_EQ(big.patches, 3);
  EXPECT_EQ(big.irregular_vertices, 6);
}

TEST(QuadBaseComplex, SplitCubeHasSixPatchesAtEveryResolution) {
  for (int k = 1; k <= 4; ++k) {
    const QuadBaseComplex r = quad_base_complex(split_cube(k));
    ASSERT_TRUE(r.manifold) << r.problem;
    EXPECT_EQ(r.quads, 6 * k * k);
    EXPECT_EQ(r.irregular_vertices, 8) << "k " << k;
    EXPECT_EQ(r.patches, 6) << "k " << k;
  }
}

TEST(QuadBaseComplex, FlippedQuadIsNotManifold) {
  PolygonMesh g = grid(2, 1, [](int, int) { return true; });
  std::swap(g.faces[1][1], g.faces[1][3]);  // reverse the second quad's orientation
  const QuadBaseComplex r = quad_base_complex(g);
  EXPECT_FALSE(r.manifold);
  EXPECT_NE(r.problem.find("face 1"), std::string::npos) << r.problem;
}

TEST(QuadBaseComplex, OtherFacesAreLeftOut) {
  PolygonMesh g = grid(2, 1, [](int, int) { return true; });
  g.faces.push_back({0, 1, 4});
  const QuadBaseComplex r = quad_base_complex(g);
  EXPECT_EQ(r.quads, 2);
  EXPECT_EQ(r.face_patch[2], -1);
}

}  // namespace
}  // namespace tmq
