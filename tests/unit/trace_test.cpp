// Unit tests of tmq-trace's motorcycle graph on exact synthetic inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "formats/errors.h"
#include "formats/obj_io.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/gen/generate.h"
#include "tools/gen/quad_param.h"
#include "tools/gen/quad_strips.h"
#include "tools/trace/motorcycle_graph.h"
#include "tools/trace/symbolic.h"

namespace tmq {
namespace {

SeamlessMesh make_input(Family f, int n, WidthMode w = WidthMode::unit, std::uint64_t seed = 1) {
  GenerateOptions o;
  o.family = f;
  o.params.n = n;
  o.widths = w;
  o.seed = seed;
  TriMesh m = generate(o).mesh;
  m.source = "test";
  return make_seamless_mesh(std::move(m));
}

TMesh trace(const SeamlessMesh& m, double alpha, trace::TraceStats* st = nullptr) {
  trace::TraceOptions o;
  o.alpha = alpha;
  return trace::build_tmesh(m, o, st);
}

std::string to_text(const TMesh& t) {
  std::ostringstream os;
  write_tmesh(os, t);
  return os.str();
}

int count_nodes(const TMesh& t, NodeKind k) {
  int c = 0;
  for (const TNode& n : t.nodes) c += n.kind == k;
  return c;
}

TEST(TraceSymbolic, CompareUsesValueThenLargestInfinitesimal) {
  using trace::Sym;
  EXPECT_LT(trace::compare(Sym{1}, Sym{2}), 0);
  EXPECT_EQ(trace::compare(Sym{1}, Sym{1}), 0);
  // 1 - eps_3 < 1 < 1 + eps_7
  EXPECT_LT(trace::compare(Sym{1, 3, -1}, Sym{1}), 0);
  EXPECT_GT(trace::compare(Sym{1, 7, +1}, Sym{1}), 0);
  // eps_2 dominates eps_5: 1 + eps_5 < 1 + eps_2, and 1 - eps_2 < 1 - eps_5
  EXPECT_LT(trace::compare(Sym{1, 5, +1}, Sym{1, 2, +1}), 0);
  EXPECT_LT(trace::compare(Sym{1, 2, -1}, Sym{1, 5, -1}), 0);
}

TEST(TraceAlpha, WithinAlphaIsExactAtTies) {
  EXPECT_EQ(tan_degrees(45), 1.0);
  EXPECT_TRUE(within_alpha(1, 1, tan_degrees(45)));       // 45 deg exactly: within
  EXPECT_FALSE(within_alpha(1, 1, tan_degrees(44.999)));
  const double t = tan_degrees(15);
  EXPECT_TRUE(within_alpha(t * 8, 8, t));                   // t*8 exact (power of two)
  EXPECT_FALSE(within_alpha(std::nextafter(t * 8, 1e9), 8, t));
}

// Subdivided cube, integer-grid map: every trace runs along a cube edge into the
// next cone and ends there. 8 cones x 3 = 24 traces; the layout is the six faces
// plus twelve zero-width strips between the head-on traces of each edge.
TEST(TraceCube, TwentyFourTracesSixFaces) {
  for (int n : {1, 3}) {
    SeamlessMesh m = make_input(Family::cube, n);
    for (double alpha : {5.0, 15.0, 35.0}) {
      trace::TraceStats st;
      TMesh t = trace(m, alpha, &st);
      EXPECT_EQ(count_nodes(t, NodeKind::cone), 8);
      ASSERT_EQ(t.traces.size(), 24u);
      for (const TTrace& tr : t.traces) EXPECT_EQ(tr.stop, StopReason::singularity);
      EXPECT_EQ(t.nodes.size(), 32u);
      EXPECT_EQ(t.arcs.size(), 48u);
      ASSERT_EQ(t.patches.size(), 18u);
      int faces = 0, strips = 0;
      for (const TPatch& p : t.patches) {
        if (p.width > 0 && p.height > 0) {
          ++faces;
          EXPECT_EQ(p.width, n);
          EXPECT_EQ(p.height, n);
        } else {
          ++strips;
          EXPECT_EQ(std::max(p.width, p.height), n);
        }
      }
      EXPECT_EQ(faces, 6);
      EXPECT_EQ(strips, 12);
      EXPECT_EQ(st.capped, 0);
    }
  }
}

// A disk (boundary corners): 6 boundary corners, the reflex ones emit motorcycles.
TEST(TraceDisk, BoundaryCornersAndSides) {
  SeamlessMesh m = make_input(Family::disk, 1);
  TMesh t = trace(m, 15);
  int corners = count_nodes(t, NodeKind::corner);
  EXPECT_GT(corners, 0);
  int boundary = 0, motorcycles = 0;
  for (const TTrace& tr : t.traces) {
    if (tr.kind == TraceKind::boundary) {
      ++boundary;
      EXPECT_EQ(tr.stop, StopReason::extent);
      EXPECT_EQ(t.nodes[tr.origin].kind, NodeKind::corner);
      EXPECT_EQ(t.nodes[tr.end].kind, NodeKind::corner);
    } else {
      ++motorcycles;
      EXPECT_TRUE(tr.stop == StopReason::boundary || tr.stop == StopReason::singularity ||
                  tr.stop == StopReason::criterion);
    }
  }
  EXPECT_EQ(boundary, corners);  // one side per corner
  // sum over corners of (valence - 1) motorcycles
  int expected = 0;
  for (const TNode& n : t.nodes)
    if (n.kind == NodeKind::corner) expected += n.valence - 1;
  EXPECT_EQ(motorcycles, expected);
  for (const TPatch& p : t.patches) EXPECT_GT(p.width + p.height, 0);
}

// The open box: its rim is a boundary loop without corners (straight, angle pi at
// every vertex): a closed boundary trace from its first T-junction back to it.
TEST(TraceBox, RimIsAClosedBoundaryLoop) {
  SeamlessMesh m = make_input(Family::box, 2);
  TMesh t = trace(m, 15);
  EXPECT_EQ(count_nodes(t, NodeKind::cone), 4);
  int loops = 0;
  for (const TTrace& tr : t.traces)
    if (tr.kind == TraceKind::boundary) {
      ++loops;
      EXPECT_EQ(tr.origin, tr.end);
      EXPECT_EQ(t.nodes[tr.origin].kind, NodeKind::tjunction);
      EXPECT_EQ(tr.length, 4 * 2);  // the rim of a 2x2x2 box
    }
  EXPECT_EQ(loops, 1);
  int real = 0;
  for (const TPatch& p : t.patches) real += p.width > 0 && p.height > 0;
  EXPECT_EQ(real, 5);  // bottom + four sides
}

// With random strip widths cones no longer line up: smaller alpha gives longer
// traces and more arcs, the number of traces stays the same (paper, Fig. 4).
TEST(TraceAlpha, SmallerAlphaMoreArcsSameTraces) {
  SeamlessMesh m = make_input(Family::sphere, 2, WidthMode::random, 7);
  TMesh t5 = trace(m, 5), t15 = trace(m, 15), t35 = trace(m, 35);
  EXPECT_EQ(t5.traces.size(), t15.traces.size());
  EXPECT_EQ(t15.traces.size(), t35.traces.size());
  EXPECT_GE(t5.arcs.size(), t15.arcs.size());
  EXPECT_GE(t15.arcs.size(), t35.arcs.size());
  EXPECT_GT(t5.arcs.size(), t35.arcs.size());
}

// Every patch of every family is a rectangle with equal opposite sides and the
// T-mesh passes its own reader; output is byte-identical and round-trips.
TEST(TraceFamilies, ValidDeterministicRoundTrip) {
  for (Family f : {Family::cube, Family::icosa, Family::genus2, Family::box, Family::disk, Family::sphere}) {
    for (WidthMode w : {WidthMode::unit, WidthMode::random}) {
      SeamlessMesh m = make_input(f, 1, w, 3);
      for (double alpha : {5.0, 35.0}) {
        TMesh a = trace(m, alpha), b = trace(m, alpha);
        std::string ta = to_text(a);
        ASSERT_EQ(ta, to_text(b));
        TMesh r = read_tmesh(ta, "roundtrip.tmesh");
        EXPECT_EQ(ta, to_text(r));
        for (const TPatch& p : r.patches) {
          double w0 = 0, w2 = 0;
          for (auto& h : p.sides[0]) w0 += r.arcs[h.arc].length;
          for (auto& h : p.sides[2]) w2 += r.arcs[h.arc].length;
          EXPECT_EQ(w0, w2);
        }
      }
    }
  }
}

// Checks a T-mesh the way later stages rely on it: its own reader re-checks
// every invariant (patches are disks with four corners...), opposite sides
// have equal length, and every cone of valence k starts exactly k traces.
void expect_valid_tmesh(const TMesh& t, const SeamlessMesh& m) {
  const std::string text = to_text(t);
  const TMesh r = read_tmesh(text, "check.tmesh");
  EXPECT_EQ(text, to_text(r));
  for (const TPatch& p : r.patches)
    for (int k = 0; k < 2; ++k) {
      double a = 0, b = 0;
      for (auto& h : p.sides[k]) a += r.arcs[h.arc].length;
      for (auto& h : p.sides[k + 2]) b += r.arcs[h.arc].length;
      EXPECT_EQ(a, b);
    }
  std::map<int, int> starts;
  for (const TTrace& tr : r.traces)
    if (tr.kind == TraceKind::motorcycle) ++starts[tr.origin];
  int cones = 0;
  for (int i = 0; i < static_cast<int>(r.nodes.size()); ++i) {
    const TNode& n = r.nodes[i];
    if (n.kind != NodeKind::cone) continue;
    ++cones;
    EXPECT_EQ(m.vertex_kind[n.vertex], VertexKind::cone);
    EXPECT_EQ(starts[i], n.valence) << "cone node " << i << " (vertex " << n.vertex << ")";
  }
  int mesh_cones = 0;
  for (int v = 0; v < m.num_vertices(); ++v) mesh_cones += m.vertex_kind[v] == VertexKind::cone;
  EXPECT_EQ(cones, mesh_cones);
}

// Strips of width 0 (zero-area UV triangles): traces cross them at zero
// length and cones next to them start their traces across them.
TEST(TraceZeroArea, ZeroWidthStrips) {
  for (Family f : {Family::cube, Family::icosa, Family::genus2, Family::sphere, Family::pillow}) {
    for (WidthMode w : {WidthMode::unit, WidthMode::random}) {
      GenerateOptions o;
      o.family = f;
      o.params = size_params(f, Size::small);
      o.widths = w;
      o.seed = 5;
      o.zero_strips = 3;
      SCOPED_TRACE(describe_options(o));
      TriMesh mesh = generate(o).mesh;
      mesh.source = "test";
      const SeamlessMesh m = make_seamless_mesh(std::move(mesh));
      ASSERT_GT(m.report.num_degenerate_faces, 0);
      for (double alpha : {5.0, 45.0}) {
        const TMesh a = trace(m, alpha);
        ASSERT_EQ(to_text(a), to_text(trace(m, alpha)));
        expect_valid_tmesh(a, m);
      }
    }
  }
}

// The cube with one cell per face and one of its 3 strips at width 0: the
// cube corners on the two sides of the strip sit at one UV point (two cones
// joined by zero-length edges): refused with a message, not traced wrongly.
TEST(TraceZeroArea, TwoConesAtOneUvPointAreRefused) {
  const QuadMesh q = build_family(Family::cube, {1, 1});
  const QuadTopology topo = build_quad_topology(q);
  const QuadStrips strips = find_quad_strips(q, topo);
  std::vector<double> len(topo.num_edges(), 1.0);
  for (int e = 0; e < topo.num_edges(); ++e)
    if (strips.strip_of_edge[e] == 0) len[e] = 0;
  TriMesh mesh = triangulate_quads(q, layout_quad_charts(q, topo, len));
  mesh.source = "cube-collapsed";
  const SeamlessMesh m = make_seamless_mesh(std::move(mesh));
  EXPECT_GT(m.report.num_degenerate_faces, 0);
  try {
    trace(m, 15);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::parametrization);
    EXPECT_NE(std::string(e.what()).find("sit at the same UV point"), std::string::npos) << e.what();
  }
}

// Low- and high-valence cones: valence 1, 2 (fold), 2 and 6 (pillow), 6 and 3,
// 5 (sphere): a valence-k cone starts k traces, the patches are rectangles.
TEST(TraceCones, LowAndHighValence) {
  for (Family f : {Family::fold, Family::pillow, Family::sphere}) {
    for (int n : {1, 2, 3}) {
      GenerateOptions o;
      o.family = f;
      o.params = {n, 1};
      SCOPED_TRACE(describe_options(o));
      TriMesh mesh = generate(o).mesh;
      mesh.source = "test";
      const SeamlessMesh m = make_seamless_mesh(std::move(mesh));
      for (double alpha : {5.0, 25.0, 45.0}) expect_valid_tmesh(trace(m, alpha), m);
    }
  }
}

// A boundary corner of valence 4 (the tip of the slit, 360 degrees) starts 3
// traces, the corners of valence 1 none; the T-mesh is valid at every alpha.
TEST(TraceCones, BoundaryCornerOfValenceFour) {
  for (WidthMode w : {WidthMode::unit, WidthMode::random}) {
    const SeamlessMesh m = make_input(Family::slit, 3, w, 2);
    for (double alpha : {5.0, 45.0}) {
      const TMesh t = trace(m, alpha);
      expect_valid_tmesh(t, m);
      std::map<int, int> starts;
      for (const TTrace& tr : t.traces)
        if (tr.kind == TraceKind::motorcycle) ++starts[tr.origin];
      int corners = 0;
      for (int i = 0; i < static_cast<int>(t.nodes.size()); ++i)
        if (t.nodes[i].kind == NodeKind::corner) {
          ++corners;
          EXPECT_EQ(starts[i], t.nodes[i].valence - 1) << "corner node " << i;
        }
      EXPECT_EQ(corners, 7);
    }
  }
}

TEST(TraceInput, ClosedSurfaceWithoutConesIsRefused) {
  SeamlessMesh m = make_input(Family::torus, 4);
  try {
    trace(m, 15);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ExitCode::parametrization);
    EXPECT_NE(std::string(e.what()).find("no cones"), std::string::npos);
  }
}

TEST(TraceInput, AlphaOutOfRangeIsAUsageError) {
  SeamlessMesh m = make_input(Family::cube, 1);
  for (double a : {0.0, -5.0, 46.0}) {
    try {
      trace(m, a);
      FAIL() << "alpha " << a;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::usage);
    }
  }
}

// The reader names the broken invariant of a hand edit.
TEST(TMeshReader, RejectsBrokenHandEdits) {
  SeamlessMesh m = make_input(Family::cube, 2);
  std::string text = to_text(trace(m, 15));
  auto expect_fail = [&](const std::string& edited, const std::string& needle, long line = -1) {
    try {
      read_tmesh(edited, "edited.tmesh");
      FAIL() << "accepted an edit that should fail with: " << needle;
    } catch (const ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_EQ(e.file(), "edited.tmesh");
      if (line >= 0) {
        EXPECT_EQ(e.line(), line) << e.what();
      }
    }
  };
  // change the length of arc 0 (field 5 of its record)
  {
    std::istringstream in(text);
    std::ostringstream out;
    std::string line;
    bool in_arcs = false, done = false;
    long line_no = 0, edited_line = 0;
    while (std::getline(in, line)) {
      ++line_no;
      if (line.rfind("arcs ", 0) == 0) in_arcs = true;
      else if (in_arcs && !done && line.rfind("0 ", 0) == 0) {
        edited_line = line_no;
        std::istringstream ls(line);
        std::vector<std::string> tok;
        for (std::string s; ls >> s;) tok.push_back(s);
        tok[4] = "1.5";
        line.clear();
        for (size_t i = 0; i < tok.size(); ++i) line += (i ? " " : "") + tok[i];
        done = true;
      }
      out << line << "\n";
    }
    // the trace owning arc 0 no longer sums up; the arc's own record is fine,
    // so the error names the trace's line (a line in the traces section)
    expect_fail(out.str(), "length");
    EXPECT_GT(edited_line, 0);
  }
  expect_fail("tmesh 2\n", "version");
  expect_fail(text.substr(0, text.size() / 2), "");
  {
    std::string t2 = text;
    t2.replace(t2.find("alpha 15"), 8, "alpha 50");
    expect_fail(t2, "alpha");
  }
}

}  // namespace
}  // namespace tmq

namespace tmq {
namespace {

// Adds the cube-face chain through the given 3D points as feature edges.
void add_feature_chain(TriMesh& m, const std::vector<Vec3>& pts) {
  auto find = [&](Vec3 p) {
    for (int i = 0; i < m.num_vertices(); ++i)
      if (norm(m.positions[i] - p) < 1e-12) return i;
    ADD_FAILURE() << "no vertex at " << p.x << " " << p.y << " " << p.z;
    return 0;
  };
  for (size_t i = 0; i + 1 < pts.size(); ++i) m.feature_edges.push_back({find(pts[i]), find(pts[i + 1])});
}

TMesh trace_with_features(WidthMode w, const std::vector<std::vector<Vec3>>& chains, double alpha) {
  GenerateOptions o;
  o.family = Family::cube;
  o.params.n = 4;
  o.widths = w;
  TriMesh m = generate(o).mesh;
  for (const auto& c : chains) add_feature_chain(m, c);
  SeamlessMesh s = make_seamless_mesh(std::move(m));
  return trace(s, alpha);
}

// The cube with its 12 edges as features: the feature curves replace the
// head-on motorcycles, and the T-mesh is exactly the six faces.
TEST(TraceFeatures, FeatureCubeIsSixFaces) {
  SeamlessMesh m = make_input(Family::feature, 2);
  for (double alpha : {5.0, 35.0}) {
    TMesh t = trace(m, alpha);
    int feature = 0;
    for (const TTrace& tr : t.traces) {
      EXPECT_EQ(tr.kind, TraceKind::feature);
      feature += tr.kind == TraceKind::feature;
    }
    EXPECT_EQ(feature, 12);
    EXPECT_EQ(t.patches.size(), 6u);
    for (const TPatch& p : t.patches) {
      EXPECT_EQ(p.width, 2);
      EXPECT_EQ(p.height, 2);
    }
  }
}

// A closed feature curve with no node on it (tmq-gen belt: round the cube's
// middle) gets one at its smallest vertex: a feature node where the curve
// passes straight, with the two motorcycles across it. The curve is one
// feature trace from that node round to itself, of the loop's length (8 cells
// round 4 sides of 2); the T-mesh has two more motorcycles than the plain
// cube's and passes every invariant.
TEST(TraceFeatures, ClosedLoopGetsANode) {
  SeamlessMesh m = make_input(Family::belt, 2);
  SeamlessMesh plain = make_input(Family::cube, 2);
  for (double alpha : {5.0, 45.0}) {
    TMesh t = trace(m, alpha);
    const TMesh c = trace(plain, alpha);
    check_tmesh(t);
    int loops = 0, motorcycles = 0;
    for (const TTrace& tr : t.traces) {
      motorcycles += tr.kind == TraceKind::motorcycle;
      if (tr.kind != TraceKind::feature) continue;
      ++loops;
      EXPECT_EQ(tr.origin, tr.end);
      const TNode& n = t.nodes[tr.origin];
      EXPECT_GE(n.vertex, 0);
      EXPECT_NE(n.kind, NodeKind::cone);
      EXPECT_EQ(m.vertex_kind[n.vertex], VertexKind::regular);
      EXPECT_DOUBLE_EQ(tr.length, 8.0);
    }
    EXPECT_EQ(loops, 1);
    EXPECT_EQ(motorcycles, static_cast<int>(c.traces.size()) + 2) << "alpha " << alpha;
    std::string text = to_text(t);
    EXPECT_EQ(text, to_text(read_tmesh(text, "belt.tmesh")));
  }
}

// A feature segment on a face, ending at two regular vertices: each end is a
// node with motorcycles in its three other directions, other motorcycles cross
// the feature under the alpha rule (crossing records name the feature trace).
TEST(TraceFeatures, DanglingSegmentAndCross) {
  const std::vector<Vec3> seg = {{-0.5, 0, 1}, {0, 0, 1}, {0.5, 0, 1}};
  const std::vector<Vec3> cross_seg = {{0, -0.5, 1}, {0, 0, 1}, {0, 0.5, 1}};
  for (WidthMode w : {WidthMode::unit, WidthMode::random}) {
    TMesh a = trace_with_features(w, {seg}, 15);
    int features = 0, motorcycles = 0;
    for (const TTrace& tr : a.traces) {
      features += tr.kind == TraceKind::feature;
      motorcycles += tr.kind == TraceKind::motorcycle;
    }
    EXPECT_EQ(features, 1);
    EXPECT_EQ(motorcycles, 24 + 2 * 3);
    // the two ends are regular nodes at mesh vertices
    int vertex_nodes = 0;
    for (const TNode& n : a.nodes) vertex_nodes += n.vertex >= 0 && n.kind != NodeKind::cone;
    EXPECT_EQ(vertex_nodes, 2);
    // round trip through the reader
    std::string text = to_text(a);
    EXPECT_EQ(text, to_text(read_tmesh(text, "f.tmesh")));
    // a cross of two feature curves: a degree-4 node in the middle
    TMesh x = trace_with_features(w, {seg, cross_seg}, 15);
    features = 0;
    for (const TTrace& tr : x.traces) features += tr.kind == TraceKind::feature;
    EXPECT_EQ(features, 4);
    // traces get longer for smaller alpha
    TMesh x5 = trace_with_features(w, {seg, cross_seg}, 5), x35 = trace_with_features(w, {seg, cross_seg}, 35);
    EXPECT_EQ(x5.traces.size(), x35.traces.size());
    EXPECT_GT(x5.arcs.size(), x35.arcs.size());
  }
}

}  // namespace
}  // namespace tmq
