// make_seamless_mesh: connectivity, transitions, sanitization, classification
// and validation of a seamless parametrization. The steps are numbered as in
// formats/FORMATS.md ("Seamless OBJ: what the reader guarantees").
#include "formats/seamless.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

#include "formats/connectivity.h"
#include "formats/predicates.h"
#include "formats/text_io.h"
#include "formats/uv_corners.h"

namespace tmq {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

// Nearest multiple of g (a power of two): exact.
double round_to(double x, double g) { return std::nearbyint(x / g) * g; }
Vec2 round_to(Vec2 p, double g) { return {round_to(p.u, g), round_to(p.v, g)}; }

// The vertices' fans in compressed form: fan_h[fan_begin[v] .. fan_begin[v+1])
// are the outgoing halfedges of v in counter-clockwise order, starting at
// conn.vertex_halfedge[v]. For an interior vertex the crossing from the i-th
// face to the next is halfedge prev(fan_h[i]) (the last one leads back to the
// first face); a boundary vertex has one crossing fewer than corners.
struct Fans {
  std::vector<int> begin, h;
  int size(int v) const { return begin[v + 1] - begin[v]; }
  const int* of(int v) const { return h.data() + begin[v]; }
};

Fans build_fans(const TriMesh& m, const Connectivity& c) {
  Fans F;
  const int nv = m.num_vertices();
  F.begin.assign(nv + 1, 0);
  F.h.reserve(3 * m.num_faces());
  for (int v = 0; v < nv; ++v) {
    F.begin[v] = static_cast<int>(F.h.size());
    const int start = c.vertex_halfedge[v];
    if (start < 0) continue;
    int h = start;
    do {
      F.h.push_back(h);
      h = c.twin[prev_halfedge(h)];
    } while (h >= 0 && h != start);
  }
  F.begin[nv] = static_cast<int>(F.h.size());
  return F;
}

int vertex_at(const TriMesh& m, int corner) { return m.faces[corner / 3][corner % 3]; }

std::string edge_name(const TriMesh& m, int h) {
  return std::to_string(vertex_at(m, h)) + "-" + std::to_string(vertex_at(m, next_halfedge(h)));
}

// Weighted union-find over (vertex, axis) nodes: x_n = sign_n * x_parent + off_n.
struct AxisUnionFind {
  std::vector<int> parent;
  std::vector<int> sign;
  std::vector<double> off;
  explicit AxisUnionFind(int n) : parent(n), sign(n, 1), off(n, 0) {
    std::iota(parent.begin(), parent.end(), 0);
  }
  // Returns the root; sets s, o with x_n = s * x_root + o.
  int find(int n, int& s, double& o) {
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
};

}  // namespace

SeamlessMesh make_seamless_mesh(TriMesh mesh, const SeamlessOptions& opt) {
  SeamlessMesh S;
  const std::string file = mesh.source;
  const int nf = mesh.num_faces(), nv = mesh.num_vertices(), nh = 3 * nf;
  auto defect = [&](ExitCode code, const std::string& msg) {
    if (!opt.keep_going) throw Error(code, msg, file);
    S.defects.push_back({code, msg});
  };

  if (nf == 0) throw TopologyError("the mesh has no faces", file);
  const Connectivity conn = build_connectivity(mesh);  // topology first
  if (!mesh.has_uvs())
    throw ParametrizationError(
        "missing UVs: the mesh has no texture coordinates (vt); a seamless "
        "parametrization is needed (make one with tmq-param)",
        file);
  if (static_cast<int>(mesh.uvs.size()) != nh)
    throw ParametrizationError("missing UVs: " + std::to_string(mesh.uvs.size()) +
                                   " corner UVs for " + std::to_string(nf) + " faces",
                               file);
  for (int c = 0; c < nh; ++c)
    if (!std::isfinite(mesh.uvs[c].u) || !std::isfinite(mesh.uvs[c].v))
      throw ParseError("non-finite UV at corner " + std::to_string(c % 3) + " of " +
                           mesh.describe_face(c / 3),
                       file, c / 3 < static_cast<int>(mesh.face_line.size()) ? mesh.face_line[c / 3] : 0);
  for (int v = 0; v < nv; ++v) {
    const Vec3& p = mesh.positions[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw ParseError("non-finite position of vertex " + std::to_string(v), file);
  }

  const Fans fans = build_fans(mesh, conn);
  const int ne = conn.num_edges();
  const std::vector<Vec2> uv_in = mesh.uvs;
  SanitizeReport& R = S.report;

  // ---- extent and grid
  double extent = 0;
  for (const Vec2& p : uv_in) extent = std::max({extent, std::fabs(p.u), std::fabs(p.v)});
  if (extent == 0)
    throw ParametrizationError("degenerate parametrization: every UV is (0, 0)", file);
  // squares of coordinates (angles, areas) must stay normal doubles: the grid
  // below and every predicate rely on it
  if (extent > std::ldexp(1.0, 200) || extent < std::ldexp(1.0, -200))
    throw ParametrizationError("the UV coordinates reach " + format_double(extent) +
                                   " in absolute value: outside the range tmq computes in exactly (2^-200 to 2^200, "
                                   "about 6e-61 to 1.6e60); scale the parametrization (tmq quantizes its unit grid, "
                                   "so an integer-grid map must keep its scale)",
                               file);
  R.uv_extent = extent;
  int ex;
  const double mant = std::frexp(extent, &ex);  // extent = mant * 2^ex, mant in [0.5, 1)
  const int ceil_log2 = mant == 0.5 ? ex - 1 : ex;
  const double g = std::ldexp(1.0, ceil_log2 - 30);
  R.grid = g;
  const double seam_tol_abs = opt.seam_tolerance * extent;

  // ---- 1. rotation per interior edge; seam residual before
  std::vector<int> rot(nh, 0);
  std::vector<std::pair<double, int>> bad_seams;  // (residual, canonical halfedge)
  std::vector<int> ambiguous;
  for (int e = 0; e < ne; ++e) {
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
  if (!ambiguous.empty()) {
    std::string s = "cannot determine the rotation between the charts across " +
                    std::to_string(ambiguous.size()) +
                    " edge(s) (their UV edge vectors are too short or do not match any "
                    "quarter turn): ";
    for (size_t i = 0; i < ambiguous.size() && i < 10; ++i) {
      const int h = ambiguous[i];
      if (i) s += "; ";
      s += "edge " + edge_name(mesh, h) + " between " + mesh.describe_face(h / 3) + " and " +
           mesh.describe_face(conn.twin[h] / 3);
    }
    if (ambiguous.size() > 10) s += "; ...";
    s += "; a zero-length UV edge is accepted when its two triangles are segments (a strip of "
         "width 0), not when a triangle is collapsed to a point";
    defect(ExitCode::parametrization, s);
  }
  if (!bad_seams.empty()) {
    std::stable_sort(bad_seams.begin(), bad_seams.end(),
                     [](const auto& a, const auto& b) { return a.first > b.first; });
    std::string s = "not seamless: " + std::to_string(bad_seams.size()) +
                    " interior edge(s) have a seam residual above the tolerance " +
                    fmt(opt.seam_tolerance) + " x UV extent " + fmt(extent) + " = " +
                    fmt(seam_tol_abs) + ": ";
    for (size_t i = 0; i < bad_seams.size() && i < 10; ++i) {
      const int h = bad_seams[i].second;
      if (i) s += "; ";
      s += "edge " + edge_name(mesh, h) + " (" + mesh.describe_face(h / 3) + " / " +
           mesh.describe_face(conn.twin[h] / 3) + ") residual " + fmt(bad_seams[i].first) +
           " (relative " + fmt(bad_seams[i].first / extent) + ")";
    }
    if (bad_seams.size() > 10) s += "; ...";
    s += "; the two sides of each edge must match up to a quarter-turn rotation and a "
         "translation (raise --seam-tolerance only if the file was printed with few digits)";
    defect(ExitCode::parametrization, s);
  }

  // ---- 3. exact translations
  // canonical transition per edge (on conn.edge_halfedge[e]); twin = inverse
  std::vector<Vec2> t_edge(ne);
  auto is_canonical = [&](int h) { return conn.edge_halfedge[conn.edge_of[h]] == h; };
  auto trans = [&](int h) -> Transition {
    const int e = conn.edge_of[h];
    const int c = conn.edge_halfedge[e];
    Transition T{rot[c], t_edge[e]};
    return h == c ? T : T.inverse();
  };
  // fan rotation per interior vertex
  S.fan_rotation.assign(nv, 0);
  std::vector<char> is_sink(nv, 0), is_constrained(nv, 0);
  for (int v = 0; v < nv; ++v) {
    if (conn.vertex_halfedge[v] < 0) continue;
    if (conn.vertex_on_boundary[v]) {
      is_sink[v] = 1;
      continue;
    }
    int r = 0;
    for (int i = 0; i < fans.size(v); ++i) r += rot[prev_halfedge(fans.of(v)[i])];
    S.fan_rotation[v] = r % 4;
    if (S.fan_rotation[v] != 0) is_sink[v] = 1;
    else is_constrained[v] = 1;
  }
  // forest: multi-source BFS from the sinks over interior edges
  std::vector<int> pivot(nv, -1), depth(nv, -1), order;
  order.reserve(nv);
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
        if (depth[w] >= 0 || !is_constrained[w]) continue;
        depth[w] = depth[v] + 1;
        pivot[w] = conn.edge_of[c];
        queue.push_back(w);
        order.push_back(w);
      }
    }
  };
  for (int v = 0; v < nv; ++v)
    if (is_sink[v]) {
      depth[v] = 0;
      queue.push_back(v);
    }
  bfs_from(0);
  std::vector<int> roots;
  for (int v = 0; v < nv; ++v) {
    if (!is_constrained[v] || depth[v] >= 0) continue;
    roots.push_back(v);
    depth[v] = 0;
    const size_t head = queue.size();
    queue.push_back(v);
    bfs_from(head);
  }
  R.sinkless_components = static_cast<int>(roots.size());
  std::vector<char> edge_is_pivot(ne, 0);
  for (int v = 0; v < nv; ++v)
    if (pivot[v] >= 0) edge_is_pivot[pivot[v]] = 1;
  // initial values: average of the two ends' estimates, rounded to the grid
  for (int e = 0; e < ne; ++e) {
    const int h = conn.edge_halfedge[e];
    const int t = conn.twin[h];
    if (t < 0) continue;
    const Vec2 ta = uv_in[next_halfedge(t)] - rotate(uv_in[h], rot[h]);
    const Vec2 tb = uv_in[t] - rotate(uv_in[next_halfedge(h)], rot[h]);
    const Vec2 est{0.5 * (ta.u + tb.u), 0.5 * (ta.v + tb.v)};
    t_edge[e] = edge_is_pivot[e] ? Vec2{} : round_to(est, g);
  }
  // holonomy of an interior fan from its first face (the reference corner's)
  auto holonomy = [&](int v) {
    Transition H;
    for (int i = 0; i < fans.size(v); ++i) H = H.then(trans(prev_halfedge(fans.of(v)[i])));
    return H;
  };
  // solve the pivots, deepest first
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const int v = *it;
    if (pivot[v] < 0) continue;
    const int n = fans.size(v);
    const int* fh = fans.of(v);
    int j = -1;
    for (int i = 0; i < n; ++i)
      if (conn.edge_of[prev_halfedge(fh[i])] == pivot[v]) j = i;
    Transition B, A;
    for (int i = 0; i < j; ++i) B = B.then(trans(prev_halfedge(fh[i])));
    for (int i = j + 1; i < n; ++i) A = A.then(trans(prev_halfedge(fh[i])));
    const Transition Tj = B.inverse().then(A.inverse());
    const int cj = prev_halfedge(fh[j]);
    if (Tj.r != rot[cj])
      throw AlgorithmError("sanitization: rotation mismatch solving the pivot edge of vertex " +
                               std::to_string(v) + " (please report)",
                           file);
    t_edge[pivot[v]] = is_canonical(cj) ? Tj.t : Tj.inverse().t;
  }
  for (int v : roots) {
    const Transition H = holonomy(v);
    if (!H.is_identity())
      defect(ExitCode::parametrization,
             "the component containing vertex " + std::to_string(v) +
                 " is closed and has no cone, and its transitions cannot be made exactly "
                 "consistent (the holonomy around vertex " + std::to_string(v) +
                 " stays rotation " + std::to_string(H.r) + ", translation (" +
                 format_double(H.t.u) + ", " + format_double(H.t.v) +
                 ")); this happens when the rotations around a handle do not close up: "
                 "re-parametrize the mesh");
  }
  // ---- 5a. boundary and feature edges: which are aligned (checked on the input UVs)
  S.edge_is_feature.assign(ne, 0);
  if (!mesh.feature_edges.empty()) {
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
      S.edge_is_feature[it->second] = 1;
    }
  }
  const double bnd_tol_abs = opt.boundary_tolerance * extent;
  struct Aligned { int h; int axis; };
  std::vector<Aligned> aligned;
  for (int e = 0; e < ne; ++e) {
    const int h = conn.edge_halfedge[e];
    if (conn.twin[h] >= 0 && !S.edge_is_feature[e]) continue;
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
  if (!R.unaligned_edges.empty() && !opt.allow_unaligned_boundary) {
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
                    " boundary) are not on a u- or v-iso-line within " + fmt(opt.boundary_tolerance) +
                    " x UV extent = " + fmt(bnd_tol_abs) + ": ";
    for (size_t i = 0; i < sorted.size() && i < 10; ++i) {
      const int h = conn.edge_halfedge[sorted[i]];
      const Vec2 d = uv_in[next_halfedge(h)] - uv_in[h];
      if (i) s += "; ";
      s += std::string(conn.twin[h] < 0 ? "boundary" : "feature") + " edge " + edge_name(mesh, h) +
           " (" + mesh.describe_face(h / 3) + ") du " + fmt(d.u) + " dv " + fmt(d.v) +
           ", misalignment " + fmt(mis_of(sorted[i])) + " (relative " +
           fmt(mis_of(sorted[i]) / extent) + ")";
    }
    if (sorted.size() > 10) s += "; ...";
    s += "; tmq-repair re-aligns it (solved again on the map's own field, cones kept), or "
         "re-parametrize with the boundary aligned to iso-lines (e.g. tmq-param, which "
         "constrains boundary and feature edges), or pass --allow-unaligned-boundary to "
         "only report it";
    defect(ExitCode::parametrization, s);
  }

  // ---- 4 + 5b. corner UVs from one reference corner per vertex, then exact
  // snapping of the aligned edges. Re-runnable: the repair below changes
  // translations and runs it again.
  std::vector<Vec2> ref(nv);
  std::vector<char> ref_fixed(nv, 0);
  std::vector<Vec2>& uv = mesh.uvs;
  auto propagate = [&](int v) {
    const int n = fans.size(v);
    const int* fh = fans.of(v);
    Vec2 p = ref[v];
    uv[fh[0]] = p;
    for (int i = 0; i + 1 < n; ++i) {
      p = trans(prev_halfedge(fh[i])).apply(p);
      uv[fh[i + 1]] = p;
    }
  };
  std::vector<char> in_constraint(nv, 0);
  for (const Aligned& al : aligned) {
    in_constraint[vertex_at(mesh, al.h)] = 1;
    in_constraint[vertex_at(mesh, next_halfedge(al.h))] = 1;
  }
  // coordinate X of T(ref) = s * ref[axis'] + t[X]
  auto coord = [](const Transition& T, int X, int& sg, int& ax, double& o) {
    switch (T.r) {
      case 0: sg = 1; ax = X; break;
      case 1: sg = X == 0 ? -1 : 1; ax = 1 - X; break;
      case 2: sg = -1; ax = X; break;
      default: sg = X == 0 ? 1 : -1; ax = 1 - X; break;
    }
    o = T.t[X];
  };
  // A constraint that cannot hold with the current translations.
  struct Conflict {
    size_t index;   // in `aligned`
    int node;       // (vertex, axis) node of its corner a
    double amount;  // cycle: the shift around the loop; tie: the difference of the two values
    bool cycle;
    std::string text;
  };
  std::vector<int> node_root(2 * nv, -1);
  // Fills `conflicts`; with all_events also the tie / loop equations that hold.
  auto place_and_snap = [&](std::vector<Conflict>& conflicts, bool all_events = false) {
    conflicts.clear();
    for (int v = 0; v < nv; ++v) {
      if (conn.vertex_halfedge[v] < 0) continue;
      if (!conn.vertex_on_boundary[v] && S.fan_rotation[v] != 0) {
        ref[v] = fixed_point(holonomy(v));
        ref_fixed[v] = 1;
      } else {
        ref[v] = round_to(uv_in[conn.vertex_halfedge[v]], g);
      }
      propagate(v);
    }
    if (aligned.empty()) return;
    // corner transitions from the reference chart: P[corner]
    std::vector<Transition> P(nh);
    for (int v = 0; v < nv; ++v) {
      if (!in_constraint[v]) continue;
      const int n = fans.size(v);
      const int* fh = fans.of(v);
      Transition T;
      P[fh[0]] = T;
      for (int i = 0; i + 1 < n; ++i) {
        T = T.then(trans(prev_halfedge(fh[i])));
        P[fh[i + 1]] = T;
      }
    }
    AxisUnionFind uf(2 * nv);
    std::vector<char> has_fixed(2 * nv, 0);
    std::vector<double> fixed_val(2 * nv, 0);
    auto fix_root = [&](int root, double value, size_t index, int node) {
      if (has_fixed[root] && (fixed_val[root] != value || all_events)) {
        const int h = aligned[index].h;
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
      if (in_constraint[v] && ref_fixed[v])
        for (int ax = 0; ax < 2; ++ax) {
          has_fixed[2 * v + ax] = 1;
          fixed_val[2 * v + ax] = ref[v][ax];
        }
    for (size_t i = 0; i < aligned.size(); ++i) {
      const Aligned& al = aligned[i];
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
      if (!in_constraint[v]) continue;
      for (int ax = 0; ax < 2; ++ax) {
        int sg;
        double o;
        const int r = uf.find(2 * v + ax, sg, o);
        node_root[2 * v + ax] = r;
        if (ref_fixed[v]) continue;
        const double xr = has_fixed[r] ? fixed_val[r] : ref[r / 2][r % 2];
        ref[v][ax] = sg * xr + o;
      }
    }
    for (int v = 0; v < nv; ++v)
      if (in_constraint[v] && !ref_fixed[v]) propagate(v);
  };

  // Repair of conflicts. Rounding the translations to the grid can leave a
  // closed iso-line (a boundary loop around a handle or hole, say) shifted by
  // a few grid steps when it comes round, or two cones on one iso-line a few
  // steps apart. A "slide" along a path of interior edges from a vertex of the
  // conflict to another sink (cone or boundary vertex) adds a translation
  // delta to every transition crossing the path from its right to its left
  // side (transported along the path): every vertex inside the path keeps its
  // holonomy exactly, only the path's two ends (sinks) see the change, and the
  // faces along the path stretch by delta. delta is solved exactly from the
  // (linear, +-1 / +-1/2) effect measured with unit trials.
  auto halfedge_from_to = [&](int a, int b) {
    for (int i = 0; i < fans.size(a); ++i) {
      const int h = fans.of(a)[i];
      if (vertex_at(mesh, next_halfedge(h)) == b) return h;
    }
    return -1;
  };
  // Adds delta (in the chart of the left face of the path's first edge) along `path`.
  auto slide = [&](const std::vector<int>& path, Vec2 delta) {
    for (size_t i = 0; i + 1 < path.size(); ++i) {
      const int hl = halfedge_from_to(path[i], path[i + 1]);  // in the left face
      const int hr = conn.twin[hl];                           // right face -> left face
      const int e = conn.edge_of[hl];
      if (hr == conn.edge_halfedge[e]) t_edge[e] = t_edge[e] + delta;
      else t_edge[e] = t_edge[e] - rotate(delta, rot[hl]);
      if (i + 2 < path.size()) {
        // transport delta from left(e_i) to left(e_{i+1}) clockwise around path[i+1]:
        // the ccw composite C from left(e_{i+1}) to left(e_i), inverted
        const int p = path[i + 1];
        const int h_out = halfedge_from_to(p, path[i + 2]);
        Transition C;
        int h = h_out;
        while (h / 3 != hl / 3) {
          C = C.then(trans(prev_halfedge(h)));
          h = conn.twin[prev_halfedge(h)];
        }
        delta = C.inverse().apply_vector(delta);
      }
    }
  };
  std::vector<Conflict> conflicts;
  place_and_snap(conflicts);
  std::vector<char> class_done(2 * nv, 0);
  // Tries one slide for conflict cf; true if applied (then re-run place_and_snap).
  auto try_repair = [&](const Conflict cf) -> bool {
    const int root = node_root[cf.node];
    std::vector<char> in_class(nv, 0);
    for (int n = 0; n < 2 * nv; ++n)
      if (node_root[n] == root) in_class[n / 2] = 1;
    int start = -1;
    for (int v = 0; v < nv && start < 0; ++v)
      if (in_class[v] && is_sink[v]) start = v;
    if (start < 0) return false;
    // BFS through vertices outside every constraint to the best sink outside the class
    std::vector<int> from(nv, -2);
    std::vector<int> q{start};
    from[start] = -1;
    int best = -1, best_prio = 9;
    for (size_t head = 0; head < q.size() && best_prio > 0; ++head) {
      const int v = q[head];
      const int n = fans.size(v);
      const int crossings = conn.vertex_on_boundary[v] ? n - 1 : n;
      for (int i = 0; i < crossings; ++i) {
        const int w = vertex_at(mesh, prev_halfedge(fans.of(v)[i]));
        if (from[w] != -2 || in_class[w]) continue;
        from[w] = v;
        if (is_sink[w]) {
          const int prio = !in_constraint[w] ? 0 : class_done[node_root[2 * w]] || class_done[node_root[2 * w + 1]] ? 2 : 1;
          if (prio < best_prio) best = w, best_prio = prio;
          continue;  // paths end at sinks
        }
        if (!in_constraint[w]) q.push_back(w);
      }
    }
    if (best < 0) return false;
    std::vector<int> path;
    for (int v = best; v >= 0; v = from[v]) path.push_back(v);
    std::reverse(path.begin(), path.end());
    // measure the effect of unit slides on this conflict's amount
    const std::vector<Vec2> saved = t_edge;
    auto amount_after = [&](Vec2 d, bool& found) {
      t_edge = saved;
      slide(path, d);
      std::vector<Conflict> c2;
      place_and_snap(c2);
      for (const Conflict& x : c2)
        if (x.index == cf.index) {
          found = true;
          return x.amount;
        }
      found = false;
      return 0.0;
    };
    bool fu, fv;
    const double au = amount_after({g, 0}, fu), av = amount_after({0, g}, fv);
    const double cu = fu ? (au - cf.amount) / g : -cf.amount / g;
    const double cv = fv ? (av - cf.amount) / g : -cf.amount / g;
    Vec2 d{};
    bool ok = false;
    for (int ax = 0; ax < 2 && !ok; ++ax) {
      const double c = ax == 0 ? cu : cv;
      if (c == 0) continue;
      const double k = -cf.amount / c / g;  // number of grid steps
      if (k == std::nearbyint(k)) {
        d[ax] = k * g;
        ok = true;
      }
    }
    t_edge = saved;
    if (!ok) return false;
    slide(path, d);
    class_done[root] = 1;
    return true;
  };
  if (!conflicts.empty()) {
    std::vector<char> hopeless(aligned.size(), 0);
    // one slide per conflict, in order; coupled conflicts (one slide undoing
    // another) are left to the joint solve below, so the rounds are bounded
    const int max_rounds = 2 * static_cast<int>(conflicts.size()) + 2;
    for (int round = 0; round < max_rounds; ++round) {
      const Conflict* next = nullptr;
      for (const Conflict& c : conflicts)
        if (!hopeless[c.index]) {
          next = &c;
          break;
        }
      if (!next) break;
      const Conflict cf = *next;
      if (!try_repair(cf)) hopeless[cf.index] = 1;
      place_and_snap(conflicts);
    }
  }

  // Coupled conflicts (cones tied by several feature lines, say): slides
  // between every sink of a conflict's class and its nearest other sink,
  // their effects on all conflicts measured (exact: multiples of 1/2 grid
  // step per step), and the small system solved exactly for integer steps.
  for (int pass = 0; pass < 3 && !conflicts.empty() && conflicts.size() <= 400; ++pass) {
    std::vector<char> involved(nv, 0);
    for (const Conflict& cf : conflicts) {
      const int root = node_root[cf.node];
      std::vector<int> q;
      std::vector<char> seen(nv, 0);
      bool has_sink = false;
      for (int n = 0; n < 2 * nv; ++n)
        if (node_root[n] == root) {
          if (is_sink[n / 2]) involved[n / 2] = 1, has_sink = true;
          if (!seen[n / 2]) seen[n / 2] = 1, q.push_back(n / 2);
        }
      if (has_sink) continue;
      // a closed loop through constrained vertices only: the sinks nearest to it
      int found = 0;
      for (size_t head = 0; head < q.size() && found < 6; ++head) {
        const int v = q[head];
        const int n = fans.size(v);
        const int crossings = conn.vertex_on_boundary[v] ? n - 1 : n;
        for (int i = 0; i < crossings && found < 6; ++i) {
          const int w = vertex_at(mesh, prev_halfedge(fans.of(v)[i]));
          if (seen[w]) continue;
          seen[w] = 1;
          if (is_sink[w]) {
            involved[w] = 1;
            ++found;
          } else {
            q.push_back(w);
          }
        }
      }
    }
    std::vector<std::vector<int>> paths;
    std::vector<std::pair<int, int>> used_pairs;
    for (int sv = 0; sv < nv; ++sv) {
      if (!involved[sv]) continue;
      // up to 3 slides from sv, to its nearest sinks (each pair once)
      std::vector<int> from(nv, -2);
      std::vector<int> q{sv};
      from[sv] = -1;
      std::vector<int> found;
      for (size_t head = 0; head < q.size() && found.size() < 3; ++head) {
        const int v = q[head];
        const int n = fans.size(v);
        const int crossings = conn.vertex_on_boundary[v] ? n - 1 : n;
        for (int i = 0; i < crossings && found.size() < 3; ++i) {
          const int w = vertex_at(mesh, prev_halfedge(fans.of(v)[i]));
          if (from[w] != -2) continue;
          from[w] = v;
          if (is_sink[w]) {
            const std::pair<int, int> pr{std::min(sv, w), std::max(sv, w)};
            if (std::find(used_pairs.begin(), used_pairs.end(), pr) == used_pairs.end()) {
              found.push_back(w);
              used_pairs.push_back(pr);
            }
            continue;
          }
          q.push_back(w);  // through feature vertices too: their effect is measured
        }
      }
      for (int best : found) {
        std::vector<int> path;
        for (int v = best; v >= 0; v = from[v]) path.push_back(v);
        std::reverse(path.begin(), path.end());
        paths.push_back(std::move(path));
      }
    }
    if (paths.empty()) break;
    // every tie / loop equation is a row, also those that hold now
    std::vector<Conflict> events;
    place_and_snap(events, true);
    const size_t m = events.size(), ncol = 2 * paths.size();
    if (m > 2000) break;
    std::vector<std::pair<size_t, bool>> keys;
    for (const Conflict& cf : events) keys.push_back({cf.index, cf.cycle});
    auto amounts = [&](const std::vector<Conflict>& cs) {
      std::vector<double> a(m, 0);
      size_t r = 0;
      for (const Conflict& c : cs) {  // same order as `events` (same union-find structure)
        while (r < m && keys[r] != std::make_pair(c.index, c.cycle)) ++r;
        if (r < m) a[r++] = c.amount;
      }
      return a;
    };
    const std::vector<double> a0 = amounts(events);
    const std::vector<Vec2> saved = t_edge;
    // integer matrix: 2 x (change of amount per grid step)
    std::vector<std::vector<long long>> A(m, std::vector<long long>(ncol + 1, 0));
    bool exact = true;
    for (size_t j = 0; j < ncol && exact; ++j) {
      t_edge = saved;
      slide(paths[j / 2], j % 2 == 0 ? Vec2{g, 0} : Vec2{0, g});
      std::vector<Conflict> c2;
      place_and_snap(c2, true);
      const std::vector<double> a1 = amounts(c2);
      for (size_t r = 0; r < m; ++r) {
        const double x = 2 * (a1[r] - a0[r]) / g;
        if (x != std::nearbyint(x) || std::fabs(x) > 64) exact = false;
        A[r][j] = static_cast<long long>(x);
      }
    }
    t_edge = saved;
    for (size_t r = 0; r < m && exact; ++r) {
      const double b = -2 * a0[r] / g;  // A k = b  with k in grid steps
      if (b != std::nearbyint(b) || std::fabs(b) > 1e12) exact = false;
      A[r][ncol] = static_cast<long long>(b);
    }
    if (!exact) break;
    // exact Gauss-Jordan elimination over the rationals (fraction-free rows)
    std::vector<int> pivot_col(m, -1);
    bool overflow = false;
    size_t rank = 0;
    for (size_t col = 0; col < ncol && rank < m && !overflow; ++col) {
      size_t pr = m;
      for (size_t r = rank; r < m; ++r)  // prefer a unit pivot
        if (A[r][col] != 0 && (pr == m || std::llabs(A[r][col]) < std::llabs(A[pr][col]))) pr = r;
      if (pr == m) continue;
      std::swap(A[pr], A[rank]);
      for (size_t r = 0; r < m; ++r) {
        if (r == rank || A[r][col] == 0) continue;
        const long long f = A[r][col], pv = A[rank][col];
        long long gg = 0;
        for (size_t c = 0; c <= ncol; ++c) {
          long long x, y, z;
          if (__builtin_mul_overflow(A[r][c], pv, &x) || __builtin_mul_overflow(A[rank][c], f, &y) ||
              __builtin_sub_overflow(x, y, &z)) {
            overflow = true;
            break;
          }
          A[r][c] = z;
          gg = std::gcd(gg, std::llabs(z));
        }
        if (gg > 1)
          for (size_t c = 0; c <= ncol; ++c) A[r][c] /= gg;
      }
      pivot_col[rank] = static_cast<int>(col);
      ++rank;
    }
    if (overflow) break;
    bool solvable = true;
    for (size_t r = rank; r < m; ++r)
      if (A[r][ncol] != 0) solvable = false;  // inconsistent
    // Integer steps: rows read pv k_pivot + sum a_f k_free = b. Choose the free
    // steps in {0, 1} so that every row with |pv| = 2 has the right parity
    // (a system over GF(2)); rows with |pv| = 1 are always whole.
    std::vector<long long> k(ncol, 0);
    if (solvable) {
      std::vector<char> is_pivot(ncol, 0);
      for (size_t r = 0; r < rank; ++r) is_pivot[pivot_col[r]] = 1;
      std::vector<size_t> free_cols;
      for (size_t c = 0; c < ncol; ++c)
        if (!is_pivot[c]) free_cols.push_back(c);
      std::vector<std::vector<char>> G;  // parity rows: bits of free columns + rhs
      for (size_t r = 0; r < rank && solvable; ++r) {
        const long long pv = std::llabs(A[r][pivot_col[r]]);
        if (pv == 1) continue;
        if (pv != 2) {
          solvable = false;
          break;
        }
        std::vector<char> row(free_cols.size() + 1, 0);
        for (size_t i = 0; i < free_cols.size(); ++i) row[i] = static_cast<char>(A[r][free_cols[i]] & 1);
        row.back() = static_cast<char>(A[r][ncol] & 1);
        G.push_back(std::move(row));
      }
      std::vector<int> gp;  // pivot column of each reduced parity row
      size_t gr = 0;
      for (size_t c = 0; c < free_cols.size() && gr < G.size(); ++c) {
        size_t pr = gr;
        while (pr < G.size() && !G[pr][c]) ++pr;
        if (pr == G.size()) continue;
        std::swap(G[pr], G[gr]);
        for (size_t r = 0; r < G.size(); ++r)
          if (r != gr && G[r][c])
            for (size_t i = 0; i <= free_cols.size(); ++i) G[r][i] ^= G[gr][i];
        gp.push_back(static_cast<int>(c));
        ++gr;
      }
      for (size_t r = gr; r < G.size(); ++r)
        if (G[r].back()) solvable = false;  // parity cannot be met
      if (solvable) {
        for (size_t r = 0; r < gr; ++r) k[free_cols[gp[r]]] = G[r].back();
        for (size_t r = 0; r < rank && solvable; ++r) {
          long long rhs = A[r][ncol];
          for (size_t c : free_cols) rhs -= A[r][c] * k[c];
          const long long pv = A[r][pivot_col[r]];
          if (rhs % pv != 0) {
            solvable = false;  // not a whole number of grid steps
          } else {
            k[pivot_col[r]] = rhs / pv;
          }
        }
      }
    }
    if (!solvable) break;
    for (size_t j = 0; j < ncol; ++j)
      if (k[j] != 0) slide(paths[j / 2], j % 2 == 0 ? Vec2{k[j] * g, 0} : Vec2{0, k[j] * g});
    place_and_snap(conflicts);
  }
  place_and_snap(conflicts);  // the state after the last trial
  if (!conflicts.empty()) {
    std::string s = "boundary/feature iso-lines cannot be made exact: ";
    for (size_t i = 0; i < conflicts.size() && i < 10; ++i) s += (i ? "; " : "") + conflicts[i].text;
    if (conflicts.size() > 10) s += "; ...";
    s += "; re-parametrize with consistently aligned boundaries and features";
    defect(ExitCode::parametrization, s);
  }

  // displacement
  for (int c = 0; c < nh; ++c) R.max_uv_displacement = std::max(R.max_uv_displacement, norm(uv[c] - uv_in[c]));

  // transitions per halfedge, seam residual after
  S.transition.assign(nh, Transition{});
  for (int h = 0; h < nh; ++h) {
    const int t = conn.twin[h];
    if (t < 0) continue;
    S.transition[h] = trans(h);
    const Transition& T = S.transition[h];
    R.seam_residual_after = std::max({R.seam_residual_after, norm(T.apply(uv[h]) - uv[next_halfedge(t)]),
                                      norm(T.apply(uv[next_halfedge(h)]) - uv[t])});
  }

  // ---- 7. folds (exact orientation); zero-area triangles are accepted
  std::vector<int> folded, degenerate, collapsed;
  for (int f = 0; f < nf; ++f) {
    const int o = orient2d(uv[3 * f], uv[3 * f + 1], uv[3 * f + 2]);
    if (o < 0) {
      folded.push_back(f);
      ++R.num_folded_faces;
    } else if (o == 0) {
      degenerate.push_back(f);
      ++R.num_degenerate_faces;
      if (uv[3 * f] == uv[3 * f + 1] && uv[3 * f] == uv[3 * f + 2]) collapsed.push_back(f);
    }
  }

  // ---- 6. classification, Poincaré–Hopf (corner angles: uv_corners.h)
  std::vector<double> angle_sum(nv, 0);
  for (int c = 0; c < nh; ++c) {
    const Vec2 p = uv[c];
    double a = 0;
    if (uv_corner_angle(uv[next_halfedge(c)] - p, uv[prev_halfedge(c)] - p, a))
      angle_sum[vertex_at(mesh, c)] += a;
  }
  S.vertex_kind.assign(nv, VertexKind::regular);
  S.vertex_valence.assign(nv, 0);
  int ph = 0;
  for (int v = 0; v < nv; ++v) {
    if (conn.vertex_halfedge[v] < 0) continue;
    const int k = static_cast<int>(std::lround(angle_sum[v] / (kPi / 2)));
    S.vertex_valence[v] = k;
    if (conn.vertex_on_boundary[v]) {
      S.vertex_kind[v] = k == 2 ? VertexKind::boundary : VertexKind::boundary_corner;
      ph += 2 - k;
    } else {
      S.vertex_kind[v] = k == 4 ? VertexKind::regular : VertexKind::cone;
      ph += 4 - k;
      if (((S.fan_rotation[v] + k) % 4 + 4) % 4 != 0) ++R.holonomy_valence_mismatches;
    }
  }
  const int used = nv - count_isolated_vertices(mesh);
  R.poincare_hopf_sum = ph;
  R.poincare_hopf_expected = 4 * (used - ne + nf);

  if (!collapsed.empty()) {
    std::string s = "UV triangles collapsed to a point: " + std::to_string(collapsed.size()) +
                    " face(s) have three equal corner UVs, so the angles at their vertices (the "
                    "valences) are undetermined: ";
    for (size_t i = 0; i < collapsed.size() && i < 20; ++i)
      s += (i ? ", " : "") + mesh.describe_face(collapsed[i]);
    if (collapsed.size() > 20) s += ", ...";
    s += "; zero-area triangles that are segments (strips of width 0) are accepted, points "
         "(two such strips crossing) are not";
    defect(ExitCode::parametrization, s);
  }
  if (!folded.empty() && !opt.allow_folds) {
    std::string s = "folded UV triangles: " + std::to_string(folded.size()) + " of " +
                    std::to_string(nf) + " faces have a negative signed UV area: ";
    for (size_t i = 0; i < folded.size() && i < 20; ++i) s += (i ? ", " : "") + mesh.describe_face(folded[i]);
    if (folded.size() > 20) s += ", ...";
    if (2 * folded.size() > static_cast<size_t>(nf))
      s += "; most faces are folded: the UV map seems mirrored (negate one UV coordinate)";
    s += "; repair them with tmq-repair (removes folds locally, keeping cones, transitions and seams) or "
         "re-parametrize with tmq-param (tmq-metrics input --allow-folds only reports them)";
    defect(ExitCode::parametrization, s);
  }
  if (folded.empty() && collapsed.empty() && R.poincare_hopf_sum != R.poincare_hopf_expected)
    defect(ExitCode::parametrization,
           "the UV angle sums fail the Poincare-Hopf check: sum of (4 - valence) over interior and "
           "(2 - valence) over boundary vertices is " + std::to_string(R.poincare_hopf_sum) +
               ", expected 4 x Euler characteristic = " + std::to_string(R.poincare_hopf_expected) +
               " (a broken parametrization)");
  S.folded_faces = std::move(folded);
  S.degenerate_faces = std::move(degenerate);
  S.mesh = std::move(mesh);
  S.conn = conn;
  return S;
}

}  // namespace tmq
