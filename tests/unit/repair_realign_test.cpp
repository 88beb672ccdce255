// tmq-repair's re-alignment of a boundary that is not on iso-lines
// (tools/repair/realign.h through repair_mesh): tmq-gen's open box (4 cones of
// valence 3, rim aligned) and L-shaped disk with all their UVs rotated by a few
// degrees (still exactly seamless: the rotation commutes with the quarter-turn
// transitions, but no boundary edge is on an iso-line any more) come back with
// every boundary edge on an iso-line, the same cones with the same valences,
// the same boundary corners, no fold; an aligned input is left alone.
#include <gtest/gtest.h>

#include <cmath>

#include "formats/errors.h"
#include "formats/predicates.h"
#include "formats/seamless.h"
#include "tools/gen/generate.h"
#include "tools/param/field_solve.h"
#include "tools/param/frames.h"
#include "tools/repair/repair_run.h"

namespace {

tmq::TriMesh generated(tmq::Family f, int n) {
  tmq::GenerateOptions o;
  o.family = f;
  o.params.n = n;
  tmq::TriMesh m = tmq::generate(o).mesh;
  m.source = "test";
  return m;
}

tmq::TriMesh rotated(tmq::TriMesh m, double degrees) {
  const double a = degrees * M_PI / 180, c = std::cos(a), s = std::sin(a);
  for (tmq::Vec2& p : m.uvs) p = {c * p.u - s * p.v, s * p.u + c * p.v};
  return m;
}

// Runs fn; the exit code of the tmq::Error it throws (-1: none thrown).
template <class F>
int error_code(F fn) {
  try {
    fn();
  } catch (const tmq::Error& e) {
    return static_cast<int>(e.code());
  }
  return -1;
}
constexpr int kParametrization = static_cast<int>(tmq::ExitCode::parametrization);

// The input's cones and boundary corners (per vertex kind and valence) are
// those of the original map; the result has no fold and is aligned.
void expect_realigned_like(const tmq::TriMesh& original, double degrees) {
  const tmq::TriMesh input = rotated(original, degrees);
  tmq::SeamlessOptions so;
  so.allow_unaligned_boundary = true;
  const tmq::SeamlessMesh U = tmq::make_seamless_mesh(input, so);
  ASSERT_GT(U.report.unaligned_edges.size(), 0u) << "the rotation must misalign the boundary";
  EXPECT_EQ(error_code([&] { tmq::make_seamless_mesh(input); }), kParametrization);

  const tmq::repair::RepairRun run = tmq::repair::repair_mesh(input);
  EXPECT_TRUE(run.realigned);
  EXPECT_EQ(run.align.misaligned_before, static_cast<int>(U.report.unaligned_edges.size()));
  EXPECT_EQ(run.misaligned_after, 0);
  EXPECT_EQ(run.folded_after, 0);
  EXPECT_TRUE(run.align.exact);
  EXPECT_EQ(run.align.iso_residual, 0.0);
  // as tmq-trace reads it: aligned (the strict reader does not throw), exact, fold-free
  const tmq::SeamlessMesh A = tmq::make_seamless_mesh(run.mesh);
  const tmq::SeamlessMesh O = tmq::make_seamless_mesh(original);
  EXPECT_TRUE(A.report.unaligned_edges.empty());
  EXPECT_EQ(A.report.seam_residual_before, 0.0);
  EXPECT_TRUE(A.folded_faces.empty());
  ASSERT_EQ(A.num_vertices(), O.num_vertices());
  int cones = 0, corners = 0;
  for (int v = 0; v < O.num_vertices(); ++v) {
    EXPECT_EQ(A.vertex_kind[v], O.vertex_kind[v]) << "vertex " << v;
    EXPECT_EQ(A.vertex_valence[v], O.vertex_valence[v]) << "vertex " << v;
    cones += O.vertex_kind[v] == tmq::VertexKind::cone;
    corners += O.vertex_kind[v] == tmq::VertexKind::boundary_corner;
  }
  EXPECT_EQ(run.align.cones, cones);
  EXPECT_EQ(run.align.corners, corners);
  // the scale is the input's: the UV area is kept within a few percent
  double a0 = 0, a1 = 0;
  for (int f = 0; f < input.num_faces(); ++f) {
    a0 += tmq::cross(input.uvs[3 * f + 1] - input.uvs[3 * f], input.uvs[3 * f + 2] - input.uvs[3 * f]);
    a1 += tmq::cross(run.mesh.uvs[3 * f + 1] - run.mesh.uvs[3 * f], run.mesh.uvs[3 * f + 2] - run.mesh.uvs[3 * f]);
  }
  EXPECT_NEAR(a1 / a0, 1.0, 0.05);
}

}  // namespace

TEST(RepairRealign, RotatedOpenBoxKeepsItsConesAndCorners) {
  const tmq::TriMesh box = generated(tmq::Family::box, 3);
  int cones = 0;
  const tmq::SeamlessMesh O = tmq::make_seamless_mesh(box);
  for (int v = 0; v < O.num_vertices(); ++v) cones += O.vertex_kind[v] == tmq::VertexKind::cone;
  ASSERT_EQ(cones, 4);
  expect_realigned_like(box, 4.0);
  expect_realigned_like(box, -7.0);
}

TEST(RepairRealign, RotatedLShapedDiskKeepsItsCorners) {
  expect_realigned_like(generated(tmq::Family::disk, 4), 6.0);
}

TEST(RepairRealign, AlignedInputIsNotTouched) {
  const tmq::TriMesh box = generated(tmq::Family::box, 3);
  const tmq::repair::RepairRun run = tmq::repair::repair_mesh(box);
  EXPECT_FALSE(run.realigned);
  const tmq::SeamlessMesh O = tmq::make_seamless_mesh(box);
  ASSERT_EQ(run.mesh.uvs.size(), box.uvs.size());
  for (size_t c = 0; c < box.uvs.size(); ++c) EXPECT_TRUE(run.mesh.uvs[c] == box.uvs[c]) << "corner " << c;
}

TEST(RepairRealign, NoAlignRefusesAnUnalignedBoundary) {
  tmq::repair::RepairOptions opt;
  opt.align = false;
  EXPECT_EQ(error_code([&] { tmq::repair::repair_mesh(rotated(generated(tmq::Family::box, 3), 5.0), opt); }),
            kParametrization);
}

TEST(RepairRealign, SeveralComponentsAreRefusedWithAMessage) {
  tmq::TriMesh a = rotated(generated(tmq::Family::box, 2), 5.0), b = a;
  const int nv = a.num_vertices();
  for (auto& p : b.positions) p.x += 10;
  a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
  for (auto f : b.faces) a.faces.push_back({f[0] + nv, f[1] + nv, f[2] + nv});
  a.uvs.insert(a.uvs.end(), b.uvs.begin(), b.uvs.end());
  a.face_line.clear();
  try {
    tmq::repair::repair_mesh(a);
    FAIL() << "expected a parametrization error";
  } catch (const tmq::Error& e) {
    EXPECT_EQ(static_cast<int>(e.code()), kParametrization);
    EXPECT_NE(std::string(e.what()).find("2 connected components"), std::string::npos) << e.what();
  }
}

TEST(RepairRealign, FieldOfAUvMapIsTheDirectionOfGradU) {
  tmq::TriMesh m;
  m.positions = {{0, 0, 0}, {2, 0, 0}, {0, 1, 0}};
  m.faces = {{0, 1, 2}};
  const tmq::FaceFrames frames = tmq::compute_face_frames(m);  // e1 along x, e2 along y
  const double t = 0.3;
  std::vector<tmq::Vec2> uv;
  for (const tmq::Vec3& p : m.positions)  // uv = R(t) (x, y): grad u = (cos t, -sin t)
    uv.push_back({std::cos(t) * p.x - std::sin(t) * p.y, std::sin(t) * p.x + std::cos(t) * p.y});
  EXPECT_NEAR(tmq::field_of_uv_map(frames, uv)[0], -t, 1e-12);
  // u constant (a segment in UV): grad v turned by -pi/2; v = y gives the x axis
  for (size_t i = 0; i < uv.size(); ++i) uv[i] = {1.0, m.positions[i].y};
  EXPECT_NEAR(tmq::field_of_uv_map(frames, uv)[0], 0.0, 1e-12);
  for (size_t i = 0; i < uv.size(); ++i) uv[i] = {1.0, m.positions[i].x};  // v = x: grad v along x
  EXPECT_NEAR(tmq::field_of_uv_map(frames, uv)[0], -M_PI / 2, 1e-12);
}

TEST(RepairRealign, FoldsAreRepairedBeforeTheFieldIsReadOffTheMap) {
  tmq::GenerateOptions o;
  o.family = tmq::Family::box;
  o.params.n = 4;
  o.fold_cones = 2;
  o.seed = 2;
  tmq::TriMesh m = tmq::generate(o).mesh;
  m.source = "test";
  tmq::SeamlessOptions so;
  so.allow_folds = true;
  ASSERT_GT(tmq::make_seamless_mesh(m, so).folded_faces.size(), 0u);
  const tmq::repair::RepairRun run = tmq::repair::repair_mesh(rotated(m, 5.0));
  EXPECT_TRUE(run.realigned);
  EXPECT_GT(run.before_align.folded_before, 0);
  EXPECT_EQ(run.folded_after, 0);
  EXPECT_EQ(run.misaligned_after, 0);
  const tmq::SeamlessMesh A = tmq::make_seamless_mesh(run.mesh);
  int cones = 0;
  for (int v = 0; v < A.num_vertices(); ++v)
    if (A.vertex_kind[v] == tmq::VertexKind::cone) {
      ++cones;
      EXPECT_EQ(A.vertex_valence[v], 3) << "vertex " << v;
    }
  EXPECT_EQ(cones, 4);
}
