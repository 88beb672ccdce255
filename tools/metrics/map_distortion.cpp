#include "tools/metrics/map_distortion.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace tmq {

MapDistortion measure_map_distortion(const TriMesh& mesh) {
  MapDistortion out;
  const int nf = mesh.num_faces();
  if (static_cast<int>(mesh.uvs.size()) != 3 * nf) return out;
  struct Face {
    double area, sine, conformal, log_scale;
  };
  std::vector<Face> faces;
  faces.reserve(nf);
  for (int f = 0; f < nf; ++f) {
    const Vec3 p0 = mesh.positions[mesh.faces[f][0]], p1 = mesh.positions[mesh.faces[f][1]],
               p2 = mesh.positions[mesh.faces[f][2]];
    const Vec3 a = p1 - p0, b = p2 - p0;
    const Vec3 n = cross(a, b);
    const double area2 = norm(n);
    const Vec2 d1 = mesh.uvs[3 * f + 1] - mesh.uvs[3 * f], d2 = mesh.uvs[3 * f + 2] - mesh.uvs[3 * f];
    const double uv_area2 = cross(d1, d2);
    if (!(area2 > 0) || !(uv_area2 > 0) || norm(a) == 0) {
      ++out.skipped;
      continue;
    }
    // A frame of the face: x along a, y = n x a / |..|; corners (0,0), P1, P2.
    const Vec3 x = (1.0 / norm(a)) * a, y = (1.0 / area2) * cross(n, x);
    const Vec2 P1{dot(a, x), dot(a, y)}, P2{dot(b, x), dot(b, y)};
    const double det = cross(P1, P2);
    // J [P1 P2] = [d1 d2]: J = [d1 d2] [P1 P2]^-1
    const double i00 = P2.v / det, i01 = -P2.u / det, i10 = -P1.v / det, i11 = P1.u / det;
    const Vec2 gu{d1.u * i00 + d2.u * i10, d1.u * i01 + d2.u * i11};  // grad u
    const Vec2 gv{d1.v * i00 + d2.v * i10, d1.v * i01 + d2.v * i11};  // grad v
    const double jdet = cross(gu, gv);  // > 0: the UV triangle is positive
    // singular values of J = [gu; gv] from its conformal and anticonformal parts
    const double E = (gu.u + gv.v) / 2, F = (gu.u - gv.v) / 2, G = (gv.u + gu.v) / 2,
                 H = (gv.u - gu.v) / 2;
    const double Q = std::hypot(E, H), R = std::hypot(F, G);
    const double s1 = Q + R, s2 = Q - R;
    if (!(s2 > 0)) {
      ++out.skipped;
      continue;
    }
    faces.push_back({area2 / 2, jdet / (norm(gu) * norm(gv)), s1 / s2, std::log(jdet)});
  }
  out.faces = static_cast<int>(faces.size());
  if (faces.empty()) return out;
  double area = 0, sine = 0, conf = 0, logs = 0;
  for (const Face& F : faces) {
    area += F.area;
    sine += F.area * F.sine;
    conf += F.area * F.conformal;
    logs += F.area * F.log_scale;
  }
  out.orthogonality = sine / area;
  out.conformal = conf / area;
  const double mean_log = logs / area;
  double var = 0;
  for (const Face& F : faces) var += F.area * (F.log_scale - mean_log) * (F.log_scale - mean_log);
  out.log_area_scale_std = std::sqrt(var / area);
  std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) {
    return a.sine < b.sine || (a.sine == b.sine && a.area < b.area);
  });
  double acc = 0;
  out.orthogonality_p05 = faces.back().sine;
  for (const Face& F : faces) {
    acc += F.area;
    if (acc >= 0.05 * area) {
      out.orthogonality_p05 = F.sine;
      break;
    }
  }
  return out;
}

}  // namespace tmq
