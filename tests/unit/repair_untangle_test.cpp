// tmq-repair's untangler (tools/repair/untangle.h): a folded start around a
// cone of valence 3 (the charts do not close up around it: one corner
// reference carries a quarter turn) is untangled with the cone fixed; regions
// that cannot be untangled are reported, not "repaired".
#include <gtest/gtest.h>

#include <map>

#include "formats/predicates.h"
#include "tools/repair/untangle.h"

namespace {

using tmq::Vec2;
using tmq::Vec3;
using tmq::repair::UntangleCorner;
using tmq::repair::UntangleTriangle;

// Three quadrants [0, n]^2 around a cone at the origin, quadrant q drawn as the
// plane's quadrant rotate(., q); quadrant 2's side (0, a) is glued to quadrant
// 0's side (a, 0) by a quarter turn: a cone of valence 3 (270 degrees). The
// outer rim is fixed, the cone is fixed, every other grid point is free, in
// the chart of quadrant 0 (or 1, 2: the plane). `exact` gets the free
// vertices' exact positions.
struct Cone3 {
  std::vector<UntangleTriangle> tris;
  std::vector<Vec2> exact;
  std::map<std::array<int, 3>, int> var;  // canonical (quadrant, a, b) -> variable
};

Cone3 cone3(int n) {
  Cone3 c;
  auto canonical = [](int q, int a, int b) {
    if (a == 0 && b > 0) return std::array<int, 3>{(q + 1) % 3, b, 0};
    return std::array<int, 3>{q, a, b};
  };
  auto corner = [&](int q, int a, int b) {
    const Vec2 plane = tmq::rotate(Vec2{double(a), double(b)}, q);
    if ((a == 0 && b == 0) || a == n || b == n) return UntangleCorner{-1, 0, plane};
    const auto key = canonical(q, a, b);
    auto [it, inserted] = c.var.emplace(key, static_cast<int>(c.exact.size()));
    if (inserted) c.exact.push_back(tmq::rotate(Vec2{double(key[1]), double(key[2])}, key[0]));
    // quadrant 2 sees quadrant 0's side (a, 0) as (0, -a): a quarter turn cw
    const int r = key[0] == 0 && key[2] == 0 && q == 2 ? 3 : 0;
    return UntangleCorner{it->second, r, Vec2{}};
  };
  for (int q = 0; q < 3; ++q)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& t : {std::array<std::array<int, 2>, 3>{{{i, j}, {i + 1, j}, {i + 1, j + 1}}},
                              std::array<std::array<int, 2>, 3>{{{i, j}, {i + 1, j + 1}, {i, j + 1}}}}) {
          UntangleTriangle tri;
          for (int k = 0; k < 3; ++k) {
            tri.corner[k] = corner(q, t[k][0], t[k][1]);
            const Vec2 p = tmq::rotate(Vec2{double(t[k][0]), double(t[k][1])}, q);
            tri.rest[k] = Vec3{p.u, p.v, 0};
          }
          c.tris.push_back(tri);
        }
  return c;
}

int not_positive(const std::vector<UntangleTriangle>& tris, const std::vector<Vec2>& x) {
  int n = 0;
  for (const auto& t : tris)
    n += tmq::orient2d(tmq::repair::untangle_uv(t, 0, x), tmq::repair::untangle_uv(t, 1, x),
                       tmq::repair::untangle_uv(t, 2, x)) <= 0;
  return n;
}

}  // namespace

TEST(Untangle, TheExactConeMapIsFoldFree) {
  const Cone3 c = cone3(3);
  EXPECT_EQ(c.tris.size(), 54u);
  EXPECT_EQ(c.exact.size(), 18u);  // per quadrant a in {1, 2}, b in {0, 1, 2}: its side a = 0 is the next one's b = 0
  EXPECT_EQ(not_positive(c.tris, c.exact), 0);
}

TEST(Untangle, AFoldedStartAroundAConeIsUntangledWithTheConeFixed) {
  for (auto smoothing : {tmq::repair::Smoothing::none, tmq::repair::Smoothing::conformal,
                         tmq::repair::Smoothing::symmetric_dirichlet}) {
    const Cone3 c = cone3(3);
    std::vector<Vec2> start = c.exact;
    // every free vertex of quadrant 0 thrown over the cone, into the plane's
    // third quadrant (which is no part of the surface), the cut vertices too
    for (const auto& [key, v] : c.var)
      if (key[0] == 0) start[v] = Vec2{-0.5 * start[v].u - 0.3, -0.5 * start[v].v - 0.2};
    ASSERT_GT(not_positive(c.tris, start), 4);
    tmq::repair::UntangleOptions opt;
    opt.smoothing = smoothing;
    const tmq::repair::UntangleResult r = tmq::repair::untangle(c.tris, start, opt);
    ASSERT_TRUE(r.ok) << r.reason;
    EXPECT_EQ(r.not_positive, 0);
    EXPECT_EQ(not_positive(c.tris, r.x), 0);
    EXPECT_GT(r.iterations, 0);
    EXPECT_NEAR(r.total_signed_area, 3 * 9.0, 1e-9);  // three 3 x 3 quadrants
    if (smoothing != tmq::repair::Smoothing::none) {
      EXPECT_GT(r.smooth_iterations, 0);
      // the rest shape is the exact map: smoothing finds it again
      for (size_t i = 0; i < r.x.size(); ++i) {
        EXPECT_NEAR(r.x[i].u, c.exact[i].u, 1e-3) << i;
        EXPECT_NEAR(r.x[i].v, c.exact[i].v, 1e-3) << i;
      }
    }
    // same input, same bits
    const tmq::repair::UntangleResult again = tmq::repair::untangle(c.tris, start, opt);
    for (size_t i = 0; i < r.x.size(); ++i) EXPECT_TRUE(r.x[i] == again.x[i]);
  }
}

TEST(Untangle, ARegionWhoseFixedRimTurnsTheWrongWayIsReported) {
  // one free vertex in a square whose rim is given clockwise: total signed
  // area -4, no placement can be fold-free
  const Vec2 rim[4] = {{1, 1}, {1, -1}, {-1, -1}, {-1, 1}};
  std::vector<UntangleTriangle> tris;
  for (int k = 0; k < 4; ++k) {
    UntangleTriangle t;
    t.corner[0] = {0, 0, {}};
    t.corner[1] = {-1, 0, rim[k]};
    t.corner[2] = {-1, 0, rim[(k + 1) % 4]};
    t.rest = {Vec3{0, 0, 0}, Vec3{rim[k].u, rim[k].v, 0}, Vec3{rim[(k + 1) % 4].u, rim[(k + 1) % 4].v, 0}};
    tris.push_back(t);
  }
  const tmq::repair::UntangleResult r = tmq::repair::untangle(tris, {Vec2{0.2, 0.1}});
  EXPECT_FALSE(r.ok);
  EXPECT_NEAR(r.total_signed_area, -4, 1e-12);
  EXPECT_NE(r.reason.find("total signed UV area"), std::string::npos) << r.reason;
  EXPECT_TRUE(r.x[0] == (Vec2{0.2, 0.1}));  // untouched
}

TEST(Untangle, AFanWithoutAKernelIsReportedAfterTheIterations) {
  // one free vertex whose fixed link is a thin "C" (counter-clockwise, positive
  // area) that no point sees whole: every placement folds a triangle
  const std::vector<Vec2> rim = {{0, 0}, {6, 0}, {6, 0.5}, {0.5, 0.5}, {0.5, 5.5}, {6, 5.5}, {6, 6}, {0, 6}};
  std::vector<UntangleTriangle> tris;
  for (size_t k = 0; k < rim.size(); ++k) {
    const Vec2 a = rim[k], b = rim[(k + 1) % rim.size()];
    UntangleTriangle t;
    t.corner[0] = {0, 0, {}};
    t.corner[1] = {-1, 0, a};
    t.corner[2] = {-1, 0, b};
    t.rest = {Vec3{0.25, 3, 0}, Vec3{a.u, a.v, 0}, Vec3{b.u, b.v, 0}};
    tris.push_back(t);
  }
  tmq::repair::UntangleOptions opt;
  opt.max_iterations = 2000;
  const tmq::repair::UntangleResult r = tmq::repair::untangle(tris, {Vec2{3, 3}}, opt);
  EXPECT_GT(r.total_signed_area, 0);
  EXPECT_FALSE(r.ok);
  EXPECT_GT(r.not_positive, 0);
  EXPECT_NE(r.reason.find("stay folded or flat"), std::string::npos) << r.reason;
}
