#include "tools/embed/patch_param.h"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "formats/errors.h"

namespace tmq::embed {
namespace {

[[noreturn]] void fail(int p, const std::string& m) {
  throw AlgorithmError("parametrizing patch " + std::to_string(p) + " onto its rectangle: " + m);
}

}  // namespace

SplitCharts split_charts(const SeamlessMesh& M, const SplitMesh& S) {
  SplitCharts c;
  const size_t SF = S.mesh.faces.size();
  c.face_uv.resize(SF);
  for (size_t f = 0; f < SF; ++f) {
    const int g = S.face_origin[f];
    const auto& gv = M.mesh.faces[g];
    const Vec3 p0 = M.mesh.positions[gv[0]];
    const Vec3 e1 = M.mesh.positions[gv[1]] - p0, e2 = M.mesh.positions[gv[2]] - p0;
    const Vec2 u0 = M.uv(3 * g), d1 = M.uv(3 * g + 1) - u0, d2 = M.uv(3 * g + 2) - u0;
    const double a = dot(e1, e1), b = dot(e1, e2), cc = dot(e2, e2), det = a * cc - b * b;
    for (int k = 0; k < 3; ++k) {
      const int v = S.mesh.faces[f][k];
      int corner = -1;
      for (int j = 0; j < 3; ++j)
        if (gv[j] == v) corner = j;
      if (corner >= 0) {
        c.face_uv[f][k] = M.uv(3 * g + corner);
      } else if (det > 1e-14 * a * cc && det > 0) {
        // barycentric coordinates of the 3D position in the input face's plane
        const Vec3 d = S.mesh.positions[v] - p0;
        const double r1 = dot(d, e1), r2 = dot(d, e2);
        const double l1 = (cc * r1 - b * r2) / det, l2 = (a * r2 - b * r1) / det;
        c.face_uv[f][k] = u0 + l1 * d1 + l2 * d2;
      } else {
        c.face_uv[f][k] = u0 + (1.0 / 3) * (d1 + d2);  // a degenerate input face: its centroid
      }
    }
  }
  // parametric length of every arc edge, measured in the lowest split face that has it
  std::map<std::pair<int, int>, double> edge_length;
  for (const auto& vs : S.arc_vertices)
    for (size_t i = 1; i < vs.size(); ++i) edge_length.emplace(std::minmax(vs[i - 1], vs[i]), -1.0);
  for (size_t f = 0; f < SF; ++f)
    for (int k = 0; k < 3; ++k) {
      const int u = S.mesh.faces[f][k], w = S.mesh.faces[f][(k + 1) % 3];
      auto it = edge_length.find(std::minmax(u, w));
      if (it != edge_length.end() && it->second < 0) it->second = norm(c.face_uv[f][(k + 1) % 3] - c.face_uv[f][k]);
    }
  for (size_t a = 0; a < S.arc_vertices.size(); ++a) {
    const auto& vs = S.arc_vertices[a];
    std::vector<double> acc{0};
    for (size_t i = 1; i < vs.size(); ++i) {
      const double l = vs[i] == vs[i - 1] ? 0 : edge_length.at(std::minmax(vs[i - 1], vs[i]));
      if (l < 0) throw AlgorithmError("the split mesh has no face along arc " + std::to_string(a));
      acc.push_back(acc.back() + l);
    }
    if (!(acc.back() > 0))
      for (size_t i = 0; i < acc.size(); ++i) acc[i] = static_cast<double>(i);
    c.arc_length.push_back(std::move(acc));
  }
  return c;
}

PatchParam parametrize_patch(const SplitMesh& S, const SplitCharts& C, const Layout& L, int patch, bool solve_inside) {
  PatchParam out;
  const LayoutPatch& P = L.patches[patch];
  // ---- local vertices: one per split-mesh vertex and sheet of the patch there. A patch may
  // touch itself (next to a cone of valence 1 or 2 two of its corners are one node, and an arc
  // can have the patch on both sides): its triangles are cut along every arc of its sides, so
  // that it is a disk whose boundary runs once round the rectangle. The corners of the
  // triangles at one vertex are one local vertex where they are joined across edges that are
  // no arc edge.
  const auto& PF = S.patch_faces[patch];
  const int T = static_cast<int>(PF.size());
  std::map<std::pair<int, int>, int> tri_at;  // directed edge (global) -> local triangle
  for (int t = 0; t < T; ++t)
    for (int k = 0; k < 3; ++k) tri_at[{S.mesh.faces[PF[t]][k], S.mesh.faces[PF[t]][(k + 1) % 3]}] = t;
  std::set<std::pair<int, int>> arc_edge;  // undirected
  for (int s = 0; s < 4; ++s)
    for (const LayoutHalfArc& h : P.sides[s]) {
      const std::vector<int>& vs = S.arc_vertices[h.arc];
      for (size_t i = 1; i < vs.size(); ++i) arc_edge.insert(std::minmax(vs[i - 1], vs[i]));
    }
  std::vector<int> root(3 * T);
  for (int i = 0; i < 3 * T; ++i) root[i] = i;
  auto find = [&](int x) {
    while (root[x] != x) x = root[x] = root[root[x]];
    return x;
  };
  auto corner_at = [&](int t, int g) {
    for (int k = 0; k < 3; ++k)
      if (S.mesh.faces[PF[t]][k] == g) return 3 * t + k;
    return -1;
  };
  for (int t = 0; t < T; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = S.mesh.faces[PF[t]][k], b = S.mesh.faces[PF[t]][(k + 1) % 3];
      if (arc_edge.count(std::minmax(a, b))) continue;
      auto it = tri_at.find({b, a});
      if (it == tri_at.end()) continue;
      for (int g : {a, b}) {
        const int x = find(3 * t + (g == a ? k : (k + 1) % 3)), y = find(corner_at(it->second, g));
        if (x != y) root[std::max(x, y)] = std::min(x, y);
      }
    }
  std::vector<int> local_of(3 * T, -1);  // per corner 3t+k: its local vertex
  for (int i = 0; i < 3 * T; ++i) {
    const int r = find(i);
    if (local_of[r] < 0) {
      local_of[r] = static_cast<int>(out.pos.size());
      const int g = S.mesh.faces[PF[i / 3]][i % 3];
      out.pos.push_back(S.mesh.positions[g]);
      out.global.push_back(g);
    }
    local_of[i] = local_of[r];
  }
  for (int t = 0; t < T; ++t) {
    out.tris.push_back({local_of[3 * t], local_of[3 * t + 1], local_of[3 * t + 2]});
    out.tri_origin.push_back(S.face_origin[PF[t]]);
    out.tri_chart.push_back(C.face_uv[PF[t]]);
  }
  const int n0 = static_cast<int>(out.pos.size());
  // ---- boundary on the rectangle: walked counter-clockwise (the patch on the left), so every
  // boundary edge a -> b is an edge of one of its triangles in that direction, which names the
  // sheets of a and b
  std::vector<char> fixed(n0, 0);
  out.uv.assign(n0, Vec2{0, 0});
  out.side_arc.assign(n0, -1), out.side_index.assign(n0, -1);
  out.side_base.assign(n0, Vec2{0, 0}), out.side_dir.assign(n0, Vec2{0, 0});
  auto arc_len = [&](int a) { return static_cast<double>(L.arcs[a].length); };
  const double W = static_cast<double>(P.width), H = static_cast<double>(P.height);
  const Vec2 corner[4] = {{0, 0}, {W, 0}, {W, H}, {0, H}};
  out.corner_local.fill(-1);
  for (int s = 0; s < 4; ++s) {
    const Vec2 e = direction_vector(s);
    double off = 0;
    for (const LayoutHalfArc& h : P.sides[s]) {
      const std::vector<int>& vs = S.arc_vertices[h.arc];
      const std::vector<double>& acc = C.arc_length[h.arc];
      const double len = arc_len(h.arc);
      const int m = static_cast<int>(vs.size());
      if (std::all_of(vs.begin(), vs.end(), [&](int v) { return v == vs[0]; })) {
        // an arc of one point of the surface: only one of length 0 (none in a layout) can be
        if (len != 0) fail(patch, "arc " + std::to_string(h.arc) + " is one point of the surface but has length " + std::to_string(len));
        continue;
      }
      // per position along the side (j = 0 .. m-1): its local vertex
      std::vector<int> at(m, -1);
      auto idx = [&](int j) { return h.forward ? j : m - 1 - j; };
      for (int j = 0; j + 1 < m; ++j) {
        const int a = vs[idx(j)], b = vs[idx(j + 1)];
        if (a == b) continue;
        auto it = tri_at.find({a, b});
        if (it == tri_at.end()) fail(patch, "arc " + std::to_string(h.arc) + " on its side is not on its triangles");
        at[j] = local_of[corner_at(it->second, a)], at[j + 1] = local_of[corner_at(it->second, b)];
      }
      for (int j = 1; j < m; ++j)
        if (at[j] < 0) at[j] = at[j - 1];
      for (int j = m - 2; j >= 0; --j)
        if (at[j] < 0) at[j] = at[j + 1];
      for (int j = 0; j < m; ++j) {
        if (at[j] < 0) fail(patch, "arc " + std::to_string(h.arc) + " on its side is not on its triangles");
        const double r = acc[idx(j)] / acc.back();  // exact 0 and 1 at the ends
        const double t = h.forward ? r : 1 - r;
        out.uv[at[j]] = corner[s] + (off + t * len) * e;
        fixed[at[j]] = 1;
        if (out.side_arc[at[j]] < 0) {
          out.side_arc[at[j]] = h.arc, out.side_index[at[j]] = idx(j);
          out.side_base[at[j]] = corner[s] + (off + (h.forward ? 0 : len)) * e;
          out.side_dir[at[j]] = (h.forward ? len : -len) * e;
        }
      }
      if (off == 0 && out.corner_local[s] < 0) out.corner_local[s] = at[0];
      off += len;
    }
  }
  // ---- split interior edges between two boundary vertices
  for (int round = 0; round < 3; ++round) {
    std::map<std::pair<int, int>, int> tri_of;  // directed edge -> triangle
    for (size_t t = 0; t < out.tris.size(); ++t)
      for (int k = 0; k < 3; ++k) tri_of[{out.tris[t][k], out.tris[t][(k + 1) % 3]}] = static_cast<int>(t);
    bool any = false;
    std::vector<char> dead(out.tris.size(), 0);
    std::vector<std::array<int, 3>> add;
    std::vector<int> add_origin;
    std::vector<std::array<Vec2, 3>> add_chart;
    auto chart = [&](int tt, int v) {
      for (int k = 0; k < 3; ++k)
        if (out.tris[tt][k] == v) return out.tri_chart[tt][k];
      return Vec2{0, 0};
    };
    for (auto& [e, t] : tri_of) {
      const int a = e.first, b = e.second;
      if (a > b || a >= static_cast<int>(fixed.size()) || b >= static_cast<int>(fixed.size()) || !fixed[a] || !fixed[b]) continue;
      auto it = tri_of.find({b, a});
      if (it == tri_of.end()) continue;  // a boundary edge
      const int t2 = it->second;
      if (dead[t] || dead[t2]) continue;
      auto third = [&](int tt, int x, int y) {
        for (int v : out.tris[tt]) if (v != x && v != y) return v;
        return -1;
      };
      const int c = third(t, a, b), d = third(t2, a, b);
      const int m = static_cast<int>(out.pos.size());
      out.pos.push_back(0.5 * (out.pos[a] + out.pos[b]));
      out.global.push_back(-1);
      out.uv.push_back({0, 0});
      fixed.push_back(0);
      out.side_arc.push_back(-1), out.side_index.push_back(-1);
      out.side_base.push_back({0, 0}), out.side_dir.push_back({0, 0});
      dead[t] = dead[t2] = 1;
      const Vec2 ua = chart(t, a), ub = chart(t, b), uc = chart(t, c), um = 0.5 * (ua + ub);
      const Vec2 va = chart(t2, a), vb = chart(t2, b), vd = chart(t2, d), vm = 0.5 * (va + vb);
      add.push_back({a, m, c}), add_origin.push_back(out.tri_origin[t]), add_chart.push_back({ua, um, uc});
      add.push_back({m, b, c}), add_origin.push_back(out.tri_origin[t]), add_chart.push_back({um, ub, uc});
      add.push_back({b, m, d}), add_origin.push_back(out.tri_origin[t2]), add_chart.push_back({vb, vm, vd});
      add.push_back({m, a, d}), add_origin.push_back(out.tri_origin[t2]), add_chart.push_back({vm, va, vd});
      any = true;
    }
    if (!any) break;
    std::vector<std::array<int, 3>> tris;
    std::vector<int> origin;
    std::vector<std::array<Vec2, 3>> charts;
    for (size_t t = 0; t < out.tris.size(); ++t)
      if (!dead[t]) tris.push_back(out.tris[t]), origin.push_back(out.tri_origin[t]), charts.push_back(out.tri_chart[t]);
    for (size_t i = 0; i < add.size(); ++i) tris.push_back(add[i]), origin.push_back(add_origin[i]), charts.push_back(add_chart[i]);
    out.tris = tris;
    out.tri_origin = origin;
    out.tri_chart = charts;
  }
  // ---- mean-value weights in the charts, solve
  const int n = static_cast<int>(out.pos.size());
  std::vector<int> unknown(n, -1);
  int nu = 0;
  for (int v = 0; v < n; ++v)
    if (!fixed[v]) unknown[v] = nu++;
  if (nu > 0 && solve_inside) {
    double scale = 0;
    for (const auto& c : out.tri_chart) scale = std::max(scale, norm(c[1] - c[0]));
    const double tiny = 1e-12 * (scale > 0 ? scale : 1);
    std::map<std::pair<int, int>, double> w;
    for (size_t tt = 0; tt < out.tris.size(); ++tt)
      for (int k = 0; k < 3; ++k) {
        const auto& t = out.tris[tt];
        const auto& c = out.tri_chart[tt];
        const int i = t[k], j = t[(k + 1) % 3], l = t[(k + 2) % 3];
        const Vec2 a = c[(k + 1) % 3] - c[k], b = c[(k + 2) % 3] - c[k];
        const double la = std::max(norm(a), tiny), lb = std::max(norm(b), tiny);
        const double ang = std::atan2(std::fabs(cross(a, b)), dot(a, b));
        const double tn = std::tan(0.5 * std::clamp(ang, 1e-9, M_PI - 1e-9));
        w[{i, j}] += tn / la;
        w[{i, l}] += tn / lb;
      }
    std::vector<Eigen::Triplet<double>> trip;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nu, 2);
    std::vector<double> diag(nu, 0);
    for (auto& [e, wij] : w) {
      const int i = e.first, j = e.second;
      if (unknown[i] < 0) continue;
      diag[unknown[i]] += wij;
      if (unknown[j] >= 0) trip.emplace_back(unknown[i], unknown[j], -wij);
      else rhs(unknown[i], 0) += wij * out.uv[j].u, rhs(unknown[i], 1) += wij * out.uv[j].v;
    }
    for (int i = 0; i < nu; ++i) trip.emplace_back(i, i, diag[i]);
    Eigen::SparseMatrix<double> Amat(nu, nu);
    Amat.setFromTriplets(trip.begin(), trip.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(Amat);
    if (lu.info() != Eigen::Success) fail(patch, "the Laplace system is singular (an interior part touches no boundary)");
    Eigen::MatrixXd x = lu.solve(rhs);
    for (int v = 0; v < n; ++v)
      if (unknown[v] >= 0) out.uv[v] = {x(unknown[v], 0), x(unknown[v], 1)};
  }
  for (const auto& t : out.tris)
    if (cross(out.uv[t[1]] - out.uv[t[0]], out.uv[t[2]] - out.uv[t[0]]) <= 0) ++out.flipped;
  return out;
}

std::array<CornerAngle, 4> patch_corner_angles(const PatchParam& pp, const SplitMesh& S, const LayoutPatch& P) {
  std::array<CornerAngle, 4> out{};
  for (int c = 0; c < 4; ++c) {
    // the corner's own sheet (a patch touching itself has the node at another corner too)
    const int g = S.node_vertex[P.corners[c]], lc = pp.corner_local[c];
    for (size_t t = 0; t < pp.tris.size(); ++t)
      for (int k = 0; k < 3; ++k) {
        const auto& T = pp.tris[t];
        if (lc >= 0 ? T[k] != lc : pp.global[T[k]] != g) continue;
        const Vec3 a = pp.pos[T[(k + 1) % 3]] - pp.pos[T[k]], b = pp.pos[T[(k + 2) % 3]] - pp.pos[T[k]];
        const Vec2 x = pp.tri_chart[t][(k + 1) % 3] - pp.tri_chart[t][k], y = pp.tri_chart[t][(k + 2) % 3] - pp.tri_chart[t][k];
        out[c].surface += std::atan2(norm(cross(a, b)), dot(a, b)) * 180 / M_PI;
        out[c].chart += std::atan2(std::fabs(cross(x, y)), dot(x, y)) * 180 / M_PI;
      }
  }
  return out;
}

}  // namespace tmq::embed
