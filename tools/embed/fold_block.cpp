#include "tools/embed/fold_block.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "formats/errors.h"

namespace tmq::embed {
namespace {

// (a, b) of a corner's frame -> (i, j) of the patch's grid (real: for w)
std::array<double, 2> to_grid(int corner, double WK, double HK, double a, double b) {
  switch (corner) {
    case 0: return {a, b};
    case 1: return {WK - b, a};
    case 2: return {WK - a, HK - b};
    default: return {b, HK - a};
  }
}

struct Located {
  bool ok = false;
  Vec3 pos;
  Vec3 normal;
};

// The point of the patch's map at x (in its rectangle): the triangle with the largest smallest
// barycentric coordinate of x, as sample_quads picks.
Located locate(const SeamlessMesh& M, const PatchParam& pp, Vec2 x) {
  double best = -std::numeric_limits<double>::infinity();
  int tri = -1;
  std::array<double, 3> l{};
  for (size_t t = 0; t < pp.tris.size(); ++t) {
    const Vec2 a = pp.uv[pp.tris[t][0]], b = pp.uv[pp.tris[t][1]], c = pp.uv[pp.tris[t][2]];
    const double area = cross(b - a, c - a);
    if (!(area > 0)) continue;
    const double l0 = cross(b - x, c - x) / area, l1 = cross(c - x, a - x) / area, l2 = 1 - l0 - l1;
    const double mn = std::min({l0, l1, l2});
    if (mn > best) best = mn, tri = static_cast<int>(t), l = {l0, l1, l2};
  }
  Located r;
  if (tri < 0 || best < -1e-6) return r;
  const auto& t = pp.tris[tri];
  r.ok = true;
  r.pos = l[0] * pp.pos[t[0]] + l[1] * pp.pos[t[1]] + l[2] * pp.pos[t[2]];
  r.normal = face_normal(M, pp.tri_origin[tri]);
  return r;
}

// strictly convex and counter-clockwise in the corner's frame
bool convex(const std::array<Vec2, 4>& x) {
  for (int c = 0; c < 4; ++c)
    if (!(cross(x[(c + 1) % 4] - x[c], x[(c + 2) % 4] - x[(c + 1) % 4]) > 0)) return false;
  return true;
}

}  // namespace

std::vector<FoldCorner> find_fold_corners(const Layout& L) {
  std::vector<FoldCorner> out;
  for (size_t p = 0; p < L.patches.size(); ++p) {
    const LayoutPatch& P = L.patches[p];
    for (int c = 0; c < 4; ++c) {
      const LayoutNode& N = L.nodes[P.corners[c]];
      if (N.kind != LayoutNodeKind::cone || N.valence != 1) continue;
      const auto& in = P.sides[(c + 3) % 4];
      const auto& out_side = P.sides[c];
      if (in.empty() || out_side.empty()) continue;
      if (in.back().arc != out_side.front().arc || in.back().forward == out_side.front().forward) continue;
      out.push_back({static_cast<int>(p), c, P.corners[c]});
    }
  }
  return out;
}

int fold_min_resolution(const Layout& L, const std::vector<FoldCorner>& folds) {
  if (folds.empty()) return 1;
  int k = 2;
  for (size_t i = 0; i < folds.size(); ++i)
    for (size_t j = i + 1; j < folds.size(); ++j) {
      if (folds[i].patch != folds[j].patch) continue;
      // two blocks of 2 x 2 steps in one patch are apart when 4 steps fit along a side between them
      // (adjacent corners cannot both be folds: an arc is on at most two sides)
      const LayoutPatch& P = L.patches[folds[i].patch];
      const long m = std::min(P.width, P.height);
      k = std::max(k, static_cast<int>((4 + m - 1) / m));
    }
  return k;
}

std::array<long, 2> fold_cell(const LayoutPatch& P, int corner, int k, int a, int b) {
  const double WK = static_cast<double>(P.width) * k, HK = static_cast<double>(P.height) * k;
  long i = std::numeric_limits<long>::max(), j = i;
  for (int da = 0; da <= 1; ++da)
    for (int db = 0; db <= 1; ++db) {
      const auto g = to_grid(corner, WK, HK, a + da, b + db);
      i = std::min(i, std::lround(g[0]));
      j = std::min(j, std::lround(g[1]));
    }
  return {i, j};
}

void mark_fold_cells(QuadMesh& q, const Layout& L, const std::vector<FoldCorner>& folds) {
  q.fold_cell.assign(q.quads.size(), 0);
  for (const FoldCorner& f : folds) {
    const LayoutPatch& P = L.patches[f.patch];
    const long HK = P.height * q.k;
    for (int a = 0; a <= 1; ++a)
      for (int b = 0; b <= 1; ++b) {
        const auto cell = fold_cell(P, f.corner, q.k, a, b);
        q.fold_cell[q.patch_first_quad[f.patch] + cell[0] * HK + cell[1]] = 1;
      }
  }
}

int write_fold_blocks(QuadMesh& q, const SeamlessMesh& M, const Layout& L, const std::vector<PatchParam>& params,
                      const std::vector<FoldCorner>& folds) {
  if (folds.empty()) return 0;
  const int k = q.k;
  std::vector<char> drop_quad(q.quads.size(), 0), drop_vertex(q.positions.size(), 0);
  for (const FoldCorner& f : folds) {
    const LayoutPatch& P = L.patches[f.patch];
    const PatchParam& pp = params[f.patch];
    const long WK = P.width * k, HK = P.height * k;
    const std::string where = "the fold block at node " + std::to_string(f.node) + " (corner " + std::to_string(f.corner) +
                              " of patch " + std::to_string(f.patch) + ")";
    if (WK < 2 || HK < 2) throw AlgorithmError(where + " needs 2 grid steps along both sides, the grid has " + std::to_string(WK) + " x " + std::to_string(HK));
    auto quad_at = [&](long ci, long cj) { return q.patch_first_quad[f.patch] + ci * HK + cj; };
    // the vertex at (a, b) of the corner's frame, from the quad of a cell it is a corner of
    auto vertex = [&](int a, int b) -> int {
      const auto g = to_grid(f.corner, static_cast<double>(WK), static_cast<double>(HK), a, b);
      const long i = std::lround(g[0]), j = std::lround(g[1]);
      const long ci = std::min(i, WK - 1), cj = std::min(j, HK - 1);
      const int c = i == ci ? (j == cj ? 0 : 3) : (j == cj ? 1 : 2);
      return q.quads[quad_at(ci, cj)][c];
    };
    auto cell_quad = [&](int a, int b) {
      const auto cell = fold_cell(P, f.corner, k, a, b);
      return quad_at(cell[0], cell[1]);
    };
    const int c = vertex(0, 0), p = vertex(1, 0), A = vertex(2, 0), B = vertex(2, 1), C = vertex(2, 2), D = vertex(1, 2),
              qv = vertex(1, 1);
    if (c != f.node || vertex(0, 1) != p || vertex(0, 2) != A)
      throw AlgorithmError(where + ": its two sides do not share their samples (an internal error)");
    // the map at (a, b) of the corner's frame
    auto at = [&](double a, double b) {
      const auto g = to_grid(f.corner, static_cast<double>(WK), static_cast<double>(HK), a, b);
      return locate(M, pp, Vec2{g[0] / k, g[1] / k});
    };
    const Located lc = at(0, 0), lA1 = at(2, 0), lA2 = at(0, 2), lB = at(2, 1), lC = at(2, 2), lD = at(1, 2);
    if (!lc.ok || !lA1.ok || !lA2.ok || !lB.ok || !lC.ok || !lD.ok)
      throw AlgorithmError(where + ": a corner of the block is outside the patch's map");
    // the three quads for w at (a, b): their minimum scaled Jacobian, -2 when one is not
    // strictly convex in the corner's frame
    struct Eval {
      double msj = -2;
      std::array<double, 3> sj{};
      std::array<int, 3> worst{};
      std::array<double, 3> bend{};
      Vec3 w;
    };
    auto evaluate = [&](double a, double b) {
      Eval e;
      const Vec2 wl{a, b};
      if (!convex({Vec2{0, 0}, Vec2{2, 0}, Vec2{2, 1}, wl}) || !convex({Vec2{1, 2}, Vec2{0, 2}, Vec2{0, 0}, wl}) ||
          !convex({Vec2{2, 1}, Vec2{2, 2}, Vec2{1, 2}, wl}))
        return e;
      const Located lw = at(a, b);
      if (!lw.ok) return e;
      e.w = lw.pos;
      const Vec3 xc = q.positions[c], xA = q.positions[A], xB = q.positions[B], xC = q.positions[C], xD = q.positions[D];
      const std::array<std::array<Vec3, 4>, 3> x{{{xc, xA, xB, lw.pos}, {xD, xA, xc, lw.pos}, {xB, xC, xD, lw.pos}}};
      const std::array<std::array<Vec3, 4>, 3> n{{{lc.normal, lA1.normal, lB.normal, lw.normal},
                                                   {lD.normal, lA2.normal, lc.normal, lw.normal},
                                                   {lB.normal, lC.normal, lD.normal, lw.normal}}};
      e.msj = 2;
      for (int i = 0; i < 3; ++i) {
        e.sj[i] = quad_scaled_jacobian(x[i], n[i], &e.worst[i]);
        e.bend[i] = e.sj[i] > 0 ? 0 : normals_spread(n[i]);
        e.msj = std::min(e.msj, e.sj[i]);
      }
      return e;
    };
    // w where the three quads' minimum scaled Jacobian is largest (all strictly convex in the
    // frame: w between the directions from c to B and to D, below the line B-D): from (4/3, 4/3),
    // the best point of a lattice of twelfths over (0, 2] x (0, 2], then a pattern search round it
    // down to steps of 1/96 (on a cone of valence 1 the surface wraps round c so tightly that the
    // best w is often nearer c than (4/3, 4/3): tmq-gen fold, about (1/2, 1/2))
    double ba = 4.0 / 3, bb = 4.0 / 3;
    Eval best = evaluate(ba, bb);
    for (int ia = 1; ia <= 24; ++ia)
      for (int ib = 1; ib <= 24; ++ib) {
        const Eval e = evaluate(ia / 12.0, ib / 12.0);
        if (e.msj > best.msj + 1e-12) best = e, ba = ia / 12.0, bb = ib / 12.0;
      }
    for (double h = 1.0 / 24; h > 1.0 / 100; h /= 2)
      for (int round = 0; round < 16; ++round) {
        bool moved = false;
        for (int d = 0; d < 8; ++d) {
          static const int da[8] = {1, 1, 0, -1, -1, -1, 0, 1}, db[8] = {0, 1, 1, 1, 0, -1, -1, -1};
          const Eval e = evaluate(ba + da[d] * h, bb + db[d] * h);
          if (e.msj > best.msj + 1e-12) best = e, ba += da[d] * h, bb += db[d] * h, moved = true;
        }
        if (!moved) break;
      }
    if (best.msj == -2) throw AlgorithmError(where + ": no point of the patch's map for its inner vertex");
    const int w = static_cast<int>(q.positions.size());
    q.positions.push_back(best.w);
    drop_vertex.push_back(0);
    const long q10 = cell_quad(1, 0), q01 = cell_quad(0, 1), q11 = cell_quad(1, 1);
    q.quads[q10] = {c, A, B, w};
    q.quads[q01] = {D, A, c, w};
    q.quads[q11] = {B, C, D, w};
    const long nq[3] = {q10, q01, q11};
    for (int i = 0; i < 3; ++i) {
      q.min_scaled_jacobian[nq[i]] = best.sj[i];
      q.worst_corner[nq[i]] = best.worst[i];
      q.bend[nq[i]] = best.bend[i];
    }
    drop_quad[cell_quad(0, 0)] = 1;
    drop_vertex[p] = drop_vertex[qv] = 1;
  }
  // renumber
  std::vector<int> to(q.positions.size(), -1);
  std::vector<Vec3> pos;
  for (size_t v = 0; v < q.positions.size(); ++v)
    if (!drop_vertex[v]) to[v] = static_cast<int>(pos.size()), pos.push_back(q.positions[v]);
  q.positions = std::move(pos);
  size_t n = 0;
  for (size_t i = 0; i < q.quads.size(); ++i) {
    if (drop_quad[i]) continue;
    for (int& v : q.quads[i]) v = to[v];
    q.quads[n] = q.quads[i];
    q.quad_patch[n] = q.quad_patch[i];
    q.min_scaled_jacobian[n] = q.min_scaled_jacobian[i];
    q.quad_cell[n] = q.quad_cell[i];
    q.worst_corner[n] = q.worst_corner[i];
    q.bend[n] = q.bend[i];
    ++n;
  }
  q.quads.resize(n);
  q.quad_patch.resize(n);
  q.min_scaled_jacobian.resize(n);
  q.quad_cell.resize(n);
  q.worst_corner.resize(n);
  q.bend.resize(n);
  q.arc_first.clear();
  q.patch_first_vertex.clear();
  q.patch_first_quad.clear();
  q.fold_cell.clear();
  return static_cast<int>(folds.size());
}

}  // namespace tmq::embed
