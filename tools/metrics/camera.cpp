#include "tools/metrics/camera.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "formats/errors.h"
#include "formats/text_io.h"

namespace tmq {

Vec3 parse_vector3(const std::string& text, const std::string& option) {
  double c[3];
  size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const size_t comma = text.find(',', start);
    if ((i < 2) != (comma != std::string::npos))
      throw UsageError(option + " '" + text + "' must be three numbers X,Y,Z");
    const std::string tok = text.substr(start, i < 2 ? comma - start : std::string::npos);
    if (!parse_double(tok, c[i]) || !std::isfinite(c[i]))
      throw UsageError(option + " '" + text + "' must be three finite numbers X,Y,Z");
    start = comma + 1;
  }
  const Vec3 v{c[0], c[1], c[2]};
  if (norm(v) == 0) throw UsageError(option + " must not be the zero vector");
  return v;
}

Vec3 view_from_angles(double az, double el) {
  const double a = az * M_PI / 180, e = el * M_PI / 180;
  return {std::cos(e) * std::sin(a), std::sin(e), std::cos(e) * std::cos(a)};
}

Vec3 auto_view_direction(const std::vector<Vec3>& pts) {
  const Vec3 fallback = ViewOptions{}.view;
  if (pts.size() < 3) return fallback;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Vec3& p : pts) mean += Eigen::Vector3d(p.x, p.y, p.z);
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : pts) {
    const Eigen::Vector3d d = Eigen::Vector3d(p.x, p.y, p.z) - mean;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  if (es.info() != Eigen::Success) return fallback;
  const Eigen::Vector3d ref(fallback.x, fallback.y, fallback.z);
  Eigen::Vector3d axis[3];
  for (int i = 0; i < 3; ++i) {
    axis[i] = es.eigenvectors().col(i);  // ascending eigenvalues: 0 = thinnest
    if (axis[i].dot(ref) < 0) axis[i] = -axis[i];
  }
  const Eigen::Vector3d v = axis[0] + 0.4 * axis[1] + 0.25 * axis[2];
  if (!(v.norm() > 0) || !v.allFinite()) return fallback;
  return {v.x(), v.y(), v.z()};
}

Vec3 Camera::project(Vec3 p) const {
  const Vec3 d = p - centre;
  return {cx + scale * dot(d, right), cy - scale * dot(d, up), dot(d, back)};
}

Camera frame_points(const std::vector<Vec3>& pts, const ViewOptions& opt, int ss) {
  Camera cam;
  if (opt.auto_view) {
    ViewOptions o = opt;
    o.auto_view = false;
    o.view = auto_view_direction(pts);
    return frame_points(pts, o, ss);
  }
  if (norm(opt.view) == 0) throw UsageError("the view direction must not be the zero vector");
  cam.back = normalized(opt.view);
  Vec3 up = opt.up;
  if (norm(cross(up, cam.back)) < 1e-6 * norm(up)) up = std::abs(cam.back.y) < 0.9 ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
  cam.right = normalized(cross(up, cam.back));
  cam.up = cross(cam.back, cam.right);

  const double inf = std::numeric_limits<double>::infinity();
  Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
  for (const Vec3& p : pts) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  if (pts.empty()) lo = hi = {};
  cam.diagonal = norm(hi - lo);
  if (!(cam.diagonal > 0)) cam.diagonal = 1;
  // Extent on screen (the projection is linear: project relative to the box centre).
  cam.centre = 0.5 * (lo + hi);
  double x0 = inf, x1 = -inf, y0 = inf, y1 = -inf, z0 = inf, z1 = -inf;
  for (const Vec3& p : pts) {
    const Vec3 d = p - cam.centre;
    const double x = dot(d, cam.right), y = dot(d, cam.up), z = dot(d, cam.back);
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    z0 = std::min(z0, z), z1 = std::max(z1, z);
  }
  if (pts.empty()) x0 = x1 = y0 = y1 = z0 = z1 = 0;
  cam.centre = cam.centre + (0.5 * (x0 + x1)) * cam.right + (0.5 * (y0 + y1)) * cam.up;
  cam.depth_extent = std::max(z1 - z0, 1e-12 * cam.diagonal);
  const double W = static_cast<double>(opt.width) * ss, H = static_cast<double>(opt.height) * ss;
  const double m = opt.margin * std::min(W, H);
  const double dx = std::max(x1 - x0, 1e-12 * cam.diagonal), dy = std::max(y1 - y0, 1e-12 * cam.diagonal);
  cam.scale = std::min((W - 2 * m) / dx, (H - 2 * m) / dy);
  if (!(cam.scale > 0)) cam.scale = 1;
  cam.cx = W / 2;
  cam.cy = H / 2;
  return cam;
}

}  // namespace tmq
