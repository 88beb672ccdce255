// Small exact-friendly geometry types. Parametric (UV) coordinates after
// sanitization are dyadic numbers on a grid (see sanitize.h), so that the
// operations here (quarter-turn rotations, additions, subtractions) are exact
// in double as long as results stay within the grid's headroom.
#pragma once
#include <array>
#include <cmath>

namespace tmq {

struct Vec2 {
  double u = 0, v = 0;
  friend Vec2 operator+(Vec2 a, Vec2 b) { return {a.u + b.u, a.v + b.v}; }
  friend Vec2 operator-(Vec2 a, Vec2 b) { return {a.u - b.u, a.v - b.v}; }
  friend Vec2 operator*(double s, Vec2 a) { return {s * a.u, s * a.v}; }
  friend bool operator==(Vec2 a, Vec2 b) { return a.u == b.u && a.v == b.v; }
  double operator[](int axis) const { return axis == 0 ? u : v; }
  double& operator[](int axis) { return axis == 0 ? u : v; }
};

struct Vec3 {
  double x = 0, y = 0, z = 0;
  friend Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  friend Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
  friend bool operator==(Vec3 a, Vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
};
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(Vec3 a) { return std::sqrt(dot(a, a)); }
// v scaled to length 1 (v itself if it is zero).
inline Vec3 normalized(Vec3 v) {
  const double n = norm(v);
  return n > 0 ? (1.0 / n) * v : v;
}
// The point at t on the segment a b: (1 - t) a + t b.
inline Vec3 lerp(Vec3 a, Vec3 b, double t) { return (1.0 - t) * a + t * b; }
inline double dot(Vec2 a, Vec2 b) { return a.u * b.u + a.v * b.v; }
inline double cross(Vec2 a, Vec2 b) { return a.u * b.v - a.v * b.u; }
inline double norm(Vec2 a) { return std::hypot(a.u, a.v); }

// Rotation by r quarter turns counter-clockwise (r taken mod 4). Exact.
inline Vec2 rotate(Vec2 p, int r) {
  switch (((r % 4) + 4) % 4) {
    case 0: return p;
    case 1: return {-p.v, p.u};
    case 2: return {-p.u, -p.v};
    default: return {p.v, -p.u};
  }
}

// A transition between two charts of a seamless parametrization:
// p -> rotate(p, r) + t. Composition and inversion are exact on the grid.
struct Transition {
  int r = 0;  // 0..3 quarter turns ccw
  Vec2 t{};
  Vec2 apply(Vec2 p) const { return rotate(p, r) + t; }
  Vec2 apply_vector(Vec2 d) const { return rotate(d, r); }
  // (a.then(b))(p) = b(a(p))
  Transition then(const Transition& b) const {
    return {(r + b.r) % 4, rotate(t, b.r) + b.t};
  }
  Transition inverse() const {
    int ri = (4 - r) % 4;
    return {ri, rotate(Vec2{-t.u, -t.v}, ri)};
  }
  bool is_identity() const { return r == 0 && t.u == 0 && t.v == 0; }
  friend bool operator==(const Transition& a, const Transition& b) {
    return a.r == b.r && a.t == b.t;
  }
};

// The unique fixed point of a transition with r != 0: p = rotate(p, r) + t.
// For r = 2: p = t/2; r = 1: p = ((t.u - t.v)/2, (t.u + t.v)/2); r = 3: p =
// ((t.u + t.v)/2, (t.v - t.u)/2). Exact on a dyadic grid (one more bit).
inline Vec2 fixed_point(const Transition& T) {
  switch (T.r) {
    case 1: return {(T.t.u - T.t.v) / 2, (T.t.u + T.t.v) / 2};
    case 2: return {T.t.u / 2, T.t.v / 2};
    case 3: return {(T.t.u + T.t.v) / 2, (T.t.v - T.t.u) / 2};
    default: return {};  // no unique fixed point
  }
}

}  // namespace tmq
