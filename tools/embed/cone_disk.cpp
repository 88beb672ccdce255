#include "tools/embed/cone_disk.h"

#include <algorithm>
#include <cmath>

namespace tmq::embed {
namespace {

double angle_between(Vec2 a, Vec2 b) { return std::atan2(std::fabs(cross(a, b)), dot(a, b)); }
Vec2 lerp2(Vec2 a, Vec2 b, double t) { return (1 - t) * a + t * b; }

}  // namespace

double chart_angle(const FanFace& F, double alpha) {
  const Vec3 x = normalized(F.E1);
  Vec3 y = F.E2 - dot(F.E2, x) * x;
  y = normalized(y);
  const Vec3 D = std::cos(alpha) * x + std::sin(alpha) * y;
  const double b = dot(D, y) / dot(F.E2, y);
  const double a = (dot(D, x) - b * dot(F.E2, x)) / norm(F.E1);
  return angle_between(F.e1, a * F.e1 + b * F.e2);
}

int ConeDisk::fan_index(int face) const {
  for (size_t i = 0; i < fan_.size(); ++i)
    if (fan_[i].face == face) return static_cast<int>(i);
  return -1;
}
int ConeDisk::fan_at_chart(double phi) const {
  phi = std::fmod(phi, total2_);
  if (phi < 0) phi += total2_;
  for (size_t i = 0; i < fan_.size(); ++i)
    if (phi < fan_[i].chart0 + fan_[i].chart) return static_cast<int>(i);
  return static_cast<int>(fan_.size()) - 1;
}
double ConeDisk::surface_to_chart(double sigma) const {
  sigma = std::fmod(sigma, total3_);
  if (sigma < 0) sigma += total3_;
  for (const FanFace& F : fan_)
    if (sigma < F.surface0 + F.surface || &F == &fan_.back())
      return F.chart0 + chart_angle(F, std::clamp(sigma - F.surface0, 0.0, F.surface));
  return 0;
}

// every face with a vertex closer than `limit` to the cone, developed into a fan face's chart
void ConeDisk::develop(double limit) {
  dev_.clear();
  std::vector<int> queue;
  for (size_t i = 0; i < fan_.size(); ++i) {
    dev_[fan_[i].face] = {static_cast<int>(i), Transition{}, fan_[i].chart0 + 0.5 * fan_[i].chart};
    queue.push_back(fan_[i].face);
  }
  for (size_t q = 0; q < queue.size(); ++q) {
    const int f = queue[q];
    const Developed F = dev_[f];
    for (int k = 0; k < 3; ++k) {
      const int tw = M.conn.twin[3 * f + k];
      if (tw < 0 || dev_.count(tw / 3)) continue;
      const int g = tw / 3;
      const Transition Tg = M.transition[tw].then(F.to_fan);
      double nearest = 1e300;
      Vec2 mid{0, 0};
      for (int c = 0; c < 3; ++c) {
        const Vec2 x = Tg.apply(M.uv(3 * g + c));
        nearest = std::min(nearest, norm(x - cone_uv(F.fan)));
        mid = mid + (1.0 / 3) * x;
      }
      if (!(nearest < limit)) continue;
      // the polar angle of its centre, continued from f's (the development lifts the angle); kept
      // only where the straight ray from the cone reaches the centre there (the development went
      // round no other cone), and developed further only from faces without singular vertices
      const Developed G{F.fan, Tg, unwrap(raw_angle(F.fan, mid - cone_uv(F.fan)), F.ref)};
      ConeSample at;
      if (!walk(std::fmod(G.ref, total2_) + (G.ref < 0 ? total2_ : 0), norm(mid - cone_uv(F.fan)), at) || at.face != g) continue;
      dev_[g] = G;
      bool regular = true;
      for (int c = 0; c < 3; ++c) {
        const int w = M.mesh.faces[g][c];
        regular = regular && M.vertex_kind[w] == VertexKind::regular && !M.conn.vertex_on_boundary[w];
      }
      if (regular) queue.push_back(g);
    }
  }
}
// polar coordinates of a point of face f (uv in its chart); false when f is not developed
bool ConeDisk::polar(int f, Vec2 uv, double& r, double& phi) const {
  auto it = dev_.find(f);
  if (it == dev_.end()) return false;
  const Developed& d = it->second;
  const Vec2 q = d.to_fan.apply(uv) - cone_uv(d.fan);
  r = norm(q);
  phi = std::fmod(unwrap(raw_angle(d.fan, q), d.ref), total2_);
  if (phi < 0) phi += total2_;
  return true;
}
// the distance from the cone to the chord a-b of face f (1e300 when f is not developed)
double ConeDisk::chord_distance(int f, Vec2 a, Vec2 b) const {
  auto it = dev_.find(f);
  if (it == dev_.end()) return 1e300;
  const Transition& T = it->second.to_fan;
  const int i = it->second.fan;
  const Vec2 p = T.apply(a) - cone_uv(i), q = T.apply(b) - cone_uv(i), d = q - p;
  const double len2 = dot(d, d);
  const double x = len2 > 0 ? std::clamp(-dot(p, d) / len2, 0.0, 1.0) : 0.0;
  return norm(p + x * d);
}
// the developed vertices closer than r to the cone (not the cone): all regular and interior, and
// no feature edge at any of them
bool ConeDisk::clean(double r) const { return !(clean_radius() < r); }

double ConeDisk::clean_radius() const {
  double nearest = 1e300;
  for (const auto& [f, dv] : dev_) {
    const Transition& T = dv.to_fan;
    const int i = dv.fan;
    for (int c = 0; c < 3; ++c) {
      const int w = M.mesh.faces[f][c];
      if (w == v_) continue;
      const double r = norm(T.apply(M.uv(3 * f + c)) - cone_uv(i));
      if (!(r < nearest)) continue;
      if (M.vertex_kind[w] != VertexKind::regular || M.conn.vertex_on_boundary[w] ||
          M.edge_is_feature[M.conn.edge_of[3 * f + c]] || M.edge_is_feature[M.conn.edge_of[3 * f + (c + 2) % 3]])
        nearest = r;
    }
  }
  return nearest;
}

// The walk at corner c of face f (a mesh vertex w), going to q (in f's chart): on into the face
// round w whose corner at w holds the direction (counter-clockwise round w, through the
// transitions), with p = w and q in that face's chart and `only` its edge opposite w; false at a
// singular or boundary vertex, or when no face holds it.
bool ConeDisk::pass_vertex(int& f, int c, Vec2& q, Vec2& p, int& only) const {
  const int w = M.mesh.faces[f][c];
  if (M.vertex_kind[w] != VertexKind::regular || M.conn.vertex_on_boundary[w]) return false;
  int g = f, k = c;
  Vec2 Q = q;
  for (int steps = 0; steps < 64; ++steps) {
    const Vec2 P = M.uv(3 * g + k), d = Q - P;
    const Vec2 e1 = M.uv(3 * g + (k + 1) % 3) - P, e2 = M.uv(3 * g + (k + 2) % 3) - P;
    if (steps > 0 && cross(e1, d) >= 0 && cross(d, e2) > 0 && cross(e1, e2) > 0) {
      f = g, p = P, q = Q, only = 3 * g + (k + 1) % 3;
      return true;
    }
    const int h = 3 * g + (k + 2) % 3, tw = M.conn.twin[h];  // from corner k + 2 to w
    if (tw < 0) return false;
    Q = M.transition[h].apply(Q);
    g = tw / 3, k = tw % 3;
    if (g == f && steps > 0) return false;
  }
  return false;
}

// The point at chart distance r from the cone along chart angle phi; false when the straight walk
// there leaves through the boundary or passes a singular vertex.
bool ConeDisk::walk(double phi, double r, ConeSample& out) const {
  const int i = fan_at_chart(phi);
  const FanFace& F = fan_[i];
  double theta = std::fmod(phi, total2_);
  if (theta < 0) theta += total2_;
  theta -= F.chart0;
  const Vec2 x = (1 / norm(F.e1)) * F.e1, y = rotate(x, 1);
  const Vec2 d = std::cos(theta) * x + std::sin(theta) * y;
  int f = F.face;
  Vec2 p = M.uv(3 * f + F.corner), q = p + r * d;
  int only = 3 * f + (F.corner + 1) % 3, entry = -1;
  for (int steps = 0; steps < 100000; ++steps) {
    bool inside = true;
    for (int k = 0; k < 3; ++k) {
      const Vec2 a = M.uv(3 * f + k), b = M.uv(3 * f + (k + 1) % 3);
      inside = inside && cross(b - a, q - a) >= 0;
    }
    if (inside) {
      out = {r, f, q};
      return true;
    }
    int exit = -1;
    double lam = 0;
    for (int k = 0; k < 3; ++k) {
      const int h = 3 * f + k;
      if (h == entry || (only >= 0 && h != only)) continue;
      const Vec2 a = M.uv(h), b = M.uv(3 * f + (k + 1) % 3);
      if (!(cross(b - a, q - a) < 0)) continue;
      const double den = cross(q - p, b - a);
      if (den == 0) continue;
      const double t = cross(a - p, b - a) / den, l = cross(a - p, q - p) / den;
      if (t < 0 || t > 1 || l < 0 || l > 1) continue;
      exit = h, lam = l;
      break;
    }
    if (exit < 0) return false;
    if (lam < kVertexGap || lam > 1 - kVertexGap) {
      // through a mesh vertex (the normal case along the grid lines of an integer-grid map): on
      // into the face round it whose corner holds the direction
      if (!pass_vertex(f, lam < kVertexGap ? exit % 3 : (exit % 3 + 1) % 3, q, p, only)) return false;
      entry = -1;
      continue;
    }
    const int tw = M.conn.twin[exit];
    if (tw < 0) return false;
    const Vec2 X = lerp2(M.uv(exit), M.uv(3 * f + (exit % 3 + 1) % 3), lam);
    const Transition& T = M.transition[exit];
    p = T.apply(X), q = T.apply(q);
    f = tw / 3, entry = tw, only = -1;
  }
  return false;
}

}  // namespace tmq::embed
