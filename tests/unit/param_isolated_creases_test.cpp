// Isolated short creases released after the iso-line sectors
// (tools/param/iso_lines.h, release_isolated_creases).
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "formats/connectivity.h"
#include "formats/mesh.h"
#include "tools/param/iso_lines.h"

namespace tmq {
namespace {

// A flat 4 x 2 grid of unit squares (each cut into two triangles), vertex (i, j) = 5 j + i.
TriMesh grid() {
  TriMesh m;
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 4; ++i) m.positions.push_back({double(i), double(j), 0});
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 4; ++i) {
      const int a = 5 * j + i;
      m.faces.push_back({a, a + 1, a + 6});
      m.faces.push_back({a, a + 6, a + 5});
    }
  return m;
}

struct Creases {
  TriMesh mesh = grid();
  Connectivity conn = build_connectivity(mesh);
  std::vector<char> feature = std::vector<char>(conn.num_edges(), 0);
  int edge(int a, int b) const {
    for (int h = 0; h < 3 * mesh.num_faces(); ++h)
      if (mesh.faces[face_of(h)][h % 3] == a && mesh.faces[face_of(h)][(h % 3 + 1) % 3] == b)
        return conn.edge_of[h];
    ADD_FAILURE() << "no edge " << a << "-" << b;
    return 0;
  }
  // As relax_iso_edges leaves it when it releases nothing: boundary and features iso.
  IsoRelaxation relaxed() const {
    IsoRelaxation r;
    r.edge_is_iso.assign(conn.num_edges(), 0);
    for (int e = 0; e < conn.num_edges(); ++e)
      r.edge_is_iso[e] = feature[e] || conn.twin[conn.edge_halfedge[e]] < 0;
    return r;
  }
};

TEST(ParamIsolatedCreases, AShortCreaseWithTwoDeadEndsIsReleased) {
  Creases t;
  t.feature[t.edge(6, 7)] = t.feature[t.edge(7, 8)] = 1;  // the inner row, 2 long, both ends free
  IsoRelaxation r = t.relaxed();
  EXPECT_EQ(release_isolated_creases(t.mesh, t.conn, t.feature, 2.5, r), 2);
  EXPECT_EQ(r.isolated, 2);
  const int a = t.edge(6, 7), b = t.edge(7, 8);
  EXPECT_EQ(r.released, (std::vector<int>{std::min(a, b), std::max(a, b)}));
  EXPECT_FALSE(r.edge_is_iso[t.edge(6, 7)]);
  EXPECT_FALSE(r.edge_is_iso[t.edge(7, 8)]);
  EXPECT_TRUE(r.edge_is_iso[t.edge(0, 1)]);  // the boundary stays
}

TEST(ParamIsolatedCreases, AsLongAsTheLimitOrLongerStays) {
  Creases t;
  t.feature[t.edge(6, 7)] = t.feature[t.edge(7, 8)] = 1;
  IsoRelaxation r = t.relaxed();
  EXPECT_EQ(release_isolated_creases(t.mesh, t.conn, t.feature, 2.0, r), 0);
  EXPECT_TRUE(r.edge_is_iso[t.edge(6, 7)]);
  EXPECT_TRUE(r.released.empty());
}

TEST(ParamIsolatedCreases, ACreaseThatMeetsTheBoundaryOrAnotherCreaseStays) {
  Creases t;
  t.feature[t.edge(5, 6)] = 1;  // from the boundary vertex 5 to 6: not isolated
  t.feature[t.edge(7, 8)] = t.feature[t.edge(8, 13)] = t.feature[t.edge(8, 9)] = 1;  // a Y at 8
  IsoRelaxation r = t.relaxed();
  EXPECT_EQ(release_isolated_creases(t.mesh, t.conn, t.feature, 10, r), 0);
  EXPECT_TRUE(r.released.empty());
}

TEST(ParamIsolatedCreases, AReleasedFeatureLeavesAPieceThatIsThenIsolated) {
  Creases t;
  t.feature[t.edge(5, 6)] = t.feature[t.edge(6, 7)] = 1;
  IsoRelaxation r = t.relaxed();
  r.edge_is_iso[t.edge(5, 6)] = 0;  // as if the sectors had released it
  r.released.push_back(t.edge(5, 6));
  EXPECT_EQ(release_isolated_creases(t.mesh, t.conn, t.feature, 1.5, r), 1);
  EXPECT_EQ(r.released, (std::vector<int>{t.edge(5, 6), t.edge(6, 7)}));
  EXPECT_EQ(r.isolated, 1);
}

}  // namespace
}  // namespace tmq
