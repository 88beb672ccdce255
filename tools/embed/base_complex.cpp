#include "tools/embed/base_complex.h"

#include <string>

#include "formats/errors.h"

namespace tmq::embed {
namespace {

[[noreturn]] void fail(const std::string& m) { throw AlgorithmError("layout (base complex): " + m); }

}  // namespace

BaseComplex build_base_complex(const CoarseQuadMesh& m) {
  const int C = m.num_cells();
  const int H = 4 * C;
  const int V = m.num_vertices;
  BaseComplex b;
  b.halfedge_separatrix.assign(H, -1);
  b.halfedge_position.assign(H, -1);
  auto singular = [&](int v) { return m.vertex_singular[v] >= 0; };
  auto mark = [&](int h, int s, int pos) {
    if (b.halfedge_separatrix[h] >= 0) fail("two separatrices overlap on the edge of halfedge " + std::to_string(h));
    b.halfedge_separatrix[h] = s, b.halfedge_position[h] = pos;
    if (m.twin[h] >= 0) b.halfedge_separatrix[m.twin[h]] = s, b.halfedge_position[m.twin[h]] = pos;
  };
  // separatrices from the irregular vertices
  for (int v = 0; v < V; ++v) {
    if (!singular(v) || m.vertex_halfedge[v] < 0) continue;
    int h0 = m.vertex_halfedge[v];
    for (int c = 0, h = h0; c < m.valence[v] && h >= 0; ++c, h = m.rotate_ccw(h)) {
      if (b.halfedge_separatrix[h] >= 0) continue;
      BaseSeparatrix s;
      s.from = v;
      s.kind = m.twin[h] < 0 ? SeparatrixKind::boundary : SeparatrixKind::interior;
      int g = h;
      for (long steps = 0;; ++steps) {
        if (steps > H) fail("a separatrix from vertex " + std::to_string(v) + " does not end");
        s.halfedges.push_back(g);
        int w = m.to(g);
        if (singular(w)) break;
        if (m.twin[g] >= 0 && m.on_boundary[w]) {
          s.kind = SeparatrixKind::to_boundary;
          break;
        }
        int x = m.twin[CoarseQuadMesh::next(g)];
        if (x < 0) fail("grid line through vertex " + std::to_string(w) + " cannot be continued");
        g = CoarseQuadMesh::next(x);
      }
      s.to = m.to(s.halfedges.back());
      const int id = static_cast<int>(b.separatrices.size());
      for (size_t i = 0; i < s.halfedges.size(); ++i) mark(s.halfedges[i], id, static_cast<int>(i));
      b.separatrices.push_back(std::move(s));
    }
  }
  // Feature curves are separatrices: the walks above run along every one that
  // has a node at a mesh vertex on it (a feature node or a singularity), and
  // tmq-trace gives every feature curve such nodes. (A curve of a T-mesh made
  // otherwise whose ends are no mesh vertices, as in hand-drawn fixtures, is
  // not walked; tmq-metrics layout checks that every feature edge of the input
  // lies on a layout arc.)
  // marked edges per vertex
  std::vector<int> marked(V, 0);
  for (int h = 0; h < H; ++h)
    if (b.halfedge_separatrix[h] >= 0) {
      ++marked[m.from(h)];
      if (m.twin[h] < 0) ++marked[m.to(h)];  // boundary edges have one halfedge
    }
  // boundary loops without an irregular vertex
  for (int h = 0; h < H; ++h) {
    if (m.twin[h] >= 0 || b.halfedge_separatrix[h] >= 0) continue;
    // find a vertex on this loop where an interior separatrix ends
    int start = -1, g = h;
    for (long steps = 0; steps <= H; ++steps) {
      if (marked[m.from(g)] > 0) { start = g; break; }
      g = CoarseQuadMesh::next(m.twin[CoarseQuadMesh::next(g)]);
      if (g == h) break;
    }
    if (start < 0)
      fail("a boundary loop (through coarse vertex " + std::to_string(m.from(h)) +
           ") meets no separatrix: its patch cannot have four corners");
    BaseSeparatrix s;
    s.kind = SeparatrixKind::boundary;
    s.closed = true;
    s.from = s.to = m.from(start);
    g = start;
    do {
      s.halfedges.push_back(g);
      g = CoarseQuadMesh::next(m.twin[CoarseQuadMesh::next(g)]);
    } while (g != start);
    const int id = static_cast<int>(b.separatrices.size());
    for (size_t i = 0; i < s.halfedges.size(); ++i) {
      mark(s.halfedges[i], id, static_cast<int>(i));
      ++marked[m.from(s.halfedges[i])];
      ++marked[m.to(s.halfedges[i])];
    }
    b.separatrices.push_back(std::move(s));
  }
  // nodes
  b.vertex_node.assign(V, -1);
  for (int v = 0; v < V; ++v) {
    if (m.vertex_halfedge[v] < 0) continue;
    LayoutNodeKind kind;
    int valence = marked[v];
    if (singular(v) && m.vertex_feature_node[v]) {
      // a feature node: a regular vertex with separatrices in every direction
      kind = m.on_boundary[v] ? LayoutNodeKind::boundary : LayoutNodeKind::crossing;
      if (marked[v] != (m.on_boundary[v] ? 3 : 4))
        fail("feature node at vertex " + std::to_string(v) + " has " + std::to_string(marked[v]) + " separatrix edges");
    } else if (singular(v)) {
      kind = m.on_boundary[v] ? LayoutNodeKind::corner : LayoutNodeKind::cone;
      valence = m.valence[v];
    } else if (!m.on_boundary[v] && marked[v] == 4) {
      kind = LayoutNodeKind::crossing;
    } else if (m.on_boundary[v] && marked[v] == 3) {
      kind = LayoutNodeKind::boundary;
    } else if (marked[v] == 0 || marked[v] == 2) {
      continue;
    } else {
      fail("vertex " + std::to_string(v) + " has " + std::to_string(marked[v]) + " separatrix edges");
    }
    b.vertex_node[v] = static_cast<int>(b.node_vertex.size());
    b.node_vertex.push_back(v);
    b.node_kind.push_back(kind);
    b.node_valence.push_back(valence);
  }
  // arcs
  b.halfedge_arc.assign(H, -1);
  b.halfedge_arc_forward.assign(H, 0);
  b.separatrix_arcs.assign(b.separatrices.size(), {});
  for (size_t s = 0; s < b.separatrices.size(); ++s) {
    const auto& sp = b.separatrices[s];
    int first = 0;
    for (int i = 0; i < static_cast<int>(sp.halfedges.size()); ++i) {
      int w = m.to(sp.halfedges[i]);
      bool last = i + 1 == static_cast<int>(sp.halfedges.size());
      if (!last && b.vertex_node[w] < 0) continue;
      BaseComplex::Arc a;
      a.from = b.vertex_node[m.from(sp.halfedges[first])];
      a.to = b.vertex_node[w];
      a.separatrix = static_cast<int>(s);
      a.first = first, a.count = i + 1 - first;
      if (a.from < 0 || a.to < 0) fail("separatrix " + std::to_string(s) + " has an arc without end node");
      const int id = static_cast<int>(b.arcs.size());
      for (int j = first; j <= i; ++j) {
        int h = sp.halfedges[j];
        b.halfedge_arc[h] = id, b.halfedge_arc_forward[h] = 1;
        if (m.twin[h] >= 0) b.halfedge_arc[m.twin[h]] = id, b.halfedge_arc_forward[m.twin[h]] = 0;
      }
      b.separatrix_arcs[s].push_back(id);
      b.arcs.push_back(a);
      first = i + 1;
    }
  }
  // patches: cells flooded across unmarked edges
  b.cell_patch.assign(C, -1);
  for (int c0 = 0; c0 < C; ++c0) {
    if (b.cell_patch[c0] >= 0) continue;
    const int pid = static_cast<int>(b.patches.size());
    std::vector<int> stack{c0}, cells;
    b.cell_patch[c0] = pid;
    std::vector<int> boundary;
    while (!stack.empty()) {
      int c = stack.back();
      stack.pop_back();
      cells.push_back(c);
      for (int k = 0; k < 4; ++k) {
        int h = 4 * c + k;
        if (b.halfedge_separatrix[h] >= 0 || m.twin[h] < 0) {
          boundary.push_back(h);
          continue;
        }
        int d = m.twin[h] / 4;
        if (b.cell_patch[d] < 0) b.cell_patch[d] = pid, stack.push_back(d);
      }
    }
    const std::string pname = "patch " + std::to_string(pid) + " (containing cell " + std::to_string(c0) + ")";
    // walk its boundary loop from the smallest boundary halfedge
    int hmin = boundary[0];
    for (int h : boundary) hmin = std::min(hmin, h);
    std::vector<int> loop, turn_cells;
    int h = hmin;
    do {
      loop.push_back(h);
      int g = CoarseQuadMesh::next(h), k = 1;
      while (b.halfedge_separatrix[g] < 0 && m.twin[g] >= 0) g = CoarseQuadMesh::next(m.twin[g]), ++k;
      turn_cells.push_back(k);  // cells of the patch at vertex to(h)
      h = g;
      if (loop.size() > boundary.size()) fail(pname + ": its boundary does not close");
    } while (h != hmin);
    if (loop.size() != boundary.size())
      fail(pname + " is not a disk: its boundary has more than one loop");
    std::vector<int> corner_at;  // indices i in loop where to(loop[i]) is a corner
    for (size_t i = 0; i < loop.size(); ++i) {
      if (turn_cells[i] == 1) corner_at.push_back(static_cast<int>(i));
      else if (turn_cells[i] != 2)
        fail(pname + " is not a rectangle: it has a reflex corner at coarse vertex " + std::to_string(m.to(loop[i])));
    }
    if (corner_at.size() != 4)
      fail(pname + " has " + std::to_string(corner_at.size()) + " corners, not 4");
    // rotate so that the loop starts at corner 0 (after corner_at[3])
    std::vector<int> ordered;
    const int start = (corner_at[3] + 1) % static_cast<int>(loop.size());
    for (size_t i = 0; i < loop.size(); ++i) ordered.push_back(loop[(start + i) % loop.size()]);
    LayoutPatch P;
    long len[4] = {0, 0, 0, 0};
    int side = 0;
    for (size_t i = 0; i < ordered.size(); ++i) {
      int g = ordered[i];
      if (len[side] == 0) P.corners[side] = b.vertex_node[m.from(g)];
      ++len[side];
      int arc = b.halfedge_arc[g];
      bool fwd = b.halfedge_arc_forward[g];
      if (P.sides[side].empty() || P.sides[side].back().arc != arc || P.sides[side].back().forward != fwd)
        P.sides[side].push_back({arc, fwd});
      int idx = static_cast<int>((start + i) % loop.size());
      for (int k = 0; k < 4; ++k)
        if (corner_at[k] == idx) ++side;
    }
    for (int k = 0; k < 4; ++k)
      if (P.corners[k] < 0) fail(pname + ": corner " + std::to_string(k) + " is not a layout node");
    if (len[0] != len[2] || len[1] != len[3] || len[0] * len[1] != static_cast<long>(cells.size()))
      fail(pname + " is not a rectangle: sides " + std::to_string(len[0]) + ", " + std::to_string(len[1]) + ", " +
           std::to_string(len[2]) + ", " + std::to_string(len[3]) + " for " + std::to_string(cells.size()) + " cells");
    P.width = len[0], P.height = len[1];
    b.patches.push_back(P);
    b.patch_boundary.push_back(ordered);
  }
  return b;
}

}  // namespace tmq::embed
