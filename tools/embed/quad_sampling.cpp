#include "tools/embed/quad_sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "formats/errors.h"

namespace tmq::embed {
namespace {

[[noreturn]] void fail(const std::string& m) { throw AlgorithmError("sampling the quad mesh: " + m); }

}  // namespace

Vec3 face_normal(const SeamlessMesh& M, int f) {
  const auto& v = M.mesh.faces[f];
  const Vec3 n = cross(M.mesh.positions[v[1]] - M.mesh.positions[v[0]], M.mesh.positions[v[2]] - M.mesh.positions[v[0]]);
  const double l = norm(n);
  return l > 0 ? (1 / l) * n : n;
}

Vec3 point_along(const std::vector<Vec3>& pts, const std::vector<double>& acc, double t) {
  const double s = t * acc.back();
  size_t i = std::upper_bound(acc.begin(), acc.end(), s) - acc.begin();
  if (i == 0) return pts.front();
  if (i >= acc.size()) return pts.back();
  const double seg = acc[i] - acc[i - 1];
  const double u = seg > 0 ? (s - acc[i - 1]) / seg : 0;
  return (1 - u) * pts[i - 1] + u * pts[i];
}

int resolution_for_quads(const Layout& L, long target) {
  long area = 0;
  for (const LayoutPatch& p : L.patches) area += p.width * p.height;
  if (area <= 0 || target <= area) return 1;
  // clamped before the conversion (a huge k is refused by the caller's quad bound)
  return static_cast<int>(std::clamp(std::round(std::sqrt(static_cast<double>(target) / static_cast<double>(area))), 1.0, 1e6));
}

int resolution_for_edge_length(const Layout& L, double h) {
  double len = 0;
  long units = 0;
  for (const LayoutArc& a : L.arcs) {
    for (size_t i = 1; i < a.polyline.size(); ++i) len += norm(a.polyline[i].x - a.polyline[i - 1].x);
    units += a.length;
  }
  if (units == 0 || !(h > 0)) return 1;
  return static_cast<int>(std::clamp(std::round(len / static_cast<double>(units) / h), 1.0, 1e6));
}

double quad_scaled_jacobian(const std::array<Vec3, 4>& x, const std::array<Vec3, 4>& normals, int* worst) {
  // the quad's normal (of its diagonals), oriented as the surface under its corners
  Vec3 n = cross(x[2] - x[0], x[3] - x[1]);
  const Vec3 below = normals[0] + normals[1] + normals[2] + normals[3];
  const double ln = norm(n);
  if (worst) *worst = 0;
  if (!(ln > 0)) return 0;
  n = (dot(n, below) < 0 ? -1 / ln : 1 / ln) * n;
  double msj = 2;
  for (int c = 0; c < 4; ++c) {
    const Vec3 e1 = x[(c + 1) % 4] - x[c], e2 = x[(c + 3) % 4] - x[c];
    const double d = norm(e1) * norm(e2);
    const double sj = d > 0 ? dot(cross(e1, e2), n) / d : 0;
    if (sj < msj) {
      msj = sj;
      if (worst) *worst = c;
    }
  }
  return msj;
}

double normals_spread(const std::array<Vec3, 4>& nm) {
  double bend = 0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) bend = std::max(bend, std::atan2(norm(cross(nm[a], nm[b])), dot(nm[a], nm[b])));
  return bend * 180 / M_PI;
}

QuadMesh sample_quads(const SeamlessMesh& M, const Layout& L, const SplitMesh& S, const SplitCharts& C,
                      const std::vector<PatchParam>& params, int k) {
  QuadMesh q;
  q.k = k;
  // shared samples: nodes, then arc-interior samples
  const int NN = static_cast<int>(L.nodes.size());
  for (int n = 0; n < NN; ++n) q.positions.push_back(S.mesh.positions[S.node_vertex[n]]);
  std::vector<long>& arc_first = q.arc_first;
  arc_first.resize(L.arcs.size());
  for (size_t a = 0; a < L.arcs.size(); ++a) {
    const auto& vs = S.arc_vertices[a];
    std::vector<Vec3> pts;
    for (int v : vs) pts.push_back(S.mesh.positions[v]);
    const std::vector<double>& acc = C.arc_length[a];
    arc_first[a] = static_cast<long>(q.positions.size());
    const long m = L.arcs[a].length * k;
    for (long j = 1; j < m; ++j) q.positions.push_back(point_along(pts, acc, static_cast<double>(j) / static_cast<double>(m)));
  }
  for (size_t p = 0; p < L.patches.size(); ++p) {
    const LayoutPatch& P = L.patches[p];
    const PatchParam& pp = params[p];
    const long WK = P.width * k, HK = P.height * k;
    // locate every sample in the patch's map
    std::vector<int> tri((WK + 1) * (HK + 1), -1);
    std::vector<double> best(tri.size(), -std::numeric_limits<double>::infinity());
    std::vector<std::array<double, 3>> bary(tri.size());
    for (size_t t = 0; t < pp.tris.size(); ++t) {
      const Vec2 a = pp.uv[pp.tris[t][0]], b = pp.uv[pp.tris[t][1]], c = pp.uv[pp.tris[t][2]];
      const double area = cross(b - a, c - a);
      if (!(area > 0)) continue;
      const double x0 = std::min({a.u, b.u, c.u}) * k, x1 = std::max({a.u, b.u, c.u}) * k;
      const double y0 = std::min({a.v, b.v, c.v}) * k, y1 = std::max({a.v, b.v, c.v}) * k;
      const long i0 = std::max(0L, static_cast<long>(std::ceil(x0 - 1e-7))), i1 = std::min(WK, static_cast<long>(std::floor(x1 + 1e-7)));
      const long j0 = std::max(0L, static_cast<long>(std::ceil(y0 - 1e-7))), j1 = std::min(HK, static_cast<long>(std::floor(y1 + 1e-7)));
      for (long i = i0; i <= i1; ++i)
        for (long j = j0; j <= j1; ++j) {
          const Vec2 x{static_cast<double>(i) / k, static_cast<double>(j) / k};
          const double l0 = cross(b - x, c - x) / area, l1 = cross(c - x, a - x) / area, l2 = 1 - l0 - l1;
          const double mn = std::min({l0, l1, l2});
          const long s = i * (HK + 1) + j;
          if (mn > best[s]) best[s] = mn, tri[s] = static_cast<int>(t), bary[s] = {l0, l1, l2};
        }
    }
    q.patch_first_vertex.push_back(static_cast<long>(q.positions.size()));
    q.patch_first_quad.push_back(static_cast<long>(q.quads.size()));
    // sample ids
    auto boundary_id = [&](int side, long o) -> long {  // o in [0, side length * k]
      long off = 0;
      for (const LayoutHalfArc& h : P.sides[side]) {
        const long m = L.arcs[h.arc].length * k;
        if (o <= off + m) {
          long j = h.forward ? o - off : m - (o - off);
          if (j == 0) return L.arcs[h.arc].from;
          if (j == m) return L.arcs[h.arc].to;
          return arc_first[h.arc] + j - 1;
        }
        off += m;
      }
      return -1;
    };
    std::vector<long> id((WK + 1) * (HK + 1), -1);
    std::vector<Vec3> normal(id.size());
    for (long i = 0; i <= WK; ++i)
      for (long j = 0; j <= HK; ++j) {
        const long s = i * (HK + 1) + j;
        if (tri[s] < 0 || best[s] < -1e-6)
          fail("patch " + std::to_string(p) + ": sample (" + std::to_string(i) + ", " + std::to_string(j) +
               ") is outside its map onto the rectangle");
        normal[s] = face_normal(M, pp.tri_origin[tri[s]]);
        long b = -1;
        if (j == 0) b = boundary_id(0, i);
        else if (i == WK) b = boundary_id(1, j);
        else if (j == HK) b = boundary_id(2, WK - i);
        else if (i == 0) b = boundary_id(3, HK - j);
        if (b >= 0) { id[s] = b; continue; }
        if (i == 0 || j == 0 || i == WK || j == HK) fail("patch " + std::to_string(p) + ": a boundary sample is on no arc");
        const auto& t = pp.tris[tri[s]];
        const auto& l = bary[s];
        id[s] = static_cast<long>(q.positions.size());
        q.positions.push_back(l[0] * pp.pos[t[0]] + l[1] * pp.pos[t[1]] + l[2] * pp.pos[t[2]]);
      }
    for (long i = 0; i < WK; ++i)
      for (long j = 0; j < HK; ++j) {
        const long s[4] = {i * (HK + 1) + j, (i + 1) * (HK + 1) + j, (i + 1) * (HK + 1) + j + 1, i * (HK + 1) + j + 1};
        std::array<int, 4> quad;
        std::array<Vec3, 4> x, nm;
        for (int c = 0; c < 4; ++c) {
          quad[c] = static_cast<int>(id[s[c]]);
          x[c] = q.positions[quad[c]];
          nm[c] = normal[s[c]];
        }
        int worst = 0;
        const double msj = quad_scaled_jacobian(x, nm, &worst);
        q.quads.push_back(quad);
        q.quad_patch.push_back(static_cast<int>(p));
        q.min_scaled_jacobian.push_back(msj);
        q.quad_cell.push_back({i, j});
        q.worst_corner.push_back(worst);
        q.bend.push_back(msj > 0 ? 0 : normals_spread(nm));  // only for the message about an inverted quad
      }
  }
  return q;
}

}  // namespace tmq::embed
