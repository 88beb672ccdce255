// tmq-repair's fold repair (tools/repair/fold_repair.h) on a disk with a fold
// pushed into it: the fold is gone, every triangle positive, and nothing
// outside the repaired region moved.
#include <gtest/gtest.h>

#include "formats/predicates.h"
#include "formats/seamless.h"
#include "tests/unit/param_meshes.h"
#include "tools/repair/fold_repair.h"

namespace {

// square_disk(n) with the UV (n x, n y): an exact integer-grid map.
tmq::TriMesh grid_disk(int n) {
  tmq::TriMesh m = tmq::test::square_disk(n);
  for (const auto& f : m.faces)
    for (int v : f) m.uvs.push_back({n * m.positions[v].x, n * m.positions[v].y});
  return m;
}

// Moves every corner of vertex v to uv.
void move_vertex(tmq::TriMesh& m, int v, tmq::Vec2 uv) {
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      if (m.faces[f][k] == v) m.uvs[3 * f + k] = uv;
}

int folded(const tmq::TriMesh& m, const std::vector<tmq::Vec2>& uv) {
  int n = 0;
  for (int f = 0; f < m.num_faces(); ++f) n += tmq::orient2d(uv[3 * f], uv[3 * f + 1], uv[3 * f + 2]) < 0;
  return n;
}

}  // namespace

TEST(Repair, FoldAtARegularVertexIsRemovedLocally) {
  const int n = 8;
  tmq::TriMesh m = grid_disk(n);
  const int v = 4 * (n + 1) + 4;                 // the vertex at (4, 4)
  move_vertex(m, v, {5.5, 4.3});                 // pushed past its neighbour (5, 4)
  tmq::SeamlessOptions so;
  so.allow_folds = true;
  const tmq::SeamlessMesh M = tmq::make_seamless_mesh(m, so);
  ASSERT_GT(folded(m, m.uvs), 0);
  const tmq::repair::RepairResult r = tmq::repair::repair_folds(M, m.uvs);
  EXPECT_EQ(r.folded_before, folded(m, m.uvs));
  ASSERT_TRUE(r.failures.empty()) << r.failures[0].reason;
  ASSERT_EQ(r.regions.size(), 1u);
  EXPECT_EQ(folded(m, r.uvs), 0);
  for (int f = 0; f < m.num_faces(); ++f)
    EXPECT_GT(tmq::orient2d(r.uvs[3 * f], r.uvs[3 * f + 1], r.uvs[3 * f + 2]), 0) << "face " << f;
  // only the corners of the moved vertices changed, and only in the region
  int changed = 0;
  for (size_t c = 0; c < m.uvs.size(); ++c)
    if (!(r.uvs[c] == m.uvs[c])) ++changed;
  EXPECT_GT(changed, 0);
  EXPECT_LE(changed, 3 * r.regions[0].faces_changed);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const tmq::Vec3 p = m.positions[m.faces[f][k]];
      const double dx = std::abs(p.x * n - 4), dy = std::abs(p.y * n - 4);
      if (std::max(dx, dy) > r.regions[0].rings + 1) {
        EXPECT_EQ(r.uvs[3 * f + k], m.uvs[3 * f + k]);
      }
    }
  EXPECT_LT(r.regions[0].angle_distortion_after, r.regions[0].angle_distortion_before);
  EXPECT_GT(r.regions[0].max_uv_change, 0.5);  // the vertex came back from 1.5 units away
}

TEST(Repair, NothingToRepairChangesNothing) {
  tmq::TriMesh m = grid_disk(4);
  const tmq::SeamlessMesh M = tmq::make_seamless_mesh(m);
  const tmq::repair::RepairResult r = tmq::repair::repair_folds(M, m.uvs);
  EXPECT_EQ(r.folded_before, 0);
  EXPECT_TRUE(r.regions.empty());
  EXPECT_TRUE(r.failures.empty());
  EXPECT_EQ(r.uvs, m.uvs);
}

TEST(Repair, RegionTooSmallIsReportedWithTheFaces) {
  const int n = 8;
  tmq::TriMesh m = grid_disk(n);
  move_vertex(m, 4 * (n + 1) + 4, {7.5, 4.3});  // far over
  tmq::SeamlessOptions so;
  so.allow_folds = true;
  const tmq::SeamlessMesh M = tmq::make_seamless_mesh(m, so);
  tmq::repair::RepairOptions opt;
  opt.max_region_faces = 4;  // smaller than the fold's first ring
  const tmq::repair::RepairResult r = tmq::repair::repair_folds(M, m.uvs, opt);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_FALSE(r.failures[0].folded_faces.empty());
  EXPECT_NE(r.failures[0].reason.find("(at most 4)"), std::string::npos) << r.failures[0].reason;
  EXPECT_TRUE(r.regions.empty());
  opt.max_region_faces = 20000;
  EXPECT_TRUE(tmq::repair::repair_folds(M, m.uvs, opt).failures.empty());
}
