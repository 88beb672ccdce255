// The software rasteriser, camera framing, PNG round trip and the pictures'
// scenes: sizes as requested, pictures not blank, depth order, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "formats/errors.h"
#include "formats/seamless.h"
#include "formats/text_io.h"
#include "tools/gen/generate.h"
#include "tools/metrics/camera.h"
#include "tools/metrics/image.h"
#include "tools/metrics/picture.h"
#include "tools/metrics/raster.h"
#include "tools/metrics/render.h"
#include "tools/metrics/tmesh_curves.h"
#include "tools/trace/motorcycle_graph.h"

namespace tmq {
namespace {

const Rgb kWhite{1, 1, 1}, kRed{1, 0, 0}, kBlue{0, 0, 1};

long count_colour(const Image& img, Rgb c) {
  long n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const Rgb p = img.get(x, y);
      n += std::abs(p.r - c.r) < 0.01 && std::abs(p.g - c.g) < 0.01 && std::abs(p.b - c.b) < 0.01;
    }
  return n;
}

TEST(Raster, TriangleCoverageIsItsArea) {
  Canvas c(64, 64, kWhite);
  // Right triangle with legs 40: area 800 pixels (pixel centres inside).
  const long n = c.triangle({{10, 10, 0}, kRed}, {{50, 10, 0}, kRed}, {{10, 50, 0}, kRed});
  EXPECT_NEAR(n, 800, 45);
  EXPECT_EQ(count_colour(c.image(), kRed), n);
  // Degenerate triangles write nothing.
  EXPECT_EQ(c.triangle({{1, 1, 0}, kBlue}, {{5, 5, 0}, kBlue}, {{9, 9, 0}, kBlue}), 0);
}

TEST(Raster, DepthTestKeepsTheNearerSurfaceAndLinesDoNotHideIt) {
  for (bool near_first : {true, false}) {
    Canvas c(32, 32, kWhite);
    auto quad = [&](double z, Rgb col) {
      c.triangle({{0, 0, z}, col}, {{32, 0, z}, col}, {{32, 32, z}, col});
      c.triangle({{0, 0, z}, col}, {{32, 32, z}, col}, {{0, 32, z}, col});
    };
    if (near_first) quad(1, kRed), quad(0, kBlue);
    else quad(0, kBlue), quad(1, kRed);
    EXPECT_EQ(count_colour(c.image(), kRed), 32 * 32) << near_first;
  }
  Canvas c(32, 32, kWhite);
  c.triangle({{0, 0, 1}, kRed}, {{32, 0, 1}, kRed}, {{32, 32, 1}, kRed});
  c.triangle({{0, 0, 1}, kRed}, {{32, 32, 1}, kRed}, {{0, 32, 1}, kRed});
  c.line({2, 2, 0}, {30, 2, 0}, kBlue, 1, 0.5);  // behind the surface by more than the bias: hidden
  EXPECT_EQ(count_colour(c.image(), kBlue), 0);
  c.line({2, 2, 0.8}, {30, 2, 0.8}, kBlue, 1, 0.5);  // within the bias: drawn
  EXPECT_GT(count_colour(c.image(), kBlue), 40);
}

TEST(Raster, TextAndDiscs) {
  Canvas c(200, 40, kWhite);
  c.text(2, 2, "alpha 15\xC2\xB0 #P", 2, Rgb{0, 0, 0});
  EXPECT_GT(count_colour(c.image(), Rgb{0, 0, 0}), 100);
  EXPECT_EQ(Canvas::text_width("ab", 1), 11);
  EXPECT_EQ(Canvas::text_width("\xC2\xB0", 1), 5);
  Canvas d(40, 40, kWhite);
  d.disc({20, 20, 0}, 10, kRed, kBlue, 2, 0, true);
  EXPECT_NEAR(count_colour(d.image(), kRed), M_PI * 100, 25);
  EXPECT_NEAR(count_colour(d.image(), kBlue), M_PI * (144 - 100), 30);
}

TEST(Camera, DefaultViewFramesEveryPoint) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 50; ++i) pts.push_back({std::cos(i * 0.7) * 3 + 10, std::sin(i * 1.3) * 0.5, i * 0.1 - 40});
  for (bool automatic : {false, true}) {
    ViewOptions v;
    v.width = 320;
    v.height = 200;
    v.auto_view = automatic;
    const Camera cam = frame_points(pts, v, 2);
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (const Vec3& p : pts) {
      const Vec3 s = cam.project(p);
      x0 = std::min(x0, s.x), x1 = std::max(x1, s.x), y0 = std::min(y0, s.y), y1 = std::max(y1, s.y);
    }
    const double m = 0.05 * 400;
    EXPECT_GE(x0, m - 1e-6);
    EXPECT_LE(x1, 640 - m + 1e-6);
    EXPECT_GE(y0, m - 1e-6);
    EXPECT_LE(y1, 400 - m + 1e-6);
    // It fills one of the two directions exactly (up to the margin).
    EXPECT_TRUE(std::abs((x1 - x0) - (640 - 2 * m)) < 1e-6 || std::abs((y1 - y0) - (400 - 2 * m)) < 1e-6);
  }
  EXPECT_THROW(parse_vector3("1,2", "--view"), UsageError);
  EXPECT_THROW(parse_vector3("0,0,0", "--view"), UsageError);
  EXPECT_THROW(parse_vector3("1,x,2", "--view"), UsageError);
  const Vec3 v = parse_vector3("1,-2.5,3", "--view");
  EXPECT_EQ(v.y, -2.5);
  const Vec3 front = view_from_angles(0, 0);
  EXPECT_NEAR(front.z, 1, 1e-15);
}

TEST(Camera, AutoViewLooksAlongTheThinnestAxis) {
  // A flat slab in the x-y plane, thin along z.
  std::vector<Vec3> pts;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 5; ++j) pts.push_back({i * 1.0, j * 1.0, (i + j) % 2 * 0.01});
  const Vec3 d = auto_view_direction(pts);
  EXPECT_GT(std::abs(d.z) / norm(d), 0.8);
}

TEST(Png, RoundTripAndDeterministicBytes) {
  Image img(37, 21, Rgb{0.2, 0.4, 0.6});
  for (int x = 1; x < 37; ++x) img.set(x, x % 21, Rgb{1, 0, 0});
  const std::string path = ::testing::TempDir() + "/render_rt.png";
  write_png_file(path, img);
  const Image back = read_png_file(path);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 21);
  EXPECT_EQ(back.rgb, img.rgb);
  std::ostringstream a, b;
  write_png(a, img);
  write_png(b, img);
  EXPECT_EQ(a.str(), b.str());
  EXPECT_EQ(a.str().substr(1, 3), "PNG");
  const std::string bad = ::testing::TempDir() + "/render_bad.png";
  std::ofstream(bad) << "not a png";
  EXPECT_THROW(read_png_file(bad), ParseError);
  std::ofstream(bad, std::ios::binary) << a.str().substr(0, 60);  // truncated
  EXPECT_THROW(read_png_file(bad), ParseError);
  const ImageStats s = image_stats(img);
  EXPECT_EQ(s.non_background, 36);
  EXPECT_EQ(s.distinct_colours, 2);
  EXPECT_EQ(parse_colour("#ff8000").g, 128 / 255.0);
  EXPECT_THROW(parse_colour("#ff80"), UsageError);
}

TEST(Render, SceneHasRequestedSizeAndIsNotBlank) {
  GenerateOptions g;
  g.family = parse_family("icosa");
  const TriMesh m = generate(g).mesh;
  Scene sc;
  sc.positions = m.positions;
  sc.triangles = m.faces;
  sc.caption = {"test"};
  sc.markers.push_back({m.positions[0], kRed, 6});
  RenderOptions ro;
  ro.view.width = 300;
  ro.view.height = 200;
  ro.supersample = 2;
  RenderStats st;
  const Image img = render_scene(sc, ro, &st);
  EXPECT_EQ(img.width, 300);
  EXPECT_EQ(img.height, 200);
  const ImageStats s = image_stats(img);
  EXPECT_GT(s.non_background_fraction, 0.25);
  EXPECT_LT(s.non_background_fraction, 0.95);
  EXPECT_GT(s.distinct_colours, 50);   // shading, not a flat fill
  EXPECT_GT(s.luminance_stddev, 0.05);
  EXPECT_EQ(st.triangles, m.num_faces());
  // Deterministic.
  EXPECT_EQ(render_scene(sc, ro).rgb, img.rgb);
  ro.view.width = 8;
  EXPECT_THROW(render_scene(sc, ro), UsageError);
}

TEST(Render, RegionsCutByCurvesGetDifferentColours) {
  // A flat 4 x 2 rectangle of 2 triangles, cut by a vertical curve at x = 1.3
  // (inside both triangles: the cut is finer than the mesh).
  Scene sc;
  sc.positions = {{0, 0, 0}, {4, 0, 0}, {4, 2, 0}, {0, 2, 0}};
  sc.triangles = {{0, 1, 2}, {0, 2, 3}};
  sc.polylines.push_back({{{1.3, -0.1, 0}, {1.3, 2.1, 0}}, Rgb{0, 0, 0}, 3});
  sc.colour_regions = true;
  RenderOptions ro;
  ro.view.width = 200;
  ro.view.height = 100;
  ro.view.view = {0, 0, 1};
  ro.supersample = 1;
  ro.show_text = false;
  RenderStats st;
  const Image img = render_scene(sc, ro, &st);
  EXPECT_EQ(st.regions, 2);
  // Sample left and right of the cut: both coloured (not white), different hues.
  const Camera cam = frame_points(sc.positions, ro.view, 1);
  const Vec3 l = cam.project({0.6, 1, 0}), r = cam.project({3, 1, 0});
  const Rgb a = img.get(static_cast<int>(l.x), static_cast<int>(l.y)), b = img.get(static_cast<int>(r.x), static_cast<int>(r.y));
  EXPECT_GT(std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b), 0.1);
  // Without the curve: one region.
  sc.polylines.clear();
  render_scene(sc, ro, &st);
  EXPECT_EQ(st.regions, 1);
}

TEST(Render, PaletteColouringSeparatesNeighbours) {
  std::vector<std::vector<int>> adj(30);
  for (int i = 0; i < 30; ++i)
    for (int j : {i - 1, i + 1, i + 5, i - 5})
      if (j >= 0 && j < 30) adj[i].push_back(j);
  const std::vector<int> c = colour_graph(adj);
  for (int i = 0; i < 30; ++i)
    for (int j : adj[i]) EXPECT_NE(c[i], c[j]);
  const Rgb a = palette_colour(0), b = palette_colour(1);
  EXPECT_GT(std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b), 0.2);
}

TEST(Render, TMeshCurvesLieOnTheSurfaceAndEndAtTheirNodes) {
  GenerateOptions g;
  g.family = parse_family("cube");
  g.widths = WidthMode::random;
  const SeamlessMesh m = make_seamless_mesh(generate(g).mesh);
  const TMesh t = trace::build_tmesh(m, {});
  const auto curves = tmesh_arc_polylines(m, t);
  ASSERT_EQ(curves.size(), t.arcs.size());
  for (size_t a = 0; a < curves.size(); ++a) {
    ASSERT_GE(curves[a].size(), 1u);
    const Vec3 from = surface_position(m, t.nodes[t.arcs[a].from].face, t.nodes[t.arcs[a].from].bary);
    const Vec3 to = surface_position(m, t.nodes[t.arcs[a].to].face, t.nodes[t.arcs[a].to].bary);
    EXPECT_EQ(curves[a].front(), from);
    EXPECT_EQ(curves[a].back(), to);
    // tmq-gen's cube is the surface of a box: every point is on a face of it.
    for (const Vec3& p : curves[a]) {
      double lo = 1e9, hi = -1e9;
      for (const Vec3& q : m.mesh.positions) lo = std::min({lo, q.x, q.y, q.z}), hi = std::max({hi, q.x, q.y, q.z});
      const bool on_face = std::abs(p.x - lo) < 1e-9 || std::abs(p.x - hi) < 1e-9 || std::abs(p.y - lo) < 1e-9 ||
                           std::abs(p.y - hi) < 1e-9 || std::abs(p.z - lo) < 1e-9 || std::abs(p.z - hi) < 1e-9;
      EXPECT_TRUE(on_face) << "arc " << a;
    }
  }
  PictureOptions po;
  po.title = "cube";
  const Scene sc = tmesh_scene(t, m, po);
  EXPECT_EQ(sc.polylines.size(), t.arcs.size());
  EXPECT_EQ(sc.markers.size(), 8u + 24u);  // 8 cones of valence 3, 24 T-junctions
  RenderOptions ro;
  ro.view.width = 240;
  ro.view.height = 180;
  const Image img = render_scene(sc, ro);
  EXPECT_GT(image_stats(img).non_background_fraction, 0.2);
  // Some dark-blue curve pixels are visible.
  long blue = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const Rgb p = img.get(x, y);
      blue += p.b > 0.35 && p.r < 0.3 && p.g < 0.4;
    }
  EXPECT_GT(blue, 50);
}

}  // namespace
}  // namespace tmq
