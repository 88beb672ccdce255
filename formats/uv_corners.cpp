#include "formats/uv_corners.h"

#include <cmath>

namespace tmq {

bool uv_corner_angle(Vec2 out, Vec2 in, double& angle) {
  constexpr double kPi = 3.14159265358979323846;
  const bool zo = out.u == 0 && out.v == 0, zi = in.u == 0 && in.v == 0;
  if (zo && zi) return false;
  if (zo || zi) {
    angle = kPi / 2;
    return true;
  }
  const double c = cross(out, in);
  if (c == 0) {
    angle = dot(out, in) > 0 ? 0 : kPi;  // exact: no -0 / atan2 sign subtleties
    return true;
  }
  angle = std::atan2(c, dot(out, in));
  return true;
}

int rotation_across_zero_edge(Vec2 u_f, Vec2 u_g, double min_length) {
  const double lf = norm(u_f), lg = norm(u_g);
  if (!(lf > min_length) || !(lg > min_length)) return -1;
  const double cos30 = 0.8660254037844386;
  for (int r = 0; r < 4; ++r)
    if (-dot(rotate(u_f, r), u_g) >= cos30 * lf * lg) return r;
  return -1;
}

}  // namespace tmq
