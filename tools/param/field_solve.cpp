#include "tools/param/field_solve.h"

#include <algorithm>
#include <cmath>

#include "formats/errors.h"
#include "tools/param/comb.h"
#include "tools/param/cut_graph.h"
#include "tools/param/features.h"
#include "tools/param/flips.h"

namespace tmq {

std::vector<double> field_of_uv_map(const FaceFrames& frames, const std::vector<Vec2>& corner_uv) {
  const int nf = frames.num_faces();
  std::vector<double> angle(nf, 0.0);
  for (int f = 0; f < nf; ++f) {
    // corner 0 at the frame's origin: [x1 y1; x2 y2] g = [u1 - u0; u2 - u0]
    const Vec2 p1 = frames.corner_xy[f][1], p2 = frames.corner_xy[f][2];
    const double det = p1.u * p2.v - p1.v * p2.u;
    if (det == 0) continue;
    auto gradient = [&](int axis) {
      const double d1 = corner_uv[3 * f + 1][axis] - corner_uv[3 * f][axis];
      const double d2 = corner_uv[3 * f + 2][axis] - corner_uv[3 * f][axis];
      return Vec2{(d1 * p2.v - d2 * p1.v) / det, (p1.u * d2 - p2.u * d1) / det};
    };
    const Vec2 gu = gradient(0);
    if (gu.u != 0 || gu.v != 0) {
      angle[f] = std::atan2(gu.v, gu.u);
    } else {  // u constant on the face (a zero-area UV triangle): grad v turned by -pi/2
      const Vec2 gv = gradient(1);
      if (gv.u != 0 || gv.v != 0) angle[f] = std::atan2(-gv.u, gv.v);
    }
  }
  return angle;
}

double exact_output_grid(double extent) {
  if (!(extent > 0)) return 0;
  int ex;
  const double mant = std::frexp(extent, &ex);
  return std::ldexp(1.0, (mant == 0.5 ? ex - 1 : ex) - 29);
}

FieldSolveResult solve_on_field(const TriMesh& mesh, const Connectivity& conn,
                                const FaceFrames& frames, const std::vector<double>& field_angle,
                                const std::vector<char>& edge_is_feature, double h,
                                const FieldSolveOptions& options) {
  if (!(h > 0) || !std::isfinite(h))
    throw UsageError("the scale of a seamless solve must be a positive number");
  FieldSolveResult out;
  const FieldConstraints constraints = alignment_constraints(mesh, conn, frames, edge_is_feature);
  out.cones = compute_cones(mesh, conn, frames, field_angle);
  out.relaxed = relax_iso_edges(mesh, conn, frames, field_angle, constraints, edge_is_feature);
  const CutGraph cut = compute_cut_graph(mesh, conn, out.cones.is_cone);
  const Wedges wedges = compute_wedges(mesh, conn, cut);
  check_cut_mesh_is_disk(mesh, conn, cut, wedges);
  const CombedField combed = comb_field(mesh, conn, frames, field_angle, cut);
  const IsoLines iso = assign_iso_lines(conn, frames, field_angle, combed.angle, constraints, out.relaxed);
  SeamlessSolver solver(mesh, conn, frames, combed, cut, wedges, out.cones.is_cone, iso);
  out.solver = solver.stats();
  StiffeningOptions so;
  so.max_rounds = options.stiffening_rounds;
  const StiffeningResult best = solve_with_stiffening(solver, mesh, conn, frames, wedges, h, so);
  out.flips_per_round = best.flips_per_round;
  std::vector<Vec2> uv = best.uv;
  out.flipped = best.flipped;
  if (options.exact && solver.dyadic_shift() >= 0) {
    double extent = 0;
    for (const Vec2& p : uv) extent = std::max({extent, std::fabs(p.u), std::fabs(p.v)});
    const double grid = exact_output_grid(extent);
    if (grid > 0) {
      std::vector<Vec2> exact = solver.uv_of(solver.round_to_grid(best.y, grid));
      std::vector<int> f2 = flipped_faces(mesh, wedges, exact);
      if (f2.size() <= out.flipped.size()) {
        uv = std::move(exact);
        out.flipped = std::move(f2);
        out.exact = true;
        out.grid = grid;
      }
    }
  }
  out.corner_uv.resize(3 * mesh.num_faces());
  for (int c = 0; c < 3 * mesh.num_faces(); ++c) out.corner_uv[c] = uv[wedges.corner_wedge[c]];
  for (int hh = 0; hh < 3 * mesh.num_faces(); ++hh) {
    const int t = conn.twin[hh];
    if (t < hh) continue;
    const Vec2 ef = out.corner_uv[next_halfedge(hh)] - out.corner_uv[hh];
    const Vec2 eg = out.corner_uv[t] - out.corner_uv[next_halfedge(t)];
    out.seam_residual = std::max(out.seam_residual, norm(rotate(ef, combed.rotation[hh]) - eg));
  }
  for (int e = 0; e < conn.num_edges(); ++e) {
    const int hh = iso.halfedge[e];
    if (hh < 0) continue;
    const int axis = iso.axis[e];
    out.iso_residual = std::max(
        out.iso_residual, std::fabs(out.corner_uv[hh][axis] - out.corner_uv[next_halfedge(hh)][axis]));
  }
  return out;
}

}  // namespace tmq
