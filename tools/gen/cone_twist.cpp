#include "tools/gen/cone_twist.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "formats/errors.h"
#include "formats/seamless.h"
#include "tools/gen/splitmix.h"

namespace tmq {
namespace {

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3 - 2 * t);
}
double angle_between(Vec3 a, Vec3 b) { return std::atan2(norm(cross(a, b)), dot(a, b)); }

}  // namespace

std::vector<ConeTwist> twist_cones(TriMesh& m, int count, std::uint64_t seed, double share) {
  // (share: of the full turn in the tangent plane, for the wedge widened)
  std::vector<ConeTwist> done;
  if (count <= 0) return done;
  const SeamlessMesh S = make_seamless_mesh(m);
  std::vector<std::vector<int>> vf(m.num_vertices());
  for (int f = 0; f < m.num_faces(); ++f)
    for (int v : m.faces[f]) vf[v].push_back(f);
  std::vector<int> cones, singular;
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (S.vertex_kind[v] == VertexKind::cone) cones.push_back(v);
    if (S.vertex_kind[v] != VertexKind::regular) singular.push_back(v);
  }
  SplitMix64 rng(seed);
  rng.shuffle(cones);
  std::vector<std::pair<int, double>> taken;  // twisted cones and their rho
  const std::vector<Vec3> original = m.positions;
  for (int c : cones) {
    if (static_cast<int>(done.size()) == count) break;
    const Vec3 p = original[c];
    double rho = 1e300;
    for (int w : singular)
      if (w != c) rho = std::min(rho, 0.5 * norm(original[w] - p));
    bool apart = true;
    for (const auto& [t, rt] : taken) apart = apart && norm(original[t] - p) >= 2 * std::max(rho, rt);
    if (!apart || !(rho < 1e300)) continue;
    // the normal and the tangent frame
    Vec3 n{0, 0, 0};
    for (int f : vf[c]) {
      const auto& F = m.faces[f];
      n = n + cross(original[F[1]] - original[F[0]], original[F[2]] - original[F[0]]);
    }
    n = normalized(n);
    Vec3 u = std::fabs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    u = normalized(u - dot(u, n) * n);
    const Vec3 w = cross(n, u);
    auto angle_of = [&](Vec3 x) { return std::atan2(dot(x - p, w), dot(x - p, u)); };
    // the quad edges at the cone (UV vectors along an axis) and the others (diagonals), by their angle
    std::vector<double> edges, others;
    for (int f : vf[c]) {
      const int k = corner_of(m, f, c);
      for (int j : {1, 2}) {
        const Vec2 d = m.uvs[3 * f + (k + j) % 3] - m.uvs[3 * f + k];
        double a = angle_of(original[m.faces[f][(k + j) % 3]]);
        if (a < 0) a += 2 * M_PI;
        std::vector<double>& list = (d.u == 0) != (d.v == 0) ? edges : others;
        bool dup = false;
        for (double e : list) dup = dup || std::fabs(e - a) < 1e-9;
        if (!dup) list.push_back(a);
      }
    }
    std::sort(edges.begin(), edges.end());
    const int k = static_cast<int>(edges.size());
    if (k < 2) continue;
    // the wedge widened: the one with the most triangles (a single triangle cannot span 180 degrees)
    {
      int best = 0, most = -1;
      for (int j = 0; j < k; ++j) {
        const double x0 = edges[j], x1 = j + 1 < k ? edges[j + 1] : edges[0] + 2 * M_PI;
        int inside = 0;
        for (double o : others) inside += (o > x0 && o < x1) || (o + 2 * M_PI > x0 && o + 2 * M_PI < x1);
        if (inside > most) most = inside, best = j;
      }
      if (most < 1) continue;
      std::rotate(edges.begin(), edges.begin() + best, edges.end());
      for (int j = 1; j < k; ++j)
        if (edges[j] < edges[0]) edges[j] += 2 * M_PI;
    }
    // psi: edges[0] kept, the wedge edges[0] -> edges[1] widened to `share` of the turn
    std::vector<double> to(k);
    to[0] = edges[0];
    for (int j = 1; j < k; ++j) to[j] = edges[0] + 2 * M_PI * (share + (1 - share) * (j - 1) / (k - 1));
    auto psi = [&](double a) {
      while (a < edges[0]) a += 2 * M_PI;
      while (a >= edges[0] + 2 * M_PI) a -= 2 * M_PI;
      for (int j = 0; j < k; ++j) {
        const double x0 = edges[j], x1 = j + 1 < k ? edges[j + 1] : edges[0] + 2 * M_PI;
        const double y0 = to[j], y1 = j + 1 < k ? to[j + 1] : to[0] + 2 * M_PI;
        if (a < x1) return y0 + (a - x0) * (y1 - y0) / (x1 - x0) - a;
      }
      return 0.0;
    };
    ConeTwist tw{c, 0, 0};
    for (int x = 0; x < m.num_vertices(); ++x) {
      const Vec3 d = original[x] - p;
      const double h = dot(d, n);
      const Vec3 q = d - h * n;
      const double r = norm(q), dist = norm(d);
      if (x == c || !(dist < rho) || vf[x].empty()) continue;
      const double a = angle_of(original[x]);
      const double b = a + (1 - smoothstep((dist / rho - 0.25) / 0.75)) * psi(a);
      m.positions[x] = p + r * (std::cos(b) * u + std::sin(b) * w) + h * n;
      ++tw.moved;
    }
    // the widest patch corner afterwards: the surface angles between the quad edges at the cone
    std::vector<std::pair<double, double>> fan;  // (position round the cone on the surface, edge or not)
    {
      const SeamlessMesh T = make_seamless_mesh(m);
      double at = 0, last_edge = -1, first_edge = -1;
      const int h0 = T.conn.vertex_halfedge[c];
      for (int h = h0, steps = 0; h >= 0 && steps <= m.num_faces(); ++steps) {
        const int f = h / 3, kk = h % 3;
        const auto& F = m.faces[f];
        const Vec2 d = m.uvs[3 * f + (kk + 1) % 3] - m.uvs[3 * f + kk];
        if ((d.u == 0) != (d.v == 0)) {
          if (first_edge < 0) first_edge = at;
          if (last_edge >= 0) tw.widest = std::max(tw.widest, at - last_edge);
          last_edge = at;
        }
        at += angle_between(m.positions[F[(kk + 1) % 3]] - m.positions[F[kk]], m.positions[F[(kk + 2) % 3]] - m.positions[F[kk]]);
        h = T.conn.twin[prev_halfedge(h)];
        if (h == h0) break;
      }
      if (first_edge >= 0) tw.widest = std::max(tw.widest, first_edge + at - last_edge);
      tw.widest *= 180 / M_PI;
    }
    taken.push_back({c, rho});
    done.push_back(tw);
  }
  if (static_cast<int>(done.size()) < count)
    throw UsageError("--twist-cones " + std::to_string(count) + ": only " + std::to_string(done.size()) +
                     " cones apart enough to twist");
  return done;
}

}  // namespace tmq
