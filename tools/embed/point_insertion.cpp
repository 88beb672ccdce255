#include "tools/embed/point_insertion.h"

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "formats/errors.h"
#include "formats/predicates.h"
#include "formats/text_io.h"

namespace tmq::embed {
namespace {

using Bary = std::array<double, 3>;

// A point this near (relative to the UV extent) a vertex of the finer mesh in its face is put on
// that vertex: the sanitization of the finer mesh tells no rotation across a shorter edge (its
// seam tolerance is 1e-5 of it; measured on the shared block through tmq-param --feature-angle
// 40, UV extent 39.6: a crossing of a motorcycle with a feature curve 1.8e-5 from a mesh vertex,
// and two crossings 1.76e-5 apart across a patch that thin).
constexpr double kSnap = 1e-5;

struct Tri {
  std::array<int, 3> v;
  std::array<Vec2, 3> uv;    // in the chart of the input face
  std::array<Bary, 3> bary;  // per corner: barycentric coordinates in the input face
  int parent = -1;
};

Bary lerp_bary(const Bary& a, const Bary& b, double l) {
  return {(1 - l) * a[0] + l * b[0], (1 - l) * a[1] + l * b[1], (1 - l) * a[2] + l * b[2]};
}

std::pair<int, int> edge_key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

class Inserter {
 public:
  Inserter(const SeamlessMesh& M) : M_(M) {
    positions_ = M.mesh.positions;
    children_.resize(M.num_faces());
    for (int f = 0; f < M.num_faces(); ++f) {
      Tri t;
      t.parent = f;
      for (int k = 0; k < 3; ++k) {
        t.v[k] = M.mesh.faces[f][k];
        t.uv[k] = M.uv(3 * f + k);
        t.bary[k] = {0, 0, 0};
        t.bary[k][k] = 1;
      }
      add(t);
    }
    for (const auto& e : M.mesh.feature_edges) features_.insert(edge_key(e[0], e[1]));
  }

  // Inserts p (or puts it on a vertex of the finer mesh in its face nearer than kSnap); returns
  // where it is, in its face's chart.
  Vec2 insert(const FacePoint& p) {
    if (p.face < 0 || p.face >= M_.num_faces()) throw AlgorithmError("a chord point lies in no face of the mesh");
    const double r = kSnap * M_.report.uv_extent;
    double best = r;
    const Vec2* near = nullptr;
    int near_vertex = -1;
    for (int id : children_[p.face])
      for (int k = 0; k < 3; ++k) {
        const Vec2& c = tris_[id].uv[k];
        if (norm(c - p.uv) <= best) best = norm(c - p.uv), near = &c, near_vertex = tris_[id].v[k];
      }
    // never onto a cone or boundary corner it is not: a separatrix through the point would pass
    // through the singularity (another homotopy class, and the line leaving it would take the
    // cone's chart, so its pieces no longer meet their targets)
    if (near && !(*near == p.uv) && near_vertex < M_.num_vertices() &&
        (M_.vertex_kind[near_vertex] == VertexKind::cone || M_.vertex_kind[near_vertex] == VertexKind::boundary_corner))
      throw AlgorithmError("the chord point (" + format_double(p.uv.u) + ", " + format_double(p.uv.v) + ") of face " +
                           std::to_string(p.face) + " lies " + format_double(best) + " from " +
                           (M_.vertex_kind[near_vertex] == VertexKind::cone ? "cone" : "boundary corner") + " vertex " +
                           std::to_string(near_vertex) + " in the parametrization, nearer than the " + format_double(r) +
                           " (" + format_double(kSnap) + " x the UV extent) the finer mesh can tell apart: the patches "
                           "between them have (nearly) no width in the input but a quantized width of at least 1, so "
                           "the chord route has no room for a separatrix between the point and the cone");
    if (near) return *near;  // already a vertex, or too near one
    for (int id : children_[p.face]) {
      const Tri& t = tris_[id];
      if (orient2d(t.uv[0], t.uv[1], t.uv[2]) <= 0) continue;
      int o[3], zeros = 0, neg = 0;
      for (int k = 0; k < 3; ++k) {
        o[k] = orient2d(t.uv[k], t.uv[(k + 1) % 3], p.uv);
        zeros += o[k] == 0;
        neg += o[k] < 0;
      }
      if (neg > 0) continue;
      if (zeros == 0) {
        split_inside(id, p.uv);
        return p.uv;
      }
      for (int k = 0; k < 3; ++k)
        if (o[k] == 0) {
          split_edge(id, k, p.uv);
          return p.uv;
        }
    }
    throw AlgorithmError("the chord point (" + format_double(p.uv.u) + ", " + format_double(p.uv.v) +
                         ") lies in no triangle of positive area of face " + std::to_string(p.face));
  }

  PointInsertion finish(const TMesh& t) {
    PointInsertion out;
    Subdivision& s = out.finer;
    s.input_vertices = M_.num_vertices();
    s.input_faces = M_.num_faces();
    TriMesh m;
    m.source = M_.mesh.source;
    m.positions = positions_;
    for (const Tri& x : tris_) {
      m.faces.push_back(x.v);
      for (const Vec2& u : x.uv) m.uvs.push_back(u);
      s.parent.push_back(x.parent);
      s.corner_bary.push_back(x.bary);
    }
    for (const auto& [a, b] : features_) m.feature_edges.push_back({a, b});
    const std::vector<Vec2> uvs = m.uvs;
    try {
      s.mesh = make_seamless_mesh(std::move(m));
    } catch (const Error& e) {  // the input's own defect would have been refused before
      throw AlgorithmError(std::string("the mesh with the chord points inserted is refused: ") + e.what());
    }
    // The sanitization puts regular vertices on its grid; a grid point may lie on an iso-line
    // half a grid step off it (through a cone at the fixed point of its holonomy). The points are
    // exact as placed: their positions back, and every transition from the two ends of its edge.
    SeamlessMesh& F = s.mesh;
    F.mesh.uvs = uvs;
    for (int h = 0; h < 3 * F.num_faces(); ++h) {
      const int g = F.conn.twin[h];
      if (g < 0) continue;
      const Vec2 a = F.uv(h), b = F.uv(3 * (h / 3) + (h % 3 + 1) % 3);
      const Vec2 ga = F.uv(3 * (g / 3) + (g % 3 + 1) % 3), gb = F.uv(g);  // the same vertices across
      Transition T = F.transition[h];
      for (int r = 0; r < 4; ++r)
        if (!(b == a) && rotate(b - a, r) == gb - ga) T.r = r;
      T.t = ga - rotate(a, T.r);
      if (!(T.apply(a) == ga && T.apply(b) == gb))
        throw AlgorithmError("the mesh with the chord points inserted has no exact transition across halfedge " +
                             std::to_string(h) + ": a bug, please report");
      F.transition[h] = T;
    }
    out.children = children_;
    carry_tmesh(t, out);
    return out;
  }

 private:
  int add(const Tri& t) {
    const int id = static_cast<int>(tris_.size());
    tris_.push_back(t);
    children_[t.parent].push_back(id);
    for (int k = 0; k < 3; ++k) edges_[edge_key(t.v[k], t.v[(k + 1) % 3])].insert(id);
    return id;
  }
  void replace(int id, const Tri& t) {
    for (int k = 0; k < 3; ++k) edges_[edge_key(tris_[id].v[k], tris_[id].v[(k + 1) % 3])].erase(id);
    tris_[id] = t;
    for (int k = 0; k < 3; ++k) edges_[edge_key(t.v[k], t.v[(k + 1) % 3])].insert(id);
  }
  static Tri with_corner(const Tri& t, int k, int v, Vec2 uv, const Bary& b) {
    Tri x = t;
    x.v[k] = v, x.uv[k] = uv, x.bary[k] = b;
    return x;
  }
  int new_vertex(Vec3 x) {
    positions_.push_back(x);
    return static_cast<int>(positions_.size()) - 1;
  }
  Vec3 point_of(int parent, const Bary& b) const {
    const auto& fv = M_.mesh.faces[parent];
    return b[0] * M_.mesh.positions[fv[0]] + b[1] * M_.mesh.positions[fv[1]] + b[2] * M_.mesh.positions[fv[2]];
  }

  void split_inside(int id, Vec2 x) {
    const Tri t = tris_[id];
    const double area = cross(t.uv[1] - t.uv[0], t.uv[2] - t.uv[0]);
    const double l0 = cross(t.uv[1] - x, t.uv[2] - x) / area, l1 = cross(t.uv[2] - x, t.uv[0] - x) / area;
    const double l2 = 1 - l0 - l1;
    Bary b;
    for (int j = 0; j < 3; ++j) b[j] = l0 * t.bary[0][j] + l1 * t.bary[1][j] + l2 * t.bary[2][j];
    const int p = new_vertex(point_of(t.parent, b));
    replace(id, with_corner(t, 2, p, x, b));  // (v0, v1, p)
    add(with_corner(t, 0, p, x, b));          // (p, v1, v2)
    add(with_corner(t, 1, p, x, b));          // (v0, p, v2)
  }

  void split_edge(int id, int k, Vec2 x) {
    const Tri t = tris_[id];
    const int a = t.v[k], b = t.v[(k + 1) % 3];
    const Vec2 ua = t.uv[k], ub = t.uv[(k + 1) % 3], d = ub - ua;
    const double lam = dot(x - ua, d) / dot(d, d);
    const Bary bp = lerp_bary(t.bary[k], t.bary[(k + 1) % 3], lam);
    const int p = new_vertex(lerp(positions_[a], positions_[b], lam));
    int other = -1;
    for (int o : edges_[edge_key(a, b)])
      if (o != id) other = o;
    replace(id, with_corner(t, (k + 1) % 3, p, x, bp));  // (a, p, c)
    add(with_corner(t, k, p, x, bp));                    // (p, b, c)
    if (features_.erase(edge_key(a, b))) {
      features_.insert(edge_key(a, p));
      features_.insert(edge_key(p, b));
    }
    if (other < 0) return;
    const Tri u = tris_[other];
    int j = -1;  // the corner of u at b, with a next
    for (int i = 0; i < 3; ++i)
      if (u.v[i] == b && u.v[(i + 1) % 3] == a) j = i;
    if (j < 0) throw AlgorithmError("the mesh is not consistently oriented at the edge of vertices " +
                                    std::to_string(a) + " and " + std::to_string(b));
    // the point in u's chart: the edge's transition, from the edge's ends in both charts
    const Vec2 vb = u.uv[j], va = u.uv[(j + 1) % 3];
    // (rotate(ub - ua, r) == vb - va for the transition's quarter turns r)
    int rr = -1;
    for (int q = 0; q < 4 && rr < 0; ++q)
      if (rotate(d, q) == vb - va) rr = q;
    if (rr < 0 || d == Vec2{}) {
      throw AlgorithmError("the edge of vertices " + std::to_string(a) + " and " + std::to_string(b) +
                           " has no quarter-turn transition between its two faces' charts");
    }
    const Vec2 xu = rotate(x - ua, rr) + va;
    if (orient2d(vb, va, xu) != 0)
      throw AlgorithmError("a chord point on the edge of vertices " + std::to_string(a) + " and " + std::to_string(b) +
                           " is off that edge in the chart across it");
    const Bary bu = lerp_bary(u.bary[(j + 1) % 3], u.bary[j], lam);  // (1 - lam) at a, lam at b
    replace(other, with_corner(u, (j + 1) % 3, p, xu, bu));         // (b, p, d)
    add(with_corner(u, j, p, xu, bu));                              // (p, a, d)
  }

  // The T-mesh on the finer mesh: node and arc start faces become the finer faces holding their
  // points (at a cone or corner, the one of its vertex whose corner holds the arc's direction);
  // path halfedges the finer halfedge along the same edge that ends at the same vertex.
  void carry_tmesh(const TMesh& t, PointInsertion& out) const {
    const SeamlessMesh& F = out.finer.mesh;
    TMesh& ft = out.finer.tmesh;
    ft = t;
    ft.mesh_vertices = F.num_vertices();
    ft.mesh_faces = F.num_faces();
    auto holding = [&](int f, Vec2 p, int vertex, const Vec2* dir) {
      int first = -1;
      // the corner's next vertex in f: a direction in no child's corner (the start face of an arc
      // is next to its direction, not always round it) is kept in the child with f's first edge
      // at the corner, so that its angle from that edge is the same
      const int pk = vertex >= 0 ? corner_of(M_.mesh, f, vertex) : -1;
      const int next_vertex = pk >= 0 ? M_.mesh.faces[f][(pk + 1) % 3] : -1;
      for (int id : out.children[f]) {
        const Tri& x = tris_[id];
        int k = -1;
        for (int i = 0; i < 3; ++i)
          if (vertex >= 0 ? x.v[i] == vertex : x.uv[i] == p) k = i;
        if (k < 0) {
          if (vertex >= 0) continue;
          bool in = orient2d(x.uv[0], x.uv[1], x.uv[2]) > 0;
          for (int i = 0; in && i < 3; ++i) in = orient2d(x.uv[i], x.uv[(i + 1) % 3], p) >= 0;
          if (in) return id;
          continue;
        }
        if (!dir) return id;
        if (first < 0 || x.v[(k + 1) % 3] == next_vertex) first = id;
        const Vec2 e1 = x.uv[(k + 1) % 3] - x.uv[k], e2 = x.uv[(k + 2) % 3] - x.uv[k];
        if (orient2d(Vec2{}, e1, *dir) >= 0 && orient2d(Vec2{}, *dir, e2) >= 0) return id;
      }
      return first >= 0 ? first : out.children[f].front();
    };
    for (TNode& n : ft.nodes) {
      if (n.face < 0 || n.face >= M_.num_faces()) continue;
      const bool singular = n.kind == NodeKind::cone || n.kind == NodeKind::corner;
      n.face = holding(n.face, n.uv, singular ? n.vertex : -1, nullptr);
    }
    for (TArc& a : ft.arcs) {
      if (a.face >= 0 && a.face < M_.num_faces()) {
        const TNode& from = t.nodes[a.from];
        const bool singular = from.kind == NodeKind::cone || from.kind == NodeKind::corner;
        const Vec2 d = direction_vector(a.dir);
        a.face = holding(a.face, a.uv, singular && corner_of(M_.mesh, a.face, from.vertex) >= 0 ? from.vertex : -1, &d);
      }
      for (int& h : a.path) {
        const int f = h / 3, w = M_.mesh.faces[f][(h % 3 + 1) % 3];
        const Vec2 uw = M_.uv(3 * f + (h % 3 + 1) % 3), uo = M_.uv(h);
        for (int id : out.children[f]) {
          const Tri& x = tris_[id];
          for (int i = 0; i < 3; ++i)
            if (x.v[(i + 1) % 3] == w && orient2d(uo, uw, x.uv[i]) == 0 && dot(uw - x.uv[i], uw - uo) > 0) h = 3 * id + i;
        }
      }
    }
  }

  const SeamlessMesh& M_;
  std::vector<Vec3> positions_;
  std::vector<Tri> tris_;
  std::vector<std::vector<int>> children_;
  std::map<std::pair<int, int>, std::set<int>> edges_;
  std::set<std::pair<int, int>> features_;
};

}  // namespace

PointInsertion insert_points(const SeamlessMesh& mesh, const TMesh& t, const std::vector<FacePoint>& points,
                             std::vector<Vec2>* placed) {
  Inserter ins(mesh);
  if (placed) placed->clear();
  for (const FacePoint& p : points) {
    const Vec2 at = ins.insert(p);
    if (placed) placed->push_back(at);
  }
  return ins.finish(t);
}

bool inserted_vertex(const PointInsertion& s, FacePoint p, int* vertex, int* face) {
  if (p.face < 0 || p.face >= static_cast<int>(s.children.size())) return false;
  for (int id : s.children[p.face])
    for (int k = 0; k < 3; ++k)
      if (s.finer.mesh.uv(3 * id + k) == p.uv) {
        *vertex = s.finer.mesh.mesh.faces[id][k];
        *face = id;
        return true;
      }
  return false;
}

}  // namespace tmq::embed
