// formats/quantization_check: consistency and validity of a quantized T-mesh,
// independent of the ILP.
#include <gtest/gtest.h>

#include "formats/quantization_check.h"
#include "tests/unit/quantize_configs.h"

namespace tmq {
namespace {

// q = 1 per unit of length on horizontal arcs inside the u-intervals `keep`,
// 0 on other horizontal arcs; vertical arcs keep their length (here 1).
void quantize_feature_pair(TMesh& t, bool middle_width) {
  for (TArc& a : t.arcs) {
    Vec2 p = t.nodes[a.from].uv, q = t.nodes[a.to].uv;
    if (p.u == q.u) {
      a.q = static_cast<long>(a.length);
      continue;
    }
    const double lo = std::min(p.u, q.u);
    const bool outer = lo < 0.5 || lo >= 2.5;
    const bool middle = lo >= 1 && lo < 2;
    a.q = outer || (middle && middle_width) ? 1 : 0;
  }
}

TEST(QuantizationCheck, UnquantizedIsReported) {
  TMesh t = test::single_patch();
  QuantizationReport r = check_quantization(t);
  EXPECT_FALSE(r.quantized);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.n_unquantized, 4);
  ASSERT_EQ(describe_defects(t, r).size(), 1u);
}

TEST(QuantizationCheck, ConsistentAndValid) {
  TMesh t = test::single_patch();
  for (TArc& a : t.arcs) a.q = 1;
  QuantizationReport r = check_quantization(t);
  EXPECT_TRUE(r.ok());
  EXPECT_EQ(r.n_singular, 4);
  EXPECT_TRUE(describe_defects(t, r).empty());
}

TEST(QuantizationCheck, InconsistentSides) {
  TMesh t = test::single_patch();
  for (TArc& a : t.arcs) a.q = 1;
  t.arcs[0].q = 2;  // bottom 2, top 1
  QuantizationReport r = check_quantization(t);
  EXPECT_TRUE(r.valid());
  EXPECT_FALSE(r.consistent());
  ASSERT_EQ(r.inconsistent.size(), 1u);
  EXPECT_EQ(r.inconsistent[0].patch, 0);
  EXPECT_EQ(r.inconsistent[0].pair, 0);
  EXPECT_EQ(r.inconsistent[0].q_first, 2);
  EXPECT_EQ(r.inconsistent[0].q_second, 1);
  auto lines = describe_defects(t, r);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("patch 0"), std::string::npos);
}

TEST(QuantizationCheck, ZeroArcPathBetweenCorners) {
  TMesh t = test::single_patch();
  for (TArc& a : t.arcs) a.q = 1;
  t.arcs[0].q = t.arcs[2].q = 0;  // width 0: the patch is a segment
  QuantizationReport r = check_quantization(t);
  EXPECT_TRUE(r.consistent());
  EXPECT_FALSE(r.valid());
  EXPECT_EQ(r.n_collapsed_groups, 2);  // bottom corners, top corners
  ASSERT_EQ(r.collapsed.size(), 2u);
  EXPECT_EQ(r.collapsed[0].path.size(), 1u);
  EXPECT_FALSE(r.collapsed[0].through_patch());
  EXPECT_EQ(r.n_collapsed_patches, 1);
}

// A and B are not joined by any chain of zero arcs, but A sits on L, L and R
// are the same point of the collapsed middle patch, and R is on B.
TEST(QuantizationCheck, CollapseThroughAZeroWidthPatch) {
  test::FeaturePair f = test::feature_pair();
  quantize_feature_pair(f.t, false);
  QuantizationReport r = check_quantization(f.t);
  EXPECT_TRUE(r.consistent()) << ::testing::PrintToString(describe_defects(f.t, r));
  ASSERT_FALSE(r.valid());
  ASSERT_EQ(r.collapsed.size(), 1u);
  EXPECT_EQ(r.collapsed[0].node_a, f.a);
  EXPECT_EQ(r.collapsed[0].node_b, f.b);
  EXPECT_TRUE(r.collapsed[0].through_patch());
  const auto& path = r.collapsed[0].path;
  ASSERT_EQ(path.size(), 3u);
  EXPECT_EQ(path[0].to, f.l);
  EXPECT_EQ(path[1].to, f.r);
  EXPECT_GE(path[1].patch, 0);
  auto lines = describe_defects(f.t, r);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("collapsed"), std::string::npos);

  quantize_feature_pair(f.t, true);  // the middle patch keeps width 1
  EXPECT_TRUE(check_quantization(f.t).ok());
}

TEST(QuantizationCheck, ReportsAreLimitedButCountsComplete) {
  TMesh t = test::cube_like();
  for (TArc& a : t.arcs) a.q = 0;
  QuantizationReport r = check_quantization(t, 0);
  EXPECT_EQ(r.n_collapsed_groups, 1);
  EXPECT_EQ(r.n_collapsed_nodes, 8);
  EXPECT_TRUE(r.collapsed.empty());
  auto lines = describe_defects(t, r);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("1 more"), std::string::npos);
}

}  // namespace
}  // namespace tmq
