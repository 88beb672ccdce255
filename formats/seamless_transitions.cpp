// Steps 1 (rotation per interior edge) and 3 (exact translations) of
// make_seamless_mesh, as numbered in formats/FORMATS.md.
#include <algorithm>
#include <cmath>

#include "formats/seamless_steps.h"
#include "formats/text_io.h"
#include "formats/uv_corners.h"

namespace tmq::seamless_steps {

namespace {

// Defect: the edges whose rotation is undetermined (up to 10 named).
void report_ambiguous(const SeamlessContext& cx, const std::vector<int>& ambiguous) {
  const TriMesh& mesh = cx.mesh;
  std::string s = "cannot determine the rotation between the charts across " +
                  std::to_string(ambiguous.size()) +
                  " edge(s) (their UV edge vectors are too short or do not match any "
                  "quarter turn): ";
  for (size_t i = 0; i < ambiguous.size() && i < 10; ++i) {
    const int h = ambiguous[i];
    if (i) s += "; ";
    s += "edge " + edge_name(mesh, h) + " between " + mesh.describe_face(h / 3) + " and " +
         mesh.describe_face(cx.conn.twin[h] / 3);
  }
  if (ambiguous.size() > 10) s += "; ...";
  s += "; a zero-length UV edge is accepted when its two triangles are segments (a strip of "
       "width 0), not when a triangle is collapsed to a point";
  cx.defect(ExitCode::parametrization, s);
}

// Defect "not seamless": the edges above the tolerance, largest first (up to 10).
void report_bad_seams(const SeamlessContext& cx, std::vector<std::pair<double, int>> bad_seams,
                      double seam_tol_abs) {
  const TriMesh& mesh = cx.mesh;
  std::stable_sort(bad_seams.begin(), bad_seams.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  std::string s = "not seamless: " + std::to_string(bad_seams.size()) +
                  " interior edge(s) have a seam residual above the tolerance " +
                  fmt(cx.opt.seam_tolerance) + " x UV extent " + fmt(cx.extent) + " = " +
                  fmt(seam_tol_abs) + ": ";
  for (size_t i = 0; i < bad_seams.size() && i < 10; ++i) {
    const int h = bad_seams[i].second;
    if (i) s += "; ";
    s += "edge " + edge_name(mesh, h) + " (" + mesh.describe_face(h / 3) + " / " +
         mesh.describe_face(cx.conn.twin[h] / 3) + ") residual " + fmt(bad_seams[i].first) +
         " (relative " + fmt(bad_seams[i].first / cx.extent) + ")";
  }
  if (bad_seams.size() > 10) s += "; ...";
  s += "; the two sides of each edge must match up to a quarter-turn rotation and a "
       "translation (raise --seam-tolerance only if the file was printed with few digits)";
  cx.defect(ExitCode::parametrization, s);
}

}  // namespace

// ---- 1. rotation per interior edge; seam residual before
std::vector<int> find_rotations(const SeamlessContext& cx, SanitizeReport& R) {
  const Connectivity& conn = cx.conn;
  const std::vector<Vec2>& uv_in = cx.uv_in;
  const double seam_tol_abs = cx.opt.seam_tolerance * cx.extent;
  std::vector<int> rot(3 * cx.mesh.num_faces(), 0);
  std::vector<std::pair<double, int>> bad_seams;  // (residual, canonical halfedge)
  std::vector<int> ambiguous;
  for (int e = 0; e < conn.num_edges(); ++e) {
    const int h = conn.edge_halfedge[e];
    const int t = conn.twin[h];
    if (t < 0) continue;
    const Vec2 fa = uv_in[h], fb = uv_in[next_halfedge(h)];
    const Vec2 gb = uv_in[t], ga = uv_in[next_halfedge(t)];
    if (!(fa == ga && fb == gb)) ++R.num_cut_edges;
    const Vec2 ef = fb - fa, eg = gb - ga;
    double d[4];
    for (int r = 0; r < 4; ++r) d[r] = norm(rotate(ef, r) - eg);
    int best = 0;
    for (int r = 1; r < 4; ++r)
      if (d[r] < d[best]) best = r;
    double second = INFINITY;
    for (int r = 0; r < 4; ++r)
      if (r != best) second = std::min(second, d[r]);
    if (second - d[best] <= seam_tol_abs) {
      // A zero-length UV edge (within the tolerance on both sides): the
      // rotation from the collapsed triangles' other corners (uv_corners.h).
      const int rz = norm(ef) <= seam_tol_abs && norm(eg) <= seam_tol_abs
                         ? rotation_across_zero_edge(uv_in[prev_halfedge(h)] - fa,
                                                     uv_in[prev_halfedge(t)] - ga, 2 * seam_tol_abs)
                         : -1;
      if (rz < 0) ambiguous.push_back(h);
      else best = rz;
    }
    rot[h] = best;
    rot[t] = (4 - best) % 4;
    if (d[best] >= R.seam_residual_before) {
      R.seam_residual_before = d[best];
      R.seam_worst_edge = e;
    }
    if (d[best] > seam_tol_abs) bad_seams.push_back({d[best], h});
  }
  R.num_seam_edges_above_tolerance = static_cast<int>(bad_seams.size());
  if (!ambiguous.empty()) report_ambiguous(cx, ambiguous);
  if (!bad_seams.empty()) report_bad_seams(cx, std::move(bad_seams), seam_tol_abs);
  return rot;
}

// ---- 3. the forest: fan rotations, sinks, and a multi-source BFS from the
// sinks over interior edges (vertex order) giving every constrained vertex
// its pivot edge; closed components without sinks from their smallest vertex.
SinkForest build_sink_forest(const TriMesh& mesh, const Connectivity& conn, const Fans& fans,
                             const std::vector<int>& rot) {
  const int nv = mesh.num_vertices();
  SinkForest F;
  F.fan_rotation.assign(nv, 0);
  F.is_sink.assign(nv, 0);
  F.is_constrained.assign(nv, 0);
  for (int v = 0; v < nv; ++v) {
    if (conn.vertex_halfedge[v] < 0) continue;
    if (conn.vertex_on_boundary[v]) {
      F.is_sink[v] = 1;
      continue;
    }
    int r = 0;
    for (int i = 0; i < fans.size(v); ++i) r += rot[prev_halfedge(fans.of(v)[i])];
    F.fan_rotation[v] = r % 4;
    if (F.fan_rotation[v] != 0) F.is_sink[v] = 1;
    else F.is_constrained[v] = 1;
  }
  F.pivot.assign(nv, -1);
  std::vector<int> depth(nv, -1);
  F.order.reserve(nv);
  std::vector<int> queue;
  queue.reserve(nv);
  auto bfs_from = [&](size_t head) {
    while (head < queue.size()) {
      const int v = queue[head++];
      const int n = fans.size(v);
      const int crossings = conn.vertex_on_boundary[v] ? n - 1 : n;
      for (int i = 0; i < crossings; ++i) {
        const int c = prev_halfedge(fans.of(v)[i]);  // runs w -> v
        const int w = vertex_at(mesh, c);
        if (depth[w] >= 0 || !F.is_constrained[w]) continue;
        depth[w] = depth[v] + 1;
        F.pivot[w] = conn.edge_of[c];
        queue.push_back(w);
        F.order.push_back(w);
      }
    }
  };
  for (int v = 0; v < nv; ++v)
    if (F.is_sink[v]) {
      depth[v] = 0;
      queue.push_back(v);
    }
  bfs_from(0);
  for (int v = 0; v < nv; ++v) {
    if (!F.is_constrained[v] || depth[v] >= 0) continue;
    F.roots.push_back(v);
    depth[v] = 0;
    const size_t head = queue.size();
    queue.push_back(v);
    bfs_from(head);
  }
  return F;
}

namespace {

// Non-pivot translations: the average of the two ends' estimates, rounded to
// the grid; pivots 0 (solved below).
void initial_translations(const SeamlessContext& cx, const SinkForest& F, EdgeTransitions& T) {
  const Connectivity& conn = cx.conn;
  const std::vector<Vec2>& uv_in = cx.uv_in;
  const int ne = conn.num_edges();
  std::vector<char> edge_is_pivot(ne, 0);
  for (int p : F.pivot)
    if (p >= 0) edge_is_pivot[p] = 1;
  T.t_edge.assign(ne, Vec2{});
  for (int e = 0; e < ne; ++e) {
    const int h = conn.edge_halfedge[e];
    const int t = conn.twin[h];
    if (t < 0) continue;
    const Vec2 ta = uv_in[next_halfedge(t)] - rotate(uv_in[h], T.rot[h]);
    const Vec2 tb = uv_in[t] - rotate(uv_in[next_halfedge(h)], T.rot[h]);
    const Vec2 est{0.5 * (ta.u + tb.u), 0.5 * (ta.v + tb.v)};
    T.t_edge[e] = edge_is_pivot[e] ? Vec2{} : round_to(est, cx.grid);
  }
}

// Deepest vertex first, each constrained vertex solves its holonomy equation
// for its pivot exactly.
void solve_pivots(const SeamlessContext& cx, const SinkForest& F, EdgeTransitions& T) {
  const Connectivity& conn = cx.conn;
  for (auto it = F.order.rbegin(); it != F.order.rend(); ++it) {
    const int v = *it;
    if (F.pivot[v] < 0) continue;
    const int n = cx.fans.size(v);
    const int* fh = cx.fans.of(v);
    int j = -1;
    for (int i = 0; i < n; ++i)
      if (conn.edge_of[prev_halfedge(fh[i])] == F.pivot[v]) j = i;
    Transition B, A;
    for (int i = 0; i < j; ++i) B = B.then(T(prev_halfedge(fh[i])));
    for (int i = j + 1; i < n; ++i) A = A.then(T(prev_halfedge(fh[i])));
    const Transition Tj = B.inverse().then(A.inverse());
    const int cj = prev_halfedge(fh[j]);
    if (Tj.r != T.rot[cj])
      throw AlgorithmError("sanitization: rotation mismatch solving the pivot edge of vertex " +
                               std::to_string(v) + " (please report)",
                           cx.file);
    T.t_edge[F.pivot[v]] = T.is_canonical(cj) ? Tj.t : Tj.inverse().t;
  }
}

// A sinkless closed component's root: its holonomy is exactly the identity
// unless the rotations around a handle do not close (defect).
void check_sinkless_roots(const SeamlessContext& cx, const SinkForest& F, const EdgeTransitions& T) {
  for (int v : F.roots) {
    const Transition H = fan_holonomy(cx.fans, T, v);
    if (!H.is_identity())
      cx.defect(ExitCode::parametrization,
                "the component containing vertex " + std::to_string(v) +
                    " is closed and has no cone, and its transitions cannot be made exactly "
                    "consistent (the holonomy around vertex " + std::to_string(v) +
                    " stays rotation " + std::to_string(H.r) + ", translation (" +
                    format_double(H.t.u) + ", " + format_double(H.t.v) +
                    ")); this happens when the rotations around a handle do not close up: "
                    "re-parametrize the mesh");
  }
}

}  // namespace

// ---- 3. exact translations
SinkForest solve_translations(const SeamlessContext& cx, EdgeTransitions& T, SanitizeReport& R) {
  SinkForest F = build_sink_forest(cx.mesh, cx.conn, cx.fans, T.rot);
  R.sinkless_components = static_cast<int>(F.roots.size());
  initial_translations(cx, F, T);
  solve_pivots(cx, F, T);
  check_sinkless_roots(cx, F, T);
  return F;
}

}  // namespace tmq::seamless_steps
