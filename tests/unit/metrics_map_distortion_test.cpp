// tmq-metrics: the distortion of a map (tools/metrics/map_distortion.h).
#include <gtest/gtest.h>

#include <cmath>

#include "tests/unit/param_meshes.h"
#include "tools/metrics/map_distortion.h"

namespace tmq {
namespace {

// A flat square disk with uv = A (x, y) per corner.
TriMesh mapped_square(double a, double b, double c, double d) {
  TriMesh m = test::square_disk(4, 0.0);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Vec3 p = m.positions[m.faces[f][k]];
      m.uvs.push_back({a * p.x + b * p.y, c * p.x + d * p.y});
    }
  return m;
}

TEST(MetricsMapDistortion, ASimilarityIsUndistorted) {
  const double r = 0.3;
  const MapDistortion d =
      measure_map_distortion(mapped_square(2 * std::cos(r), -2 * std::sin(r), 2 * std::sin(r), 2 * std::cos(r)));
  EXPECT_EQ(d.faces, 32);
  EXPECT_EQ(d.skipped, 0);
  EXPECT_NEAR(d.orthogonality, 1, 1e-12);
  EXPECT_NEAR(d.orthogonality_p05, 1, 1e-12);
  EXPECT_NEAR(d.conformal, 1, 1e-9);
  EXPECT_NEAR(d.log_area_scale_std, 0, 1e-12);
}

TEST(MetricsMapDistortion, AShearIsMeasured) {
  // u = x + y / 2, v = y: grad u = (1, 1/2), grad v = (0, 1); the sine of the
  // iso-lines' angle 1 / |(1, 1/2)|, singular values with s1 s2 = 1 and
  // s1^2 + s2^2 = 9/4.
  const MapDistortion d = measure_map_distortion(mapped_square(1, 0.5, 0, 1));
  EXPECT_NEAR(d.orthogonality, 1 / std::sqrt(1.25), 1e-12);
  const double s1 = std::sqrt((2.25 + std::sqrt(2.25 * 2.25 - 4)) / 2);
  EXPECT_NEAR(d.conformal, s1 * s1, 1e-9);
  EXPECT_NEAR(d.log_area_scale_std, 0, 1e-12);
}

TEST(MetricsMapDistortion, FoldedAndDegenerateFacesAreSkipped) {
  TriMesh m = mapped_square(1, 0, 0, 1);
  m.uvs[0] = m.uvs[1];  // face 0 collapsed to a segment
  std::swap(m.uvs[3], m.uvs[4]);  // face 1 folded
  const MapDistortion d = measure_map_distortion(m);
  EXPECT_EQ(d.skipped, 2);
  EXPECT_EQ(d.faces, 30);
  EXPECT_NEAR(d.orthogonality, 1, 1e-12);
  EXPECT_EQ(measure_map_distortion(test::square_disk(2)).faces, 0);  // no uvs
}

}  // namespace
}  // namespace tmq
