#include "tools/embed/patch_param.h"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "formats/errors.h"

namespace tmq::embed {
namespace {

[[noreturn]] void fail(int p, const std::string& m) {
  throw AlgorithmError("parametrizing patch " + std::to_string(p) + " onto its rectangle: " + m);
}

}  // namespace

PatchParam parametrize_patch(const SplitMesh& S, const Layout& L, int patch) {
  PatchParam out;
  const LayoutPatch& P = L.patches[patch];
  std::map<int, int> local;
  auto loc = [&](int g) {
    auto it = local.find(g);
    if (it != local.end()) return it->second;
    const int id = static_cast<int>(out.pos.size());
    local[g] = id;
    out.pos.push_back(S.mesh.positions[g]);
    out.global.push_back(g);
    return id;
  };
  for (size_t f = 0; f < S.mesh.faces.size(); ++f) {
    if (S.face_patch[f] != patch) continue;
    const auto& fv = S.mesh.faces[f];
    out.tris.push_back({loc(fv[0]), loc(fv[1]), loc(fv[2])});
    out.tri_origin.push_back(S.face_origin[f]);
  }
  const int n0 = static_cast<int>(out.pos.size());
  // ---- boundary on the rectangle
  std::vector<char> fixed(n0, 0);
  out.uv.assign(n0, Vec2{0, 0});
  const double W = static_cast<double>(P.width), H = static_cast<double>(P.height);
  const Vec2 corner[4] = {{0, 0}, {W, 0}, {W, H}, {0, H}};
  for (int s = 0; s < 4; ++s) {
    const Vec2 e = direction_vector(s);
    double off = 0;
    for (const LayoutHalfArc& h : P.sides[s]) {
      std::vector<int> vs = S.arc_vertices[h.arc];
      if (!h.forward) std::reverse(vs.begin(), vs.end());
      std::vector<double> acc{0};
      for (size_t i = 1; i < vs.size(); ++i) acc.push_back(acc.back() + norm(S.mesh.positions[vs[i]] - S.mesh.positions[vs[i - 1]]));
      const double len = static_cast<double>(L.arcs[h.arc].length);
      for (size_t i = 0; i < vs.size(); ++i) {
        auto it = local.find(vs[i]);
        if (it == local.end()) fail(patch, "arc " + std::to_string(h.arc) + " on its side is not on its triangles");
        double t = acc.back() > 0 ? acc[i] / acc.back() : static_cast<double>(i) / static_cast<double>(vs.size() - 1);
        if (i + 1 == vs.size()) t = 1;
        out.uv[it->second] = corner[s] + (off + t * len) * e;
        fixed[it->second] = 1;
      }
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
      dead[t] = dead[t2] = 1;
      add.push_back({a, m, c}), add_origin.push_back(out.tri_origin[t]);
      add.push_back({m, b, c}), add_origin.push_back(out.tri_origin[t]);
      add.push_back({b, m, d}), add_origin.push_back(out.tri_origin[t2]);
      add.push_back({m, a, d}), add_origin.push_back(out.tri_origin[t2]);
      any = true;
    }
    if (!any) break;
    std::vector<std::array<int, 3>> tris;
    std::vector<int> origin;
    for (size_t t = 0; t < out.tris.size(); ++t)
      if (!dead[t]) tris.push_back(out.tris[t]), origin.push_back(out.tri_origin[t]);
    for (size_t i = 0; i < add.size(); ++i) tris.push_back(add[i]), origin.push_back(add_origin[i]);
    out.tris = tris;
    out.tri_origin = origin;
  }
  // ---- mean-value weights, solve
  const int n = static_cast<int>(out.pos.size());
  std::vector<int> unknown(n, -1);
  int nu = 0;
  for (int v = 0; v < n; ++v)
    if (!fixed[v]) unknown[v] = nu++;
  if (nu > 0) {
    double scale = 0;
    for (const auto& t : out.tris) scale = std::max(scale, norm(out.pos[t[1]] - out.pos[t[0]]));
    const double tiny = 1e-12 * (scale > 0 ? scale : 1);
    std::map<std::pair<int, int>, double> w;
    for (const auto& t : out.tris)
      for (int k = 0; k < 3; ++k) {
        const int i = t[k], j = t[(k + 1) % 3], l = t[(k + 2) % 3];
        const Vec3 a = out.pos[j] - out.pos[i], b = out.pos[l] - out.pos[i];
        const double la = std::max(norm(a), tiny), lb = std::max(norm(b), tiny);
        const double ang = std::atan2(norm(cross(a, b)), dot(a, b));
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

}  // namespace tmq::embed
