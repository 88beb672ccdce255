// tmq-param: the scale of the flat cone metric (tools/param/cone_metric.h).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "formats/connectivity.h"
#include "tests/unit/param_meshes.h"
#include "tools/metrics/map_distortion.h"
#include "tools/param/cone_metric.h"
#include "tools/param/cones.h"
#include "tools/param/cross_field.h"
#include "tools/param/features.h"
#include "tools/param/field_solve.h"
#include "tools/param/frames.h"

namespace tmq {
namespace {

struct Fielded {
  TriMesh mesh;
  Connectivity conn;
  FaceFrames frames;
  std::vector<char> feature;
  std::vector<double> angle;
  ConeSet cones;
  Fielded(TriMesh m, double curvature_weight) : mesh(std::move(m)) {
    mesh.source = "test";
    conn = build_connectivity(mesh);
    frames = compute_face_frames(mesh);
    feature.assign(conn.num_edges(), 0);
    CrossFieldOptions o;
    o.curvature_weight = curvature_weight;
    angle = compute_cross_field(mesh, conn, frames, alignment_constraints(mesh, conn, frames, feature), o)
                .angle;
    cones = compute_cones(mesh, conn, frames, angle);
  }
};

// The signed UV area of a map given per corner (3 per face).
double uv_area(const std::vector<Vec2>& corner_uv) {
  double area = 0;
  for (size_t c = 0; c + 2 < corner_uv.size(); c += 3)
    area += cross(corner_uv[c + 1] - corner_uv[c], corner_uv[c + 2] - corner_uv[c]) / 2;
  return area;
}

TEST(ParamConeMetric, ACubeWithItsEightConesIsAlreadyFlat) {
  // The angle defect is pi/2 at the corners (the cones' valence 3) and 0 on the
  // flat faces: nothing to rescale.
  const Fielded c(test::subdivided_cube(4), 0.0);
  ASSERT_EQ(c.cones.num_cones, 8);
  const std::vector<double> phi = cone_metric_log_scale(c.mesh, c.conn, c.frames, c.cones);
  for (double p : phi) EXPECT_NEAR(p, 0, 1e-9);
  for (double h : cone_metric_face_scale(c.mesh, c.frames, phi, 2.5, 1.0)) EXPECT_NEAR(h, 2.5, 1e-9);
}

TEST(ParamConeMetric, TheFaceScaleKeepsTheTotalAreaAndStrengthZeroIsUniform) {
  const Fielded t(test::torus(24, 8), 1.0);
  ASSERT_EQ(t.cones.num_cones, 0);
  const std::vector<double> phi = cone_metric_log_scale(t.mesh, t.conn, t.frames, t.cones);
  double mean = 0, spread = 0;
  for (double p : phi) mean += p / phi.size();
  for (double p : phi) spread = std::max(spread, std::fabs(p - mean));
  EXPECT_NEAR(mean, 0, 1e-12);
  EXPECT_GT(spread, 0.1);  // a torus of revolution is flat only after a scale change
  // larger scale (a denser grid) on the outer equator, where the defect is positive
  // ... and the relation L phi = K_target - K holds at every vertex: checked through the
  // map below. The normalization:
  for (double strength : {0.0, 0.5, 1.0}) {
    const std::vector<double> hf = cone_metric_face_scale(t.mesh, t.frames, phi, 3.0, strength);
    double area = 0, scaled = 0;
    for (int f = 0; f < t.mesh.num_faces(); ++f) {
      area += t.frames.area[f];
      scaled += t.frames.area[f] * (hf[f] / 3.0) * (hf[f] / 3.0);
      if (strength == 0) {
        EXPECT_EQ(hf[f], 3.0);
      }
    }
    EXPECT_NEAR(scaled, area, 1e-9 * area) << strength;
  }
}

TEST(ParamConeMetric, TheTorusMapIsConformalWithTheConeMetric) {
  // The curvature-aligned torus field has no cone; with one scale the map must
  // stretch the inner equator against the outer one (not conformal); with the
  // cone metric's scale it is nearly a similarity everywhere.
  const Fielded t(test::torus(48, 16), 1.0);
  ASSERT_EQ(t.cones.num_cones, 0);
  auto distortion = [&](double strength) {
    FieldSolveOptions o;
    o.cone_metric = strength;
    const FieldSolveResult r = solve_on_field(t.mesh, t.conn, t.frames, t.angle, t.feature, 2.0, o);
    EXPECT_TRUE(r.flipped.empty());
    TriMesh m = t.mesh;
    m.uvs = r.corner_uv;
    return measure_map_distortion(m);
  };
  const MapDistortion plain = distortion(0), scaled = distortion(1);
  EXPECT_GT(plain.conformal, 1.2) << plain.conformal;
  EXPECT_LT(scaled.conformal - 1, 0.3 * (plain.conformal - 1)) << plain.conformal << " " << scaled.conformal;
  EXPECT_GT(scaled.orthogonality, plain.orthogonality - 1e-9);
  EXPECT_GT(scaled.log_area_scale_std, plain.log_area_scale_std);
}

TEST(ParamConformalRefine, LocalGlobalStepsMakeTheTorusMapNearlyConformal) {
  // The same torus: one scale, then conformal refinement (conformal_refine.h)
  // instead of the cone metric. Each step keeps the constraints exact (the
  // output is still seamless: solve_on_field measures the seam residual) and
  // folds nothing.
  const Fielded t(test::torus(48, 16), 1.0);
  double area = 0;
  for (int f = 0; f < t.mesh.num_faces(); ++f) area += t.frames.area[f];
  auto solve = [&](int iterations) {
    FieldSolveOptions o;
    o.conformal_iterations = iterations;
    const FieldSolveResult r = solve_on_field(t.mesh, t.conn, t.frames, t.angle, t.feature, 2.0, o);
    EXPECT_TRUE(r.flipped.empty()) << iterations;
    EXPECT_LT(r.seam_residual, 1e-9) << iterations;
    // the scale is kept: about the uniform target's UV area (h^2 times the surface's)
    EXPECT_NEAR(uv_area(r.corner_uv) / (4 * area), 1, 0.1) << iterations;
    TriMesh m = t.mesh;
    m.uvs = r.corner_uv;
    return measure_map_distortion(m);
  };
  const MapDistortion plain = solve(0), one = solve(1), five = solve(5);
  EXPECT_GT(plain.conformal, 1.2) << plain.conformal;
  EXPECT_LT(one.conformal, plain.conformal) << one.conformal;
  EXPECT_LT(five.conformal, one.conformal) << five.conformal;
  EXPECT_LT(five.conformal - 1, 0.5 * (plain.conformal - 1)) << five.conformal;
}

TEST(ParamConformalRefine, OrthogonalTargetsStraightenTheIsoLinesAndKeepTheStretch) {
  // A field twisted along the torus (a smooth rotation added to it, no new cone) that no map
  // follows at one scale: the Poisson fit shears. Local-global steps with either target
  // (conformal_refine.h) bring its u- and v-lines back to right angles, with the constraints
  // exact, no fold and the UV area of the target scale; the orthogonal target does it without
  // evening out the spacings of the u- and v-lines (the stretch the similarity target removes).
  Fielded t(test::torus(48, 16), 1.0);
  for (int f = 0; f < t.mesh.num_faces(); ++f) {
    Vec3 c;
    for (int v : t.mesh.faces[f]) c = c + t.mesh.positions[v];
    t.angle[f] += 0.35 * std::sin(std::atan2(c.y, c.x) * 2);
  }
  EXPECT_EQ(compute_cones(t.mesh, t.conn, t.frames, t.angle).is_cone, t.cones.is_cone);
  double area = 0;
  for (int f = 0; f < t.mesh.num_faces(); ++f) area += t.frames.area[f];
  auto solve = [&](int iterations, RefineTarget target) {
    FieldSolveOptions o;
    o.conformal_iterations = iterations;
    o.refine_target = target;
    const FieldSolveResult r = solve_on_field(t.mesh, t.conn, t.frames, t.angle, t.feature, 2.0, o);
    EXPECT_TRUE(r.flipped.empty()) << iterations;
    EXPECT_LT(r.seam_residual, 1e-9) << iterations;
    if (iterations > 0) {  // the refinement's scale: the target's UV area (h^2 times the surface's)
      EXPECT_NEAR(uv_area(r.corner_uv) / (4 * area), 1, 0.05) << iterations;
    }
    TriMesh m = t.mesh;
    m.uvs = r.corner_uv;
    return measure_map_distortion(m);
  };
  // measured: orthogonality 0.973 / 0.9985 / 0.9984, conformal distortion 1.41 / 1.08 / 1.30
  const MapDistortion plain = solve(0, RefineTarget::similarity);
  const MapDistortion similar = solve(3, RefineTarget::similarity);
  const MapDistortion orthogonal = solve(3, RefineTarget::orthogonal);
  EXPECT_LT(plain.orthogonality, 0.98) << plain.orthogonality;
  for (const MapDistortion& d : {similar, orthogonal})
    EXPECT_LT(1 - d.orthogonality, 0.1 * (1 - plain.orthogonality)) << plain.orthogonality << " " << d.orthogonality;
  EXPECT_GT(orthogonal.conformal, similar.conformal + 0.1) << similar.conformal << " " << orthogonal.conformal;
}

}  // namespace
}  // namespace tmq
