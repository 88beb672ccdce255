// tmq-metrics layout: the Table 1 numbers against independent computations on a
// hand-built layout (known #P and d) over a hand-built seamless mesh, MSJ of
// quads with known scaled Jacobians, #variables against the quantizer's ILP,
// the stats logs, and the run table.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "formats/errors.h"
#include "formats/layout.h"
#include "formats/obj_io.h"
#include "formats/seamless.h"
#include "formats/text_io.h"
#include "tests/unit/quantize_configs.h"
#include "tools/gen/generate.h"
#include "tools/metrics/json.h"
#include "tools/metrics/layout_report.h"
#include "tools/metrics/quad_quality.h"
#include "tools/metrics/run_stats.h"
#include "tools/metrics/table.h"
#include "tools/quantize/ilp_builder.h"
#include "tools/trace/motorcycle_graph.h"

namespace tmq {
namespace {

std::string temp_path(const std::string& name) { return ::testing::TempDir() + "/metrics_layout_" + name; }

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string p = temp_path(name);
  std::ofstream(p) << text;
  return p;
}

// A flat 4 x 2 grid of unit cells, two triangles per cell, positions (x, y, 0).
// UVs: (x, y) on the left half; on the right half (x >= 2) a chart rotated by
// a quarter turn and moved: (x, y) -> (10 - y, x - 2), so that the seam x = 2
// carries a transition with r = 1 and the development must undo it.
constexpr int NX = 4, NY = 2;
int vid(int i, int j) { return j * (NX + 1) + i; }

TriMesh grid_mesh(bool rotate_right) {
  TriMesh m;
  for (int j = 0; j <= NY; ++j)
    for (int i = 0; i <= NX; ++i) m.positions.push_back({double(i), double(j), 0});
  for (int j = 0; j < NY; ++j)
    for (int i = 0; i < NX; ++i) {
      const std::array<int, 3> t0{vid(i, j), vid(i + 1, j), vid(i + 1, j + 1)};
      const std::array<int, 3> t1{vid(i, j), vid(i + 1, j + 1), vid(i, j + 1)};
      for (const auto& t : {t0, t1}) {
        m.faces.push_back(t);
        for (int v : t) {
          const Vec3 p = m.positions[v];
          Vec2 uv{p.x, p.y};
          if (rotate_right && i >= 2) uv = {10 - p.y, p.x - 2};
          m.uvs.push_back(uv);
        }
      }
    }
  m.source = "grid";
  return m;
}

// The face of the grid containing (x, y) and the barycentric coordinates there.
SurfacePoint locate(double x, double y) {
  const int i = std::min(static_cast<int>(std::floor(x)), NX - 1), j = std::min(static_cast<int>(std::floor(y)), NY - 1);
  const double fx = x - i, fy = y - j;
  const bool lower = fx >= fy;
  const int face = 2 * (j * NX + i) + (lower ? 0 : 1);
  // Corner positions of that triangle.
  Vec2 a{double(i), double(j)}, b, c;
  if (lower) b = {i + 1.0, double(j)}, c = {i + 1.0, j + 1.0};
  else b = {i + 1.0, j + 1.0}, c = {double(i), j + 1.0};
  const Vec2 p{x, y};
  const double area = cross(b - a, c - a);
  const double wa = cross(b - p, c - p) / area, wb = cross(c - p, a - p) / area;
  SurfacePoint s;
  s.face = face;
  s.bary = {wa, wb, 1 - wa - wb};
  s.x = {x, y, 0};
  return s;
}

std::vector<SurfacePoint> segment(Vec2 from, Vec2 to, int samples) {
  std::vector<SurfacePoint> pts;
  for (int k = 0; k <= samples; ++k) {
    const double t = double(k) / samples;
    pts.push_back(locate(from.u + t * (to.u - from.u), from.v + t * (to.v - from.v)));
  }
  return pts;
}

// Two patches: the separatrix from (2, 0) to (top_x, 2) splits the rectangle.
// With top_x = 2.5 its displacement is (0.5, 2) (in the left chart), so
// d = atan(0.5 / 2) = 14.036243467926479 degrees. #P = 2.
Layout two_patch_layout(double top_x, double stored_d, double alpha) {
  Layout L;
  L.tmesh = "-";
  L.input = "-";
  L.mesh_vertices = (NX + 1) * (NY + 1);
  L.mesh_faces = 2 * NX * NY;
  L.alpha = alpha;
  auto node = [&](LayoutNodeKind k, int valence, int vertex, double x, double y) {
    LayoutNode n;
    n.kind = k;
    n.valence = valence;
    n.vertex = vertex;
    n.at = locate(x, y);
    L.nodes.push_back(n);
  };
  node(LayoutNodeKind::corner, 1, vid(0, 0), 0, 0);     // 0
  node(LayoutNodeKind::boundary, 3, -1, 2, 0);          // 1
  node(LayoutNodeKind::corner, 1, vid(4, 0), 4, 0);     // 2
  node(LayoutNodeKind::corner, 1, vid(4, 2), 4, 2);     // 3
  node(LayoutNodeKind::boundary, 3, -1, top_x, 2);      // 4
  node(LayoutNodeKind::corner, 1, vid(0, 2), 0, 2);     // 5
  auto arc = [&](int from, int to, int sep, long len) {
    LayoutArc a;
    a.from = from;
    a.to = to;
    a.separatrix = sep;
    a.length = len;
    const LayoutNode &f = L.nodes[from], &t = L.nodes[to];
    a.polyline = segment({f.at.x.x, f.at.x.y}, {t.at.x.x, t.at.x.y}, 24);
    L.arcs.push_back(a);
  };
  arc(0, 1, 0, 2);  // 0 bottom left
  arc(1, 2, 0, 2);  // 1 bottom right
  arc(2, 3, 1, 2);  // 2 right
  arc(3, 4, 2, 2);  // 3 top right
  arc(4, 5, 2, 2);  // 4 top left
  arc(5, 0, 3, 2);  // 5 left
  arc(1, 4, 4, 2);  // 6 the separatrix
  auto sep = [&](SeparatrixKind k, int from, int to, std::vector<int> arcs, double d) {
    LayoutSeparatrix s;
    s.kind = k;
    s.from = from;
    s.to = to;
    s.arcs = std::move(arcs);
    s.d = d;
    L.separatrices.push_back(s);
  };
  sep(SeparatrixKind::boundary, 0, 2, {0, 1}, 0);
  sep(SeparatrixKind::boundary, 2, 3, {2}, 0);
  sep(SeparatrixKind::boundary, 3, 5, {3, 4}, 0);
  sep(SeparatrixKind::boundary, 5, 0, {5}, 0);
  sep(SeparatrixKind::interior, 1, 4, {6}, stored_d);
  LayoutPatch left, right;
  left.width = left.height = right.width = right.height = 2;
  left.corners = {0, 1, 4, 5};
  left.sides = {std::vector<LayoutHalfArc>{{0, true}}, {{6, true}}, {{4, true}}, {{5, true}}};
  right.corners = {1, 2, 3, 4};
  right.sides = {std::vector<LayoutHalfArc>{{1, true}}, {{2, true}}, {{3, true}}, {{6, false}}};
  L.patches = {left, right};
  check_layout(L);
  return L;
}

const double kD = std::atan(0.25) * 180 / M_PI;  // 14.036243467926479

std::string write_layout_file(const std::string& name, Layout L, const std::string& input) {
  L.input = input;
  std::ostringstream o;
  write_layout(o, L);
  return write_temp(name, o.str());
}

std::string write_grid(const std::string& name, bool rotate) {
  std::ostringstream o;
  write_obj(o, grid_mesh(rotate));
  return write_temp(name, o.str());
}

const LayoutCheck* find_check(const LayoutReport& r, const std::string& name) {
  for (const LayoutCheck& c : r.checks)
    if (c.name == name) return &c;
  return nullptr;
}

TEST(MetricsLayout, DeviationDegrees) {
  EXPECT_EQ(deviation_degrees({0, 0}), 0);
  EXPECT_EQ(deviation_degrees({3, 0}), 0);
  EXPECT_EQ(deviation_degrees({0, -2}), 0);
  EXPECT_NEAR(deviation_degrees({2, 2}), 45, 1e-12);
  EXPECT_NEAR(deviation_degrees({-0.5, 2}), kD, 1e-12);
  EXPECT_NEAR(deviation_degrees({2, 0.5}), kD, 1e-12);
}

TEST(MetricsLayout, DevelopedDisplacementAcrossARotatedSeam) {
  for (bool rotate : {false, true}) {
    const SeamlessMesh m = make_seamless_mesh(grid_mesh(rotate));
    // From (1, 0.25) to (3.5, 1.75): crosses the seam at x = 2.
    const Vec2 d = developed_displacement(m, segment({1, 0.25}, {3.5, 1.75}, 40), "test");
    EXPECT_NEAR(std::abs(d.u), 2.5, 1e-12) << "rotate " << rotate;
    EXPECT_NEAR(std::abs(d.v), 1.5, 1e-12) << "rotate " << rotate;
    EXPECT_NEAR(deviation_degrees(d), std::atan(1.5 / 2.5) * 180 / M_PI, 1e-10);
    // Starting in the rotated chart: the displacement comes out in that chart, rotated.
    const Vec2 back = developed_displacement(m, segment({3.5, 1.75}, {1, 0.25}, 40), "test");
    if (rotate) {
      EXPECT_NEAR(back.u, 1.5, 1e-12);   // (x, y) -> (10 - y, x - 2): -dy = +1.5
      EXPECT_NEAR(back.v, -2.5, 1e-12);  // dx = -2.5
    } else {
      EXPECT_NEAR(back.u, -2.5, 1e-12);
      EXPECT_NEAR(back.v, -1.5, 1e-12);
    }
  }
}

TEST(MetricsLayout, DevelopedDisplacementRefusesJumps) {
  const SeamlessMesh m = make_seamless_mesh(grid_mesh(false));
  EXPECT_THROW(developed_displacement(m, {locate(0.2, 0.1), locate(3.8, 1.9)}, "sep 0"), ParseError);
}

TEST(MetricsLayout, HandBuiltLayoutKnownPandD) {
  for (bool rotate : {false, true}) {
    const std::string obj = write_grid(rotate ? "grid-rot.obj" : "grid.obj", rotate);
    const std::string lay = write_layout_file(rotate ? "two-rot.layout" : "two.layout", two_patch_layout(2.5, kD, 15), obj);
    LayoutReportOptions o;
    o.model = "grid";
    const LayoutReport r = make_layout_report(lay, o);
    EXPECT_EQ(r.model, "grid");
    EXPECT_EQ(r.patches, 2);
    EXPECT_EQ(r.faces, 16);
    EXPECT_EQ(r.cones, 0);
    EXPECT_EQ(r.corners, 4);
    EXPECT_TRUE(r.d_recomputed);
    EXPECT_NEAR(r.d_max, kD, 1e-9);
    EXPECT_NEAR(r.d_mean, kD, 1e-9);
    EXPECT_EQ(r.interior_separatrices, 1);
    EXPECT_EQ(r.alpha, 15);
    EXPECT_FALSE(r.traces.has_value());  // no T-mesh
    EXPECT_FALSE(r.msj_avg.has_value());
    for (const char* name : {"no T-junctions", "node valences", "singularities", "patches are disks",
                             "d from the input parametrization", "d_max <= alpha"}) {
      const LayoutCheck* c = find_check(r, name);
      ASSERT_NE(c, nullptr) << name;
      EXPECT_EQ(c->status, CheckStatus::pass) << name << ": " << c->detail;
    }
    EXPECT_EQ(find_check(r, "consistency")->status, CheckStatus::skipped);
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_TRUE(r.all_pass());
  }
}

TEST(MetricsLayout, StraightSeparatrixHasZeroDeviation) {
  const std::string obj = write_grid("grid0.obj", true);
  const std::string lay = write_layout_file("straight.layout", two_patch_layout(2, 0, 5), obj);
  const LayoutReport r = make_layout_report(lay, {});
  EXPECT_NEAR(r.d_max, 0, 1e-12);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.model, "metrics_layout_grid0");  // the input's base name
}

TEST(MetricsLayout, WrongStoredDeviationFails) {
  const std::string obj = write_grid("grid1.obj", false);
  const std::string lay = write_layout_file("wrong-d.layout", two_patch_layout(2.5, 10, 15), obj);
  const LayoutReport r = make_layout_report(lay, {});
  EXPECT_EQ(find_check(r, "d from the input parametrization")->status, CheckStatus::fail);
  EXPECT_NEAR(r.d_max, kD, 1e-9);  // the recomputed value is reported
  EXPECT_EQ(r.d_max_stored, 10);
  EXPECT_EQ(r.exit_code, 7);
}

TEST(MetricsLayout, DeviationAboveAlphaFails) {
  const std::string obj = write_grid("grid2.obj", false);
  const std::string lay = write_layout_file("alpha10.layout", two_patch_layout(2.5, kD, 10), obj);
  const LayoutReport r = make_layout_report(lay, {});
  EXPECT_EQ(find_check(r, "d_max <= alpha")->status, CheckStatus::fail);
  EXPECT_EQ(r.exit_code, 7);
  // The alpha of the run from quantize's --stats log replaces the layout's.
  LayoutReportOptions o;
  o.stats = {write_temp("q.stats", "tmq-quantize: stats: alpha 15\ntmq-quantize: stats: solve_ms 3.5\n")};
  const LayoutReport r2 = make_layout_report(lay, o);
  EXPECT_EQ(r2.alpha, 15);
  EXPECT_EQ(find_check(r2, "d_max <= alpha")->status, CheckStatus::pass);
  ASSERT_TRUE(r2.t_ilp_ms.has_value());
  EXPECT_EQ(*r2.t_ilp_ms, 3.5);
}

TEST(MetricsLayout, WithoutInputMeshTheStoredDIsUsed) {
  const std::string lay = write_layout_file("noinput.layout", two_patch_layout(2.5, 7, 15), "does-not-exist.obj");
  const LayoutReport r = make_layout_report(lay, {});
  EXPECT_FALSE(r.d_recomputed);
  EXPECT_EQ(r.d_max, 7);
  EXPECT_EQ(find_check(r, "singularities")->status, CheckStatus::skipped);
  EXPECT_EQ(r.exit_code, 0);
  LayoutReportOptions o;
  o.input = "also-missing.obj";
  EXPECT_THROW(make_layout_report(lay, o), IoError);
}

TEST(MetricsLayout, WrongMeshIsReported) {
  // A 4 x 2 grid with a different face count: the layout does not belong to it.
  TriMesh small = grid_mesh(false);
  small.faces.resize(14);
  small.uvs.resize(42);
  std::ostringstream o;
  write_obj(o, small);
  const std::string obj = write_temp("small.obj", o.str());
  const std::string lay = write_layout_file("wrongmesh.layout", two_patch_layout(2.5, kD, 15), obj);
  const LayoutReport r = make_layout_report(lay, {});
  ASSERT_NE(find_check(r, "input mesh matches layout"), nullptr);
  EXPECT_EQ(find_check(r, "input mesh matches layout")->status, CheckStatus::fail);
  EXPECT_EQ(r.exit_code, 7);
}

// --- quads

const char* kQuads =
    "# a unit square, a 60-degree rhombus, a non-convex (arrow) quad\n"
    "g patch_0\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"
    "g patch_1\n"
    "v 0 0 1\nv 2 0 1\nv 3 1.7320508075688772 1\nv 1 1.7320508075688772 1\nf 5/1 6/2 7/3 8/4\n"
    "v 0 0 2\nv 2 0 2\nv 0.5 0.5 2\nv 0 2 2\nf -4 -3 -2 -1\n";

TEST(MetricsQuads, KnownScaledJacobians) {
  EXPECT_NEAR(quad_min_scaled_jacobian({Vec3{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}), 1, 1e-15);
  // A square tilted in 3D is still perfect.
  const double s = std::sqrt(0.5);
  EXPECT_NEAR(quad_min_scaled_jacobian({Vec3{0, 0, 0}, {1, 0, 0}, {1, s, s}, {0, s, s}}), 1, 1e-15);
  EXPECT_NEAR(quad_min_scaled_jacobian({Vec3{0, 0, 0}, {2, 0, 0}, {3, std::sqrt(3.0), 0}, {1, std::sqrt(3.0), 0}}),
              std::sqrt(3.0) / 2, 1e-12);
  // Non-convex: the reflex corner (0.5, 0.5) has SJ = -2 / 2.5 = -0.8.
  EXPECT_NEAR(quad_min_scaled_jacobian({Vec3{0, 0, 0}, {2, 0, 0}, {0.5, 0.5, 0}, {0, 2, 0}}), -0.8, 1e-12);
  // A zero-length edge counts as 0 (inverted).
  EXPECT_EQ(quad_min_scaled_jacobian({Vec3{0, 0, 0}, {0, 0, 0}, {1, 1, 0}, {0, 1, 0}}), 0);
}

TEST(MetricsQuads, ReadAndMeasure) {
  const PolygonMesh m = read_polygon_obj(kQuads, "q.obj");
  ASSERT_EQ(m.faces.size(), 3u);
  EXPECT_EQ(m.groups, (std::vector<std::string>{"patch_0", "patch_1"}));
  EXPECT_EQ(m.face_group, (std::vector<int>{0, 1, 1}));
  EXPECT_EQ(m.faces[2], (std::vector<int>{8, 9, 10, 11}));
  const QuadQuality q = measure_quads(m);
  EXPECT_EQ(q.quads, 3);
  EXPECT_EQ(q.inverted, 1);
  EXPECT_EQ(q.worst_face, 2);
  EXPECT_NEAR(q.msj_min, -0.8, 1e-12);
  EXPECT_NEAR(q.msj_avg, (1 + std::sqrt(3.0) / 2 - 0.8) / 3, 1e-12);
  EXPECT_THROW(read_polygon_obj("v 0 0 0\nf 1 2 3\n", "bad.obj"), ParseError);
  EXPECT_THROW(read_polygon_obj("v 0 0 0\nv 1 0 0\nf 1 2\n", "bad.obj"), ParseError);
}

TEST(MetricsQuads, LayoutReportWithQuads) {
  const std::string obj = write_grid("grid3.obj", false);
  const std::string lay = write_layout_file("quads.layout", two_patch_layout(2.5, kD, 15), obj);
  LayoutReportOptions o;
  o.quads = write_temp("quads.obj", kQuads);
  const LayoutReport r = make_layout_report(lay, o);
  ASSERT_TRUE(r.msj_avg.has_value());
  EXPECT_NEAR(*r.msj_avg, (1 + std::sqrt(3.0) / 2 - 0.8) / 3, 1e-12);
  EXPECT_EQ(*r.quads, 3);
  EXPECT_EQ(r.inverted_quads, 1);
  EXPECT_EQ(find_check(r, "no inverted quad")->status, CheckStatus::fail);
  EXPECT_EQ(find_check(r, "quads cover every patch")->status, CheckStatus::pass);
  EXPECT_EQ(r.exit_code, 7);
  // A quad mesh whose own base complex has the layout's 2 patches (two
  // separate squares): everything passes.
  o.quads = write_temp("good.obj",
                       "g patch_0\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"
                       "g patch_1\nv 2 0 0\nv 3 0 0\nv 3 1 0\nv 2 1 0\nf 5 6 7 8\n");
  const LayoutReport r2 = make_layout_report(lay, o);
  EXPECT_EQ(r2.exit_code, 0);
  EXPECT_EQ(*r2.msj_avg, 1);
  EXPECT_EQ(r2.quad_base_complex_patches, 2);
  // The same square twice (the same edges in the same direction) is not a
  // manifold: the independent count fails, naming the edge.
  o.quads = write_temp("twice.obj", "g patch_0\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\ng patch_1\nf 1 2 3 4\n");
  const LayoutReport r3 = make_layout_report(lay, o);
  EXPECT_EQ(find_check(r3, "quad mesh base complex = #P")->status, CheckStatus::fail);
  EXPECT_NE(find_check(r3, "quad mesh base complex = #P")->detail.find("edge 1-2"), std::string::npos);
  EXPECT_EQ(r3.exit_code, 7);
  // One quad for two patches: the base complex has 1.
  o.quads = write_temp("one.obj", "g patch_0\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  const LayoutReport r4 = make_layout_report(lay, o);
  EXPECT_EQ(find_check(r4, "quad mesh base complex = #P")->status, CheckStatus::fail);
}

// --- #variables

TEST(MetricsLayout, VariablesMatchTheQuantizer) {
  std::vector<TMesh> ts = {test::single_patch(), test::strip_2x1(), test::cube_like()};
  for (const char* fam : {"cube", "icosa", "box"}) {
    GenerateOptions g;
    g.family = parse_family(fam);
    g.widths = WidthMode::random;
    const SeamlessMesh m = make_seamless_mesh(generate(g).mesh);
    for (double a : {5.0, 15.0, 35.0}) {
      trace::TraceOptions to;
      to.alpha = a;
      ts.push_back(trace::build_tmesh(m, to));
    }
  }
  for (size_t i = 0; i < ts.size(); ++i) {
    const IlpModel ilp = build_ilp(ts[i], {}, "t");
    EXPECT_EQ(count_arc_classes(ts[i]), static_cast<int>(ilp.vars.size())) << "T-mesh " << i;
  }
}

// --- stats logs

TEST(MetricsRunStats, ParsesTheToolsStatsLines) {
  RunStats s;
  parse_run_stats(
      "tmq-trace: cones 8, corners 0, traces 24 (24 motorcycles, 0 boundary, 0 feature), nodes 32\n"
      "tmq-trace: time trace 1.5 ms, build 2.25 ms\n"
      "tmq-quantize: stats: variables 12\n"
      "tmq-quantize: stats: solve_ms 7.125\n"
      "tmq-quantize: stats: status optimal\n"
      "something else\n",
      s);
  ASSERT_TRUE(s.t_mcg_ms().has_value());
  EXPECT_EQ(*s.t_mcg_ms(), 3.75);
  EXPECT_EQ(*s.t_ilp_ms(), 7.125);
  EXPECT_EQ(*s.number("quantize.variables"), 12);
  EXPECT_EQ(s.values.at("quantize.status"), "optimal");
  EXPECT_FALSE(s.number("quantize.status").has_value());
  RunStats empty;
  parse_run_stats("", empty);
  EXPECT_FALSE(empty.t_mcg_ms().has_value());
  EXPECT_FALSE(empty.t_ilp_ms().has_value());
}

// --- JSON and table

TEST(MetricsTable, ReportJsonRoundTripsIntoATable) {
  const std::string obj = write_grid("grid4.obj", true);
  const std::string lay = write_layout_file("table.layout", two_patch_layout(2.5, kD, 15), obj);
  LayoutReportOptions o;
  o.model = "GRID";
  o.stats = {write_temp("t.stats", "tmq-trace: time trace 10 ms, build 2 ms\ntmq-quantize: stats: solve_ms 30\n")};
  const LayoutReport r = make_layout_report(lay, o);
  std::ostringstream js;
  write_layout_report_json(js, r);
  const JsonValue j = parse_json(js.str(), "r.json");
  EXPECT_EQ(j.find("patches")->number, 2);
  EXPECT_EQ(j.find("d_max")->number, r.d_max);  // shortest round trip: exact
  EXPECT_TRUE(j.find("msj_avg")->is_null());
  EXPECT_EQ(j.find("t_mcg_ms")->number, 12);
  const TableRow row = table_row_from_json(j, "r.json");
  EXPECT_EQ(row.model, "GRID");
  EXPECT_EQ(row.patches, 2);
  EXPECT_EQ(row.checks_failed, 0);
  EXPECT_GT(row.checks_passed, 5);
  std::ostringstream csv;
  write_table(csv, {row, row}, TableFormat::csv);
  std::istringstream lines(csv.str());
  std::string head, line1;
  std::getline(lines, head);
  std::getline(lines, line1);
  EXPECT_EQ(head, "model,faces,cones,alpha,traces,arcs,variables,patches,d_mean,d_max,msj_avg,t_mcg_ms,t_ilp_ms,quads,"
                  "checks_failed,source");
  EXPECT_EQ(line1, "GRID,16,0,15,,,,2," + format_double(r.d_mean) + "," + format_double(r.d_max) + ",,12,30,,0,r.json");
  std::ostringstream text, md;
  write_table(text, {row}, TableFormat::text);
  EXPECT_NE(text.str().find("14.0\xC2\xB0"), std::string::npos) << text.str();
  EXPECT_NE(text.str().find("12 ms"), std::string::npos);
  write_table(md, {row}, TableFormat::markdown);
  EXPECT_EQ(md.str().rfind("| Model", 0), 0u);
  std::ostringstream tj;
  write_table(tj, {row}, TableFormat::json);
  const JsonValue back = parse_json(tj.str(), "t.json");
  ASSERT_EQ(back.array.size(), 1u);
  EXPECT_EQ(back.array[0].find("patches")->number, 2);
}

TEST(MetricsTable, JsonErrorsNameTheLine) {
  try {
    parse_json("{\n  \"a\": 1,\n  \"b\": tru\n}", "bad.json");
    FAIL() << "no exception";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 3);
  }
  EXPECT_THROW(table_row_from_json(parse_json("{\"model\": \"x\"}", "x.json"), "x.json"), ParseError);
  EXPECT_THROW(parse_table_format("html"), UsageError);
  const JsonValue v = parse_json("{\"s\": \"a\\\"b\\u00b0\", \"n\": -1.5e2, \"l\": [true, false, null]}", "ok.json");
  EXPECT_EQ(v.find("s")->string, "a\"b\xC2\xB0");
  EXPECT_EQ(v.find("n")->number, -150);
  EXPECT_EQ(v.find("l")->array.size(), 3u);
}

}  // namespace
}  // namespace tmq
