// tmq-trace: where traces start. The boundary sides (between boundary corners,
// or closed loops), the iso-directions at cones, corners and feature nodes (one
// motorcycle per direction; around the whole cluster of vertices at the UV point
// when zero-length UV edges join them), and the feature curves between nodes.
#include <cmath>
#include <string>
#include <vector>

#include "formats/errors.h"
#include "formats/union_find.h"
#include "tools/trace/tracer.h"

namespace tmq::trace::detail {

// ---- boundary sides -------------------------------------------------------------
void Tracer::collect_boundary_sides() {
  const int H = 3 * M_.num_faces();
  he_side_.assign(H, -1);
  he_side_index_.assign(H, -1);
  const auto& C = M_.conn;
  auto next_boundary = [&](int h, Vec2& O) {
    // From boundary halfedge h (v -> w), rotate clockwise around w to the next
    // outgoing boundary halfedge, transporting the point O into its chart.
    int g = next_halfedge(h);
    while (C.twin[g] >= 0) {
      O = M_.transition[g].apply(O);
      g = next_halfedge(C.twin[g]);
    }
    return g;
  };
  std::vector<char> seen(H, 0);
  // Walks boundary halfedges from h0 (interior on the left) until the next
  // corner, or, for a loop without corners, back to h0.
  auto walk = [&](int h0, bool closed) {
    BoundarySide side;
    side.closed = closed;
    side.from_vertex = closed ? -1 : M_.mesh.faces[face_of(h0)][h0 % 3];
    Vec2 O = uv(h0);
    int h = h0;
    do {
      const Vec2 e = uv(next_halfedge(h)) - uv(h);
      const int d = dir_of_vector(e);
      if (e == Vec2{})
        throw ParametrizationError("boundary edge " + std::to_string(M_.mesh.faces[face_of(h)][h % 3]) + "-" +
                                   std::to_string(M_.mesh.faces[face_of(h)][(h + 1) % 3]) +
                                   " has UV length 0 (a strip of width 0 that reaches the boundary): not "
                                   "supported yet",
                                   M_.mesh.source);
      if (d < 0)
        throw ParametrizationError("boundary edge " + std::to_string(M_.mesh.faces[face_of(h)][h % 3]) + "-" +
                                   std::to_string(M_.mesh.faces[face_of(h)][(h + 1) % 3]) +
                                   " is not an iso-line after sanitization");
      he_side_[h] = static_cast<int>(sides_.size());
      he_side_index_[h] = static_cast<int>(side.hes.size());
      seen[h] = 1;
      side.hes.push_back(h);
      side.origin.push_back(O);
      side.dir.push_back(d);
      side.length += std::fabs(e.u + e.v);
      const int w = M_.mesh.faces[face_of(h)][(h + 1) % 3];
      h = next_boundary(h, O);
      if (!closed && M_.vertex_kind[w] == VertexKind::boundary_corner) {
        side.to_vertex = w;
        break;
      }
    } while (h != h0);
    sides_.push_back(std::move(side));
  };
  for (int v = 0; v < M_.num_vertices(); ++v)
    if (M_.vertex_kind[v] == VertexKind::boundary_corner) walk(C.vertex_halfedge[v], false);
  // boundary loops without corners: closed traces whose nodes are the hits
  for (int h0 = 0; h0 < H; ++h0)
    if (C.twin[h0] < 0 && !seen[h0]) walk(h0, true);
}

// ---- motorcycles at cones and corners ------------------------------------------
// The next corner counter-clockwise around the UV point of corner h (the
// corner of face(h) at the start of halfedge h). Normally the corner of the
// same vertex in the next face of its fan; but if the edge to h's previous
// corner has UV length 0 (a strip of width 0: that vertex sits at the same UV
// point), the walk goes on around that vertex, in the same face. So the walk
// goes round the whole cluster of vertices at one UV point, whose corner
// wedges together cover the directions at the point. *crossed: the halfedge
// whose transition the walk crossed into the new corner's face (-1 if it
// stayed in the face). Returns -1 at the boundary.
int Tracer::next_corner_ccw(int h, int* crossed) const {
  const int p = prev_halfedge(h);
  if (uv(p) == uv(h)) {
    if (crossed) *crossed = -1;
    return p;
  }
  if (crossed) *crossed = p;
  return M_.conn.twin[p];
}

std::vector<NodeDir> Tracer::directions_at(int v, bool corner) const {
  const auto& C = M_.conn;
  std::vector<NodeDir> out;
  int slot = corner ? 1 : 0;
  int h = C.vertex_halfedge[v];
  const int h0 = h;
  // The other vertices at v's UV point (across zero-length edges) must be
  // regular: two singularities at one point are not supported.
  {
    int g = h;
    for (int guard = 0; guard < 4096; ++guard) {
      const int w = M_.mesh.faces[face_of(g)][g % 3];
      if (w != v && M_.vertex_kind[w] != VertexKind::regular)
        throw ParametrizationError("vertices " + std::to_string(v) + " and " + std::to_string(w) +
                                       " (both cones, boundary or corners) sit at the same UV point, joined "
                                       "by UV edges of length 0 (a strip of width 0 between two "
                                       "singularities): not supported",
                                   M_.mesh.source);
      g = next_corner_ccw(g, nullptr);
      if (g < 0 || g == h0) break;
    }
  }
  do {
    const Vec2 p = uv(h), en = uv(next_halfedge(h)) - p, ep = uv(prev_halfedge(h)) - p;
    // axis directions d with angle in [en, ep): the half-open wedge of this corner
    std::vector<int> dirs;
    for (int d = 0; d < 4; ++d) {
      Vec2 dv = direction_vector(d);
      double c1 = cross(en, dv), c2 = cross(dv, ep);
      bool in = (c1 > 0 || (c1 == 0 && dot(en, dv) > 0)) && c2 > 0;
      if (in) dirs.push_back(d);
    }
    if (dirs.size() == 2) {  // ccw order from en
      Vec2 a = direction_vector(dirs[0]), b = direction_vector(dirs[1]);
      if (cross(a, b) < 0) std::swap(dirs[0], dirs[1]);
    }
    for (int d : dirs) {
      const bool along_edge = cross(en, direction_vector(d)) == 0;
      if (corner && h == h0 && along_edge) continue;  // the boundary side itself
      NodeDir nd;
      nd.slot = slot++;
      if (along_edge && M_.edge_is_feature[C.edge_of[h]]) nd.feature_he = h;
      // The perturbed trace starts at v + eps*L (L: left of d). Its first
      // face is the one whose corner wedge contains L' = L + delta*d, found
      // by rotating counter-clockwise from this face, carrying d along.
      int hh = h, dd = d;
      for (int guard = 0;; ++guard) {
        const Vec2 q = uv(hh), a = uv(next_halfedge(hh)) - q, b = uv(prev_halfedge(hh)) - q;
        const Vec2 L = direction_vector(dd + 1), dv = direction_vector(dd);
        auto cs = [](Vec2 x, Vec2 y1, Vec2 y2) {  // sign of cross(x, y1 + delta*y2)
          double c = cross(x, y1);
          return c != 0 ? sgn(c) : sgn(cross(x, y2));
        };
        auto cs2 = [](Vec2 y1, Vec2 y2, Vec2 x) {  // sign of cross(y1 + delta*y2, x)
          double c = cross(y1, x);
          return c != 0 ? sgn(c) : sgn(cross(y2, x));
        };
        if (cs(a, L, dv) > 0 && cs2(L, dv, b) > 0) break;
        int crossed = -1;
        const int nx = next_corner_ccw(hh, &crossed);
        if (nx < 0 || guard > 4096)
          throw AlgorithmError("internal: no first face for the trace from vertex " + std::to_string(v));
        if (crossed >= 0) dd = (dd + M_.transition[crossed].r) % 4;
        hh = nx;
      }
      nd.start_he = hh;
      nd.start_dir = dd;
      out.push_back(nd);
    }
    h = next_corner_ccw(h, nullptr);
    if (corner && h < 0) break;
  } while (h != h0 && h >= 0);
  return out;
}

void Tracer::start_motorcycles() {
  const auto& C = M_.conn;
  const int V = M_.num_vertices();
  vertex_node_.assign(V, -1);
  feature_node_.assign(V, 0);
  node_kind_arcs_.assign(V, 0);
  std::vector<int> fdeg(V, 0);
  for (int e = 0; e < C.num_edges(); ++e)
    if (M_.edge_is_feature[e]) {
      int h = C.edge_halfedge[e];
      if (uv(h) == uv(next_halfedge(h)))
        throw ParametrizationError("feature edge " + std::to_string(M_.mesh.faces[face_of(h)][h % 3]) + "-" +
                                       std::to_string(M_.mesh.faces[face_of(h)][(h + 1) % 3]) +
                                       " has UV length 0 (a strip of width 0 across a feature curve): not "
                                       "supported yet",
                                   M_.mesh.source);
      ++fdeg[M_.mesh.faces[face_of(h)][h % 3]];
      ++fdeg[M_.mesh.faces[face_of(h)][(h + 1) % 3]];
    }
  std::vector<std::vector<NodeDir>> node_dirs(V);
  std::vector<int> straight;  // regular vertices a feature curve passes straight through
  // Makes v a node (cone, corner or feature node) with its motorcycles; with
  // `force`, also where a curve passes straight through v.
  auto visit = [&](int v, bool force) {
    const VertexKind k = M_.vertex_kind[v];
    const bool cone = k == VertexKind::cone, corner = k == VertexKind::boundary_corner;
    if (!cone && !corner && fdeg[v] == 0) return;
    if (k == VertexKind::boundary && fdeg[v] > 0)
      throw ParametrizationError("a feature curve meets the boundary at vertex " + std::to_string(v) +
                                 ", which is not a boundary corner: not supported yet (end the feature at a "
                                 "corner, or remove its `l` lines)",
                                 M_.mesh.source);
    std::vector<NodeDir> D = directions_at(v, corner);
    const int expected = corner ? M_.vertex_valence[v] - 1 : M_.vertex_valence[v];
    if (static_cast<int>(D.size()) != expected)
      throw AlgorithmError("vertex " + std::to_string(v) + " (valence " + std::to_string(M_.vertex_valence[v]) +
                           ") has " + std::to_string(D.size()) + " iso-directions in its triangles, expected " +
                           std::to_string(expected));
    int nfeat = 0;
    for (const NodeDir& d : D) nfeat += d.feature_he >= 0;
    if (nfeat != fdeg[v])
      throw ParametrizationError("the feature edges at vertex " + std::to_string(v) +
                                 " do not all leave it along iso-directions", M_.mesh.source);
    std::vector<char> is_feat(D.size(), 0);
    for (size_t i = 0; i < D.size(); ++i) is_feat[i] = D[i].feature_he >= 0;
    if (!cone && !corner) {
      // a regular vertex on feature curves: a node unless a curve passes straight through
      if (fdeg[v] == 2) {
        int a = -1, b = -1;
        for (size_t i = 0; i < 4; ++i)
          if (is_feat[i]) (a < 0 ? a : b) = static_cast<int>(i);
        if (b - a == 2 && !force) {
          straight.push_back(v);
          return;
        }
      }
    }
    feature_node_[v] = fdeg[v] > 0;
    int arcs = 0;
    for (size_t i = 0; i < D.size(); ++i) {
      const NodeDir& d = D[i];
      if (is_feat[i]) { ++arcs; continue; }
      // At a regular feature node (a curve ends, turns or branches) every
      // direction without a feature curve gets a motorcycle, as at a cone: the
      // continuations carry the curve on, and the node always has a trace in
      // every direction (so a trace running exactly into it ends there).
      Motorcycle m;
      m.vertex = v;
      m.slot = d.slot;
      m.start_face = face_of(d.start_he);
      m.start_corner = d.start_he;
      m.face = m.start_face;
      m.dir = d.start_dir;
      m.origin = uv(d.start_he);
      mc_.push_back(m);
      ++arcs;
    }
    node_kind_arcs_[v] = arcs;
    node_dirs[v] = std::move(D);
  };
  for (int v = 0; v < V; ++v) visit(v, false);
  // A closed feature curve with no node on it (a crease round a cylinder, the
  // rim of a hole) gets one at its smallest vertex: a feature node where the
  // curve passes straight, with motorcycles in the two directions across it.
  // The curve is then a trace from that node round to itself, which the
  // layout embeds like any other (a loop without a node would have only the
  // crossings of other traces to start from).
  {
    UnionFind<> uf(V);
    for (int e = 0; e < C.num_edges(); ++e)
      if (M_.edge_is_feature[e]) {
        const int h = C.edge_halfedge[e];
        uf.unite(M_.mesh.faces[face_of(h)][h % 3], M_.mesh.faces[face_of(h)][(h + 1) % 3]);
      }
    std::vector<char> has_node(V, 0);
    for (int v = 0; v < V; ++v)
      if (fdeg[v] > 0 && (feature_node_[v] || M_.vertex_kind[v] != VertexKind::regular)) has_node[uf.find(v)] = 1;
    for (int v : straight)
      if (!has_node[uf.find(v)]) {
        has_node[uf.find(v)] = 1;
        visit(v, true);
      }
  }
  // feature curves between feature nodes
  const int H = 3 * M_.num_faces();
  fe_trace_.assign(H, -1);
  fe_index_.assign(H, -1);
  fe_dir_.assign(H, -1);
  fe_origin_.assign(H, Vec2{});
  for (int v = 0; v < V; ++v)
    for (const NodeDir& d : node_dirs[v])
      if (d.feature_he >= 0 && fe_trace_[d.feature_he] < 0) walk_feature(v, d, node_dirs);
  for (int e = 0; e < C.num_edges(); ++e)
    if (M_.edge_is_feature[e] && fe_trace_[C.edge_halfedge[e]] < 0)
      throw AlgorithmError("internal: the feature edge through vertex " +
                           std::to_string(M_.mesh.faces[face_of(C.edge_halfedge[e])][C.edge_halfedge[e] % 3]) +
                           " is on no feature curve");
}

// Records halfedge h (and its twin) as position F.hes.size() of feature id,
// whose origin in face(h)'s chart is O.
void Tracer::record_feature_edge(int id, FeatureTrace& F, int h, const Vec2& O) {
  const auto& C = M_.conn;
  const Vec2 e = uv(next_halfedge(h)) - uv(h);
  const int dir = dir_of_vector(e);
  if (dir < 0) throw ParametrizationError("feature edge is not an iso-line after sanitization", M_.mesh.source);
  const int idx = static_cast<int>(F.hes.size());
  F.hes.push_back(h);
  fe_trace_[h] = id; fe_index_[h] = idx; fe_dir_[h] = dir; fe_origin_[h] = O;
  const int tw = C.twin[h];
  if (tw >= 0) {
    const Transition& T = M_.transition[h];
    fe_trace_[tw] = id; fe_index_[tw] = idx; fe_dir_[tw] = (dir + T.r) % 4; fe_origin_[tw] = T.apply(O);
  }
  F.length += std::fabs(e.u + e.v);
}

// The feature halfedge after h, through h's end vertex (a regular vertex of
// the curve: exactly one other feature edge), with the origin O carried into
// its face's chart.
int Tracer::continue_feature(int h, Vec2& O) const {
  const auto& C = M_.conn;
  const int edge = C.edge_of[h];
  const int w = M_.mesh.faces[face_of(h)][(h + 1) % 3];
  int g = next_halfedge(h);
  for (int k = 0;; ++k) {
    if (M_.edge_is_feature[C.edge_of[g]] && C.edge_of[g] != edge) return g;
    const int t2 = C.twin[g];
    if (t2 < 0 || k > 64) throw AlgorithmError("internal: feature curve lost at vertex " + std::to_string(w));
    O = M_.transition[g].apply(O);
    g = next_halfedge(t2);
  }
}

void Tracer::walk_feature(int v, const NodeDir& d, std::vector<std::vector<NodeDir>>& node_dirs) {
  const auto& C = M_.conn;
  const int id = static_cast<int>(features_.size());
  FeatureTrace F;
  F.from_vertex = v;
  F.out_slot = d.slot;
  int h = d.feature_he;
  Vec2 O = uv(h);
  for (int guard = 0; guard <= M_.conn.num_edges(); ++guard) {
    record_feature_edge(id, F, h, O);
    const int w = M_.mesh.faces[face_of(h)][(h + 1) % 3];
    const int edge = C.edge_of[h];
    if (feature_node_[w] || M_.vertex_kind[w] == VertexKind::cone || M_.vertex_kind[w] == VertexKind::boundary_corner) {
      F.to_vertex = w;
      for (const NodeDir& nd : node_dirs[w])
        if (nd.feature_he >= 0 && C.edge_of[nd.feature_he] == edge && nd.feature_he != h) F.in_slot = nd.slot;
      if (F.in_slot < 0)
        throw AlgorithmError("internal: feature curve from vertex " + std::to_string(v) + " finds no slot at vertex " +
                             std::to_string(w));
      features_.push_back(std::move(F));
      return;
    }
    // continue straight through the regular vertex w: its other feature edge
    h = continue_feature(h, O);
  }
  throw AlgorithmError("internal: feature curve from vertex " + std::to_string(v) + " does not end");
}

}  // namespace tmq::trace::detail
