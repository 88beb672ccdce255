#include "tools/embed/cone_rings.h"

#include <algorithm>
#include <cmath>

#include "tools/embed/cone_disk.h"
#include "tools/embed/corner_bend.h"
#include "tools/embed/zero_uv_edges.h"

namespace tmq::embed {
namespace {

// a bend (corner_bend.h) needs R, at most kBendCleanMargin of the distance to the nearest vertex
// that is not clean, to be more than twice the first ring (with its 5% margin, and more)
constexpr double kRoomFactor = 2.2;
constexpr int kMaxHalvings = 20;

}  // namespace

std::vector<FacePoint> close_cone_ring_points(const SeamlessMesh& M) {
  std::vector<FacePoint> out;
  for (int v = 0; v < M.num_vertices(); ++v) {
    if (M.vertex_kind[v] != VertexKind::cone || M.conn.vertex_on_boundary[v] || has_zero_uv_edge(M, v)) continue;
    ConeDisk D(M, v);
    if (D.fan().empty()) continue;
    double longest = 0;
    for (const FanFace& F : D.fan()) longest = std::max({longest, norm(F.e1), norm(F.e2)});
    D.develop(2 * kRoomFactor * longest / kBendCleanMargin);
    const double clean = D.clean_radius();
    if (!(clean < 1e300) || kBendCleanMargin * clean > kRoomFactor * longest) continue;
    for (const FanFace& F : D.fan()) {
      const Vec2 a = M.uv(3 * F.face + F.corner), b = M.uv(3 * F.face + (F.corner + 1) % 3);
      const double len = norm(b - a);
      if (!(len > 0)) continue;
      double share = 0.5;
      for (int k = 0; k < kMaxHalvings && share * len > kRingShare * clean; ++k) share *= 0.5;
      out.push_back({F.face, a + share * (b - a)});
    }
  }
  return out;
}

}  // namespace tmq::embed
