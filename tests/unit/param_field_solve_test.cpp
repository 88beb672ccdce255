// The one seamless-solve path (field_solve.h) that tmq-param (per component,
// tools/param/param_component.h) and tmq-repair (solve_on_field) share, and
// the driver's per-component pieces: exact_output_grid, solve_field's steps
// and their names, output_on_grid's rounding and residuals, solve_on_field =
// solve_field + output_on_grid, split_components, StageClock.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "formats/connectivity.h"
#include "tests/unit/param_meshes.h"
#include "tools/param/cross_field.h"
#include "tools/param/features.h"
#include "tools/param/field_solve.h"
#include "tools/param/frames.h"
#include "tools/param/param_component.h"

namespace tmq {
namespace {

// A mesh with its field (the smoothest one, aligned to the boundary).
struct Field {
  TriMesh mesh;
  Connectivity conn;
  FaceFrames frames;
  std::vector<char> feature;
  FieldConstraints constraints;
  std::vector<double> angle;
  explicit Field(TriMesh m) : mesh(std::move(m)) {
    mesh.source = "test";
    conn = build_connectivity(mesh);
    frames = compute_face_frames(mesh);
    feature.assign(conn.num_edges(), 0);
    constraints = alignment_constraints(mesh, conn, frames, feature);
    angle = compute_cross_field(mesh, conn, frames, constraints).angle;
  }
};

TEST(FieldSolve, ExactOutputGridIsTheNextPowerOfTwoTimesTwoToTheMinus29) {
  EXPECT_EQ(exact_output_grid(0), 0.0);
  EXPECT_EQ(exact_output_grid(-1), 0.0);
  EXPECT_EQ(exact_output_grid(1), std::ldexp(1.0, -29));       // a power of two: itself
  EXPECT_EQ(exact_output_grid(0.5), std::ldexp(1.0, -30));
  EXPECT_EQ(exact_output_grid(0.75), std::ldexp(1.0, -29));    // else the next one up
  EXPECT_EQ(exact_output_grid(48.47), std::ldexp(1.0, -23));   // block.off's grid, 1.19e-7
  for (double e : {1e-3, 0.3, 7.0, 33.3, 1000.0}) {
    const double g = exact_output_grid(e);
    EXPECT_GE(std::ldexp(g, 29), e) << e;
    EXPECT_LT(std::ldexp(g, 28), e) << e;
  }
}

TEST(FieldSolve, SolveFieldRunsTheStepsInOrderAndReportsEach) {
  const Field f(test::square_disk(6));
  std::vector<std::string> steps;
  FieldSolveOptions o;
  o.step_done = [&](const char* s) { steps.push_back(s); };
  const auto s = solve_field(f.mesh, f.conn, f.frames, f.angle, f.constraints, f.feature, 4, o);
  EXPECT_EQ(steps, (std::vector<std::string>{"cones", "iso-lines", "cut graph", "comb", "constraints",
                                             "poisson"}));
  ASSERT_TRUE(s->solver);
  EXPECT_EQ(static_cast<int>(s->wedges.corner_wedge.size()), 3 * f.mesh.num_faces());
  EXPECT_EQ(static_cast<int>(s->best.uv.size()), s->wedges.count());
  EXPECT_EQ(s->cones.num_boundary_corners, 4);  // the square's corners
  EXPECT_TRUE(s->best.flipped.empty());
  EXPECT_GT(solution_extent(*s), 0);
}

TEST(FieldSolve, OutputOnGridRoundsExactlyOrLeavesTheSolveAsItIs) {
  const Field f(test::square_disk(6));
  const auto s = solve_field(f.mesh, f.conn, f.frames, f.angle, f.constraints, f.feature, 4);
  ASSERT_GE(s->solver->dyadic_shift(), 0);
  // grid 0: the solve as it is, per corner
  const FieldOutput raw = output_on_grid(f.mesh, f.conn, *s, 0);
  EXPECT_FALSE(raw.exact);
  ASSERT_EQ(static_cast<int>(raw.corner_uv.size()), 3 * f.mesh.num_faces());
  for (int c = 0; c < 3 * f.mesh.num_faces(); ++c)
    EXPECT_EQ(raw.corner_uv[c], s->best.uv[s->wedges.corner_wedge[c]]) << "corner " << c;
  EXPECT_EQ(raw.flipped, s->best.flipped);
  // on the grid: every coordinate a multiple of it, the constraints exact
  const double grid = exact_output_grid(solution_extent(*s));
  const FieldOutput exact = output_on_grid(f.mesh, f.conn, *s, grid);
  EXPECT_TRUE(exact.exact);
  EXPECT_TRUE(exact.flipped.empty());
  EXPECT_EQ(exact.seam_residual, 0.0);
  EXPECT_EQ(exact.iso_residual, 0.0);
  for (const Vec2& p : exact.corner_uv) {
    EXPECT_EQ(std::fmod(p.u, grid), 0.0);
    EXPECT_EQ(std::fmod(p.v, grid), 0.0);
  }
}

TEST(FieldSolve, SolveOnFieldIsSolveFieldThenOutputOnItsOwnGrid) {
  const Field f(test::subdivided_cube(4));
  const FieldSolveResult r = solve_on_field(f.mesh, f.conn, f.frames, f.angle, f.feature, 3);
  const auto s = solve_field(f.mesh, f.conn, f.frames, f.angle, f.constraints, f.feature, 3);
  const double grid = exact_output_grid(solution_extent(*s));
  const FieldOutput o = output_on_grid(f.mesh, f.conn, *s, grid);
  EXPECT_EQ(r.corner_uv, o.corner_uv);
  EXPECT_EQ(r.flipped, o.flipped);
  EXPECT_EQ(r.exact, o.exact);
  EXPECT_EQ(r.grid, o.exact ? grid : 0.0);
  EXPECT_EQ(r.seam_residual, o.seam_residual);
  EXPECT_EQ(r.iso_residual, o.iso_residual);
  EXPECT_EQ(r.cones.num_cones, 8);
  EXPECT_EQ(r.cones.valence, s->cones.valence);
  EXPECT_EQ(r.flips_per_round, s->best.flips_per_round);
  EXPECT_EQ(r.solver.num_rows, s->solver->stats().num_rows);
  // not exact when asked not to be
  FieldSolveOptions no;
  no.exact = false;
  const FieldSolveResult r2 = solve_on_field(f.mesh, f.conn, f.frames, f.angle, f.feature, 3, no);
  EXPECT_FALSE(r2.exact);
  EXPECT_EQ(r2.grid, 0.0);
  EXPECT_EQ(r2.corner_uv, output_on_grid(f.mesh, f.conn, *s, 0).corner_uv);
}

TEST(ParamComponent, SplitComponentsKeepsInputOrderAndMapsFeatureEdges) {
  TriMesh m = test::subdivided_cube(2);
  const int cube_faces = m.num_faces(), cube_vertices = m.num_vertices();
  test::append(m, test::square_disk(3));
  const Connectivity conn = build_connectivity(m);
  std::vector<int> face_comp;
  const int ncomp = face_components(m, conn, &face_comp);
  ASSERT_EQ(ncomp, 2);
  // one feature edge in the second component: the disk's first edge
  std::vector<char> feature(conn.num_edges(), 0);
  const int h = 3 * cube_faces;  // corner 0 of the disk's first face
  feature[conn.edge_of[h]] = 1;
  const std::vector<param::Component> comps = param::split_components(m, conn, face_comp, ncomp, feature);
  ASSERT_EQ(comps.size(), 2u);
  EXPECT_EQ(comps[0].mesh.num_faces(), cube_faces);
  EXPECT_EQ(comps[0].mesh.num_vertices(), cube_vertices);
  EXPECT_TRUE(comps[0].mesh.feature_edges.empty());
  const param::Component& d = comps[1];
  EXPECT_EQ(d.mesh.num_faces() + cube_faces, m.num_faces());
  for (size_t i = 0; i < d.face_id.size(); ++i) {
    EXPECT_EQ(d.face_id[i], cube_faces + static_cast<int>(i));
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(d.vertex_id[d.mesh.faces[i][k]], m.faces[d.face_id[i]][k]);
  }
  for (size_t i = 1; i < d.vertex_id.size(); ++i) EXPECT_LT(d.vertex_id[i - 1], d.vertex_id[i]);
  for (size_t i = 0; i < d.vertex_id.size(); ++i)
    EXPECT_EQ(d.mesh.positions[i], m.positions[d.vertex_id[i]]);
  ASSERT_EQ(d.mesh.feature_edges.size(), 1u);
  const std::array<int, 2> e = d.mesh.feature_edges[0];
  EXPECT_EQ(d.vertex_id[e[0]], m.faces[cube_faces][0]);
  EXPECT_EQ(d.vertex_id[e[1]], m.faces[cube_faces][1]);
}

TEST(ParamComponent, StageClockAddsAStageNamedAgainToItsFirstEntry) {
  ParamStats stats;
  param::StageClock clock(stats);
  clock.lap("a");
  clock.lap("b");
  clock.lap("a");
  ASSERT_EQ(stats.seconds.size(), 2u);
  EXPECT_EQ(stats.seconds[0].stage, "a");
  EXPECT_EQ(stats.seconds[1].stage, "b");
  for (const auto& s : stats.seconds) {
    EXPECT_GE(s.wall, 0);
    EXPECT_GE(s.cpu, 0);
  }
}

}  // namespace
}  // namespace tmq
