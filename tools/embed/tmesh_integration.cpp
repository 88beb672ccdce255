#include "tools/embed/tmesh_integration.h"

#include <map>
#include <string>
#include <tuple>

#include "formats/errors.h"
#include "formats/predicates.h"
#include "formats/union_find.h"

namespace tmq::embed {
namespace {

[[noreturn]] void fail_arc(int a, const std::string& m) {
  throw AlgorithmError("integrating the T-mesh into the mesh: arc " + std::to_string(a) + " " + m);
}

// The point at chart position x of face f: a corner, on an edge, or inside.
CurvePoint classify(const SeamlessMesh& M, int f, Vec2 x) {
  CurvePoint p;
  for (int k = 0; k < 3; ++k)
    if (M.uv(3 * f + k) == x) {
      p.kind = CurvePoint::Kind::vertex;
      p.vertex = M.mesh.faces[f][k];
      p.at = corner_point(M, f, k);
      return p;
    }
  p.at = face_point(M, f, x);
  for (int k = 0; k < 3; ++k) {
    const Vec2 a = M.uv(3 * f + k), b = M.uv(3 * f + (k + 1) % 3);
    if (orient2d(a, b, x) != 0) continue;
    const Vec2 d = b - a;
    p.kind = CurvePoint::Kind::edge;
    p.halfedge = 3 * f + k;
    p.lambda = dot(x - a, d) / dot(d, d);
    return p;
  }
  p.kind = CurvePoint::Kind::inside;
  return p;
}

// The corner of face f at vertex v, or -1.
int corner_at(const SeamlessMesh& M, int f, int v) {
  for (int k = 0; k < 3; ++k)
    if (M.mesh.faces[f][k] == v) return k;
  return -1;
}

}  // namespace

TMeshOnSurface tmesh_on_surface(const TMesh& t, const SeamlessMesh& M) {
  const int F = M.num_faces();
  if (t.mesh_faces != F || t.mesh_vertices != M.num_vertices())
    throw ParseError("the T-mesh was traced from a mesh with " + std::to_string(t.mesh_vertices) + " vertices and " +
                         std::to_string(t.mesh_faces) + " faces, not this one (" + std::to_string(M.num_vertices()) +
                         ", " + std::to_string(F) + ")",
                     M.mesh.source);
  TMeshOnSurface out;
  Layout& L = out.layout;
  L.input = t.input;
  L.mesh_vertices = M.num_vertices();
  L.mesh_faces = F;
  L.alpha = t.alpha;
  for (const TNode& n : t.nodes) {
    LayoutNode ln;
    ln.kind = n.kind == NodeKind::cone     ? LayoutNodeKind::cone
              : n.kind == NodeKind::corner ? LayoutNodeKind::corner
                                           : LayoutNodeKind::crossing;
    ln.valence = n.valence;
    ln.vertex = n.kind == NodeKind::cone || n.kind == NodeKind::corner ? n.vertex : -1;
    if (n.face < 0 || n.face >= F) throw ParseError("a T-mesh node lies in no face of this mesh", M.mesh.source);
    ln.at = face_point(M, n.face, n.uv);
    L.nodes.push_back(ln);
  }
  // nodes joined by arcs of parametric length 0 are one point of the surface
  UnionFind<int> node_class(static_cast<int>(t.nodes.size()));
  for (const TArc& a : t.arcs)
    if (!(a.length > 0)) node_class.unite(a.from, a.to);
  // point ids (SplitOptions::point_ids): a point on a mesh edge is named by the edge and the
  // iso-line through it in the chart of the edge's canonical halfedge, a node by its class; the
  // ids of names that turn out to be one point are joined
  std::map<std::tuple<int, int, double>, int> edge_name;  // (edge, fixed axis, iso value) -> id
  std::map<int, int> node_name;                           // node class -> id
  std::vector<int> id_parent;
  auto find_id = [&](int x) {
    while (id_parent[x] != x) x = id_parent[x] = id_parent[id_parent[x]];
    return x;
  };
  auto name_point = [&](const std::tuple<int, int, double>* edge, int node) {
    int id = -1;
    auto join = [&](int other) {
      if (id < 0) id = find_id(other);
      else if (find_id(other) != id) id_parent[std::max(id, find_id(other))] = std::min(id, find_id(other)), id = find_id(id);
    };
    std::map<std::tuple<int, int, double>, int>::iterator ei;
    std::map<int, int>::iterator ni;
    if (edge && (ei = edge_name.find(*edge)) != edge_name.end()) join(ei->second);
    if (node >= 0 && (ni = node_name.find(node_class.find(node))) != node_name.end()) join(ni->second);
    if (id < 0) {
      id = static_cast<int>(id_parent.size());
      id_parent.push_back(id);
    }
    if (edge) edge_name[*edge] = id;
    if (node >= 0) node_name[node_class.find(node)] = id;
    return id;
  };
  // the name of a point on halfedge h of face f on the iso-line `fixed` = iso of f's chart, in
  // the chart of the edge's canonical halfedge; the point itself with that halfedge and lambda
  auto edge_point = [&](int h, int fixed, double iso, std::tuple<int, int, double>* name) {
    const int e = M.conn.edge_of[h];
    const int c = M.conn.edge_halfedge[e];
    if (c != h) {
      const Transition& T = M.transition[h];
      Vec2 on;  // a point of the line, carried over
      on[fixed] = iso;
      on[1 - fixed] = 0;
      const Vec2 along = T.apply_vector(direction_vector(1 - fixed));
      fixed = along.u != 0 ? 1 : 0;
      iso = T.apply(on)[fixed];
    }
    *name = std::make_tuple(e, fixed, iso);
    const int cf = c / 3;
    const Vec2 A = M.uv(c), B = M.uv(3 * cf + (c % 3 + 1) % 3);
    CurvePoint x;
    const double lam = (iso - A[fixed]) / (B[fixed] - A[fixed]);
    if (!(lam > 0 && lam < 1)) return x;  // kind vertex, no vertex: the caller's error
    Vec2 xu = A + lam * (B - A);
    xu[fixed] = iso;
    x.kind = CurvePoint::Kind::edge;
    x.halfedge = c;
    x.lambda = lam;
    x.at = face_point(M, cf, xu);
    return x;
  };
  std::vector<std::vector<int>> ids(t.arcs.size());
  out.curves.resize(t.arcs.size());
  for (size_t ai = 0; ai < t.arcs.size(); ++ai) {
    const int arc = static_cast<int>(ai);
    const TArc& a = t.arcs[ai];
    ArcCurve& c = out.curves[ai];
    std::vector<int>& id = ids[ai];
    LayoutArc la;
    la.from = a.from;
    la.to = a.to;
    la.separatrix = a.trace;
    la.length = a.q > 0 ? a.q : 0;
    L.arcs.push_back(la);
    const TNode& from = t.nodes[a.from];
    const TNode& to = t.nodes[a.to];
    for (int h : a.path)
      if (h < 0 || h >= 3 * F) throw ParseError("arc " + std::to_string(arc) + ": halfedge out of range", M.mesh.source);
    // a node's point: its name joins the node's class (and the edge it lies on)
    auto push_node = [&](const CurvePoint& p, int node, int fixed, double iso) {
      std::tuple<int, int, double> name;
      const std::tuple<int, int, double>* en = nullptr;
      if (p.kind == CurvePoint::Kind::edge && fixed >= 0) {  // on the arc's iso-line
        edge_point(p.halfedge, fixed, iso, &name);
        en = &name;
      }
      c.points.push_back(p);
      id.push_back(p.kind == CurvePoint::Kind::vertex ? -1 : name_point(en, node));
    };
    if (t.traces[a.trace].kind == TraceKind::motorcycle) {
      int f = a.face, dir = a.dir;
      if (f < 0 || f >= F) throw ParseError("arc " + std::to_string(arc) + ": start face out of range", M.mesh.source);
      Vec2 p0 = a.uv;  // the arc's start, carried into the chart of the current face
      auto add = [&](const CurvePoint& p, int pid) {
        const CurvePoint& q = c.points.back();
        if (q.kind == CurvePoint::Kind::vertex && p.kind == CurvePoint::Kind::vertex && q.vertex == p.vertex) return;
        CurveSegment g;
        g.face = f;
        const int fixed = 1 - dir % 2;
        if (q.kind == CurvePoint::Kind::vertex && p.kind == CurvePoint::Kind::vertex) {
          g.along_edge = true;
          g.from_corner = corner_at(M, f, q.vertex);
          g.to_corner = corner_at(M, f, p.vertex);
          if (g.from_corner < 0 || g.to_corner < 0) fail_arc(arc, "leaves its face between two vertices");
        }
        Vec2 base;
        base[fixed] = p0[fixed];
        base[1 - fixed] = 0;
        g.p0 = base;
        g.p1 = base + direction_vector(dir % 2);
        c.segments.push_back(g);
        c.points.push_back(p);
        id.push_back(pid);
      };
      // the start: at the node's vertex, else where the start frame puts it
      const CurvePoint start = classify(M, f, p0);
      if (from.vertex >= 0 && (from.kind == NodeKind::cone || from.kind == NodeKind::corner)) {
        const int k = corner_at(M, f, from.vertex);
        if (k < 0 || !(M.uv(3 * f + k) == p0)) fail_arc(arc, "does not start at its node's vertex");
      }
      push_node(start, a.from, 1 - dir % 2, p0[1 - dir % 2]);
      if (!(a.length > 0)) {  // one point of the surface
        c.segments.push_back(CurveSegment{f, true, -1, -1, {}, {}});
        c.points.push_back(start);
        id.push_back(id.back());
        continue;
      }
      for (size_t i = 0; i < a.path.size(); ++i) {
        const int h = a.path[i];
        if (h / 3 != f) throw ParseError("arc " + std::to_string(arc) + ": halfedge " + std::to_string(h) +
                                             " is not in face " + std::to_string(f), M.mesh.source);
        const int fixed = 1 - dir % 2;
        const double iso = p0[fixed];
        const int k = h % 3, k1 = (k + 1) % 3;
        const Vec2 A = M.uv(3 * f + k), B = M.uv(3 * f + k1);
        if (A[fixed] == iso) {
          add(classify(M, f, A), -1);
        } else if (B[fixed] == iso) {
          add(classify(M, f, B), -1);
        } else {
          std::tuple<int, int, double> name;
          const CurvePoint x = edge_point(h, fixed, iso, &name);
          if (x.kind != CurvePoint::Kind::edge) fail_arc(arc, "does not cross halfedge " + std::to_string(h) + " of its path");
          add(x, name_point(&name, -1));
        }
        const int g = M.conn.twin[h];
        if (g < 0) {
          if (i + 1 == a.path.size()) break;  // ends on the boundary here
          fail_arc(arc, "crosses the boundary halfedge " + std::to_string(h));
        }
        const Transition& T = M.transition[h];
        p0 = T.apply(p0);
        dir = (dir + T.r) % 4;
        f = g / 3;
      }
      // the end: at the arc's length from its start
      const Vec2 e = p0 + a.length * direction_vector(dir);
      const int fixed = 1 - dir % 2;
      CurvePoint end;
      if (to.vertex >= 0 && (to.kind == NodeKind::cone || to.kind == NodeKind::corner)) {
        const int k = corner_at(M, f, to.vertex);
        if (k < 0) fail_arc(arc, "does not end in a face of its node's vertex");
        end.kind = CurvePoint::Kind::vertex;
        end.vertex = to.vertex;
        end.at = corner_point(M, f, k);
      } else {
        end = classify(M, f, e);
      }
      const CurvePoint& last = c.points.back();
      if (last.kind == CurvePoint::Kind::vertex && end.kind == CurvePoint::Kind::vertex && last.vertex == end.vertex &&
          c.points.size() > 1) {
        // the end is the last point passed: name it as the node too (nothing to do for a vertex)
      } else {
        std::tuple<int, int, double> name;
        int pid = -1;
        if (end.kind == CurvePoint::Kind::edge) {
          edge_point(end.halfedge, fixed, e[fixed], &name);
          pid = name_point(&name, a.to);
        } else if (end.kind == CurvePoint::Kind::inside) {
          pid = name_point(nullptr, a.to);
        }
        add(end, pid);
      }
      if (c.points.size() < 2) fail_arc(arc, "has no extent on the surface");
    } else {
      // boundary and feature arcs: along their mesh edges
      const int m = static_cast<int>(a.path.size());
      if (m == 0) fail_arc(arc, "runs along no mesh edge");
      auto ends = [&](int h) {
        return std::make_pair(M.mesh.faces[h / 3][h % 3], M.mesh.faces[h / 3][(h % 3 + 1) % 3]);
      };
      // the vertices v0 .. vm along the path
      std::vector<int> vs;
      {
        auto [x0, y0] = ends(a.path[0]);
        bool rev;
        if (m > 1) {
          auto [x1, y1] = ends(a.path[1]);
          rev = !(y0 == x1 || y0 == y1);
        } else {
          rev = from.vertex == y0 || to.vertex == x0;
          if (from.vertex < 0 && to.vertex < 0) {
            const int kf = corner_at(M, from.face, x0), kt = corner_at(M, to.face, x0);
            if (kf < 0 || kt < 0) fail_arc(arc, "has its nodes off its mesh edge");
            rev = from.bary[kf] < to.bary[kt];
          }
        }
        vs.push_back(rev ? y0 : x0);
        for (int h : a.path) {
          auto [x, y] = ends(h);
          if (x == vs.back()) vs.push_back(y);
          else if (y == vs.back()) vs.push_back(x);
          else fail_arc(arc, "runs along mesh edges that do not chain");
        }
      }
      auto node_point = [&](const TNode& n, int h, int at_index) {
        CurvePoint p;
        if (n.vertex >= 0) {
          if (n.vertex != vs[at_index]) fail_arc(arc, "does not end at its node's vertex");
          p.kind = CurvePoint::Kind::vertex;
          p.vertex = n.vertex;
          p.at = corner_point(M, h / 3, corner_at(M, h / 3, n.vertex));
          return p;
        }
        auto [x, y] = ends(h);
        const int kx = corner_at(M, n.face, x), ky = corner_at(M, n.face, y);
        if (kx < 0 || ky < 0) fail_arc(arc, "has a node off its mesh edge");
        if (n.bary[ky] == 0 || n.bary[kx] == 0) {  // at a mesh vertex: the point of that vertex
          p.kind = CurvePoint::Kind::vertex;
          p.vertex = n.bary[ky] == 0 ? x : y;
          p.at = corner_point(M, h / 3, corner_at(M, h / 3, p.vertex));
          return p;
        }
        p.kind = CurvePoint::Kind::edge;
        p.halfedge = h;
        p.lambda = n.bary[ky] / (n.bary[kx] + n.bary[ky]);
        p.at = face_point(M, h / 3, (1 - p.lambda) * M.uv(h) + p.lambda * M.uv(3 * (h / 3) + (h % 3 + 1) % 3));
        return p;
      };
      push_node(node_point(from, a.path[0], 0), a.from, -1, 0);
      for (int i = 0; i < m; ++i) {
        const int h = a.path[i];
        CurveSegment g;
        g.face = h / 3;
        g.along_edge = true;
        const bool fwd = ends(h).first == vs[i];
        g.from_corner = fwd ? h % 3 : (h % 3 + 1) % 3;
        g.to_corner = fwd ? (h % 3 + 1) % 3 : h % 3;
        c.segments.push_back(g);
        if (i + 1 < m) {
          CurvePoint p;
          p.kind = CurvePoint::Kind::vertex;
          p.vertex = vs[i + 1];
          p.at = corner_point(M, h / 3, g.to_corner);
          c.points.push_back(p);
          id.push_back(-1);
        } else {
          push_node(node_point(to, h, m), a.to, -1, 0);
        }
      }
    }
  }
  for (const TPatch& p : t.patches) {
    LayoutPatch lp;
    for (int s = 0; s < 4; ++s) {
      lp.corners[s] = side_nodes(t, p, s).front();
      for (const HalfArc& h : p.sides[s]) lp.sides[s].push_back({h.arc, h.forward});
    }
    for (const HalfArc& h : p.sides[0]) lp.width += t.arcs[h.arc].q > 0 ? t.arcs[h.arc].q : 0;
    for (const HalfArc& h : p.sides[1]) lp.height += t.arcs[h.arc].q > 0 ? t.arcs[h.arc].q : 0;
    L.patches.push_back(lp);
    out.degenerate.push_back(!(p.width > 0) || !(p.height > 0));
  }
  for (auto& v : ids)
    for (int& x : v)
      if (x >= 0) x = find_id(x);
  out.point_ids = std::move(ids);
  return out;
}

}  // namespace tmq::embed
