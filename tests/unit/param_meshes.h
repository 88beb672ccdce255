// Small triangle meshes built in code for the tmq-param unit tests.
#pragma once
#include <cmath>
#include <map>
#include <tuple>

#include "formats/mesh.h"

namespace tmq::test {

// Adds the quad a b c d (ccw) as two triangles (a,b,c), (a,c,d).
inline void add_quad(TriMesh& m, int a, int b, int c, int d) {
  m.faces.push_back({a, b, c});
  m.faces.push_back({a, c, d});
}

// The surface of [-1,1]^3, every face an n x n grid, outward (ccw) faces.
inline TriMesh subdivided_cube(int n) {
  TriMesh m;
  std::map<std::tuple<int, int, int>, int> id;  // lattice point -> vertex
  auto vertex = [&](int i, int j, int k) {
    auto key = std::make_tuple(i, j, k);
    auto it = id.find(key);
    if (it != id.end()) return it->second;
    const int v = m.num_vertices();
    m.positions.push_back({2.0 * i / n - 1, 2.0 * j / n - 1, 2.0 * k / n - 1});
    id[key] = v;
    return v;
  };
  // For each axis and side: a lattice map (s, t) -> (i, j, k) with outward normal.
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      for (int s = 0; s < n; ++s)
        for (int t = 0; t < n; ++t) {
          auto P = [&](int a, int b) {
            int c[3];
            c[axis] = side * n;
            c[(axis + 1) % 3] = a;
            c[(axis + 2) % 3] = b;
            return vertex(c[0], c[1], c[2]);
          };
          // (axis+1, axis+2) is right-handed with axis: ccw seen from +axis.
          if (side == 1)
            add_quad(m, P(s, t), P(s + 1, t), P(s + 1, t + 1), P(s, t + 1));
          else
            add_quad(m, P(s, t), P(s, t + 1), P(s + 1, t + 1), P(s + 1, t));
        }
  return m;
}

// Torus of revolution, n cells around the ring and m around the tube.
inline TriMesh torus(int n, int m_, double R = 3, double r = 1) {
  TriMesh m;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m_; ++j) {
      const double a = 2 * M_PI * i / n, b = 2 * M_PI * j / m_;
      m.positions.push_back(
          {(R + r * std::cos(b)) * std::cos(a), (R + r * std::cos(b)) * std::sin(a), r * std::sin(b)});
    }
  auto v = [&](int i, int j) { return ((i % n + n) % n) * m_ + ((j % m_ + m_) % m_); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m_; ++j) add_quad(m, v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1));
  return m;
}

// A gently curved square disk [0,1]^2 of n x n cells, diagonals alternating,
// z = bump * sin(pi x) sin(pi y).
inline TriMesh square_disk(int n, double bump = 0.2) {
  TriMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = double(i) / n, y = double(j) / n;
      m.positions.push_back({x, y, bump * std::sin(M_PI * x) * std::sin(M_PI * y)});
    }
  auto v = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if ((i + j) % 2 == 0)
        add_quad(m, v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1));
      else
        add_quad(m, v(i + 1, j), v(i + 1, j + 1), v(i, j + 1), v(i, j));
    }
  return m;
}

// A flat annulus (ring) with radii 1 and 2, n cells around, k across.
inline TriMesh annulus(int n, int k) {
  TriMesh m;
  for (int j = 0; j <= k; ++j)
    for (int i = 0; i < n; ++i) {
      const double r = 1 + double(j) / k, a = 2 * M_PI * i / n;
      m.positions.push_back({r * std::cos(a), r * std::sin(a), 0});
    }
  auto v = [&](int i, int j) { return j * n + (i % n); };
  for (int j = 0; j < k; ++j)
    for (int i = 0; i < n; ++i) add_quad(m, v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1));
  return m;
}

// Appends b to a (a second connected component).
inline void append(TriMesh& a, const TriMesh& b) {
  const int off = a.num_vertices();
  for (const Vec3& p : b.positions) a.positions.push_back(p + Vec3{10, 0, 0});
  for (const auto& f : b.faces) a.faces.push_back({f[0] + off, f[1] + off, f[2] + off});
}

}  // namespace tmq::test
