#include "tools/repair/untangle.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>

#include "formats/predicates.h"

namespace tmq::repair {

namespace {

using Vector = std::vector<double>;
// energy at x, its gradient into g (same size); +inf where not defined
using Energy = std::function<double(const Vector& x, Vector& g)>;

double dot(const Vector& a, const Vector& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

std::vector<Vec2> to_points(const Vector& x) {
  std::vector<Vec2> p(x.size() / 2);
  for (size_t i = 0; i < p.size(); ++i) p[i] = {x[2 * i], x[2 * i + 1]};
  return p;
}

Vec2 corner_uv(const UntangleCorner& c, const Vector& x) {
  if (c.var < 0) return c.t;
  return rotate(Vec2{x[2 * c.var], x[2 * c.var + 1]}, c.r) + c.t;
}

// Adds the gradient gu (with respect to the corner's UV) to the corner's variable.
void add_gradient(const UntangleCorner& c, Vec2 gu, Vector& g) {
  if (c.var < 0) return;
  const Vec2 gx = rotate(gu, (4 - c.r % 4) % 4);  // the transpose of the rotation
  g[2 * c.var] += gx.u;
  g[2 * c.var + 1] += gx.v;
}

int count_not_positive(const std::vector<UntangleTriangle>& tris, const Vector& x) {
  int n = 0;
  for (const UntangleTriangle& t : tris)
    n += orient2d(corner_uv(t.corner[0], x), corner_uv(t.corner[1], x), corner_uv(t.corner[2], x)) <= 0;
  return n;
}

// The rest triangle in a 2D frame of its own: edges p1 = (l, 0) and p2, both
// from corner 0, scaled by s.
struct RestFrame {
  Vec2 p1, p2;
  double area = 0;  // cross(p1, p2) / 2
};

RestFrame rest_frame(const UntangleTriangle& t, double s) {
  const Vec3 e1 = t.rest[1] - t.rest[0], e2 = t.rest[2] - t.rest[0];
  const double l1 = std::max(norm(e1), 1e-300);
  const double c = dot(e1, e2) / l1, h = norm(cross(e1, e2)) / l1;
  RestFrame f;
  f.p1 = {s * l1, 0};
  f.p2 = {s * c, s * h};
  f.area = 0.5 * (f.p1.u * f.p2.v - f.p1.v * f.p2.u);
  return f;
}

// Minimises `energy` from x with L-BFGS (memory 8, Armijo backtracking);
// `stop` is asked after every accepted step. Returns the iterations used.
// Stops when the line search finds no decrease, when the decrease stays below
// a relative 1e-12 for 20 steps, or after max_iterations.
int minimise(const Energy& energy, Vector& x, int max_iterations, const std::function<bool(const Vector&)>& stop,
             double length_scale) {
  const size_t n = x.size();
  Vector g(n), gn(n), xn(n), d(n);
  double f = energy(x, g);
  if (!std::isfinite(f)) return 0;
  std::deque<Vector> S, Y;
  int flat = 0, it = 0;
  for (; it < max_iterations; ++it) {
    // two-loop recursion
    d = g;
    std::vector<double> alpha(S.size());
    for (size_t k = S.size(); k-- > 0;) {
      alpha[k] = dot(S[k], d) / dot(Y[k], S[k]);
      for (size_t i = 0; i < n; ++i) d[i] -= alpha[k] * Y[k][i];
    }
    if (!S.empty()) {
      const double gamma = dot(S.back(), Y.back()) / dot(Y.back(), Y.back());
      for (double& v : d) v *= gamma;
    } else {
      double gmax = 0;
      for (double v : g) gmax = std::max(gmax, std::abs(v));
      if (gmax == 0) break;
      for (double& v : d) v *= length_scale / gmax;  // first step: at most one length scale
    }
    for (size_t k = 0; k < S.size(); ++k) {
      const double beta = dot(Y[k], d) / dot(Y[k], S[k]);
      for (size_t i = 0; i < n; ++i) d[i] += S[k][i] * (alpha[k] - beta);
    }
    for (double& v : d) v = -v;
    double slope = dot(g, d);
    if (!(slope < 0)) {  // not a descent direction: restart from the gradient
      S.clear(), Y.clear();
      double gmax = 0;
      for (double v : g) gmax = std::max(gmax, std::abs(v));
      if (gmax == 0) break;
      for (size_t i = 0; i < n; ++i) d[i] = -g[i] * length_scale / gmax;
      slope = dot(g, d);
    }
    double step = 1, fn = 0;
    bool accepted = false;
    for (int tries = 0; tries < 60; ++tries, step *= 0.5) {
      for (size_t i = 0; i < n; ++i) xn[i] = x[i] + step * d[i];
      fn = energy(xn, gn);
      if (std::isfinite(fn) && fn <= f + 1e-4 * step * slope) {
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      if (S.empty()) break;  // no decrease along the gradient either
      S.clear(), Y.clear();
      continue;
    }
    Vector s(n), y(n);
    for (size_t i = 0; i < n; ++i) s[i] = xn[i] - x[i], y[i] = gn[i] - g[i];
    if (dot(s, y) > 1e-300) {
      S.push_back(std::move(s));
      Y.push_back(std::move(y));
      if (S.size() > 8) S.pop_front(), Y.pop_front();
    }
    flat = f - fn <= 1e-12 * std::abs(f) ? flat + 1 : 0;
    x.swap(xn);
    g.swap(gn);
    f = fn;
    if (stop(x)) return it + 1;
    if (flat >= 20) return it + 1;
  }
  return it;
}

}  // namespace

Vec2 untangle_uv(const UntangleTriangle& t, int k, const std::vector<Vec2>& x) {
  const UntangleCorner& c = t.corner[k];
  return c.var < 0 ? c.t : rotate(x[c.var], c.r) + c.t;
}

UntangleResult untangle(const std::vector<UntangleTriangle>& tris, const std::vector<Vec2>& start,
                        const UntangleOptions& opt) {
  UntangleResult res;
  res.x = start;
  Vector x(2 * start.size());
  for (size_t i = 0; i < start.size(); ++i) x[2 * i] = start[i].u, x[2 * i + 1] = start[i].v;
  // the total signed area (fixed by the fixed corners) and the rest scale
  double total = 0, rest_total = 0;
  for (const UntangleTriangle& t : tris) {
    const Vec2 a = corner_uv(t.corner[0], x), b = corner_uv(t.corner[1], x), c = corner_uv(t.corner[2], x);
    total += 0.5 * cross(b - a, c - a);
    rest_total += rest_frame(t, 1).area;
  }
  res.total_signed_area = total;
  res.not_positive = count_not_positive(tris, x);
  if (tris.empty() || start.empty()) {
    res.ok = res.not_positive == 0;
    if (!res.ok) res.reason = "no vertex of the region can move";
    return res;
  }
  if (!(total > 0) || !(rest_total > 0)) {
    res.reason = "the region's total signed UV area (fixed by its fixed vertices) is not positive: no placement of "
                 "its free vertices is fold-free";
    return res;
  }
  const double s = std::sqrt(total / rest_total);
  std::vector<RestFrame> frames;
  frames.reserve(tris.size());
  for (const UntangleTriangle& t : tris) frames.push_back(rest_frame(t, s));
  const double length = std::sqrt(total / tris.size());
  auto all_positive = [&](const Vector& y) { return count_not_positive(tris, y) == 0; };

  // stage 1: total lifted content, a decreasing
  double a = opt.first_a;
  if (res.not_positive > 0) {
    while (res.iterations < opt.max_iterations) {
      const Energy tlc = [&](const Vector& y, Vector& g) {
        std::fill(g.begin(), g.end(), 0.0);
        double e = 0;
        for (size_t k = 0; k < tris.size(); ++k) {
          const UntangleTriangle& t = tris[k];
          const RestFrame& R = frames[k];
          const Vec2 u0 = corner_uv(t.corner[0], y);
          const Vec2 d1 = corner_uv(t.corner[1], y) - u0, d2 = corner_uv(t.corner[2], y) - u0;
          // 4 A^2 = cross(d1, d2)^2 + a^2 cross(p1, p2)^2 + a sum_ij (d1_i p2_j - d2_i p1_j)^2
          const double c = cross(d1, d2), rc = 2 * R.area;
          const double m[2][2] = {{d1.u * R.p2.u - d2.u * R.p1.u, d1.u * R.p2.v - d2.u * R.p1.v},
                                  {d1.v * R.p2.u - d2.v * R.p1.u, d1.v * R.p2.v - d2.v * R.p1.v}};
          const double q = c * c + a * a * rc * rc + a * (m[0][0] * m[0][0] + m[0][1] * m[0][1] + m[1][0] * m[1][0] +
                                                           m[1][1] * m[1][1]);
          const double A = 0.5 * std::sqrt(q);
          e += A;
          if (!(A > 0)) continue;
          // dA = d(q) / (8 A)
          const double w = 1 / (8 * A);
          Vec2 g1{2 * c * d2.v, -2 * c * d2.u}, g2{-2 * c * d1.v, 2 * c * d1.u};
          g1.u += a * 2 * (m[0][0] * R.p2.u + m[0][1] * R.p2.v);
          g1.v += a * 2 * (m[1][0] * R.p2.u + m[1][1] * R.p2.v);
          g2.u -= a * 2 * (m[0][0] * R.p1.u + m[0][1] * R.p1.v);
          g2.v -= a * 2 * (m[1][0] * R.p1.u + m[1][1] * R.p1.v);
          g1 = Vec2{g1.u * w, g1.v * w};
          g2 = Vec2{g2.u * w, g2.v * w};
          add_gradient(t.corner[1], g1, g);
          add_gradient(t.corner[2], g2, g);
          add_gradient(t.corner[0], Vec2{-g1.u - g2.u, -g1.v - g2.v}, g);
        }
        return e;
      };
      res.iterations += minimise(tlc, x, opt.max_iterations - res.iterations, all_positive, length);
      if (all_positive(x)) break;
      if (a <= opt.last_a) break;
      a /= 10;
    }
  }
  res.a = a;
  res.not_positive = count_not_positive(tris, x);
  if (res.not_positive > 0) {
    res.reason = std::to_string(res.not_positive) + " of " + std::to_string(tris.size()) +
                 " triangles stay folded or flat after " + std::to_string(res.iterations) +
                 " untangling iterations (lifted content down to a = " + std::to_string(a) + ")";
    res.x = to_points(x);
    return res;
  }

  // stage 2: symmetric Dirichlet, fold-free steps only
  if (opt.smoothing != Smoothing::none && opt.smooth_iterations > 0) {
    const bool conformal = opt.smoothing == Smoothing::conformal;
    const Energy sd = [&](const Vector& y, Vector& g) {
      std::fill(g.begin(), g.end(), 0.0);
      double e = 0;
      for (size_t k = 0; k < tris.size(); ++k) {
        const UntangleTriangle& t = tris[k];
        const RestFrame& R = frames[k];
        const Vec2 u0 = corner_uv(t.corner[0], y), u1 = corner_uv(t.corner[1], y), u2 = corner_uv(t.corner[2], y);
        if (orient2d(u0, u1, u2) <= 0) return std::numeric_limits<double>::infinity();
        const Vec2 d1 = u1 - u0, d2 = u2 - u0;
        // J = Ds Dm^-1, Ds = [d1 d2], Dm = [p1 p2]; |J^-1|^2 = |J|^2 / det(J)^2
        const double dm = 2 * R.area;
        const double inv[2][2] = {{R.p2.v / dm, -R.p2.u / dm}, {-R.p1.v / dm, R.p1.u / dm}};
        const double J[2][2] = {{d1.u * inv[0][0] + d2.u * inv[1][0], d1.u * inv[0][1] + d2.u * inv[1][1]},
                                {d1.v * inv[0][0] + d2.v * inv[1][0], d1.v * inv[0][1] + d2.v * inv[1][1]}};
        const double fro = J[0][0] * J[0][0] + J[0][1] * J[0][1] + J[1][0] * J[1][0] + J[1][1] * J[1][1];
        const double ds = cross(d1, d2);
        double G[2][2];
        if (conformal) {
          // E = area fro / det J, det J = ds / dm:
          // dE/dDs = area [2 J Dm^-T / det J - fro / (det J^2 dm) cof(Ds)]
          const double det = ds / dm;
          e += R.area * fro / det;
          for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) G[i][j] = 2 * (J[i][0] * inv[j][0] + J[i][1] * inv[j][1]) / det;
          const double h = fro / (det * det * dm);
          G[0][0] -= h * d2.v;  // cof(Ds) = [[d2.v, -d1.v], [-d2.u, d1.u]] (rows u, v; columns d1, d2)
          G[0][1] -= h * -d1.v;
          G[1][0] -= h * -d2.u;
          G[1][1] -= h * d1.u;
        } else {
          const double cdet = dm * dm, f = 1 + cdet / (ds * ds);
          e += R.area * f * fro;
          // dE/dDs = area [f * 2 J Dm^-T - 2 cdet fro / ds^3 cof(Ds)]
          for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 2; ++j) G[i][j] = 2 * f * (J[i][0] * inv[j][0] + J[i][1] * inv[j][1]);
          const double h = 2 * cdet * fro / (ds * ds * ds);
          G[0][0] -= h * d2.v;
          G[0][1] -= h * -d1.v;
          G[1][0] -= h * -d2.u;
          G[1][1] -= h * d1.u;
        }
        const Vec2 g1{R.area * G[0][0], R.area * G[1][0]}, g2{R.area * G[0][1], R.area * G[1][1]};
        add_gradient(t.corner[1], g1, g);
        add_gradient(t.corner[2], g2, g);
        add_gradient(t.corner[0], Vec2{-g1.u - g2.u, -g1.v - g2.v}, g);
      }
      return e;
    };
    res.smooth_iterations = minimise(sd, x, opt.smooth_iterations, [](const Vector&) { return false; }, length);
  }
  res.not_positive = count_not_positive(tris, x);
  res.ok = res.not_positive == 0;
  if (!res.ok) res.reason = "a smoothing step folded a triangle (a bug in tmq-repair's untangler)";
  res.x = to_points(x);
  return res;
}

}  // namespace tmq::repair
