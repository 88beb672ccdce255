// Unit tests of the position round a vertex of a curve end along an edge of a face of zero area
// in the charts (vertex_wedges.h), on exact tmq-gen inputs with strips of width 0.
#include <gtest/gtest.h>

#include <cmath>

#include "formats/seamless.h"
#include "tests/unit/gen_models.h"
#include "tools/embed/vertex_wedges.h"
#include "tools/gen/generate.h"

namespace tmq {
namespace {

// An end along a mesh edge at a vertex is at one place round it, whichever of the edge's two
// faces names it (along the second edge of one face's corner, or the first of the next). In a
// face of zero area (a strip of width 0: the corner has angle 0 in the charts, not on the surface)
// whose first edge has UV length 0, the one along its second edge was put at the corner's start: on tmq-gen genus2 --zero-strips 3
// --seed 5 at alpha 35 that put two of a cone's three separatrix ends at one place, so a patch
// corner there measured 180 degrees on the surface (90 in the chart) instead of 90, and tmq-quantize
// solve --mesh added 2 embedding rows.
TEST(EmbedZeroCorner, AnEndAlongAnEdgeIsAtOnePlaceWhicheverFaceNamesIt) {
  for (const auto& [family, seed] : {std::pair{Family::genus2, 5}, std::pair{Family::icosa, 2}}) {
    const SeamlessMesh m = test::generated_mesh(family, 2, 3, static_cast<std::uint64_t>(seed));
    int zero_corners = 0;
    for (int v = 0; v < m.num_vertices(); ++v) {
      if (m.conn.vertex_on_boundary[v]) continue;
      double t3 = 0, t2 = 0;
      const std::vector<embed::FanFace> fan = embed::vertex_fan(m, v, t3, t2);
      for (size_t i = 0; i < fan.size(); ++i) {
        const embed::FanFace& F = fan[i];
        const embed::FanFace& N = fan[(i + 1) % fan.size()];
        if (F.e2 == Vec2{0, 0} || N.e1 == Vec2{0, 0}) continue;  // an edge of UV length 0: no direction
        const bool zero = cross(F.e1, F.e2) == 0;
        // (both edges of a corner of angle 0 the same way in the charts, a strip's side and its
        // diagonal: a direction does not tell them apart; such an end is named by the face whose
        // first edge it runs along, strip_corners.h's first_end)
        if (zero && !(F.e1 == Vec2{0, 0}) && dot(F.e1, F.e2) > 0) continue;
        zero_corners += zero;
        const std::vector<embed::FanPosition> p =
            embed::end_positions(m, v, {embed::CurveEnd{0, F.face, F.e2}, embed::CurveEnd{1, N.face, N.e1}});
        const double a = std::fmod(p[0].surface, t3), b = std::fmod(p[1].surface, t3);
        EXPECT_NEAR(std::min(std::fabs(a - b), t3 - std::fabs(a - b)), 0, 1e-12)
            << "vertex " << v << ", face " << F.face << (zero ? " (zero area)" : "");
        if (zero) {
          EXPECT_NEAR(p[0].surface, F.surface0 + F.surface, 1e-12) << "vertex " << v << ", face " << F.face;
        }
      }
    }
    EXPECT_GT(zero_corners, 0);
  }
}

}  // namespace
}  // namespace tmq
