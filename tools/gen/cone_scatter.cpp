#include "tools/gen/cone_scatter.h"

#include <array>
#include <cmath>
#include <vector>

#include "formats/errors.h"
#include "tools/gen/splitmix.h"

namespace tmq {

namespace {

constexpr std::uint64_t kPlacementSeed = 0x636f6e6573ull;  // "cones"
constexpr int kSmoothingIterations = 12;

// Re-splits the hexagon of quads A and B, which share the edge A[k] -> A[k+1],
// along the diagonal h1-h4 (`second` false) or h2-h5 (true), where h is the
// hexagon ccw starting at A[k+1]: h = (A[k+1], A[k+2], A[k+3], A[k], B..., B...).
// h0 and h3 (the shared edge's ends) lose a quad, the diagonal's ends gain one.
void rotate_edge(std::array<int, 4>& a, std::array<int, 4>& b, int k, bool second) {
  int m = 0;
  while (m < 4 && b[m] != a[k]) ++m;
  if (m == 4 || b[(m + 3) % 4] != a[(k + 1) % 4])
    throw AlgorithmError("cones family: quads do not share the edge to rotate (a bug)");
  const std::array<int, 6> h{a[(k + 1) % 4], a[(k + 2) % 4], a[(k + 3) % 4],
                             a[k],           b[(m + 1) % 4], b[(m + 2) % 4]};
  // Each new quad starts at h3 or h0, the straight corner between two of its
  // collinear sides, so the diagonal of the triangle split leaves from there.
  if (!second) {
    a = {h[3], h[4], h[1], h[2]};
    b = {h[0], h[1], h[4], h[5]};
  } else {
    a = {h[3], h[4], h[5], h[2]};
    b = {h[0], h[1], h[2], h[5]};
  }
}

}  // namespace

int cone_scatter_tube(int n) { return std::max(1, n / 2); }

QuadMesh cone_scatter_torus(int n) {
  if (n < 1) throw UsageError("--n must be >= 1 for cones, got " + std::to_string(n));
  const int B = kConeScatterBlock;
  const int bm = cone_scatter_tube(n);
  const int nx = n * B, ny = bm * B;
  auto vid = [&](int i, int j) { return ((j % ny + ny) % ny) * nx + ((i % nx + nx) % nx); };
  auto qid = [&](int i, int j) { return j * nx + i; };
  QuadMesh m;
  m.quads.reserve(static_cast<size_t>(nx) * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) m.quads.push_back({vid(i, j), vid(i + 1, j), vid(i + 1, j + 1), vid(i, j + 1)});

  SplitMix64 rng(kPlacementSeed);
  for (int by = 0; by < bm; ++by)
    for (int bx = 0; bx < n; ++bx) {
      const bool horizontal = rng.below(2) == 0;
      const bool second = rng.below(2) == 0;
      // The two quads span 2 x 1 (or 1 x 2) cells; their vertices stay inside
      // the block's open interior [1, B-1].
      const int along = 1 + static_cast<int>(rng.below(B - 3));  // 1..B-3
      const int other = 1 + static_cast<int>(rng.below(B - 2));  // 1..B-2
      const int i = bx * B + (horizontal ? along : other), j = by * B + (horizontal ? other : along);
      if (horizontal) rotate_edge(m.quads[qid(i, j)], m.quads[qid(i + 1, j)], 1, second);
      else rotate_edge(m.quads[qid(i, j)], m.quads[qid(i, j + 1)], 2, second);
    }

  // Relax in the plane of the grid (coordinates modulo nx, ny), neighbours
  // along quad edges; a regular grid vertex is a fixed point.
  std::vector<std::vector<int>> nb(static_cast<size_t>(nx) * ny);
  for (const auto& q : m.quads)
    for (int k = 0; k < 4; ++k) {
      const int a = q[k], b = q[(k + 1) % 4];
      nb[a].push_back(b);  // every interior edge is seen once from each side
    }
  std::vector<double> x(nb.size()), y(nb.size());
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) x[vid(i, j)] = i, y[vid(i, j)] = j;
  auto wrap = [](double d, double period) {
    if (d > period / 2) return d - period;
    if (d < -period / 2) return d + period;
    return d;
  };
  for (int it = 0; it < kSmoothingIterations; ++it) {
    std::vector<double> nxv = x, nyv = y;
    for (size_t v = 0; v < nb.size(); ++v) {
      double dx = 0, dy = 0;
      for (int w : nb[v]) dx += wrap(x[w] - x[v], nx), dy += wrap(y[w] - y[v], ny);
      nxv[v] = x[v] + 0.5 * dx / nb[v].size();
      nyv[v] = y[v] + 0.5 * dy / nb[v].size();
    }
    x.swap(nxv);
    y.swap(nyv);
  }
  const double R = 2.0, r = 1.0, pi = std::acos(-1.0);
  m.positions.resize(nb.size());
  for (size_t v = 0; v < nb.size(); ++v) {
    const double theta = 2 * pi * x[v] / nx, phi = 2 * pi * y[v] / ny;
    m.positions[v] = {(R + r * std::cos(phi)) * std::cos(theta), (R + r * std::cos(phi)) * std::sin(theta),
                      r * std::sin(phi)};
  }
  return m;
}

}  // namespace tmq
