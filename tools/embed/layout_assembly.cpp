#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "formats/errors.h"
#include "tools/embed/embed_stages.h"

namespace tmq::embed {

// The Layout from the traced separatrices: its nodes (cones and corners at their vertices,
// crossings where separatrices meet, T-points where they reach the boundary), every arc's curve
// (the separatrices cut at their nodes; boundary separatrices along the mesh boundary, cut at
// the T-points), checked (check_layout).
EmbedResult Embedding::assemble_layout() {
  const int NN = static_cast<int>(bc.node_vertex.size());
  Layout L;
  L.input = t.input;
  L.mesh_vertices = M.num_vertices();
  L.mesh_faces = M.num_faces();
  L.alpha = alpha;
  L.nodes.resize(NN);
  std::vector<char> placed(NN, 0);
  for (int n = 0; n < NN; ++n) {
    LayoutNode& ln = L.nodes[n];
    ln.kind = bc.node_kind[n];
    ln.valence = bc.node_valence[n];
    const int sn = cq.vertex_singular[bc.node_vertex[n]];
    if (sn >= 0) {
      const int v = t.nodes[sn].vertex;
      // a feature node is a crossing or boundary node at a mesh vertex: the
      // layout names mesh vertices of cones and corners only
      if (!cq.vertex_feature_node[bc.node_vertex[n]]) ln.vertex = v;
      const int h = M.conn.vertex_halfedge[v];
      ln.at = corner_point(M, h / 3, h % 3);
      placed[n] = 1;
    }
  }
  for (const Meeting& m : meetings)
    if (m.node >= 0) L.nodes[m.node].at = m.at, placed[m.node] = 1;
  // T-points: ends of separatrices on the boundary
  std::vector<int> boundary_end_of_node(NN, -1);  // node -> to_boundary separatrix ending there
  for (int s = 0; s < S; ++s)
    if (bc.separatrices[s].kind == SeparatrixKind::to_boundary) {
      const int n = lseps[s].to;
      L.nodes[n].at = lines[s].points.back().at;
      placed[n] = 1;
      boundary_end_of_node[n] = s;
    }
  for (int n = 0; n < NN; ++n)
    if (!placed[n]) fail(node_name(n) + " has no position on the surface (no embedded separatrix reaches it)");
  // every cone and corner of the input is a node of its valence, and no other node is irregular
  {
    std::vector<int> node_at(M.num_vertices(), -1);
    for (int n = 0; n < NN; ++n)
      if (L.nodes[n].vertex >= 0) node_at[L.nodes[n].vertex] = n;
    for (int v = 0; v < M.num_vertices(); ++v) {
      const VertexKind k = M.vertex_kind[v];
      const bool singular = k == VertexKind::cone || k == VertexKind::boundary_corner;
      const int n = node_at[v];
      if (singular && n < 0)
        fail(std::string(k == VertexKind::cone ? "cone" : "boundary corner") + " at mesh vertex " + std::to_string(v) +
             " (valence " + std::to_string(M.vertex_valence[v]) + ") is not a node of the layout");
      if (n >= 0 && (!singular || L.nodes[n].valence != M.vertex_valence[v]))
        fail(node_name(n) + " at mesh vertex " + std::to_string(v) + " has valence " + std::to_string(L.nodes[n].valence) +
             " in the layout, but the input has valence " + std::to_string(M.vertex_valence[v]) + " there");
    }
  }

  // ---- arc curves of the traced separatrices, cut at their nodes
  EmbedResult res;
  res.arc_curves.resize(bc.arcs.size());
  for (int s = 0; s < S; ++s) {
    if (bc.separatrices[s].kind == SeparatrixKind::boundary) continue;
    const TracedLine& Lt = lines[s];
    const auto& cuts = along[s];
    const auto& arcs = bc.separatrix_arcs[s];
    size_t ai = 0, ci = 0;
    ArcCurve cur;
    cur.points.push_back(Lt.points[0]);
    auto close = [&](const CurvePoint& p) {
      if (ai >= arcs.size()) fail(sep_name(s) + ": more pieces on the surface than arcs in the layout");
      res.arc_curves[arcs[ai++]] = cur;
      cur = ArcCurve{};
      cur.points.push_back(p);
    };
    for (size_t i = 0; i < Lt.segments.size(); ++i) {
      while (ci < cuts.size() && cuts[ci].first.k == 2L * static_cast<long>(i) + 1) {
        CurvePoint p;
        p.kind = CurvePoint::Kind::inside;
        p.at = meetings[cuts[ci].second.first].at;
        if (Lt.segments[i].along_edge) {  // a crossing on an edge this one runs along
          p.kind = CurvePoint::Kind::edge;
          const CurveSegment& g = Lt.segments[i];
          p.halfedge = (g.to_corner == (g.from_corner + 1) % 3) ? 3 * g.face + g.from_corner : 3 * g.face + g.to_corner;
          p.lambda = p.halfedge == 3 * g.face + g.from_corner ? cuts[ci].first.mu : 1 - cuts[ci].first.mu;
        }
        cur.segments.push_back(Lt.segments[i]);
        cur.points.push_back(p);
        close(p);
        ++ci;
      }
      cur.segments.push_back(Lt.segments[i]);
      cur.points.push_back(Lt.points[i + 1]);
      if (ci < cuts.size() && cuts[ci].first.k == 2L * static_cast<long>(i + 1)) {
        close(Lt.points[i + 1]);
        ++ci;
      }
    }
    if (ai + 1 != arcs.size()) fail(sep_name(s) + ": fewer pieces on the surface than arcs in the layout");
    res.arc_curves[arcs[ai]] = cur;
  }

  // ---- boundary separatrices: along the mesh boundary, cut at the T-points
  for (int s = 0; s < S; ++s) {
    const BaseSeparatrix& sp = bc.separatrices[s];
    if (sp.kind != SeparatrixKind::boundary) continue;
    // the mesh boundary path and where it starts
    std::vector<int> path;
    double lambda0 = 0;
    if (!sp.closed) {
      const int v0 = t.nodes[cq.vertex_singular[sp.from]].vertex;
      const int v1 = t.nodes[cq.vertex_singular[sp.to]].vertex;
      int h = M.conn.vertex_halfedge[v0];
      for (int steps = 0;; ++steps) {
        if (h < 0 || M.conn.twin[h] >= 0 || steps > 3 * M.num_faces()) fail(sep_name(s) + ": cannot follow the mesh boundary");
        path.push_back(h);
        const int w = M.mesh.faces[h / 3][(h % 3 + 1) % 3];
        if (M.vertex_kind[w] == VertexKind::boundary_corner) {
          if (w != v1) fail(sep_name(s) + ": the mesh boundary from vertex " + std::to_string(v0) + " reaches corner vertex " +
                            std::to_string(w) + ", not " + std::to_string(v1));
          break;
        }
        h = M.conn.vertex_halfedge[w];
      }
    } else {
      const int ts = boundary_end_of_node[lseps[s].from];
      if (ts < 0) fail(sep_name(s) + ": no separatrix ends at its start");
      const CurvePoint& p = lines[ts].points.back();
      int h;
      if (p.kind == CurvePoint::Kind::edge) h = p.halfedge, lambda0 = p.lambda;
      else h = M.conn.vertex_halfedge[p.vertex];
      const int h0 = h;
      for (int steps = 0;; ++steps) {
        if (steps > 3 * M.num_faces()) fail(sep_name(s) + ": cannot follow the mesh boundary loop");
        path.push_back(h);
        const int w = M.mesh.faces[h / 3][(h % 3 + 1) % 3];
        h = M.conn.vertex_halfedge[w];
        if (h == h0) break;
      }
      if (p.kind == CurvePoint::Kind::edge) path.push_back(h0);  // the loop ends on its first edge again
    }
    std::map<int, int> index_of;  // boundary halfedge -> first index in path
    for (int i = static_cast<int>(path.size()) - 1; i >= 0; --i) index_of[path[i]] = i;
    // the T-points on it, ordered along it
    struct TP {
      Pos pos;
      int node;
      CurvePoint p;
    };
    std::vector<TP> tps;
    for (size_t i = 0; i < sp.halfedges.size(); ++i) {
      if (!sp.closed && i + 1 == sp.halfedges.size()) break;
      const int n = bc.vertex_node[cq.to(sp.halfedges[i])];
      if (n < 0) continue;
      if (sp.closed && i + 1 == sp.halfedges.size()) break;
      const int ts = boundary_end_of_node[n];
      if (ts < 0) fail(sep_name(s) + ": " + node_name(n) + " on it is not the end of a separatrix");
      const CurvePoint& p = lines[ts].points.back();
      int hh = p.kind == CurvePoint::Kind::edge ? p.halfedge : M.conn.vertex_halfedge[p.vertex];
      auto it = index_of.find(hh);
      if (it == index_of.end()) fail(sep_name(ts) + " ends on the boundary away from " + sep_name(s));
      Pos pos{it->second, p.kind == CurvePoint::Kind::edge ? p.lambda : 0};
      if (sp.closed && pos.k == 0 && pos.mu < lambda0) pos.k = static_cast<long>(path.size()) - 1;
      tps.push_back({pos, n, p});
    }
    std::vector<int> expect_order;
    for (const TP& x : tps) expect_order.push_back(x.node);
    std::stable_sort(tps.begin(), tps.end(), [](const TP& a, const TP& b) { return a.pos < b.pos; });
    for (size_t i = 0; i < tps.size(); ++i) {
      if (tps[i].node != expect_order[i])
        fail(sep_name(s) + ": the separatrices reach it in another order than in the layout (at " + node_name(expect_order[i]) + ")");
      if (i > 0 && !(tps[i - 1].pos < tps[i].pos)) fail(sep_name(s) + ": two separatrices end in the same boundary point");
    }
    // polyline
    const auto& arcs = bc.separatrix_arcs[s];
    size_t ai = 0, ti = 0;
    ArcCurve cur;
    auto vertex_point = [&](int h) {
      CurvePoint q;
      q.kind = CurvePoint::Kind::vertex;
      q.vertex = M.mesh.faces[h / 3][h % 3];
      q.at = corner_point(M, h / 3, h % 3);
      return q;
    };
    auto seg = [&](int h) {
      CurveSegment g;
      g.face = h / 3, g.along_edge = true, g.from_corner = h % 3, g.to_corner = (h % 3 + 1) % 3;
      return g;
    };
    auto close = [&](const CurvePoint& p) {
      if (ai >= arcs.size()) fail(sep_name(s) + ": more pieces than arcs");
      res.arc_curves[arcs[ai++]] = cur;
      cur = ArcCurve{};
      cur.points.push_back(p);
    };
    if (sp.closed) {
      const int ts = boundary_end_of_node[lseps[s].from];
      cur.points.push_back(lines[ts].points.back());
    } else {
      cur.points.push_back(vertex_point(path[0]));
    }
    const bool start_mid = sp.closed && lines[boundary_end_of_node[lseps[s].from]].points.back().kind == CurvePoint::Kind::edge;
    for (size_t i = 0; i < path.size(); ++i) {
      const int h = path[i];
      const bool last = i + 1 == path.size();
      // T-points on this edge (or at its start vertex, handled as mu 0)
      while (ti < tps.size() && tps[ti].pos.k == static_cast<long>(i)) {
        const TP& x = tps[ti++];
        if (x.p.kind == CurvePoint::Kind::vertex) {  // at the start vertex of this edge: already the last point
          close(x.p);
          continue;
        }
        cur.segments.push_back(seg(h));
        cur.points.push_back(x.p);
        close(x.p);
      }
      if (last && start_mid) {  // ends at the loop's start point on this edge
        cur.segments.push_back(seg(h));
        cur.points.push_back(lines[boundary_end_of_node[lseps[s].from]].points.back());
        break;
      }
      cur.segments.push_back(seg(h));
      const int nh = 3 * (h / 3) + (h % 3 + 1) % 3;
      if (!last || !sp.closed) cur.points.push_back(vertex_point(nh));
      else cur.points.push_back(lines[boundary_end_of_node[lseps[s].from]].points.back());
    }
    if (ai + 1 != arcs.size()) fail(sep_name(s) + ": fewer pieces than arcs (" + std::to_string(ai + 1) + " of " + std::to_string(arcs.size()) + ")");
    res.arc_curves[arcs[ai]] = cur;
  }

  // ---- assemble
  L.separatrices = lseps;
  L.arcs.resize(bc.arcs.size());
  for (size_t a = 0; a < bc.arcs.size(); ++a) {
    LayoutArc& la = L.arcs[a];
    la.from = bc.arcs[a].from;
    la.to = bc.arcs[a].to;
    la.separatrix = bc.arcs[a].separatrix;
    la.length = bc.arcs[a].count;
    for (const CurvePoint& p : res.arc_curves[a].points) la.polyline.push_back(p.at);
  }
  L.patches = bc.patches;
  check_layout(L);
  res.layout = std::move(L);
  return res;
}

void Embedding::fill_stats(const EmbedResult& res, EmbedStats* stats) const {
  stats->cells = cq.num_cells();
  stats->coarse_vertices = cq.num_vertices;
  stats->separatrices = S;
  stats->nodes = static_cast<int>(bc.node_vertex.size());
  stats->arcs = static_cast<int>(bc.arcs.size());
  stats->patches = static_cast<int>(bc.patches.size());
  int crossings = 0;
  for (size_t n = 0; n < bc.node_vertex.size(); ++n) crossings += bc.node_kind[n] == LayoutNodeKind::crossing;
  stats->crossings = crossings;
  stats->bent = static_cast<int>(std::count(bent.begin(), bent.end(), 1));
  stats->boundary_ends_moved = moved_boundary_ends;
  stats->split_ends = split_ends;
  stats->chart_reflex_corners = chart_reflex_corners;
  stats->chart_reflex_corner = chart_reflex_corner;
  stats->d_max = res.layout.d_max();
  stats->d_mean = res.layout.d_mean();
}

}  // namespace tmq::embed
