#include "tools/embed/coarse_quad_mesh.h"

#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <string>

#include "formats/errors.h"
#include "formats/union_find.h"

namespace tmq::embed {
namespace {

// A unit segment on a patch side: arc, unit index from the arc's `from`, and
// whether the patch uses the arc forward (+a) on that side.
struct SideUnit {
  int arc = -1;
  long k = 0;
  bool forward = true;
};

[[noreturn]] void fail(const std::string& m) {
  throw AlgorithmError("coarse quad mesh of the quantization: " + m);
}

}  // namespace

CoarseQuadMesh build_coarse_quad_mesh(const TMesh& t, const PatchFrames& f) {
  const int N = static_cast<int>(t.nodes.size());
  const int A = static_cast<int>(t.arcs.size());
  const int P = static_cast<int>(t.patches.size());
  CoarseQuadMesh m;

  // --- grid points and their identification
  // (every count is checked before it is added or multiplied: q, W and H come
  // from a file and may be anything up to LONG_MAX)
  constexpr long kMaxPoints = 1L << 30;
  auto too_fine = [] { fail("more than 2^30 grid points: the quantization is far too fine for a layout"); };
  std::vector<long> arc_base(A), patch_base(P);
  long n = N;
  for (int a = 0; a < A; ++a) {
    if (t.arcs[a].q > kMaxPoints) too_fine();
    arc_base[a] = n, n += t.arcs[a].q + 1;
    if (n > kMaxPoints) too_fine();
  }
  for (int p = 0; p < P; ++p) {
    patch_base[p] = n;
    if (f.wq[p] > kMaxPoints || f.hq[p] > kMaxPoints || (f.wq[p] + 1) > kMaxPoints / (f.hq[p] + 1)) too_fine();
    n += (f.wq[p] + 1) * (f.hq[p] + 1);
    if (n > kMaxPoints) too_fine();
  }
  auto grid = [&](int p, long i, long j) { return patch_base[p] + i * (f.hq[p] + 1) + j; };
  auto side_point = [&](int p, int s, long pos) {
    const long W = f.wq[p], H = f.hq[p];
    switch (s) {
      case 0: return grid(p, pos, 0);
      case 1: return grid(p, W, pos);
      case 2: return grid(p, W - pos, H);
      default: return grid(p, 0, H - pos);
    }
  };
  UnionFind<long> uf(n);
  for (int a = 0; a < A; ++a) {
    const TArc& arc = t.arcs[a];
    uf.unite(arc_base[a], arc.from);
    uf.unite(arc_base[a] + arc.q, arc.to);
    for (int lr = 0; lr < 2; ++lr) {
      const ArcSide& as = lr == 0 ? f.left[a] : f.right[a];
      if (as.patch < 0) continue;
      for (long k = 0; k <= arc.q; ++k) {
        long pos = lr == 0 ? as.qoffset + k : as.qoffset + arc.q - k;
        uf.unite(arc_base[a] + k, side_point(as.patch, as.side, pos));
      }
    }
  }
  std::vector<int> id(n, -1);
  for (long e = 0; e < n; ++e) {
    long r = uf.find(e);
    if (id[r] < 0) id[r] = m.num_vertices++;
    id[e] = id[r];
  }
  const int V = m.num_vertices;
  m.vertex_node.assign(V, -1);
  m.vertex_singular.assign(V, -1);
  m.vertex_feature_node.assign(V, 0);
  m.node_vertex.assign(N, -1);
  for (int i = 0; i < N; ++i) {
    int v = id[i];
    m.node_vertex[i] = v;
    if (m.vertex_node[v] < 0) m.vertex_node[v] = i;
    NodeKind k = t.nodes[i].kind;
    if (k == NodeKind::cone || k == NodeKind::corner) {
      if (m.vertex_singular[v] >= 0)
        fail("the quantization is invalid: singular nodes " + std::to_string(m.vertex_singular[v]) + " and " +
             std::to_string(i) + " coincide (a path of quantized length 0 joins them)");
      m.vertex_singular[v] = i;
      m.vertex_feature_node[v] = 0;
    } else if (t.nodes[i].vertex >= 0 && m.vertex_singular[v] < 0) {
      // a feature node (a curve ends, turns or branches at this mesh vertex):
      // its separatrices start here like a singularity's, the vertex stays regular
      m.vertex_singular[v] = i;
      m.vertex_feature_node[v] = 1;
    }
  }

  // --- cells
  std::vector<int> first_cell(P, -1);
  for (int p = 0; p < P; ++p) {
    if (f.degenerate(p)) continue;
    first_cell[p] = m.num_cells();
    for (long i = 0; i < f.wq[p]; ++i)
      for (long j = 0; j < f.hq[p]; ++j) {
        CoarseQuadMesh::Cell c;
        c.patch = p, c.i = i, c.j = j;
        // Two corners of a cell may be one vertex (a cell complex, not a simplicial one): the
        // cell of a valence-1 cone has its two edges at the cone glued, so their other ends
        // coincide, and a patch may touch itself next to a cone of valence 1 or 2. What makes
        // an identification invalid is checked below on edges and fans (manifold, orientation,
        // one fan per vertex, valences) and on the Euler characteristic.
        c.v = {id[grid(p, i, j)], id[grid(p, i + 1, j)], id[grid(p, i + 1, j + 1)], id[grid(p, i, j + 1)]};
        m.cells.push_back(c);
      }
  }
  const int C = m.num_cells();
  if (C == 0) fail("no cell: every patch is quantized to zero area");
  auto cell_of = [&](int p, long i, long j) { return first_cell[p] + static_cast<int>(i * f.hq[p] + j); };
  auto cell_halfedge = [&](int p, int s, long pos) {
    const long W = f.wq[p], H = f.hq[p];
    switch (s) {
      case 0: return 4 * cell_of(p, pos, 0) + 0;
      case 1: return 4 * cell_of(p, W - 1, pos) + 1;
      case 2: return 4 * cell_of(p, W - 1 - pos, H - 1) + 2;
      default: return 4 * cell_of(p, 0, H - 1 - pos) + 3;
    }
  };

  // unit segments per patch side
  std::vector<std::array<std::vector<SideUnit>, 4>> units(P);
  for (int p = 0; p < P; ++p)
    for (int s = 0; s < 4; ++s)
      for (const HalfArc& h : t.patches[p].sides[s]) {
        const long q = t.arcs[h.arc].q;
        for (long u = 0; u < q; ++u) units[p][s].push_back({h.arc, h.forward ? u : q - 1 - u, h.forward});
      }
  // The unit segment at (p, s, pos) seen from inside p: the cell halfedge there
  // (through collapsed patches), with the transition chart(p0) -> chart(patch of the cell).
  // Returns -1 (and the last arc in *last_arc) when the chain reaches the boundary.
  const long limit = 4L * (n + 1);
  auto resolve = [&](int p, int s, long pos, Transition& T, int* last_arc, std::vector<int>* chain) -> int {
    for (long steps = 0; steps < limit; ++steps) {
      if (!f.degenerate(p)) return cell_halfedge(p, s, pos);
      const int s2 = (s + 2) % 4;
      const long pos2 = f.side_length(p, s2) - 1 - pos;
      const SideUnit u = units[p][s2][pos2];
      const ArcSide& other = u.forward ? f.right[u.arc] : f.left[u.arc];
      if (last_arc) *last_arc = u.arc;
      if (other.patch < 0) return -1;
      T = T.then(f.across(u.arc, u.forward));
      if (chain) chain->push_back(2 * u.arc + (u.forward ? 1 : 0));
      const long q = t.arcs[u.arc].q;
      pos = u.forward ? other.qoffset + (q - 1 - u.k) : other.qoffset + u.k;
      p = other.patch, s = other.side;
    }
    fail("a chain of collapsed patches through patch " + std::to_string(p) + " closes on itself");
  };

  // --- twins and transitions
  m.twin.assign(4 * C, -1);
  m.transition.assign(4 * C, {});
  m.boundary_arc.assign(4 * C, -1);
  m.crossed_start.assign(4 * C + 1, 0);
  std::vector<int> chain;
  for (int c = 0; c < C; ++c) {
    const auto& cell = m.cells[c];
    const int p = cell.patch;
    const long W = f.wq[p], H = f.hq[p], i = cell.i, j = cell.j;
    for (int k = 0; k < 4; ++k) {
      const int h = 4 * c + k;
      m.crossed_start[h] = static_cast<int>(m.crossed.size());
      m.crossed_start[h + 1] = m.crossed_start[h];
      int s = -1;
      long pos = 0;
      if (k == 0) { if (j == 0) s = 0, pos = i; else m.twin[h] = 4 * cell_of(p, i, j - 1) + 2; }
      if (k == 1) { if (i == W - 1) s = 1, pos = j; else m.twin[h] = 4 * cell_of(p, i + 1, j) + 3; }
      if (k == 2) { if (j == H - 1) s = 2, pos = W - 1 - i; else m.twin[h] = 4 * cell_of(p, i, j + 1) + 0; }
      if (k == 3) { if (i == 0) s = 3, pos = H - 1 - j; else m.twin[h] = 4 * cell_of(p, i - 1, j) + 1; }
      if (s < 0) continue;
      const SideUnit u = units[p][s][pos];
      const ArcSide& other = u.forward ? f.right[u.arc] : f.left[u.arc];
      if (other.patch < 0) {
        m.boundary_arc[h] = u.arc;
        continue;
      }
      Transition T = f.across(u.arc, u.forward);
      chain.assign(1, 2 * u.arc + (u.forward ? 1 : 0));
      const long q = t.arcs[u.arc].q;
      long opos = u.forward ? other.qoffset + (q - 1 - u.k) : other.qoffset + u.k;
      int last = u.arc;
      int h2 = resolve(other.patch, other.side, opos, T, &last, &chain);
      if (h2 < 0) {
        m.boundary_arc[h] = last;
        continue;
      }
      m.twin[h] = h2;
      m.transition[h] = T;
      m.crossed.insert(m.crossed.end(), chain.begin(), chain.end());
      m.crossed_start[h + 1] = static_cast<int>(m.crossed.size());
    }
  }
  for (int h = 0; h < 4 * C; ++h) {
    int g = m.twin[h];
    if (g < 0) continue;
    if (m.twin[g] != h)
      fail("edge " + std::to_string(h / 4) + ":" + std::to_string(h % 4) + " is shared by more than two cells");
    if (m.from(h) != m.to(g) || m.to(h) != m.from(g))
      fail("the cells " + std::to_string(h / 4) + " and " + std::to_string(g / 4) +
           " meet with inconsistent orientation (non-manifold identification)");
  }

  // --- vertices: valence, boundary, fans
  m.valence.assign(V, 0);
  m.on_boundary.assign(V, 0);
  m.vertex_halfedge.assign(V, -1);
  for (int h = 0; h < 4 * C; ++h) {
    int v = m.from(h);
    ++m.valence[v];
    if (m.twin[h] < 0) {
      if (m.on_boundary[v]) fail("vertex " + std::to_string(v) + " has two boundary fans (non-manifold)");
      m.on_boundary[v] = 1;
      m.vertex_halfedge[v] = h;
    } else if (m.vertex_halfedge[v] < 0) {
      m.vertex_halfedge[v] = h;
    }
  }
  auto describe = [&](int v) {
    std::string s = "vertex " + std::to_string(v);
    if (m.vertex_node[v] >= 0) s += " (T-mesh node " + std::to_string(m.vertex_node[v]) + ")";
    return s;
  };
  for (int v = 0; v < V; ++v) {
    if (m.vertex_halfedge[v] < 0) continue;  // grid point without a cell: a collapsed point of a degenerate patch
    int count = 0, h = m.vertex_halfedge[v];
    do {
      ++count;
      h = m.rotate_ccw(h);
    } while (h >= 0 && h != m.vertex_halfedge[v] && count <= m.valence[v]);
    if (count != m.valence[v]) fail(describe(v) + " is non-manifold (its cells form more than one fan)");
    const int sn = m.vertex_singular[v];
    int expect = m.on_boundary[v] ? 2 : 4;
    if (sn >= 0 && !m.vertex_feature_node[v]) {
      const TNode& node = t.nodes[sn];
      if ((node.kind == NodeKind::cone) == static_cast<bool>(m.on_boundary[v]))
        fail(describe(v) + ": the " + std::string(to_string(node.kind)) + " node " + std::to_string(sn) + " is " +
             (m.on_boundary[v] ? "on" : "off") + " the boundary of the quad mesh");
      expect = node.valence;
    }
    if (m.valence[v] != expect)
      fail(describe(v) + " has " + std::to_string(m.valence[v]) + " cells, expected " + std::to_string(expect) +
           (sn >= 0 ? " (the valence of " + std::string(to_string(t.nodes[sn].kind)) + " node " + std::to_string(sn) + ")"
                    : " (no other irregular vertex may exist)"));
  }
  for (int i = 0; i < N; ++i) {
    NodeKind k = t.nodes[i].kind;
    if ((k == NodeKind::cone || k == NodeKind::corner) && m.vertex_halfedge[m.node_vertex[i]] < 0)
      fail("the " + std::string(to_string(k)) + " node " + std::to_string(i) + " is in no cell");
  }
  // Euler characteristic
  {
    long used = 0, bnd = 0;
    for (int v = 0; v < V; ++v) used += m.vertex_halfedge[v] >= 0;
    for (int h = 0; h < 4 * C; ++h) bnd += m.twin[h] < 0;
    long E = (4L * C + bnd) / 2;
    long chi = used - E + C;
    long chi_t = static_cast<long>(t.nodes.size()) - static_cast<long>(t.arcs.size()) + static_cast<long>(t.patches.size());
    if (chi != chi_t)
      fail("Euler characteristic " + std::to_string(chi) + " differs from the T-mesh's " + std::to_string(chi_t) +
           " (the quantization collapses a handle or a loop)");
  }

  // --- unit segments -> halfedges
  m.unit_halfedge.assign(A, {});
  m.unit_forward.assign(A, {});
  for (int a = 0; a < A; ++a) {
    const long q = t.arcs[a].q;
    m.unit_halfedge[a].assign(q, -1);
    m.unit_forward[a].assign(q, 1);
    for (long k = 0; k < q; ++k) {
      for (int lr = 0; lr < 2; ++lr) {
        const ArcSide& as = lr == 0 ? f.left[a] : f.right[a];
        if (as.patch < 0) continue;
        Transition T;
        long pos = lr == 0 ? as.qoffset + k : as.qoffset + q - 1 - k;
        int h = resolve(as.patch, as.side, pos, T, nullptr, nullptr);
        if (h < 0) continue;
        m.unit_halfedge[a][k] = h;
        m.unit_forward[a][k] = lr == 0;
        break;
      }
      if (m.unit_halfedge[a][k] < 0)
        fail("unit " + std::to_string(k) + " of arc " + std::to_string(a) + " borders no cell");
    }
  }
  // feature arcs -> feature edges
  m.feature_edge.assign(4 * C, 0);
  for (int a = 0; a < A; ++a) {
    if (t.traces[t.arcs[a].trace].kind != TraceKind::feature) continue;
    for (int h : m.unit_halfedge[a]) {
      m.feature_edge[h] = 1;
      if (m.twin[h] >= 0) m.feature_edge[m.twin[h]] = 1;
    }
  }

  // --- exact positions of the singularities in the charts of their cells' patches.
  // A search over the grid points of the singularity's class, patch by patch:
  // from a grid point on a patch side, across every arc through that point to
  // the same point in the neighbouring patch. Crossing only at points of the
  // class keeps every chart the development along a path inside the class
  // (which holds no other singularity), so each cell corner at the vertex gets
  // the singularity's position on its own sheet.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  m.singular_position.assign(4 * C, Vec2{nan, nan});
  std::vector<std::vector<int>> node_arcs(N);
  for (int a = 0; a < A; ++a) {
    node_arcs[t.arcs[a].from].push_back(a);
    if (t.arcs[a].to != t.arcs[a].from) node_arcs[t.arcs[a].to].push_back(a);
  }
  auto patch_of = [&](long g) {
    // patch_base is increasing: binary search
    int lo = 0, hi = P - 1;
    while (lo < hi) {
      int mid = (lo + hi + 1) / 2;
      if (patch_base[mid] <= g) lo = mid; else hi = mid - 1;
    }
    return lo;
  };
  for (int v = 0; v < V; ++v) {
    const int node = m.vertex_singular[v];
    if (node < 0 || m.vertex_halfedge[v] < 0) continue;
    std::map<long, Vec2> pos;                // grid point -> position of the singularity in its patch's chart
    std::map<long, std::vector<int>> how;    // grid point -> chain (see singular_chain)
    std::deque<long> queue;
    for (int a : node_arcs[node]) {
      const TArc& arc = t.arcs[a];
      const bool at_from = arc.from == node;
      const Vec2 at = at_from ? arc.uv : arc.uv + arc.length * direction_vector(arc.dir);
      for (int lr = 0; lr < 2; ++lr) {
        const ArcSide& as = lr == 0 ? f.left[a] : f.right[a];
        if (as.patch < 0) continue;
        const long sp = (lr == 0) == at_from ? as.qoffset : as.qoffset + arc.q;
        const long g = side_point(as.patch, as.side, sp);
        if (pos.count(g)) continue;
        pos[g] = (lr == 0 ? f.face_to_left[a] : f.face_to_right[a]).apply(at);
        how[g] = {2 * a + (lr == 0 ? 1 : 0)};
        queue.push_back(g);
      }
    }
    while (!queue.empty()) {
      const long g = queue.front();
      queue.pop_front();
      const int p = patch_of(g);
      const long W = f.wq[p], H = f.hq[p];
      const long i = (g - patch_base[p]) / (H + 1), j = (g - patch_base[p]) % (H + 1);
      for (int s = 0; s < 4; ++s) {
        long sp = -1;
        if (s == 0 && j == 0) sp = i;
        if (s == 1 && i == W) sp = j;
        if (s == 2 && j == H) sp = W - i;
        if (s == 3 && i == 0) sp = H - j;
        if (sp < 0) continue;
        long o = 0;
        for (const HalfArc& h : t.patches[p].sides[s]) {
          const long q = t.arcs[h.arc].q;
          if (o > sp) break;
          if (sp <= o + q) {
            const long k = h.forward ? sp - o : o + q - sp;  // point index from the arc's `from`
            const ArcSide& other = h.forward ? f.right[h.arc] : f.left[h.arc];
            if (other.patch >= 0) {
              const long osp = h.forward ? other.qoffset + q - k : other.qoffset + k;
              const long g2 = side_point(other.patch, other.side, osp);
              if (!pos.count(g2)) {
                pos[g2] = f.across(h.arc, h.forward).apply(pos[g]);
                how[g2] = how[g];
                how[g2].push_back(2 * h.arc + (h.forward ? 1 : 0));
                queue.push_back(g2);
              }
            }
          }
          o += q;
        }
      }
    }
    int h = m.vertex_halfedge[v];
    for (int c = 0; c < m.valence[v]; ++c, h = m.rotate_ccw(h)) {
      const auto& cell = m.cells[h / 4];
      const long ci[4] = {0, 1, 1, 0}, cj[4] = {0, 0, 1, 1};
      const long g = grid(cell.patch, cell.i + ci[h % 4], cell.j + cj[h % 4]);
      auto it = pos.find(g);
      if (it == pos.end())
        fail("cannot locate the " + std::string(to_string(t.nodes[node].kind)) + " node " + std::to_string(node) +
             " in the chart of patch " + std::to_string(cell.patch) + " (cell " + std::to_string(h / 4) + ")");
      m.singular_position[h] = it->second;
      m.singular_chain[h] = how[g];
    }
  }
  return m;
}

}  // namespace tmq::embed
