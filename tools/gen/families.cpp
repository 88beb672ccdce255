#include "tools/gen/families.h"

#include <cmath>

#include "formats/errors.h"
#include "tools/gen/cone_scatter.h"

namespace tmq {

namespace {

// Largest output accepted (triangles): keeps every index well inside int.
constexpr long long kMaxTriangles = 50'000'000;

int torus_tube(int n) { return std::max(3, n / 2); }

// The surface of a union of unit cubes (cells), as quads oriented outward:
// one quad per cell face whose neighbour cell is empty. `skip_top` drops the
// +z faces at the top of the block (for the open box).
QuadMesh voxel_surface(int nx, int ny, int nz, const std::vector<char>& filled, bool skip_top) {
  auto cell = [&](int x, int y, int z) {
    if (x < 0 || y < 0 || z < 0 || x >= nx || y >= ny || z >= nz) return false;
    return filled[(z * ny + y) * nx + x] != 0;
  };
  QuadMesh m;
  std::map<std::array<int, 3>, int> index;
  auto vertex = [&](std::array<int, 3> p) {
    auto [it, inserted] = index.emplace(p, m.num_vertices());
    if (inserted)
      m.positions.push_back({static_cast<double>(p[0]), static_cast<double>(p[1]),
                             static_cast<double>(p[2])});
    return it->second;
  };
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        if (!cell(x, y, z)) continue;
        const std::array<int, 3> c{x, y, z};
        for (int axis = 0; axis < 3; ++axis)
          for (int sign : {-1, 1}) {
            std::array<int, 3> nb = c;
            nb[axis] += sign;
            if (cell(nb[0], nb[1], nb[2])) continue;
            if (skip_top && axis == 2 && sign > 0 && z == nz - 1) continue;
            // Axes u, w with u x w = +e_axis; corners ccw seen from outside.
            const int u = (axis + 1) % 3, w = (axis + 2) % 3;
            const int offs[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
            std::array<int, 4> q{};
            for (int k = 0; k < 4; ++k) {
              const int kk = sign > 0 ? k : (4 - k) % 4;  // reversed for -axis
              std::array<int, 3> p = c;
              p[axis] += sign > 0 ? 1 : 0;
              p[u] += offs[kk][0];
              p[w] += offs[kk][1];
              q[k] = vertex(p);
            }
            m.quads.push_back(q);
          }
      }
  return m;
}

void transform(QuadMesh& m, double scale, Vec3 shift) {
  for (Vec3& p : m.positions) p = scale * (p + shift);
}

QuadMesh unit_cube(bool skip_top) {
  QuadMesh m = voxel_surface(1, 1, 1, {1}, skip_top);
  transform(m, 2.0, {-0.5, -0.5, -0.5});  // [-1, 1]^3
  return m;
}

QuadMesh genus2_block() {
  // 3 x 5 x 1 cells, the cells (1,1) and (1,3) removed: a double torus.
  std::vector<char> filled(15, 1);
  filled[1 * 3 + 1] = 0;
  filled[3 * 3 + 1] = 0;
  QuadMesh m = voxel_surface(3, 5, 1, filled, false);
  transform(m, 1.0, {-1.5, -2.5, -0.5});
  return m;
}

QuadMesh l_disk() {
  QuadMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0},
                 {1, 1, 0}, {2, 1, 0}, {0, 2, 0}, {1, 2, 0}};
  m.quads = {{0, 1, 4, 3}, {1, 2, 5, 4}, {3, 4, 7, 6}};
  return m;
}

QuadMesh square_grid(int n) {
  QuadMesh m;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) m.positions.push_back({static_cast<double>(i), static_cast<double>(j), 0});
  auto id = [&](int i, int j) { return i * (n + 1) + j; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return m;
}

// Turns the part x - y > c of the plane z = 0 about the line x - y = c by deg degrees.
void fold_along_diagonal(QuadMesh& m, double c, double deg) {
  const double phi = deg * std::acos(-1.0) / 180, h = std::sqrt(0.5);
  const Vec3 o{c, 0, 0}, d{h, h, 0};
  for (Vec3& p : m.positions) {
    if (!(p.x - p.y > c)) continue;
    const Vec3 r = p - o;
    p = o + std::cos(phi) * r + std::sin(phi) * cross(d, r) + (dot(d, r) * (1 - std::cos(phi))) * d;
  }
}

QuadMesh torus_grid(int n, int m) {
  QuadMesh t;
  const double R = 2.0, r = 1.0;
  const double pi = std::acos(-1.0);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const double theta = 2 * pi * i / n, phi = 2 * pi * j / m;
      t.positions.push_back({(R + r * std::cos(phi)) * std::cos(theta),
                             (R + r * std::cos(phi)) * std::sin(theta), r * std::sin(phi)});
    }
  auto id = [&](int i, int j) { return (j % m) * n + (i % n); };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i)
      t.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return t;
}

PolyMesh icosahedron() {
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;
  PolyMesh m;
  m.positions = {{-1, p, 0}, {1, p, 0},  {-1, -p, 0}, {1, -p, 0}, {0, -1, p},  {0, 1, p},
                 {0, -1, -p}, {0, 1, -p}, {p, 0, -1},  {p, 0, 1},  {-p, 0, -1}, {-p, 0, 1}};
  m.faces = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
             {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
             {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
             {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  // Orient every face outward (the solid is convex and contains 0).
  for (auto& f : m.faces) {
    const Vec3 a = m.positions[f[0]], b = m.positions[f[1]], c = m.positions[f[2]];
    if (dot(cross(b - a, c - a), a + b + c) < 0) std::swap(f[1], f[2]);
  }
  return m;
}

QuadMesh split_sphere(int frequency, int sub) {
  PolyMesh base = subdivide_triangles(icosahedron(), frequency);
  project_to_sphere(base.positions);
  QuadMesh q = catmull_clark_split(base);
  project_to_sphere(q.positions);
  q = subdivide_quads(q, sub);
  project_to_sphere(q.positions);
  return q;
}

// Two hexagons glued along their rim, split: valence-2 cones at the 6 rim
// vertices, valence-6 cones at the two centres (lifted to z = +-0.5 so that
// they do not coincide).
QuadMesh hexagon_pillow() {
  PolyMesh m;
  const double pi = std::acos(-1.0);
  for (int i = 0; i < 6; ++i)
    m.positions.push_back({std::cos(pi * i / 3), std::sin(pi * i / 3), 0});
  m.faces = {{0, 1, 2, 3, 4, 5}, {5, 4, 3, 2, 1, 0}};
  QuadMesh q = catmull_clark_split(m);
  const int n = q.num_vertices();
  q.positions[n - 2].z = 0.5;  // the face centres come last, in face order
  q.positions[n - 1].z = -0.5;
  return q;
}

// The square [0, 2n]^2 of unit cells cut along x = n from y = 0 to y = n: the
// points of the cut have a second copy for the cells on its right, lifted
// (z > 0) so that no two vertices share a position; the tip (n, n) is shared.
QuadMesh slit_square(int n) {
  QuadMesh m;
  const int s = 2 * n + 1;
  for (int j = 0; j < s; ++j)
    for (int i = 0; i < s; ++i) m.positions.push_back({double(i), double(j), 0});
  std::vector<int> right_copy(n, -1);
  for (int j = 0; j < n; ++j) {
    right_copy[j] = m.num_vertices();
    m.positions.push_back({double(n), double(j), 0.5 * (n - j) / n});
  }
  auto id = [&](int i, int j, bool right_of_cut) {
    if (i == n && j < n && right_of_cut) return right_copy[j];
    return j * s + i;
  };
  for (int j = 0; j < 2 * n; ++j)
    for (int i = 0; i < 2 * n; ++i) {
      const bool r = i >= n;  // the cell lies right of the cut line x = n
      m.quads.push_back({id(i, j, r), id(i + 1, j, r), id(i + 1, j + 1, r), id(i, j + 1, r)});
    }
  return m;
}

void mark_all_edges_as_features(QuadMesh& m) {
  std::map<std::array<int, 2>, int> seen;
  for (const auto& q : m.quads)
    for (int k = 0; k < 4; ++k) {
      const int a = q[k], b = q[(k + 1) % 4];
      if (seen.emplace(std::array<int, 2>{std::min(a, b), std::max(a, b)}, 0).second)
        m.feature_edges.push_back({a, b});
    }
}

// The edges round the cube's four sides at height z: a closed feature curve
// that passes no cone (the cube's corners are at z = -1 and 1).
void mark_belt_as_features(QuadMesh& m, double z) {
  auto at = [&](int v) { return std::fabs(m.positions[v].z - z) < 1e-9; };
  std::map<std::array<int, 2>, int> seen;
  for (const auto& q : m.quads)
    for (int k = 0; k < 4; ++k) {
      const int a = q[k], b = q[(k + 1) % 4];
      if (at(a) && at(b) && seen.emplace(std::array<int, 2>{std::min(a, b), std::max(a, b)}, 0).second)
        m.feature_edges.push_back({a, b});
    }
}

}  // namespace

const std::vector<Family>& all_families() {
  static const std::vector<Family> f = {Family::cube,  Family::torus, Family::icosa,
                                        Family::genus2, Family::box,  Family::disk,
                                        Family::feature, Family::sphere, Family::pillow,
                                        Family::fold, Family::slit, Family::cones, Family::belt,
                                        Family::crease};
  return f;
}

const char* family_name(Family f) {
  switch (f) {
    case Family::cube: return "cube";
    case Family::torus: return "torus";
    case Family::icosa: return "icosa";
    case Family::genus2: return "genus2";
    case Family::box: return "box";
    case Family::disk: return "disk";
    case Family::feature: return "feature";
    case Family::sphere: return "sphere";
    case Family::pillow: return "pillow";
    case Family::fold: return "fold";
    case Family::slit: return "slit";
    case Family::cones: return "cones";
    case Family::belt: return "belt";
    case Family::crease: return "crease";
  }
  return "?";
}

Family parse_family(const std::string& name) {
  std::string known;
  for (Family f : all_families()) {
    if (name == family_name(f)) return f;
    known += known.empty() ? "" : ", ";
    known += family_name(f);
  }
  throw UsageError("unknown family '" + name + "' (known: " + known + ")");
}

Size parse_size(const std::string& name) {
  if (name == "small") return Size::small;
  if (name == "medium") return Size::medium;
  if (name == "large") return Size::large;
  throw UsageError("unknown size '" + name + "' (known: small, medium, large)");
}

FamilyParams size_params(Family family, Size size) {
  const int i = static_cast<int>(size);
  auto pick = [&](int s, int m, int l) { return std::array<int, 3>{s, m, l}[i]; };
  switch (family) {
    case Family::cube:
    case Family::feature:
    case Family::belt: return {pick(6, 29, 129), 1};   // 12 n^2: 432, 10092, 199692
    case Family::torus: return {pick(20, 100, 448), 1};   // 2 n (n/2): 400, 10000, 200704
    case Family::icosa: return {pick(2, 9, 41), 1};       // 120 n^2: 480, 9720, 201720
    case Family::genus2: return {pick(2, 10, 45), 1};     // 100 n^2: 400, 10000, 202500
    case Family::box: return {pick(6, 32, 141), 1};       // 10 n^2: 360, 10240, 198810
    case Family::disk: return {pick(8, 41, 183), 1};      // 6 n^2: 384, 10086, 200934
    case Family::pillow: return {pick(4, 20, 90), 1};     // 24 n^2: 384, 9600, 194400
    case Family::fold: return {pick(5, 25, 112), 1};      // 16 n^2 - 8: 392, 9992, 200696
    case Family::slit: return {pick(6, 35, 158), 1};      // 8 n^2: 288, 9800, 199712
    case Family::sphere:                                  // 120 f^2 sub^2
      return {pick(2, 5, 10), pick(1, 2, 4)};             // 480, 12000, 192000
    case Family::cones: return {pick(3, 14, 62), 1};      // 98 n max(1,n/2): 294, 9604, 188356
    case Family::crease: return {pick(12, 71, 316), 1};   // 2 n^2: 288, 10082, 199712
  }
  return {};
}

long long predicted_triangles(Family family, const FamilyParams& p) {
  const long long n = p.n, s2 = static_cast<long long>(p.sub) * p.sub;
  switch (family) {
    case Family::cube:
    case Family::feature:
    case Family::belt: return 12 * n * n * s2;
    case Family::torus: return 2 * n * torus_tube(p.n) * s2;
    case Family::icosa:
    case Family::sphere: return 120 * n * n * s2;
    case Family::genus2: return 100 * n * n * s2;
    case Family::box: return 10 * n * n * s2;
    case Family::disk: return 6 * n * n * s2;
    case Family::pillow: return 24 * n * n * s2;
    case Family::fold: return (16 * n * n - 8) * s2;
    case Family::slit: return 8 * n * n * s2;
    case Family::cones:
      return 2LL * kConeScatterBlock * kConeScatterBlock * n * cone_scatter_tube(p.n) * s2;
    case Family::crease: return 2 * n * n * s2;
  }
  return 0;
}

QuadMesh build_family(Family family, const FamilyParams& p) {
  const int min_n = family == Family::torus ? 3 : 1;
  if (p.n < min_n)
    throw UsageError(std::string("--n must be >= ") + std::to_string(min_n) + " for " +
                     family_name(family) + ", got " + std::to_string(p.n));
  if (p.sub < 1) throw UsageError("--sub must be >= 1, got " + std::to_string(p.sub));
  // The size guard in double (the exact count could overflow for absurd n, sub).
  const double estimate = 120.0 * p.n * p.n * static_cast<double>(p.sub) * p.sub;
  if (estimate > 120.0 * kMaxTriangles || predicted_triangles(family, p) > kMaxTriangles)
    throw UsageError(std::string(family_name(family)) + " with n=" + std::to_string(p.n) +
                     " sub=" + std::to_string(p.sub) + " would exceed " +
                     std::to_string(kMaxTriangles) + " triangles; choose smaller --n/--sub");
  QuadMesh m;
  switch (family) {
    case Family::cube: m = subdivide_quads(unit_cube(false), p.n); break;
    case Family::feature: {
      QuadMesh base = unit_cube(false);
      mark_all_edges_as_features(base);
      m = subdivide_quads(base, p.n);
      break;
    }
    case Family::belt:
      if (p.n < 2) throw UsageError("belt needs --n 2 or more (its belt runs between the cube's edges)");
      m = subdivide_quads(unit_cube(false), p.n);
      mark_belt_as_features(m, -1.0 + 2.0 * (p.n / 2) / p.n);
      break;
    case Family::box: m = subdivide_quads(unit_cube(true), p.n); break;
    case Family::torus: m = torus_grid(p.n, torus_tube(p.n)); break;
    case Family::genus2: m = subdivide_quads(genus2_block(), p.n); break;
    case Family::disk: m = subdivide_quads(l_disk(), p.n); break;
    case Family::pillow: m = subdivide_quads(hexagon_pillow(), p.n); break;
    case Family::slit: m = slit_square(p.n); break;
    case Family::fold:
      throw UsageError("fold is not a quad mesh (a valence-1 cone needs a quad glued to itself): "
                       "it is built as triangles (build_fold)");
    case Family::icosa: return split_sphere(1, p.n * p.sub);
    case Family::sphere: return split_sphere(p.n, p.sub);
    case Family::cones: m = cone_scatter_torus(p.n); break;
    case Family::crease:  // folded after the split, so that the crease stays a line of edges
      m = subdivide_quads(square_grid(p.n), p.sub);
      fold_along_diagonal(m, static_cast<double>(p.n / 3), kCreaseDegrees);
      return m;
  }
  return subdivide_quads(m, p.sub);
}

ExpectedCones expected_cones(Family family, const FamilyParams& p) {
  switch (family) {
    case Family::cube:
    case Family::feature:
    case Family::belt: return {{{3, 8}}, {}};
    case Family::torus: return {};
    case Family::icosa: return {{{3, 20}, {5, 12}}, {}};
    case Family::genus2: return {{{3, 8}, {5, 16}}, {}};
    case Family::box: return {{{3, 4}}, {}};
    case Family::disk: return {{}, {{1, 5}, {3, 1}}};
    case Family::pillow: return {{{2, 6}, {6, 2}}, {}};
    case Family::fold: return {{{1, 2}, {2, 1}}, {}};
    case Family::slit: return {{}, {{1, 6}, {4, 1}}};
    case Family::crease: return {{}, {{1, 4}}};
    case Family::sphere: {
      const int f2 = p.n * p.n;
      if (p.n == 1) return {{{3, 20}, {5, 12}}, {}};
      return {{{3, 20 * f2}, {5, 12}, {6, 10 * f2 - 10}}, {}};
    }
    case Family::cones: {
      const int pairs = 2 * p.n * cone_scatter_tube(p.n);
      return {{{3, pairs}, {5, pairs}}, {}};
    }
  }
  return {};
}

int family_euler_characteristic(Family family) {
  switch (family) {
    case Family::torus:
    case Family::cones: return 0;
    case Family::genus2: return -2;
    case Family::box:
    case Family::disk:
    case Family::slit:
    case Family::crease: return 1;
    default: return 2;
  }
}

}  // namespace tmq
