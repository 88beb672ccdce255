#include "tools/param/field_solve.h"

#include <algorithm>
#include <cmath>

#include "formats/errors.h"

namespace tmq {

std::vector<double> field_of_uv_map(const FaceFrames& frames, const std::vector<Vec2>& corner_uv) {
  const int nf = frames.num_faces();
  std::vector<double> angle(nf, 0.0);
  for (int f = 0; f < nf; ++f) {
    Vec2 gu, gv;
    if (!map_gradients(frames, f, corner_uv[3 * f], corner_uv[3 * f + 1], corner_uv[3 * f + 2], gu, gv))
      continue;
    if (gu.u != 0 || gu.v != 0) {
      angle[f] = std::atan2(gu.v, gu.u);
    } else if (gv.u != 0 || gv.v != 0) {  // u constant on the face (a zero-area UV triangle): grad v turned by -pi/2
      angle[f] = std::atan2(-gv.u, gv.v);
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

std::unique_ptr<FieldSolution> solve_field(const TriMesh& mesh, const Connectivity& conn,
                                           const FaceFrames& frames,
                                           const std::vector<double>& field_angle,
                                           const FieldConstraints& constraints,
                                           const std::vector<char>& edge_is_feature, double h,
                                           const FieldSolveOptions& options) {
  if (!(h > 0) || !std::isfinite(h))
    throw UsageError("the scale of a seamless solve must be a positive number");
  auto step_done = [&](const char* step) {
    if (options.step_done) options.step_done(step);
  };
  auto s = std::make_unique<FieldSolution>();
  s->cones = compute_cones(mesh, conn, frames, field_angle);
  step_done("cones");
  s->relaxed = relax_iso_edges(mesh, conn, frames, field_angle, constraints, edge_is_feature);
  if (options.isolated_crease_length > 0)
    release_isolated_creases(mesh, conn, edge_is_feature, options.isolated_crease_length, s->relaxed);
  step_done("iso-lines");
  s->cut = compute_cut_graph(mesh, conn, s->cones.is_cone);
  s->wedges = compute_wedges(mesh, conn, s->cut);
  check_cut_mesh_is_disk(mesh, conn, s->cut, s->wedges);
  step_done("cut graph");
  s->combed = comb_field(mesh, conn, frames, field_angle, s->cut);
  step_done("comb");
  s->iso = assign_iso_lines(conn, frames, field_angle, s->combed.angle, constraints, s->relaxed);
  s->solver = std::make_unique<SeamlessSolver>(mesh, conn, frames, s->combed, s->cut, s->wedges,
                                               s->cones.is_cone, s->iso);
  step_done("constraints");
  if (options.cone_metric > 0)
    s->face_h = cone_metric_face_scale(
        mesh, frames, cone_metric_log_scale(mesh, conn, frames, s->cones), h, options.cone_metric);
  else
    s->face_h.assign(mesh.num_faces(), h);
  StiffeningOptions so;
  so.max_rounds = options.stiffening_rounds;
  s->best = solve_with_stiffening(*s->solver, mesh, conn, frames, s->wedges, s->face_h, so);
  if (options.conformal_iterations > 0)
    refine_conformal(*s->solver, mesh, conn, frames, s->wedges, s->face_h,
                     options.conformal_iterations, so, s->best,
                     options.refine_target);
  step_done("poisson");
  return s;
}

double solution_extent(const FieldSolution& s) {
  double extent = 0;
  for (const Vec2& p : s.best.uv) extent = std::max({extent, std::fabs(p.u), std::fabs(p.v)});
  return extent;
}

FieldOutput output_on_grid(const TriMesh& mesh, const Connectivity& conn, const FieldSolution& s,
                           double grid) {
  FieldOutput out;
  std::vector<Vec2> uv = s.best.uv;
  out.flipped = s.best.flipped;
  if (grid > 0 && s.solver->dyadic_shift() >= 0) {
    std::vector<Vec2> rounded = s.solver->uv_of(s.solver->round_to_grid(s.best.y, grid));
    std::vector<int> f2 = flipped_faces(mesh, s.wedges, rounded);
    if (f2.size() <= out.flipped.size()) {
      uv = std::move(rounded);
      out.flipped = std::move(f2);
      out.exact = true;
    }
  }
  out.corner_uv.resize(3 * mesh.num_faces());
  for (int c = 0; c < 3 * mesh.num_faces(); ++c) out.corner_uv[c] = uv[s.wedges.corner_wedge[c]];
  for (int hh = 0; hh < 3 * mesh.num_faces(); ++hh) {
    const int t = conn.twin[hh];
    if (t < hh) continue;  // boundary (-1) or seen from the other side
    // the oriented edge a -> b: in face(hh) from corner hh to next(hh); in
    // face(t) from corner next(t) to t
    const Vec2 ef = out.corner_uv[next_halfedge(hh)] - out.corner_uv[hh];
    const Vec2 eg = out.corner_uv[t] - out.corner_uv[next_halfedge(t)];
    out.seam_residual = std::max(out.seam_residual, norm(rotate(ef, s.combed.rotation[hh]) - eg));
  }
  for (int e = 0; e < conn.num_edges(); ++e) {
    const int hh = s.iso.halfedge[e];
    if (hh < 0) continue;
    const int axis = s.iso.axis[e];
    out.iso_residual = std::max(
        out.iso_residual, std::fabs(out.corner_uv[hh][axis] - out.corner_uv[next_halfedge(hh)][axis]));
  }
  return out;
}

FieldSolveResult solve_on_field(const TriMesh& mesh, const Connectivity& conn,
                                const FaceFrames& frames, const std::vector<double>& field_angle,
                                const std::vector<char>& edge_is_feature, double h,
                                const FieldSolveOptions& options) {
  const FieldConstraints constraints = alignment_constraints(mesh, conn, frames, edge_is_feature);
  const std::unique_ptr<FieldSolution> s =
      solve_field(mesh, conn, frames, field_angle, constraints, edge_is_feature, h, options);
  const double grid = options.exact ? exact_output_grid(solution_extent(*s)) : 0;
  FieldOutput o = output_on_grid(mesh, conn, *s, grid);
  FieldSolveResult out;
  out.corner_uv = std::move(o.corner_uv);
  out.flipped = std::move(o.flipped);
  out.cones = s->cones;
  out.relaxed = s->relaxed;
  out.solver = s->solver->stats();
  out.flips_per_round = s->best.flips_per_round;
  out.exact = o.exact;
  out.grid = o.exact ? grid : 0;
  out.seam_residual = o.seam_residual;
  out.iso_residual = o.iso_residual;
  return out;
}

}  // namespace tmq
