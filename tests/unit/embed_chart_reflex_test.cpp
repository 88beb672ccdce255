// The straight embedding's count of patch corners that are reflex on the surface even with their
// separatrices along their iso-lines (EmbedStats::chart_reflex_corners, cone_corners.cpp): the
// parametrization's own, no separatrix to blame, so tmq-quantize solve --mesh cannot take the
// straight embedding's word for them and runs tmq-embed's route with its quads
// (tools/quantize/quantize.cpp). tmq-gen's twisted cones are such corners (about 240 degrees on
// the surface, the parametrization unchanged).
#include <gtest/gtest.h>

#include <cmath>

#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/embed/embed.h"
#include "tests/unit/gen_models.h"

namespace tmq {
namespace {

SeamlessMesh cube(int twist_cones) {
  GenerateOptions o;
  o.family = Family::cube;
  o.params.n = 6;  // tmq-gen cube's default
  o.twist_cones = twist_cones;
  return test::generated_mesh(o);
}

TEST(EmbedChartReflexCorners, TheStraightEmbeddingCountsTheTwistedCubesCornersAndDescribesTheFirst) {
  const SeamlessMesh m = cube(2);
  embed::EmbedStats st;
  embed::embed_layout(test::igm_quantized(m), m, {}, &st);  // the straight embedding accepts the layout
  EXPECT_EQ(st.chart_reflex_corners, 2);
  EXPECT_NE(st.chart_reflex_corner.find("degrees on the surface"), std::string::npos) << st.chart_reflex_corner;
  EXPECT_NE(st.chart_reflex_corner.find("with its separatrices along their iso-lines"), std::string::npos)
      << st.chart_reflex_corner;
}

TEST(EmbedChartReflexCorners, ThePlainCubeHasNone) {
  const SeamlessMesh m = cube(0);
  embed::EmbedStats st;
  embed::embed_layout(test::igm_quantized(m), m, {}, &st);
  EXPECT_EQ(st.chart_reflex_corners, 0);
  EXPECT_TRUE(st.chart_reflex_corner.empty());
}

}  // namespace
}  // namespace tmq
