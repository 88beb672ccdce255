#include "tools/gen/fold.h"

#include <array>
#include <cmath>
#include <map>
#include <string>

#include "formats/errors.h"

namespace tmq {

TriMesh build_fold(int n) {
  if (n < 1) throw UsageError("--n must be >= 1 for fold, got " + std::to_string(n));
  const int m = 2 * n;
  TriMesh t;
  std::map<std::array<int, 3>, int> index;  // (block, i, j) canonical -> vertex
  // The canonical grid point of block b's (i, j): rim points belong to B1
  // (B2's (i, j) is B1's (j, i)); on the fold, (0, t) is (t, 0).
  auto canonical = [&](int b, int i, int j) {
    if (b == 1 && (i == m || j == m)) {
      std::swap(i, j);
      b = 0;
    }
    if (i == 0 && j > 0) std::swap(i, j);
    return std::array<int, 3>{b, i, j};
  };
  auto vertex = [&](int b, int i, int j) {
    const std::array<int, 3> key = canonical(b, i, j);
    auto [it, inserted] = index.emplace(key, static_cast<int>(t.positions.size()));
    if (inserted) {
      const int bi = key[1], bj = key[2];
      // B2's interior (i, j) sits under B1's (j, i)
      const double x = key[0] == 0 ? bi : bj, y = key[0] == 0 ? bj : bi;
      const double phi = 4 * std::atan2(y, x);
      const double rho = std::hypot(x, y) / m;
      const double z = (key[0] == 0 ? 1 : -1) * (1 - static_cast<double>(std::max(bi, bj)) / m);
      t.positions.push_back({rho * std::cos(phi), rho * std::sin(phi), z});
    }
    return it->second;
  };
  auto tri = [&](int b, std::array<std::array<int, 2>, 3> c) {
    std::array<int, 3> f{};
    for (int k = 0; k < 3; ++k) {
      f[k] = vertex(b, c[k][0], c[k][1]);
      t.uvs.push_back({static_cast<double>(c[k][0]), static_cast<double>(c[k][1])});
    }
    t.faces.push_back(f);
  };
  for (int b = 0; b < 2; ++b) {
    // the fan at a over the rim of [0, 2]^2
    const std::array<std::array<int, 2>, 5> rim{{{2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}}};
    for (int k = 0; k < 4; ++k) tri(b, {{{0, 0}, rim[k], rim[k + 1]}});
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        if (i < 2 && j < 2) continue;
        tri(b, {{{i, j}, {i + 1, j}, {i + 1, j + 1}}});
        tri(b, {{{i, j}, {i + 1, j + 1}, {i, j + 1}}});
      }
  }
  return t;
}

}  // namespace tmq
