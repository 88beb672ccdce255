#include "tools/param/frames.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "formats/errors.h"

namespace tmq {

double angle_of(Vec2 v) { return std::atan2(v.v, v.u); }

double wrap_angle(double a) {
  const double two_pi = 2 * M_PI;
  a = std::fmod(a, two_pi);
  if (a <= -M_PI) a += two_pi;
  if (a > M_PI) a -= two_pi;
  return a;
}

double FaceFrames::transport_angle(int h, const std::vector<int>& twin) const {
  // The oriented edge start(h) -> end(h) has angle edge_angle[h] in face(h);
  // in face(twin) the same oriented edge is twin reversed: edge_angle[twin] + pi.
  return wrap_angle(edge_angle[twin[h]] + M_PI - edge_angle[h]);
}

Vec3 FaceFrames::direction(int f, double angle) const {
  return std::cos(angle) * e1[f] + std::sin(angle) * e2[f];
}

FaceFrames compute_face_frames(const TriMesh& mesh) {
  const int nf = mesh.num_faces();
  FaceFrames fr;
  fr.e1.resize(nf);
  fr.e2.resize(nf);
  fr.normal.resize(nf);
  fr.area.resize(nf);
  fr.corner_xy.resize(nf);
  fr.edge_angle.resize(3 * nf);
  fr.corner_angle.resize(3 * nf);
  // Bounding box of the referenced vertices.
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
  Vec3 hi = -1.0 * lo;
  for (const auto& F : mesh.faces)
    for (int v : F) {
      const Vec3& p = mesh.positions[v];
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
  fr.bbox_diagonal = nf > 0 ? norm(hi - lo) : 0.0;
  const double min_area = 1e-12 * fr.bbox_diagonal * fr.bbox_diagonal;
  for (int f = 0; f < nf; ++f) {
    const Vec3 p0 = mesh.positions[mesh.faces[f][0]];
    const Vec3 p1 = mesh.positions[mesh.faces[f][1]];
    const Vec3 p2 = mesh.positions[mesh.faces[f][2]];
    const Vec3 a = p1 - p0, b = p2 - p0;
    const Vec3 c = cross(a, b);
    const double twice_area = norm(c);
    const double la = norm(a);
    if (!(twice_area > 2 * min_area) || !(la > 0) || !(norm(b) > 0) || !(norm(p2 - p1) > 0))
      throw TopologyError("degenerate triangle: " + mesh.describe_face(f) + " (vertices " +
                              std::to_string(mesh.faces[f][0]) + " " +
                              std::to_string(mesh.faces[f][1]) + " " +
                              std::to_string(mesh.faces[f][2]) + ") has area " +
                              std::to_string(0.5 * twice_area) +
                              ", below 1e-12 of the bounding box diagonal squared; "
                              "remove or repair it (e.g. collapse its shortest edge)",
                          mesh.source);
    fr.area[f] = 0.5 * twice_area;
    fr.normal[f] = (1.0 / twice_area) * c;
    fr.e1[f] = (1.0 / la) * a;
    fr.e2[f] = cross(fr.normal[f], fr.e1[f]);
    const Vec3 P[3] = {p0, p1, p2};
    for (int k = 0; k < 3; ++k) {
      const Vec3 d = P[k] - p0;
      fr.corner_xy[f][k] = {dot(d, fr.e1[f]), dot(d, fr.e2[f])};
    }
    for (int k = 0; k < 3; ++k) {
      const Vec2 s = fr.corner_xy[f][k], e = fr.corner_xy[f][(k + 1) % 3];
      const Vec2 o = fr.corner_xy[f][(k + 2) % 3];
      fr.edge_angle[3 * f + k] = angle_of(e - s);
      // interior angle at corner k, between the edges to k+1 and to k+2
      const Vec2 u = e - s, w = o - s;
      fr.corner_angle[3 * f + k] = std::atan2(std::fabs(cross(u, w)), dot(u, w));
    }
  }
  return fr;
}

bool map_gradients(const FaceFrames& frames, int f, Vec2 q0, Vec2 q1, Vec2 q2, Vec2& grad_u,
                   Vec2& grad_v) {
  // corner 0 at the frame's origin: [x1 y1; x2 y2] g = [w1 - w0; w2 - w0]
  const Vec2 p1 = frames.corner_xy[f][1], p2 = frames.corner_xy[f][2];
  const double det = p1.u * p2.v - p1.v * p2.u;
  if (det == 0) return false;
  auto gradient = [&](int axis) {
    const double d1 = q1[axis] - q0[axis], d2 = q2[axis] - q0[axis];
    return Vec2{(d1 * p2.v - d2 * p1.v) / det, (p1.u * d2 - p2.u * d1) / det};
  };
  grad_u = gradient(0);
  grad_v = gradient(1);
  return true;
}

}  // namespace tmq
