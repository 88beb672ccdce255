#include "tools/param/param_component.h"

#include <algorithm>
#include <cmath>

namespace tmq::param {

std::vector<Component> split_components(const TriMesh& input, const Connectivity& conn,
                                        const std::vector<int>& face_comp, int ncomp,
                                        const std::vector<char>& feature) {
  std::vector<Component> comps(ncomp);
  std::vector<int> local(input.num_vertices(), -1);
  for (int f = 0; f < input.num_faces(); ++f) comps[face_comp[f]].face_id.push_back(f);
  for (int c = 0; c < ncomp; ++c) {
    Component& comp = comps[c];
    std::vector<int> verts;
    for (int f : comp.face_id)
      for (int v : input.faces[f]) verts.push_back(v);
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    comp.vertex_id = verts;
    for (size_t i = 0; i < verts.size(); ++i) local[verts[i]] = static_cast<int>(i);
    comp.mesh.source = input.source;
    for (int v : verts) comp.mesh.positions.push_back(input.positions[v]);
    for (int f : comp.face_id) {
      const auto& F = input.faces[f];
      comp.mesh.faces.push_back({local[F[0]], local[F[1]], local[F[2]]});
      if (!input.face_line.empty()) comp.mesh.face_line.push_back(input.face_line[f]);
    }
  }
  for (int e = 0; e < conn.num_edges(); ++e) {
    if (!feature[e]) continue;
    const int h = conn.edge_halfedge[e];
    const int a = input.faces[face_of(h)][h % 3], b = input.faces[face_of(h)][(h % 3 + 1) % 3];
    Component& comp = comps[face_comp[face_of(h)]];
    auto idx = [&](int v) {
      return static_cast<int>(std::lower_bound(comp.vertex_id.begin(), comp.vertex_id.end(), v) -
                              comp.vertex_id.begin());
    };
    comp.mesh.feature_edges.push_back({idx(a), idx(b)});
  }
  return comps;
}

ComponentField component_field(const Component& comp, const ParamOptions& options, double h,
                               ParamStats& stats, StageClock& clock) {
  ComponentField cf;
  const TriMesh& mesh = comp.mesh;
  cf.conn = build_connectivity(mesh);
  cf.frames = compute_face_frames(mesh);
  clock.lap("frames");
  FeatureOptions fo;
  fo.feature_angle_deg = 0;  // features were detected on the whole mesh
  fo.use_feature_lines = true;
  cf.feature = detect_feature_edges(mesh, cf.conn, cf.frames, fo);
  cf.constraints = alignment_constraints(mesh, cf.conn, cf.frames, cf.feature);
  stats.fixed_faces += cf.constraints.num_fixed;
  clock.lap("features");
  cf.cfo.curvature_weight = options.curvature_weight >= 0 ? options.curvature_weight
                            : cf.constraints.num_fixed == 0 ? kDefaultCurvatureWeight
                                                            : 0.0;
  cf.cfo.curvature.radius = options.curvature_scale / h;
  cf.cfo.curvature.exponent = options.curvature_exponent;
  cf.field = compute_cross_field(mesh, cf.conn, cf.frames, cf.constraints, cf.cfo);
  stats.field_iterations = std::max(stats.field_iterations, cf.field.iterations);
  bool closed = true;
  for (int t : cf.conn.twin) closed = closed && t >= 0;
  cf.cancellable = closed && cf.constraints.num_fixed == 0;
  clock.lap("cross field");
  return cf;
}

void add_solve_stats(ParamStats& total, const ParamStats& s) {
  total.released_features += s.released_features;
  total.released_isolated += s.released_isolated;
  total.cusps += s.cusps;
  total.turned_boundary_edges += s.turned_boundary_edges;
  total.cut_edges += s.cut_edges;
  total.chains += s.chains;
  total.wedges += s.wedges;
  total.constraint_rows += s.constraint_rows;
  total.dependent_rows += s.dependent_rows;
  total.free_unknowns += s.free_unknowns;
  total.iso_edges += s.iso_edges;
  for (const auto& r : s.flips_per_round) total.flips_per_round.push_back(r);
}

std::unique_ptr<ComponentState> solve_component(const Component& comp, const ComponentField& cf,
                                                const std::vector<double>& angle,
                                                const ParamOptions& options, double h,
                                                ParamStats& stats, StageClock& clock,
                                                FeatureEdgeList& out_features) {
  auto st = std::make_unique<ComponentState>();
  st->comp = &comp;
  const TriMesh& mesh = comp.mesh;
  st->conn = cf.conn;
  st->frames = cf.frames;
  const Connectivity& conn = st->conn;
  FieldSolveOptions fo;
  fo.stiffening_rounds = options.stiffening_rounds;
  fo.cone_metric = options.cone_metric;
  fo.conformal_iterations = options.conformal_iterations;
  fo.refine_target = options.refine_target;
  fo.isolated_crease_length = 1.0 / h;  // shorter than one target edge
  fo.step_done = [&](const char* step) { clock.lap(step); };
  st->sol = solve_field(mesh, conn, st->frames, angle, cf.constraints, cf.feature, h, fo);
  const FieldSolution& s = *st->sol;
  stats.released_features += static_cast<int>(s.relaxed.released.size());
  stats.released_isolated += s.relaxed.isolated;
  stats.cusps += s.relaxed.cusps;
  stats.turned_boundary_edges += static_cast<int>(s.relaxed.turned.size());
  for (int e = 0; e < conn.num_edges(); ++e)
    if (cf.feature[e] && s.relaxed.edge_is_iso[e]) {
      const int he = conn.edge_halfedge[e];
      out_features.push_back({comp.vertex_id[mesh.faces[face_of(he)][he % 3]],
                              comp.vertex_id[mesh.faces[face_of(he)][(he % 3 + 1) % 3]]});
    }
  stats.cut_edges += s.cut.num_cut_edges;
  stats.chains += static_cast<int>(s.cut.chains.size());
  stats.wedges += s.wedges.count();
  stats.constraint_rows += s.solver->stats().num_rows;
  stats.dependent_rows += s.solver->stats().num_dependent;
  stats.free_unknowns += s.solver->stats().num_free;
  stats.iso_edges += s.solver->stats().num_iso_edges;
  stats.flips_per_round.push_back(s.best.flips_per_round);
  return st;
}

TriMesh component_output(const ComponentState& st, const FeatureEdgeList& features) {
  const Component& comp = *st.comp;
  TriMesh m = comp.mesh;
  m.uvs = output_on_grid(comp.mesh, st.conn, *st.sol, exact_output_grid(solution_extent(*st.sol))).corner_uv;
  auto local = [&](int v) {
    return static_cast<int>(std::lower_bound(comp.vertex_id.begin(), comp.vertex_id.end(), v) -
                            comp.vertex_id.begin());
  };
  m.feature_edges.clear();
  m.feature_line.clear();
  for (auto [a, b] : features) m.feature_edges.push_back({local(a), local(b)});
  return m;
}

FieldOutput finish_component(const ComponentState& st, double grid, ParamStats& stats) {
  const TriMesh& mesh = st.comp->mesh;
  const Connectivity& conn = st.conn;
  FieldOutput out = output_on_grid(mesh, conn, *st.sol, grid);
  if (out.exact) ++stats.exact_components;
  // Checks on the result: seam residual, boundary / feature alignment.
  stats.seam_residual = std::max(stats.seam_residual, out.seam_residual);
  stats.boundary_misalignment = std::max(stats.boundary_misalignment, out.iso_residual);
  // Cones and boundary corners of the result: UV angle sums in quarter turns.
  std::vector<double> angle_sum(mesh.num_vertices(), 0.0);
  for (int c = 0; c < 3 * mesh.num_faces(); ++c) {
    const Vec2 p = out.corner_uv[c], q = out.corner_uv[next_halfedge(c)],
               r = out.corner_uv[prev_halfedge(c)];
    angle_sum[mesh.faces[face_of(c)][c % 3]] += std::atan2(cross(q - p, r - p), dot(q - p, r - p));
  }
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (conn.vertex_halfedge[v] < 0) continue;
    const int k = static_cast<int>(std::lround(angle_sum[v] / (M_PI / 2)));
    if (conn.vertex_on_boundary[v]) {
      if (k != 2) ++stats.boundary_corners[k];
    } else if (k != 4) {
      ++stats.cones[k];
    }
  }
  return out;
}

}  // namespace tmq::param
