// Steps 5a (which boundary and feature edges are aligned) and 4 + 5b (corner
// UVs from one reference corner per vertex, exact snapping of the aligned
// edges) of make_seamless_mesh, as numbered in formats/FORMATS.md.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

#include "formats/seamless_steps.h"
#include "formats/text_io.h"

namespace tmq::seamless_steps {

// ---- 5a. feature edges: each `l` line must be an edge of the mesh
std::vector<char> feature_edge_flags(const TriMesh& mesh, const Connectivity& conn,
                                     const std::string& file) {
  const int ne = conn.num_edges();
  std::vector<char> is_feature(ne, 0);
  if (mesh.feature_edges.empty()) return is_feature;
  std::unordered_map<uint64_t, int> edge_by_pair;
  edge_by_pair.reserve(2 * ne);
  auto key = [](int a, int b) {
    return (static_cast<uint64_t>(std::min(a, b)) << 32) | static_cast<uint32_t>(std::max(a, b));
  };
  for (int e = 0; e < ne; ++e) {
    const int h = conn.edge_halfedge[e];
    edge_by_pair[key(vertex_at(mesh, h), vertex_at(mesh, next_halfedge(h)))] = e;
  }
  for (size_t i = 0; i < mesh.feature_edges.size(); ++i) {
    const auto& fe = mesh.feature_edges[i];
    auto it = edge_by_pair.find(key(fe[0], fe[1]));
    if (it == edge_by_pair.end())
      throw ParseError("feature edge " + std::to_string(fe[0]) + "-" + std::to_string(fe[1]) +
                           " (an `l` line) is not an edge of the mesh",
                       file, i < mesh.feature_line.size() ? mesh.feature_line[i] : 0);
    is_feature[it->second] = 1;
  }
  return is_feature;
}

namespace {

// Defect "boundary not aligned to iso-lines": the unaligned edges, most misaligned first (up to 10).
void report_unaligned(const SeamlessContext& cx, const SanitizeReport& R, double bnd_tol_abs) {
  const TriMesh& mesh = cx.mesh;
  const Connectivity& conn = cx.conn;
  const std::vector<Vec2>& uv_in = cx.uv_in;
  std::vector<int> sorted = R.unaligned_edges;
  auto mis_of = [&](int e) {
    const int h = conn.edge_halfedge[e];
    const Vec2 d = uv_in[next_halfedge(h)] - uv_in[h];
    return std::min(std::fabs(d.u), std::fabs(d.v));
  };
  std::stable_sort(sorted.begin(), sorted.end(), [&](int a, int b) { return mis_of(a) > mis_of(b); });
  int nb = 0;
  for (int e : R.unaligned_edges) nb += conn.twin[conn.edge_halfedge[e]] < 0;
  std::string s = "boundary not aligned to iso-lines: " + std::to_string(R.unaligned_edges.size()) +
                  " boundary/feature edge(s) (" + std::to_string(nb) +
                  " boundary) are not on a u- or v-iso-line within " + fmt(cx.opt.boundary_tolerance) +
                  " x UV extent = " + fmt(bnd_tol_abs) + ": ";
  for (size_t i = 0; i < sorted.size() && i < 10; ++i) {
    const int h = conn.edge_halfedge[sorted[i]];
    const Vec2 d = uv_in[next_halfedge(h)] - uv_in[h];
    if (i) s += "; ";
    s += std::string(conn.twin[h] < 0 ? "boundary" : "feature") + " edge " + edge_name(mesh, h) +
         " (" + mesh.describe_face(h / 3) + ") du " + fmt(d.u) + " dv " + fmt(d.v) +
         ", misalignment " + fmt(mis_of(sorted[i])) + " (relative " +
         fmt(mis_of(sorted[i]) / cx.extent) + ")";
  }
  if (sorted.size() > 10) s += "; ...";
  s += "; tmq-repair re-aligns it (solved again on the map's own field, cones kept), or "
       "re-parametrize with the boundary aligned to iso-lines (e.g. tmq-param, which "
       "constrains boundary and feature edges), or pass --allow-unaligned-boundary to "
       "only report it";
  cx.defect(ExitCode::parametrization, s);
}

}  // namespace

// ---- 5a. per boundary/feature edge the iso axis (the smaller |difference|
// in the input); that difference is the misalignment.
std::vector<AlignedEdge> check_alignment(const SeamlessContext& cx,
                                         const std::vector<char>& edge_is_feature, SanitizeReport& R) {
  const Connectivity& conn = cx.conn;
  const std::vector<Vec2>& uv_in = cx.uv_in;
  const double bnd_tol_abs = cx.opt.boundary_tolerance * cx.extent;
  std::vector<AlignedEdge> aligned;
  for (int e = 0; e < conn.num_edges(); ++e) {
    const int h = conn.edge_halfedge[e];
    if (conn.twin[h] >= 0 && !edge_is_feature[e]) continue;
    const Vec2 d = uv_in[next_halfedge(h)] - uv_in[h];
    const int axis = std::fabs(d.u) <= std::fabs(d.v) ? 0 : 1;
    const double mis = std::fabs(d[axis]);
    const double len = norm(d);
    if (len > 0) R.max_boundary_misalignment_ratio = std::max(R.max_boundary_misalignment_ratio, mis / len);
    if (mis >= R.max_boundary_misalignment) {
      R.max_boundary_misalignment = mis;
      R.boundary_worst_edge = e;
    }
    if (mis > bnd_tol_abs) R.unaligned_edges.push_back(e);
    else aligned.push_back({h, axis});
  }
  R.num_aligned_edges = static_cast<int>(aligned.size());
  if (!R.unaligned_edges.empty() && !cx.opt.allow_unaligned_boundary) report_unaligned(cx, R, bnd_tol_abs);
  return aligned;
}

AxisUnionFind::AxisUnionFind(int n) : parent(n), sign(n, 1), off(n, 0) {
  std::iota(parent.begin(), parent.end(), 0);
}

int AxisUnionFind::find(int n, int& s, double& o) {
  // iterative: collect the path, then compress
  std::vector<int> path;
  int r = n;
  while (parent[r] != r) {
    path.push_back(r);
    r = parent[r];
  }
  // from the node nearest to the root outwards
  for (int i = static_cast<int>(path.size()) - 1; i >= 0; --i) {
    const int x = path[i];
    const int p = parent[x];
    if (p != r) {  // p already points at r with its composed relation
      off[x] = sign[x] * off[p] + off[x];
      sign[x] = sign[x] * sign[p];
      parent[x] = r;
    }
  }
  s = n == r ? 1 : sign[n];
  o = n == r ? 0 : off[n];
  return r;
}

namespace {

// coordinate X of T(ref) = s * ref[axis'] + t[X]
void coord(const Transition& T, int X, int& sg, int& ax, double& o) {
  switch (T.r) {
    case 0: sg = 1; ax = X; break;
    case 1: sg = X == 0 ? -1 : 1; ax = 1 - X; break;
    case 2: sg = -1; ax = X; break;
    default: sg = X == 0 ? 1 : -1; ax = 1 - X; break;
  }
  o = T.t[X];
}

}  // namespace

// ---- 4 + 5b
Placement::Placement(const SeamlessContext& cx, const std::vector<AlignedEdge>& aligned,
                     const std::vector<int>& fan_rotation, const EdgeTransitions& T, std::vector<Vec2>& uv)
    : cx_(cx), aligned_(aligned), fan_rotation_(fan_rotation), T_(T), uv_(uv) {
  const int nv = cx.mesh.num_vertices();
  ref_.assign(nv, Vec2{});
  ref_fixed_.assign(nv, 0);
  in_constraint_.assign(nv, 0);
  for (const AlignedEdge& al : aligned) {
    in_constraint_[vertex_at(cx.mesh, al.h)] = 1;
    in_constraint_[vertex_at(cx.mesh, next_halfedge(al.h))] = 1;
  }
  node_root_.assign(2 * nv, -1);
}

// 4. the reference corner's UV propagated around the fan through the exact transitions.
void Placement::propagate(int v) {
  const int n = cx_.fans.size(v);
  const int* fh = cx_.fans.of(v);
  Vec2 p = ref_[v];
  uv_[fh[0]] = p;
  for (int i = 0; i + 1 < n; ++i) {
    p = T_(prev_halfedge(fh[i])).apply(p);
    uv_[fh[i + 1]] = p;
  }
}

void Placement::run(std::vector<Conflict>& conflicts, bool all_events) {
  const TriMesh& mesh = cx_.mesh;
  const Connectivity& conn = cx_.conn;
  const Fans& fans = cx_.fans;
  const int nv = mesh.num_vertices();
  conflicts.clear();
  // 4. reference corners: cones at the exact fixed point of their holonomy, else rounded to the grid
  for (int v = 0; v < nv; ++v) {
    if (conn.vertex_halfedge[v] < 0) continue;
    if (!conn.vertex_on_boundary[v] && fan_rotation_[v] != 0) {
      ref_[v] = fixed_point(fan_holonomy(fans, T_, v));
      ref_fixed_[v] = 1;
    } else {
      ref_[v] = round_to(cx_.uv_in[conn.vertex_halfedge[v]], cx_.grid);
    }
    propagate(v);
  }
  if (aligned_.empty()) return;
  // 5b. corner transitions from the reference chart: P[corner]
  std::vector<Transition> P(3 * mesh.num_faces());
  for (int v = 0; v < nv; ++v) {
    if (!in_constraint_[v]) continue;
    const int n = fans.size(v);
    const int* fh = fans.of(v);
    Transition T;
    P[fh[0]] = T;
    for (int i = 0; i + 1 < n; ++i) {
      T = T.then(T_(prev_halfedge(fh[i])));
      P[fh[i + 1]] = T;
    }
  }
  AxisUnionFind uf(2 * nv);
  std::vector<char> has_fixed(2 * nv, 0);
  std::vector<double> fixed_val(2 * nv, 0);
  auto fix_root = [&](int root, double value, size_t index, int node) {
    if (has_fixed[root] && (fixed_val[root] != value || all_events)) {
      const int h = aligned_[index].h;
      conflicts.push_back({index, node, value - fixed_val[root], false,
                           "edge " + edge_name(mesh, h) + " (" + mesh.describe_face(h / 3) +
                               ") joins iso-lines fixed at " + format_double(fixed_val[root]) + " and " +
                               format_double(value) + " (cones or closed loops)"});
      return;
    }
    has_fixed[root] = 1;
    fixed_val[root] = value;
  };
  for (int v = 0; v < nv; ++v)  // cones' coordinates are fixed
    if (in_constraint_[v] && ref_fixed_[v])
      for (int ax = 0; ax < 2; ++ax) {
        has_fixed[2 * v + ax] = 1;
        fixed_val[2 * v + ax] = ref_[v][ax];
      }
  for (size_t i = 0; i < aligned_.size(); ++i) {
    const AlignedEdge& al = aligned_[i];
    const int ca = al.h, cb = next_halfedge(al.h);
    const int va = vertex_at(mesh, ca), vb = vertex_at(mesh, cb);
    int sa, axa, sb, axb;
    double oa, ob;
    coord(P[ca], al.axis, sa, axa, oa);
    coord(P[cb], al.axis, sb, axb, ob);
    // sa x_A + oa = sb x_B + ob  =>  x_A = (sa sb) x_B + sa (ob - oa)
    const int nA = 2 * va + axa, nB = 2 * vb + axb;
    const int sab = sa * sb;
    const double o = sa * (ob - oa);
    int S1, S2;
    double O1, O2;
    const int r1 = uf.find(nA, S1, O1), r2 = uf.find(nB, S2, O2);
    // S1 x_r1 + O1 = sab (S2 x_r2 + O2) + o  =>  x_r1 = sr x_r2 + orr
    const int sr = S1 * sab * S2;
    const double orr = S1 * (sab * O2 + o - O1);
    if (r1 == r2) {
      if (sr == 1) {
        if (orr != 0 || all_events)
          conflicts.push_back({i, nA, orr, true,
                               "the iso-line through edge " + edge_name(mesh, al.h) + " (" +
                                   mesh.describe_face(al.h / 3) +
                                   ") closes a loop of boundary/feature edges whose transitions shift it by " +
                                   format_double(orr)});
      } else {
        fix_root(r1, orr / 2, i, nA);  // x = -x + orr
      }
      continue;
    }
    // x_r2 = sr x_r1 - sr orr. The smaller root stays the root, so a class's
    // root is its smallest node (deterministic).
    if (r1 < r2) {
      uf.parent[r2] = r1;
      uf.sign[r2] = sr;
      uf.off[r2] = -sr * orr;
      if (has_fixed[r2]) fix_root(r1, sr * fixed_val[r2] + orr, i, nA);
    } else {
      uf.parent[r1] = r2;
      uf.sign[r1] = sr;
      uf.off[r1] = orr;
      if (has_fixed[r1]) fix_root(r2, sr * (fixed_val[r1] - orr), i, nA);
    }
  }
  // class values: fixed, or the (grid) value of the class's smallest node (its root)
  for (int v = 0; v < nv; ++v) {
    if (!in_constraint_[v]) continue;
    for (int ax = 0; ax < 2; ++ax) {
      int sg;
      double o;
      const int r = uf.find(2 * v + ax, sg, o);
      node_root_[2 * v + ax] = r;
      if (ref_fixed_[v]) continue;
      const double xr = has_fixed[r] ? fixed_val[r] : ref_[r / 2][r % 2];
      ref_[v][ax] = sg * xr + o;
    }
  }
  for (int v = 0; v < nv; ++v)
    if (in_constraint_[v] && !ref_fixed_[v]) propagate(v);
}

}  // namespace tmq::seamless_steps
