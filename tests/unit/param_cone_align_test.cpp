// Cone alignment (cone_align.h) and its exact rows in the seamless solver.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "formats/connectivity.h"
#include "formats/errors.h"
#include "tests/unit/param_meshes.h"
#include "tools/param/comb.h"
#include "tools/param/cone_align.h"
#include "tools/param/cones.h"
#include "tools/param/cross_field.h"
#include "tools/param/cut_graph.h"
#include "tools/param/features.h"
#include "tools/param/flips.h"
#include "tools/param/frames.h"
#include "tools/param/iso_lines.h"
#include "tools/param/seamless_solve.h"

namespace tmq {
namespace {

// A cube whose vertices are moved by a fixed pseudo-random amount (so that
// its eight cones are no longer exactly on shared iso-lines), solved as
// tmq-param's solve_component does.
struct Solved {
  TriMesh mesh;
  Connectivity conn;
  FaceFrames frames;
  std::vector<double> angle;
  ConeSet cones;
  CutGraph cut;
  Wedges wedges;
  CombedField combed;
  IsoLines iso;
  std::unique_ptr<SeamlessSolver> solver;
  StiffeningResult best;
  double h = 3;

  explicit Solved(int n) {
    mesh = test::subdivided_cube(n);
    unsigned s = 12345;
    auto rnd = [&] {
      s = s * 1103515245u + 12345u;
      return ((s >> 8) & 0xffff) / 65535.0 - 0.5;
    };
    for (Vec3& p : mesh.positions) {
      const double j = 0.5 / n;
      p = p + Vec3{j * rnd(), j * rnd(), j * rnd()};
    }
    conn = build_connectivity(mesh);
    frames = compute_face_frames(mesh);
    const std::vector<char> feature(conn.num_edges(), 0);
    const FieldConstraints constraints = alignment_constraints(mesh, conn, frames, feature);
    angle = compute_cross_field(mesh, conn, frames, constraints).angle;
    cones = compute_cones(mesh, conn, frames, angle);
    const IsoRelaxation relaxed = relax_iso_edges(mesh, conn, frames, angle, constraints, feature);
    cut = compute_cut_graph(mesh, conn, cones.is_cone);
    wedges = compute_wedges(mesh, conn, cut);
    combed = comb_field(mesh, conn, frames, angle, cut);
    iso = assign_iso_lines(conn, frames, angle, combed.angle, constraints, relaxed);
    solve({});
  }
  void solve(const std::vector<AlignmentRow>& rows) {
    solver = std::make_unique<SeamlessSolver>(mesh, conn, frames, combed, cut, wedges,
                                              cones.is_cone, iso, rows);
    best = solve_with_stiffening(*solver, mesh, conn, frames, wedges, h);
  }
  std::vector<ConeAlignment> find(double deg, double along = 8) const {
    ConeAlignOptions o;
    o.max_angle_deg = deg;
    o.max_along = along;
    return find_cone_alignments(mesh, conn, combed, wedges, best.uv, cones.is_cone, o);
  }
};

TEST(ConeAlign, OffFindsNothing) {
  Solved s(6);
  EXPECT_TRUE(s.find(0).empty());
}

TEST(ConeAlign, RowsPutThePairsOnSharedIsoLinesExactly) {
  Solved s(6);
  ASSERT_EQ(s.cones.num_cones, 8);
  const std::vector<ConeAlignment> pairs = s.find(20);
  ASSERT_FALSE(pairs.empty());
  double before = 0;
  for (const ConeAlignment& p : pairs) {
    // The offset find reports is the one carried along the row's path.
    const Vec2 d = carried_offset(s.conn, s.combed, s.wedges, s.best.uv, p.row);
    EXPECT_NEAR(d[p.row.axis], p.across, 1e-9);
    EXPECT_NEAR(d[1 - p.row.axis], p.along, 1e-9);
    EXPECT_LE(std::fabs(p.across), std::tan(20 * M_PI / 180) * std::fabs(p.along) + 1e-12);
    before = std::max(before, std::fabs(p.across));
  }
  EXPECT_GT(before, 1e-4);  // the jitter moved them off
  // Greedy order: smallest |across| first; one pair of cones at most once.
  for (size_t i = 1; i < pairs.size(); ++i)
    EXPECT_LE(std::fabs(pairs[i - 1].across), std::fabs(pairs[i].across));
  std::vector<AlignmentRow> rows;
  for (const ConeAlignment& p : pairs) rows.push_back(p.row);
  s.solve(rows);
  EXPECT_EQ(s.solver->stats().num_alignment_rows, static_cast<int>(rows.size()));
  EXPECT_TRUE(s.best.flipped.empty());
  for (const ConeAlignment& p : pairs) {
    const Vec2 d = carried_offset(s.conn, s.combed, s.wedges, s.best.uv, p.row);
    EXPECT_LE(std::fabs(d[p.row.axis]), 1e-9) << "cones " << p.cone_a << " " << p.cone_b;
    EXPECT_GT(std::fabs(d[1 - p.row.axis]), 0.1);  // they do not collapse
  }
  // On the dyadic grid the rows hold exactly.
  ASSERT_GE(s.solver->dyadic_shift(), 0);
  const std::vector<Vec2> grid = s.solver->uv_of(s.solver->round_to_grid(s.best.y, std::ldexp(1.0, -20)));
  for (const ConeAlignment& p : pairs)
    EXPECT_EQ(carried_offset(s.conn, s.combed, s.wedges, grid, p.row)[p.row.axis], 0.0);
}

TEST(ConeAlign, SameInputSamePairs) {
  Solved a(5), b(5);
  const auto pa = a.find(25), pb = b.find(25);
  ASSERT_EQ(pa.size(), pb.size());
  for (size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa[i].cone_a, pb[i].cone_a);
    EXPECT_EQ(pa[i].cone_b, pb[i].cone_b);
    EXPECT_EQ(pa[i].row.crossings, pb[i].row.crossings);
  }
}

TEST(ConeAlign, MalformedRowIsRefused) {
  Solved s(4);
  AlignmentRow bad;
  bad.corner_a = 0;
  bad.corner_b = 3 * 5;  // another face, but no path given
  EXPECT_THROW(SeamlessSolver(s.mesh, s.conn, s.frames, s.combed, s.cut, s.wedges, s.cones.is_cone,
                              s.iso, {bad}),
               AlgorithmError);
}

}  // namespace
}  // namespace tmq
