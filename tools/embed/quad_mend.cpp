#include "tools/embed/quad_mend.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>

namespace tmq::embed {
namespace {

constexpr double kNone = -std::numeric_limits<double>::infinity();

// Point location in one patch map: a bucket grid over its triangles' bounding boxes.
struct Locator {
  const PatchParam* pp = nullptr;
  double W = 1, H = 1;
  int nx = 1, ny = 1;
  std::vector<std::vector<int>> cells;

  Locator(const PatchParam& p, double w, double h) : pp(&p), W(w), H(h) {
    const double n = std::sqrt(static_cast<double>(p.tris.size()) / 2.0) + 1;
    nx = std::clamp(static_cast<int>(n * std::sqrt(W / H)), 1, 512);
    ny = std::clamp(static_cast<int>(n * std::sqrt(H / W)), 1, 512);
    cells.resize(static_cast<size_t>(nx) * ny);
    for (size_t t = 0; t < p.tris.size(); ++t) {
      const Vec2 a = p.uv[p.tris[t][0]], b = p.uv[p.tris[t][1]], c = p.uv[p.tris[t][2]];
      if (!(cross(b - a, c - a) > 0)) continue;
      const int i0 = cx(std::min({a.u, b.u, c.u}) - 1e-9), i1 = cx(std::max({a.u, b.u, c.u}) + 1e-9);
      const int j0 = cy(std::min({a.v, b.v, c.v}) - 1e-9), j1 = cy(std::max({a.v, b.v, c.v}) + 1e-9);
      for (int i = i0; i <= i1; ++i)
        for (int j = j0; j <= j1; ++j) cells[static_cast<size_t>(i) * ny + j].push_back(static_cast<int>(t));
    }
  }
  int cx(double u) const { return std::clamp(static_cast<int>(std::floor(u / W * nx)), 0, nx - 1); }
  int cy(double v) const { return std::clamp(static_cast<int>(std::floor(v / H * ny)), 0, ny - 1); }
  // the triangle with the largest smallest barycentric coordinate of x (as sample_quads picks)
  bool locate(Vec2 x, int* tri, std::array<double, 3>* bary) const {
    double best = kNone;
    for (int t : cells[static_cast<size_t>(cx(x.u)) * ny + cy(x.v)]) {
      const Vec2 a = pp->uv[pp->tris[t][0]], b = pp->uv[pp->tris[t][1]], c = pp->uv[pp->tris[t][2]];
      const double area = cross(b - a, c - a);
      const double l0 = cross(b - x, c - x) / area, l1 = cross(c - x, a - x) / area, l2 = 1 - l0 - l1;
      const double mn = std::min({l0, l1, l2});
      if (mn > best) best = mn, *tri = t, *bary = {l0, l1, l2};
    }
    return best >= -1e-6;
  }
  // triangles whose bounding boxes may meet the box round x of half-size r
  std::vector<int> near(Vec2 x, double r) const {
    std::vector<int> out;
    for (int i = cx(x.u - r); i <= cx(x.u + r); ++i)
      for (int j = cy(x.v - r); j <= cy(x.v + r); ++j) {
        const auto& c = cells[static_cast<size_t>(i) * ny + j];
        out.insert(out.end(), c.begin(), c.end());
      }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }
};

struct Mender {
  QuadMesh& q;
  const SeamlessMesh& M;
  const Layout& L;
  const SplitMesh& S;
  const SplitCharts& C;
  const std::vector<PatchParam>& params;
  const int k;
  std::vector<std::unique_ptr<Locator>> locators;
  std::map<long, Vec2> moved_uv;   // inside a patch: current position in its rectangle
  std::map<long, double> moved_t;  // inside an arc: current fraction
  struct SideUse {
    int patch, side;
    long off;  // in grid steps
    bool forward;
  };
  std::vector<std::vector<SideUse>> arc_uses;  // per arc

  Mender(QuadMesh& qm, const SeamlessMesh& m, const Layout& l, const SplitMesh& s, const SplitCharts& c,
         const std::vector<PatchParam>& p)
      : q(qm), M(m), L(l), S(s), C(c), params(p), k(qm.k), locators(l.patches.size()), arc_uses(l.arcs.size()) {
    for (size_t pi = 0; pi < L.patches.size(); ++pi)
      for (int sd = 0; sd < 4; ++sd) {
        long off = 0;
        for (const LayoutHalfArc& h : L.patches[pi].sides[sd]) {
          arc_uses[h.arc].push_back({static_cast<int>(pi), sd, off, h.forward});
          off += L.arcs[h.arc].length * k;
        }
      }
  }

  const Locator& locator(int p) {
    if (!locators[p])
      locators[p] = std::make_unique<Locator>(params[p], static_cast<double>(L.patches[p].width),
                                              static_cast<double>(L.patches[p].height));
    return *locators[p];
  }

  // ---- where a vertex lies
  struct Site {
    int kind = 0;  // 0 node, 1 arc, 2 patch
    int arc = -1, patch = -1;
    long j = 0, m = 0;  // arc: sample j of m
    long gi = 0, gj = 0;  // patch: grid point
  };
  Site site(long v) const {
    Site s;
    const long NN = static_cast<long>(L.nodes.size());
    const long first_patch_vertex = q.patch_first_vertex.empty() ? static_cast<long>(q.positions.size()) : q.patch_first_vertex[0];
    if (v < NN) return s;
    if (v < first_patch_vertex) {
      s.kind = 1;
      s.arc = static_cast<int>(std::upper_bound(q.arc_first.begin(), q.arc_first.end(), v) - q.arc_first.begin()) - 1;
      s.j = v - q.arc_first[s.arc] + 1;
      s.m = L.arcs[s.arc].length * k;
      return s;
    }
    s.kind = 2;
    s.patch = static_cast<int>(std::upper_bound(q.patch_first_vertex.begin(), q.patch_first_vertex.end(), v) -
                               q.patch_first_vertex.begin()) - 1;
    const long HK1 = L.patches[s.patch].height * k - 1, r = v - q.patch_first_vertex[s.patch];
    s.gi = r / HK1 + 1, s.gj = r % HK1 + 1;
    return s;
  }
  double t_of(long v, const Site& s) const {
    auto it = moved_t.find(v);
    return it != moved_t.end() ? it->second : static_cast<double>(s.j) / static_cast<double>(s.m);
  }
  // the fraction of the arc at its sample j (0 and m: its nodes)
  double t_at(int arc, long j, long m) const {
    if (j <= 0) return 0;
    if (j >= m) return 1;
    const long v = q.arc_first[arc] + j - 1;
    auto it = moved_t.find(v);
    return it != moved_t.end() ? it->second : static_cast<double>(j) / static_cast<double>(m);
  }

  // ---- a quad corner's position in its patch's rectangle, with vertex `cand` at (cand_uv | cand_t)
  Vec2 corner_uv(int qi, int c, long cand, Vec2 cand_uv, double cand_t) const {
    const int p = q.quad_patch[qi];
    const LayoutPatch& P = L.patches[p];
    const long WK = P.width * k, HK = P.height * k;
    static const int di[4] = {0, 1, 1, 0}, dj[4] = {0, 0, 1, 1};
    const long gi = q.quad_cell[qi][0] + di[c], gj = q.quad_cell[qi][1] + dj[c];
    const Vec2 grid{static_cast<double>(gi) / k, static_cast<double>(gj) / k};
    const long v = q.quads[qi][c];
    const Site s = site(v);
    if (s.kind == 0) return grid;
    if (s.kind == 2) {
      if (v == cand) return cand_uv;
      auto it = moved_uv.find(v);
      return it != moved_uv.end() ? it->second : grid;
    }
    const double t = v == cand ? cand_t : t_of(v, s);
    // the side the grid point is on (as sample_quads numbers them) and the offset along it
    int side;
    long o;
    if (gj == 0) side = 0, o = gi;
    else if (gi == WK) side = 1, o = gj;
    else if (gj == HK) side = 2, o = WK - gi;
    else side = 3, o = HK - gj;
    long off = 0;
    for (const LayoutHalfArc& h : P.sides[side]) {
      const long m = L.arcs[h.arc].length * k;
      if (o <= off + m) {
        const double tau = h.forward ? t : 1 - t;
        static const Vec2 corner0[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        const Vec2 c0{corner0[side].u * P.width, corner0[side].v * P.height};
        return c0 + ((static_cast<double>(off) + tau * static_cast<double>(m)) / k) * direction_vector(side);
      }
      off += m;
    }
    return grid;
  }

  // min scaled Jacobian of quad qi with vertex cand moved (kNone: a corner leaves its map or the
  // quad is not strictly convex in its rectangle)
  double quad_quality(int qi, long cand, Vec3 cand_pos, Vec2 cand_uv, double cand_t, int* worst = nullptr,
                      double* bend = nullptr) {
    const int p = q.quad_patch[qi];
    const Locator& loc = locator(p);
    std::array<Vec2, 4> uv;
    std::array<Vec3, 4> x, nm;
    for (int c = 0; c < 4; ++c) {
      uv[c] = corner_uv(qi, c, cand, cand_uv, cand_t);
      const long v = q.quads[qi][c];
      x[c] = v == cand ? cand_pos : q.positions[v];
      int t;
      std::array<double, 3> b;
      if (!loc.locate(uv[c], &t, &b)) return kNone;
      nm[c] = face_normal(M, params[p].tri_origin[t]);
    }
    for (int c = 0; c < 4; ++c)
      if (!(cross(uv[(c + 1) % 4] - uv[c], uv[(c + 3) % 4] - uv[c]) > 0)) return kNone;
    const double s = quad_scaled_jacobian(x, nm, worst);
    if (bend) *bend = s > 0 ? 0 : normals_spread(nm);
    return s;
  }

  // the quads at vertex v
  std::vector<int> quads_at(long v, const Site& s) const {
    std::vector<int> out;
    auto add_cells = [&](int p, long gi, long gj) {
      const long WK = L.patches[p].width * k, HK = L.patches[p].height * k;
      for (long ci = gi - 1; ci <= gi; ++ci)
        for (long cj = gj - 1; cj <= gj; ++cj)
          if (ci >= 0 && cj >= 0 && ci < WK && cj < HK) {
            const int qi = static_cast<int>(q.patch_first_quad[p] + ci * HK + cj);
            for (int c = 0; c < 4; ++c)
              if (q.quads[qi][c] == v) out.push_back(qi);
          }
    };
    if (s.kind == 2) add_cells(s.patch, s.gi, s.gj);
    if (s.kind == 1)
      for (const SideUse& u : arc_uses[s.arc]) {
        const LayoutPatch& P = L.patches[u.patch];
        const long WK = P.width * k, HK = P.height * k;
        const long o = u.off + (u.forward ? s.j : s.m - s.j);
        long gi = 0, gj = 0;
        if (u.side == 0) gi = o, gj = 0;
        else if (u.side == 1) gi = WK, gj = o;
        else if (u.side == 2) gi = WK - o, gj = HK;
        else gi = 0, gj = HK - o;
        add_cells(u.patch, gi, gj);
      }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  double objective(const std::vector<int>& qs, long v, Vec3 pos, Vec2 uv, double t) {
    double mn = std::numeric_limits<double>::infinity();
    for (int qi : qs) {
      mn = std::min(mn, quad_quality(qi, v, pos, uv, t));
      if (mn == kNone) break;
    }
    return mn;
  }

  // moves v to its best candidate when that raises the minimum over its quads; true when moved
  bool improve(long v) {
    const Site s = site(v);
    if (s.kind == 0) return false;
    const std::vector<int> qs = quads_at(v, s);
    if (qs.empty()) return false;
    const double h = 1.0 / k;
    if (s.kind == 2) {
      const Locator& loc = locator(s.patch);
      const PatchParam& pp = params[s.patch];
      auto it = moved_uv.find(v);
      const Vec2 c = it != moved_uv.end() ? it->second : Vec2{static_cast<double>(s.gi) / k, static_cast<double>(s.gj) / k};
      auto place = [&](Vec2 x, Vec3* pos) {
        int t;
        std::array<double, 3> b;
        if (!loc.locate(x, &t, &b)) return false;
        const auto& T = pp.tris[t];
        *pos = b[0] * pp.pos[T[0]] + b[1] * pp.pos[T[1]] + b[2] * pp.pos[T[2]];
        return true;
      };
      const double current = objective(qs, v, q.positions[v], c, 0);
      std::vector<Vec2> cand;
      for (double r : {0.08, 0.16, 0.25, 0.35, 0.45})
        for (int d = 0; d < 16; ++d) cand.push_back(c + (r * h) * Vec2{std::cos(d * M_PI / 8), std::sin(d * M_PI / 8)});
      const double R = 0.5 * h;
      for (int t : loc.near(c, R))
        for (int e = 0; e < 3; ++e) {
          const Vec2 a = pp.uv[pp.tris[t][e]], b = pp.uv[pp.tris[t][(e + 1) % 3]];
          if (norm(a - c) < R) cand.push_back(a);
          const Vec2 ab = b - a;
          const double l2 = dot(ab, ab);
          if (l2 > 0) {
            const double f = std::clamp(dot(c - a, ab) / l2, 0.0, 1.0);
            const Vec2 x = a + f * ab;
            if (norm(x - c) < R) cand.push_back(x);
          }
        }
      double best = current;
      Vec2 best_uv = c;
      Vec3 best_pos = q.positions[v];
      for (const Vec2& x : cand) {
        Vec3 pos;
        if (!place(x, &pos)) continue;
        const double o = objective(qs, v, pos, x, 0);
        if (o > best + 1e-12) best = o, best_uv = x, best_pos = pos;
      }
      if (!(best > current + 1e-12)) return false;
      moved_uv[v] = best_uv;
      q.positions[v] = best_pos;
    } else {
      const double t0 = t_of(v, s), lo = t_at(s.arc, s.j - 1, s.m), hi = t_at(s.arc, s.j + 1, s.m);
      const std::vector<double>& acc = C.arc_length[s.arc];
      std::vector<Vec3> pts;
      for (int x : S.arc_vertices[s.arc]) pts.push_back(S.mesh.positions[x]);
      const double current = objective(qs, v, q.positions[v], Vec2{}, t0);
      std::vector<double> cand;
      for (double f : {0.1, 0.2, 0.35, 0.5, 0.65, 0.8}) cand.push_back(t0 + f * (hi - t0)), cand.push_back(t0 - f * (t0 - lo));
      const double margin = 0.05 * (hi - lo);
      for (double a : acc) {
        const double t = a / acc.back();
        if (t > lo + margin && t < hi - margin) cand.push_back(t);
      }
      double best = current, best_t = t0;
      Vec3 best_pos = q.positions[v];
      for (double t : cand) {
        const Vec3 pos = point_along(pts, acc, t);
        const double o = objective(qs, v, pos, Vec2{}, t);
        if (o > best + 1e-12) best = o, best_t = t, best_pos = pos;
      }
      if (!(best > current + 1e-12)) return false;
      moved_t[v] = best_t;
      q.positions[v] = best_pos;
    }
    for (int qi : qs) {
      int w = 0;
      double b = 0;
      q.min_scaled_jacobian[qi] = quad_quality(qi, -1, Vec3{}, Vec2{}, 0, &w, &b);
      q.worst_corner[qi] = w;
      q.bend[qi] = b;
    }
    return true;
  }
};

}  // namespace

MendStats mend_quads(QuadMesh& q, const SeamlessMesh& M, const Layout& L, const SplitMesh& S, const SplitCharts& C,
                     const std::vector<PatchParam>& params) {
  MendStats st;
  auto fold = [&](size_t i) { return i < q.fold_cell.size() && q.fold_cell[i]; };  // replaced, not mended
  for (size_t i = 0; i < q.quads.size(); ++i)
    if (!(q.min_scaled_jacobian[i] > 0) && !fold(i)) ++st.inverted_before;
  if (st.inverted_before == 0) return st;
  Mender m(q, M, L, S, C, params);
  for (int pass = 0; pass < kMaxMendPasses; ++pass) {
    std::vector<int> bad;
    for (size_t i = 0; i < q.quads.size(); ++i)
      if (!(q.min_scaled_jacobian[i] > 0) && !fold(i)) bad.push_back(static_cast<int>(i));
    if (bad.empty()) break;
    ++st.passes;
    bool any = false;
    for (int qi : bad)
      for (int c = 0; c < 4; ++c)
        if (!(q.min_scaled_jacobian[qi] > 0))
          if (m.improve(q.quads[qi][c])) ++st.moved_vertices, any = true;
    if (!any) break;
  }
  return st;
}

}  // namespace tmq::embed
