#include "tools/embed/subdivide.h"

#include <algorithm>

#include "formats/predicates.h"

namespace tmq::embed {
namespace {

// The child of parent face f holding chart point p (ties: the first one in order 3, 0, 1, 2).
int child_holding(const SeamlessMesh& fine, int f, Vec2 p) {
  for (int k : {3, 0, 1, 2}) {
    const int c = 4 * f + k;
    const Vec2 a = fine.uv(3 * c), b = fine.uv(3 * c + 1), d = fine.uv(3 * c + 2);
    if (orient2d(a, b, p) >= 0 && orient2d(b, d, p) >= 0 && orient2d(d, a, p) >= 0) return c;
  }
  return 4 * f + 3;
}

}  // namespace

Subdivision subdivide(const SeamlessMesh& M, const TMesh& t) {
  Subdivision s;
  const int V = M.num_vertices(), F = M.num_faces();
  s.input_vertices = V, s.input_faces = F;
  TriMesh m;
  m.source = M.mesh.source;
  m.positions = M.mesh.positions;
  for (int e = 0; e < M.conn.num_edges(); ++e) {
    const int h = M.conn.edge_halfedge[e];
    const auto& fv = M.mesh.faces[h / 3];
    m.positions.push_back(0.5 * (M.mesh.positions[fv[h % 3]] + M.mesh.positions[fv[(h % 3 + 1) % 3]]));
  }
  s.parent.resize(4 * F);
  s.corner_bary.resize(4 * F);
  for (int f = 0; f < F; ++f) {
    const auto& fv = M.mesh.faces[f];
    int mid[3];  // mid[k]: vertex at the midpoint of edge k -> k+1
    Vec2 uvm[3];
    std::array<double, 3> bm[3];
    for (int k = 0; k < 3; ++k) {
      mid[k] = V + M.conn.edge_of[3 * f + k];
      uvm[k] = 0.5 * (M.uv(3 * f + k) + M.uv(3 * f + (k + 1) % 3));
      bm[k] = {0, 0, 0};
      bm[k][k] = 0.5, bm[k][(k + 1) % 3] = 0.5;
    }
    auto unit = [](int k) {
      std::array<double, 3> b{0, 0, 0};
      b[k] = 1;
      return b;
    };
    for (int k = 0; k < 4; ++k) {
      std::array<int, 3> cv;
      std::array<Vec2, 3> cu;
      std::array<std::array<double, 3>, 3> cb;
      if (k < 3) {  // corner k: (v_k, mid(k, k+1), mid(k+2, k))
        const int km = (k + 2) % 3;
        cv = {fv[k], mid[k], mid[km]};
        cu = {M.uv(3 * f + k), uvm[k], uvm[km]};
        cb = {unit(k), bm[k], bm[km]};
      } else {
        cv = {mid[0], mid[1], mid[2]};
        cu = {uvm[0], uvm[1], uvm[2]};
        cb = {bm[0], bm[1], bm[2]};
      }
      m.faces.push_back(cv);
      for (const Vec2& u : cu) m.uvs.push_back(u);
      s.parent[4 * f + k] = f;
      s.corner_bary[4 * f + k] = cb;
    }
  }
  for (const auto& fe : M.mesh.feature_edges) {
    // the edge's midpoint vertex: find a halfedge between the two vertices
    int mid = -1;
    for (int h = 0; h < 3 * F && mid < 0; ++h) {
      const auto& fv = M.mesh.faces[h / 3];
      const int a = fv[h % 3], b = fv[(h % 3 + 1) % 3];
      if ((a == fe[0] && b == fe[1]) || (a == fe[1] && b == fe[0])) mid = V + M.conn.edge_of[h];
    }
    if (mid < 0) continue;
    m.feature_edges.push_back({fe[0], mid});
    m.feature_edges.push_back({mid, fe[1]});
  }
  s.mesh = make_seamless_mesh(std::move(m));
  // the T-mesh: start faces of arcs and node faces on the finer mesh, halfedges run along: their
  // half ending at the parent halfedge's end
  s.tmesh = t;
  s.tmesh.mesh_vertices = s.mesh.num_vertices();
  s.tmesh.mesh_faces = s.mesh.num_faces();
  auto child_at_vertex = [&](int f, int v) {
    const int c = corner_of(M.mesh, f, v);
    return c >= 0 ? 4 * f + c : -1;
  };
  for (TNode& n : s.tmesh.nodes) {
    if (n.face < 0) continue;
    const int c = n.vertex >= 0 ? child_at_vertex(n.face, n.vertex) : -1;
    n.face = c >= 0 ? c : child_holding(s.mesh, n.face, n.uv);
  }
  for (TArc& a : s.tmesh.arcs) {
    if (a.face >= 0) {
      const int v = t.nodes[a.from].vertex;
      const int c = v >= 0 ? child_at_vertex(a.face, v) : -1;
      a.face = c >= 0 ? c : child_holding(s.mesh, a.face, a.uv);
    }
    for (int& h : a.path) {
      const int f = h / 3, k = h % 3;
      // corner child at the halfedge's end (corner k+1): its halfedge 2 runs from mid(k, k+1) to it
      h = 3 * (4 * f + (k + 1) % 3) + 2;
    }
  }
  return s;
}

SurfacePoint to_input(const Subdivision& s, const SurfacePoint& p) {
  if (p.face < 0 || p.face >= static_cast<int>(s.parent.size())) return p;
  SurfacePoint q;
  q.face = s.parent[p.face];
  q.x = p.x;
  q.bary = {0, 0, 0};
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) q.bary[k] += p.bary[j] * s.corner_bary[p.face][j][k];
  return q;
}

void layout_to_input(const Subdivision& s, Layout& L) {
  L.mesh_vertices = s.input_vertices;
  L.mesh_faces = s.input_faces;
  for (LayoutNode& n : L.nodes) n.at = to_input(s, n.at);
  for (LayoutArc& a : L.arcs)
    for (SurfacePoint& p : a.polyline) p = to_input(s, p);
}

}  // namespace tmq::embed
