// QuadOptions::keep_layout (run_embed; tmq-embed --keep-layout, which make bench uses): the
// tmq-gen cube --n 1 quantized by arc length, its positions flattened to z = 0. Its side faces
// then have no area, so every quad there is inverted at every resolution and by every route,
// while the layout (from the parametrization) embeds.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "formats/errors.h"
#include "formats/layout.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/embed/embed_run.h"
#include "tools/gen/generate.h"
#include "tests/unit/gen_models.h"

namespace tmq {
namespace {

std::string layout_text(const Layout& l) {
  std::ostringstream s;
  write_layout(s, l);
  return s.str();
}

TEST(EmbedKeepLayout, WhereOnlyTheQuadsFailTheLayoutOfARunWithoutQuads) {
  GenerateOptions o;
  o.family = Family::cube;
  o.params.n = 1;
  TriMesh m = generate(o).mesh;
  m.source = "test";
  const SeamlessMesh cube = make_seamless_mesh(m);
  for (Vec3& p : m.positions) p.z = 0;
  const SeamlessMesh flat = make_seamless_mesh(std::move(m));
  TMesh t = test::igm_quantized(cube);
  embed::EmbedOptions eo;
  eo.split_corners = true;
  embed::QuadOptions qo;
  EXPECT_THROW(embed::run_embed(t, flat, eo, &qo), AlgorithmError);
  const embed::EmbedRun alone = embed::run_embed(t, flat, eo, nullptr);
  qo.keep_layout = true;
  const embed::EmbedRun kept = embed::run_embed(t, flat, eo, &qo);
  EXPECT_NE(kept.quads_failed.find("is inverted"), std::string::npos) << kept.quads_failed;
  EXPECT_TRUE(kept.quads.quads.quads.empty());
  EXPECT_TRUE(alone.quads_failed.empty());
  EXPECT_EQ(layout_text(kept.embedded.layout), layout_text(alone.embedded.layout));
  EXPECT_EQ(kept.stats.patches, 6);
  EXPECT_EQ(kept.stats.patches, alone.stats.patches);
  EXPECT_EQ(kept.stats.split_ends, alone.stats.split_ends);
  EXPECT_EQ(kept.subdivisions, alone.subdivisions);
  EXPECT_EQ(kept.chord_route, alone.chord_route);
  // where the quads embed, the option changes nothing
  const embed::EmbedRun on_cube = embed::run_embed(t, cube, eo, &qo);
  EXPECT_TRUE(on_cube.quads_failed.empty());
  EXPECT_FALSE(on_cube.quads.quads.quads.empty());
  qo.keep_layout = false;
  const embed::EmbedRun plain = embed::run_embed(t, cube, eo, &qo);
  EXPECT_EQ(layout_text(on_cube.embedded.layout), layout_text(plain.embedded.layout));
  EXPECT_EQ(on_cube.quads.quads.positions.size(), plain.quads.quads.positions.size());
}

}  // namespace
}  // namespace tmq
