// Step 5c of make_seamless_mesh (formats/FORMATS.md): the repair of snapping
// conflicts by slides.
//
// Rounding the translations to the grid can leave a closed iso-line (a
// boundary loop around a handle or hole, say) shifted by a few grid steps
// when it comes round, or two cones on one iso-line a few steps apart. A
// "slide" along a path of interior edges from a vertex of the conflict to
// another sink (cone or boundary vertex) adds a translation delta to every
// transition crossing the path from its right to its left side (transported
// along the path): every vertex inside the path keeps its holonomy exactly,
// only the path's two ends (sinks) see the change, and the faces along the
// path stretch by delta. delta is solved exactly from the (linear, +-1 /
// +-1/2) effect measured with unit trials.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "formats/seamless_steps.h"

namespace tmq::seamless_steps {

namespace {

class SlideRepair {
 public:
  SlideRepair(const SeamlessContext& cx, const std::vector<char>& is_sink, Placement& place, EdgeTransitions& T)
      : cx_(cx), is_sink_(is_sink), place_(place), T_(T), g_(cx.grid),
        class_done_(2 * cx.mesh.num_vertices(), 0) {}

  // One slide per conflict, in order; coupled conflicts (one slide undoing
  // another) are left to the joint solve, so the rounds are bounded.
  void one_per_conflict(std::vector<Conflict>& conflicts) {
    if (conflicts.empty()) return;
    std::vector<char> hopeless(place_.num_aligned(), 0);
    const int max_rounds = 2 * static_cast<int>(conflicts.size()) + 2;
    for (int round = 0; round < max_rounds; ++round) {
      const Conflict* next = nullptr;
      for (const Conflict& c : conflicts)
        if (!hopeless[c.index]) {
          next = &c;
          break;
        }
      if (!next) break;
      const Conflict cf = *next;
      if (!try_repair(cf)) hopeless[cf.index] = 1;
      place_.run(conflicts);
    }
  }

  // Coupled conflicts (cones tied by several feature lines, say): slides
  // between every sink of a conflict's class and its nearest other sink,
  // their effects on all conflicts measured (exact: multiples of 1/2 grid
  // step per step), and the small system solved exactly for integer steps.
  void joint(std::vector<Conflict>& conflicts) {
    for (int pass = 0; pass < 3 && !conflicts.empty() && conflicts.size() <= 400; ++pass) {
      const std::vector<std::vector<int>> paths = slide_paths(involved_sinks(conflicts));
      if (paths.empty()) break;
      if (!joint_pass(paths, conflicts)) break;
    }
  }

 private:
  int nv() const { return cx_.mesh.num_vertices(); }
  int crossings(int v) const {
    const int n = cx_.fans.size(v);
    return cx_.conn.vertex_on_boundary[v] ? n - 1 : n;
  }
  // The vertex across the i-th crossing of v's fan.
  int neighbour(int v, int i) const { return vertex_at(cx_.mesh, prev_halfedge(cx_.fans.of(v)[i])); }

  int halfedge_from_to(int a, int b) const {
    for (int i = 0; i < cx_.fans.size(a); ++i) {
      const int h = cx_.fans.of(a)[i];
      if (vertex_at(cx_.mesh, next_halfedge(h)) == b) return h;
    }
    return -1;
  }

  // Adds delta (in the chart of the left face of the path's first edge) along `path`.
  void slide(const std::vector<int>& path, Vec2 delta) {
    const Connectivity& conn = cx_.conn;
    for (size_t i = 0; i + 1 < path.size(); ++i) {
      const int hl = halfedge_from_to(path[i], path[i + 1]);  // in the left face
      const int hr = conn.twin[hl];                           // right face -> left face
      const int e = conn.edge_of[hl];
      if (hr == conn.edge_halfedge[e]) T_.t_edge[e] = T_.t_edge[e] + delta;
      else T_.t_edge[e] = T_.t_edge[e] - rotate(delta, T_.rot[hl]);
      if (i + 2 < path.size()) {
        // transport delta from left(e_i) to left(e_{i+1}) clockwise around path[i+1]:
        // the ccw composite C from left(e_{i+1}) to left(e_i), inverted
        const int p = path[i + 1];
        const int h_out = halfedge_from_to(p, path[i + 2]);
        Transition C;
        int h = h_out;
        while (h / 3 != hl / 3) {
          C = C.then(T_(prev_halfedge(h)));
          h = conn.twin[prev_halfedge(h)];
        }
        delta = C.inverse().apply_vector(delta);
      }
    }
  }

  // Tries one slide for conflict cf; true if applied (then re-run place).
  bool try_repair(const Conflict cf) {
    const std::vector<int>& node_root = place_.node_root();
    const std::vector<char>& in_constraint = place_.in_constraint();
    const int root = node_root[cf.node];
    std::vector<char> in_class(nv(), 0);
    for (int n = 0; n < 2 * nv(); ++n)
      if (node_root[n] == root) in_class[n / 2] = 1;
    int start = -1;
    for (int v = 0; v < nv() && start < 0; ++v)
      if (in_class[v] && is_sink_[v]) start = v;
    if (start < 0) return false;
    // BFS through vertices outside every constraint to the best sink outside the class
    std::vector<int> from(nv(), -2);
    std::vector<int> q{start};
    from[start] = -1;
    int best = -1, best_prio = 9;
    for (size_t head = 0; head < q.size() && best_prio > 0; ++head) {
      const int v = q[head];
      for (int i = 0; i < crossings(v); ++i) {
        const int w = neighbour(v, i);
        if (from[w] != -2 || in_class[w]) continue;
        from[w] = v;
        if (is_sink_[w]) {
          const int prio = !in_constraint[w] ? 0 : class_done_[node_root[2 * w]] || class_done_[node_root[2 * w + 1]] ? 2 : 1;
          if (prio < best_prio) best = w, best_prio = prio;
          continue;  // paths end at sinks
        }
        if (!in_constraint[w]) q.push_back(w);
      }
    }
    if (best < 0) return false;
    std::vector<int> path;
    for (int v = best; v >= 0; v = from[v]) path.push_back(v);
    std::reverse(path.begin(), path.end());
    // measure the effect of unit slides on this conflict's amount
    const std::vector<Vec2> saved = T_.t_edge;
    auto amount_after = [&](Vec2 d, bool& found) {
      T_.t_edge = saved;
      slide(path, d);
      std::vector<Conflict> c2;
      place_.run(c2);
      for (const Conflict& x : c2)
        if (x.index == cf.index) {
          found = true;
          return x.amount;
        }
      found = false;
      return 0.0;
    };
    bool fu, fv;
    const double au = amount_after({g_, 0}, fu), av = amount_after({0, g_}, fv);
    const double cu = fu ? (au - cf.amount) / g_ : -cf.amount / g_;
    const double cv = fv ? (av - cf.amount) / g_ : -cf.amount / g_;
    Vec2 d{};
    bool ok = false;
    for (int ax = 0; ax < 2 && !ok; ++ax) {
      const double c = ax == 0 ? cu : cv;
      if (c == 0) continue;
      const double k = -cf.amount / c / g_;  // number of grid steps
      if (k == std::nearbyint(k)) {
        d[ax] = k * g_;
        ok = true;
      }
    }
    T_.t_edge = saved;
    if (!ok) return false;
    slide(path, d);
    class_done_[root] = 1;
    return true;
  }

  // The sinks of every conflict's class; for a class without sinks (a closed
  // loop through constrained vertices only) up to 6 sinks nearest to it.
  std::vector<char> involved_sinks(const std::vector<Conflict>& conflicts) const {
    const std::vector<int>& node_root = place_.node_root();
    std::vector<char> involved(nv(), 0);
    for (const Conflict& cf : conflicts) {
      const int root = node_root[cf.node];
      std::vector<int> q;
      std::vector<char> seen(nv(), 0);
      bool has_sink = false;
      for (int n = 0; n < 2 * nv(); ++n)
        if (node_root[n] == root) {
          if (is_sink_[n / 2]) involved[n / 2] = 1, has_sink = true;
          if (!seen[n / 2]) seen[n / 2] = 1, q.push_back(n / 2);
        }
      if (has_sink) continue;
      int found = 0;
      for (size_t head = 0; head < q.size() && found < 6; ++head) {
        const int v = q[head];
        for (int i = 0; i < crossings(v) && found < 6; ++i) {
          const int w = neighbour(v, i);
          if (seen[w]) continue;
          seen[w] = 1;
          if (is_sink_[w]) {
            involved[w] = 1;
            ++found;
          } else {
            q.push_back(w);
          }
        }
      }
    }
    return involved;
  }

  // Up to 3 slides from every involved sink, to its nearest sinks (each pair once).
  std::vector<std::vector<int>> slide_paths(const std::vector<char>& involved) const {
    std::vector<std::vector<int>> paths;
    std::vector<std::pair<int, int>> used_pairs;
    for (int sv = 0; sv < nv(); ++sv) {
      if (!involved[sv]) continue;
      std::vector<int> from(nv(), -2);
      std::vector<int> q{sv};
      from[sv] = -1;
      std::vector<int> found;
      for (size_t head = 0; head < q.size() && found.size() < 3; ++head) {
        const int v = q[head];
        for (int i = 0; i < crossings(v) && found.size() < 3; ++i) {
          const int w = neighbour(v, i);
          if (from[w] != -2) continue;
          from[w] = v;
          if (is_sink_[w]) {
            const std::pair<int, int> pr{std::min(sv, w), std::max(sv, w)};
            if (std::find(used_pairs.begin(), used_pairs.end(), pr) == used_pairs.end()) {
              found.push_back(w);
              used_pairs.push_back(pr);
            }
            continue;
          }
          q.push_back(w);  // through feature vertices too: their effect is measured
        }
      }
      for (int best : found) {
        std::vector<int> path;
        for (int v = best; v >= 0; v = from[v]) path.push_back(v);
        std::reverse(path.begin(), path.end());
        paths.push_back(std::move(path));
      }
    }
    return paths;
  }

  // One pass of the joint solve: every tie / loop equation is a row (also
  // those that hold now), every slide's u and v step a column. False: stop.
  bool joint_pass(const std::vector<std::vector<int>>& paths, std::vector<Conflict>& conflicts) {
    std::vector<Conflict> events;
    place_.run(events, true);
    const size_t m = events.size(), ncol = 2 * paths.size();
    if (m > 2000) return false;
    std::vector<std::pair<size_t, bool>> keys;
    for (const Conflict& cf : events) keys.push_back({cf.index, cf.cycle});
    auto amounts = [&](const std::vector<Conflict>& cs) {
      std::vector<double> a(m, 0);
      size_t r = 0;
      for (const Conflict& c : cs) {  // same order as `events` (same union-find structure)
        while (r < m && keys[r] != std::make_pair(c.index, c.cycle)) ++r;
        if (r < m) a[r++] = c.amount;
      }
      return a;
    };
    const std::vector<double> a0 = amounts(events);
    const std::vector<Vec2> saved = T_.t_edge;
    // integer matrix: 2 x (change of amount per grid step)
    std::vector<std::vector<long long>> A(m, std::vector<long long>(ncol + 1, 0));
    bool exact = true;
    for (size_t j = 0; j < ncol && exact; ++j) {
      T_.t_edge = saved;
      slide(paths[j / 2], j % 2 == 0 ? Vec2{g_, 0} : Vec2{0, g_});
      std::vector<Conflict> c2;
      place_.run(c2, true);
      const std::vector<double> a1 = amounts(c2);
      for (size_t r = 0; r < m; ++r) {
        const double x = 2 * (a1[r] - a0[r]) / g_;
        if (x != std::nearbyint(x) || std::fabs(x) > 64) exact = false;
        A[r][j] = static_cast<long long>(x);
      }
    }
    T_.t_edge = saved;
    for (size_t r = 0; r < m && exact; ++r) {
      const double b = -2 * a0[r] / g_;  // A k = b  with k in grid steps
      if (b != std::nearbyint(b) || std::fabs(b) > 1e12) exact = false;
      A[r][ncol] = static_cast<long long>(b);
    }
    if (!exact) return false;
    std::vector<long long> k;
    if (!solve_integer_steps(std::move(A), ncol, k)) return false;
    for (size_t j = 0; j < ncol; ++j)
      if (k[j] != 0) slide(paths[j / 2], j % 2 == 0 ? Vec2{k[j] * g_, 0} : Vec2{0, k[j] * g_});
    place_.run(conflicts);
    return true;
  }

  const SeamlessContext& cx_;
  const std::vector<char>& is_sink_;
  Placement& place_;
  EdgeTransitions& T_;
  const double g_;
  std::vector<char> class_done_;  // per (vertex, axis) class root: a slide was applied for it
};

}  // namespace

void repair_by_slides(const SeamlessContext& cx, const std::vector<char>& is_sink, Placement& place,
                      EdgeTransitions& T, std::vector<Conflict>& conflicts) {
  SlideRepair repair(cx, is_sink, place, T);
  repair.one_per_conflict(conflicts);
  repair.joint(conflicts);
}

bool solve_integer_steps(std::vector<std::vector<long long>> A, size_t ncol, std::vector<long long>& k) {
  const size_t m = A.size();
  // exact Gauss-Jordan elimination over the rationals (fraction-free rows)
  std::vector<int> pivot_col(m, -1);
  size_t rank = 0;
  for (size_t col = 0; col < ncol && rank < m; ++col) {
    size_t pr = m;
    for (size_t r = rank; r < m; ++r)  // prefer a unit pivot
      if (A[r][col] != 0 && (pr == m || std::llabs(A[r][col]) < std::llabs(A[pr][col]))) pr = r;
    if (pr == m) continue;
    std::swap(A[pr], A[rank]);
    for (size_t r = 0; r < m; ++r) {
      if (r == rank || A[r][col] == 0) continue;
      const long long f = A[r][col], pv = A[rank][col];
      long long gg = 0;
      for (size_t c = 0; c <= ncol; ++c) {
        long long x, y, z;
        if (__builtin_mul_overflow(A[r][c], pv, &x) || __builtin_mul_overflow(A[rank][c], f, &y) ||
            __builtin_sub_overflow(x, y, &z))
          return false;  // overflow
        A[r][c] = z;
        gg = std::gcd(gg, std::llabs(z));
      }
      if (gg > 1)
        for (size_t c = 0; c <= ncol; ++c) A[r][c] /= gg;
    }
    pivot_col[rank] = static_cast<int>(col);
    ++rank;
  }
  for (size_t r = rank; r < m; ++r)
    if (A[r][ncol] != 0) return false;  // inconsistent
  // Integer steps: rows read pv k_pivot + sum a_f k_free = b. Choose the free
  // steps in {0, 1} so that every row with |pv| = 2 has the right parity
  // (a system over GF(2)); rows with |pv| = 1 are always whole.
  k.assign(ncol, 0);
  std::vector<char> is_pivot(ncol, 0);
  for (size_t r = 0; r < rank; ++r) is_pivot[pivot_col[r]] = 1;
  std::vector<size_t> free_cols;
  for (size_t c = 0; c < ncol; ++c)
    if (!is_pivot[c]) free_cols.push_back(c);
  std::vector<std::vector<char>> G;  // parity rows: bits of free columns + rhs
  for (size_t r = 0; r < rank; ++r) {
    const long long pv = std::llabs(A[r][pivot_col[r]]);
    if (pv == 1) continue;
    if (pv != 2) return false;
    std::vector<char> row(free_cols.size() + 1, 0);
    for (size_t i = 0; i < free_cols.size(); ++i) row[i] = static_cast<char>(A[r][free_cols[i]] & 1);
    row.back() = static_cast<char>(A[r][ncol] & 1);
    G.push_back(std::move(row));
  }
  std::vector<int> gp;  // pivot column of each reduced parity row
  size_t gr = 0;
  for (size_t c = 0; c < free_cols.size() && gr < G.size(); ++c) {
    size_t pr = gr;
    while (pr < G.size() && !G[pr][c]) ++pr;
    if (pr == G.size()) continue;
    std::swap(G[pr], G[gr]);
    for (size_t r = 0; r < G.size(); ++r)
      if (r != gr && G[r][c])
        for (size_t i = 0; i <= free_cols.size(); ++i) G[r][i] ^= G[gr][i];
    gp.push_back(static_cast<int>(c));
    ++gr;
  }
  for (size_t r = gr; r < G.size(); ++r)
    if (G[r].back()) return false;  // parity cannot be met
  for (size_t r = 0; r < gr; ++r) k[free_cols[gp[r]]] = G[r].back();
  for (size_t r = 0; r < rank; ++r) {
    long long rhs = A[r][ncol];
    for (size_t c : free_cols) rhs -= A[r][c] * k[c];
    const long long pv = A[r][pivot_col[r]];
    if (rhs % pv != 0) return false;  // not a whole number of grid steps
    k[pivot_col[r]] = rhs / pv;
  }
  return true;
}

}  // namespace tmq::seamless_steps
