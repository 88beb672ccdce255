// The ends of separatrices on the boundary (tools/embed/boundary_end.h): their places on a
// boundary arc, and the iso-line ends kept on a generated disk.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/unit/gen_models.h"
#include "tools/embed/boundary_end.h"
#include "tools/embed/embed.h"
#include "tools/embed/quantized_layout.h"

namespace tmq {
namespace {

using embed::ArcEndPlace;
using embed::place_arc_ends;

TEST(BoundaryEnd, IsoEndsInsideTheArcAndInOrderAreKept) {
  const std::vector<ArcEndPlace> p = place_arc_ends(0, 1, {0.1, 0.4, 0.9});
  ASSERT_EQ(p.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(p[i].moved) << i;
  EXPECT_EQ(p[0].offset, 0.1);
  EXPECT_EQ(p[1].offset, 0.4);
  EXPECT_EQ(p[2].offset, 0.9);
}

TEST(BoundaryEnd, AnIsoEndOffTheArcIsMovedBetweenItsNeighbours) {
  // the lion's class at alpha 25: the second end's iso-line reaches the side beyond the arc
  const std::vector<ArcEndPlace> p = place_arc_ends(0, 0.7, {0.2, 0.87, 0.6});
  ASSERT_EQ(p.size(), 3u);
  EXPECT_FALSE(p[0].moved);
  EXPECT_TRUE(p[1].moved);
  EXPECT_FALSE(p[2].moved);
  EXPECT_GT(p[1].offset, 0.2);
  EXPECT_LT(p[1].offset, 0.6);
  // nearest its iso-line within a quarter of its part of the gap (0.2, 0.6): at 0.4 + 0.05
  EXPECT_NEAR(p[1].offset, 0.45, 1e-12);
}

TEST(BoundaryEnd, EndsOutOfOrderKeepTheirQuantizedOrder) {
  // the second end's iso-line lies before the first's: it moves after it, before the arc's end
  const std::vector<ArcEndPlace> p = place_arc_ends(0, 1, {0.5, 0.3, -0.2, 1.5});
  ASSERT_EQ(p.size(), 4u);
  EXPECT_FALSE(p[0].moved);
  for (int i = 1; i < 4; ++i) EXPECT_TRUE(p[i].moved) << i;
  for (int i = 1; i < 4; ++i) {
    EXPECT_GT(p[i].offset, p[i - 1].offset) << i;
    EXPECT_LT(p[i].offset, 1) << i;
  }
  // each within a quarter part of its own place in the gap (0.5, 1): parts of 0.125
  for (int i = 1; i < 4; ++i) EXPECT_LE(std::abs(p[i].offset - (0.5 + 0.125 * i)), 0.125 / 4 + 1e-12) << i;
}

TEST(BoundaryEnd, AnEndBeforeTheArcIsMovedToItsStart) {
  const std::vector<ArcEndPlace> p = place_arc_ends(2, 4, {1.0});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(p[0].moved);
  EXPECT_NEAR(p[0].offset, 2.75, 1e-12);  // the gap (2, 4) in parts of 1: its place 3, less a quarter
}

TEST(BoundaryEnd, OnAnIntegerGridDiskEveryEndIsItsIsoLine) {
  for (Family fam : {Family::disk, Family::slit}) {
    const SeamlessMesh m = test::generated_mesh(fam, 2);
    TMesh t = test::igm_quantized(m);
    const embed::QuantizedLayout L = embed::build_quantized_layout(t);
    const std::vector<embed::BoundaryEnd> ends = embed::boundary_ends(t, L.frames, L.cq, L.bc);
    int to_boundary = 0;
    for (size_t s = 0; s < ends.size(); ++s) {
      if (L.bc.separatrices[s].kind != SeparatrixKind::to_boundary) continue;
      ++to_boundary;
      EXPECT_FALSE(ends[s].moved) << s;
      EXPECT_EQ(ends[s].offset, ends[s].iso_offset) << s;
      if (ends[s].arc >= 0) {
        EXPECT_GT(ends[s].iso_offset, ends[s].arc_from) << s;
        EXPECT_LT(ends[s].iso_offset, ends[s].arc_to) << s;
      }
    }
    EXPECT_GT(to_boundary, 0) << static_cast<int>(fam);
    const embed::EmbedResult r = embed::embed_layout(t, m, {});
    for (const LayoutSeparatrix& sp : r.layout.separatrices) {
      if (sp.kind == SeparatrixKind::to_boundary) {
        EXPECT_EQ(sp.d, 0);
      }
    }
  }
}

}  // namespace
}  // namespace tmq
