#include "tools/embed/line_tracer.h"

#include <algorithm>
#include <cmath>

#include "formats/errors.h"
#include "formats/predicates.h"
#include "tools/embed/zero_uv_edges.h"

namespace tmq::embed {
namespace {

constexpr Vec2 kOrigin{0, 0};

int sgn_cross(Vec2 a, Vec2 b) { return orient2d(kOrigin, a, b); }
double approx_side(Vec2 p0, Vec2 p1, Vec2 x) { return cross(p1 - p0, x - p0); }

}  // namespace

SurfacePoint corner_point(const SeamlessMesh& M, int f, int k) {
  SurfacePoint p;
  p.face = f;
  p.bary = {0, 0, 0};
  p.bary[k] = 1;
  p.x = M.mesh.positions[M.mesh.faces[f][k]];
  return p;
}

SurfacePoint face_point(const SeamlessMesh& M, int f, Vec2 uv) {
  const Vec2 a = M.uv(3 * f), b = M.uv(3 * f + 1), c = M.uv(3 * f + 2);
  double area = cross(b - a, c - a);
  double l0 = cross(b - uv, c - uv) / area, l1 = cross(c - uv, a - uv) / area;
  l0 = std::clamp(l0, 0.0, 1.0), l1 = std::clamp(l1, 0.0, 1.0 - l0);
  SurfacePoint p;
  p.face = f;
  p.bary = {l0, l1, 1 - l0 - l1};
  const auto& fv = M.mesh.faces[f];
  p.x = l0 * M.mesh.positions[fv[0]] + l1 * M.mesh.positions[fv[1]] + p.bary[2] * M.mesh.positions[fv[2]];
  return p;
}

CurvePoint edge_point(const SeamlessMesh& M, int h, double lambda) {
  const int f = h / 3, k = h % 3;
  CurvePoint q;
  q.kind = CurvePoint::Kind::edge;
  q.halfedge = h;
  q.lambda = lambda;
  q.at.face = f;
  q.at.bary = {0, 0, 0};
  q.at.bary[k] = 1 - lambda;
  q.at.bary[(k + 1) % 3] = lambda;
  q.at.x = lerp(M.mesh.positions[M.mesh.faces[f][k]], M.mesh.positions[M.mesh.faces[f][(k + 1) % 3]], lambda);
  return q;
}

double lambda_on(const SeamlessMesh& M, int h, Vec2 p) {
  const Vec2 a = M.uv(h), b = M.uv(3 * (h / 3) + (h % 3 + 1) % 3);
  const Vec2 e = b - a;
  return std::clamp(dot(p - a, e) / dot(e, e), 0.0, 1.0);
}

// Each vertex point at the face of the segment arriving at it (the first: of the one leaving it),
// as trace_line places them: tmq-metrics develops the polylines from face to face.
void place_vertex_points(const SeamlessMesh& M, TracedLine& L) {
  for (size_t i = 0; i < L.points.size() && !L.segments.empty(); ++i) {
    CurvePoint& p = L.points[i];
    if (p.kind != CurvePoint::Kind::vertex) continue;
    const int f = L.segments[i == 0 ? 0 : i - 1].face;
    const int k = corner_of(M.mesh, f, p.vertex);
    if (k >= 0) p.at = corner_point(M, f, k);
  }
}

TracedLine reversed(const SeamlessMesh& M, const TracedLine& L) {
  TracedLine out;
  out.hit_boundary = L.hit_boundary;
  out.points.assign(L.points.rbegin(), L.points.rend());
  for (CurvePoint& p : out.points)
    if (p.kind == CurvePoint::Kind::edge) {
      const int g = M.conn.twin[p.halfedge];
      if (g >= 0) {  // the face it now leaves, which the segment arriving at it runs through
        p.halfedge = g;
        p.lambda = 1 - p.lambda;
        const int f = g / 3, k = g % 3;
        p.at.face = f;
        p.at.bary = {0, 0, 0};
        p.at.bary[k] = 1 - p.lambda;
        p.at.bary[(k + 1) % 3] = p.lambda;
      }
    }
  out.segments.assign(L.segments.rbegin(), L.segments.rend());
  for (CurveSegment& g : out.segments) {
    std::swap(g.p0, g.p1);
    if (g.along_edge) std::swap(g.from_corner, g.to_corner);
  }
  place_vertex_points(M, out);
  return out;
}

namespace {
TracedLine trace_line_from(const SeamlessMesh& M, const LineStart& start, const std::string& name);
}  // namespace

TracedLine trace_line(const SeamlessMesh& M, const LineStart& start, const std::string& name) {
  TracedLine out = trace_line_from(M, start, name);
  // the start point at a face of the first segment (it was placed before that was known)
  if (!out.segments.empty() && out.points.front().kind == CurvePoint::Kind::vertex) {
    const int f = out.segments.front().face, k = corner_of(M.mesh, f, out.points.front().vertex);
    if (k >= 0) out.points.front().at = corner_point(M, f, k);
  }
  return out;
}

namespace {
TracedLine trace_line_from(const SeamlessMesh& M, const LineStart& start, const std::string& name) {
  const auto& twin = M.conn.twin;
  auto fail = [&](const std::string& m) -> void { throw AlgorithmError(name + ": " + m); };
  TracedLine out;
  const bool edge_start = start.vertex < 0 && start.edge >= 0;
  const bool has_target = start.target >= 0 || start.target_edge >= 0;
  int f = (edge_start ? start.edge : start.halfedge) / 3, c = (edge_start ? start.edge : start.halfedge) % 3;
  Vec2 p0 = edge_start ? start.at : M.uv(3 * f + c);
  Vec2 p1 = p0 + start.direction;
  Vec2 d = start.direction;  // rotated along with the charts below
  auto move = [&](int h) {  // into the chart of face(twin h)
    const Transition& T = M.transition[h];
    p0 = T.apply(p0), p1 = T.apply(p1), d = T.apply_vector(d);
  };
  auto uvk = [&](int k) { return M.uv(3 * f + (k % 3)); };
  auto vert = [&](int k) { return M.mesh.faces[f][k % 3]; };

  auto push_vertex_point = [&]() {  // the line is at corner c of face f
    CurvePoint q;
    q.kind = CurvePoint::Kind::vertex, q.vertex = vert(c), q.at = corner_point(M, f, c);
    out.points.push_back(q);
  };

  // A walk along UV edges of length 0 (zero_uv_edges.h), as segments along those edges.
  auto push_steps = [&](const std::vector<ZeroEdgeStep>& steps, bool reversed) {
    for (size_t i = 0; i < steps.size(); ++i) {
      const ZeroEdgeStep& z = steps[reversed ? steps.size() - 1 - i : i];
      const int from = reversed ? z.to_corner : z.from_corner, to = reversed ? z.from_corner : z.to_corner;
      const Vec2 at = M.uv(3 * z.face + to);
      out.segments.push_back(CurveSegment{z.face, true, from, to, at, at});
      CurvePoint q;
      q.kind = CurvePoint::Kind::vertex, q.vertex = M.mesh.faces[z.face][to], q.at = corner_point(M, z.face, to);
      out.points.push_back(q);
    }
  };
  // Singular vertices at the UV point of v other than `except` (its cluster, zero_uv_edges.h).
  auto singular_in_cluster = [&](int v, int except) {
    if (!has_zero_uv_edge(M, v)) return -1;
    for (int w : zero_uv_cluster(M, v)) {
      const VertexKind k = M.vertex_kind[w];
      if (w != except && w != v && (k == VertexKind::cone || k == VertexKind::boundary_corner)) return w;
    }
    return -1;
  };

  // the vertex the line is at: its start (the start face may be at another vertex of the start's
  // cluster, zero_uv_edges.h: the line walks there along UV edges of length 0 when it leaves)
  int origin = vert(c);
  if (edge_start) {
    // strictly inside its edge (exactly), the direction into face f
    const Vec2 a = uvk(c), b = uvk(c + 1);
    if (orient2d(a, b, p0) != 0 || !(dot(p0 - a, b - a) > 0) || !(dot(p0 - b, a - b) > 0))
      fail("its start point is not inside the edge of halfedge " + std::to_string(start.edge));
    if (orient2d(a, b, p1) <= 0) fail("its direction does not enter face " + std::to_string(f) + " from its start edge");
    const int g = twin[start.edge];
    const double l = lambda_on(M, start.edge, p0);
    out.points.push_back(g >= 0 ? edge_point(M, g, 1 - l) : edge_point(M, start.edge, l));
  } else if (start.vertex >= 0 && start.vertex != vert(c)) {
    if (zero_uv_distance(M, start.vertex, vert(c)) < 0)
      fail("its start face " + std::to_string(f) + " is not at its start vertex " + std::to_string(start.vertex));
    origin = start.vertex;
    const int h = M.conn.vertex_halfedge[origin];
    CurvePoint q;
    q.kind = CurvePoint::Kind::vertex, q.vertex = origin, q.at = corner_point(M, h / 3, h % 3);
    out.points.push_back(q);
  } else {
    push_vertex_point();
  }

  enum { AT_VERTEX, FROM_VERTEX, FROM_EDGE } state = edge_start ? FROM_EDGE : AT_VERTEX;
  int rotate = start.rotate;
  const long limit = 40L * M.num_faces() + 100;
  bool first_vertex = !edge_start;
  for (long steps = 0; steps < limit; ++steps) {
    if (state == AT_VERTEX) {
      const int v = vert(c);
      if (!first_vertex) {
        if (uvk(c) == p1 && start.target >= 0) {
          if (v != start.target) {
            // at another vertex of the target's cluster: on along the UV edges of length 0
            std::vector<ZeroEdgeStep> steps;
            if (!zero_uv_path(M, start.target, v, &steps))
              fail("ends at mesh vertex " + std::to_string(v) + ", not at its target vertex " + std::to_string(start.target));
            push_steps(steps, true);
          }
          return out;
        }
        VertexKind vk = M.vertex_kind[v];
        int sv = v;
        if (vk != VertexKind::cone && vk != VertexKind::boundary_corner) {
          sv = singular_in_cluster(v, start.vertex);
          if (sv >= 0) vk = M.vertex_kind[sv];
        }
        if (vk == VertexKind::cone || vk == VertexKind::boundary_corner)
          fail("runs into the " + std::string(vk == VertexKind::cone ? "cone" : "boundary corner") + " at mesh vertex " +
               std::to_string(sv) + (sv != v ? " (at its UV point: mesh vertex " + std::to_string(v) + ", joined by UV edges of length 0)" : "") +
               " on its way (a separatrix may meet singularities only at its ends)");
      }
      // find the face (or edge) around v containing direction d
      bool boundary_vertex = M.conn.vertex_on_boundary[v];
      int tries = 0;
      bool found = false;
      int way = rotate != 0 ? rotate : 1;
      const int f0 = f, c0 = c;
      const Vec2 s0 = p0, s1 = p1, sd = d;
      // Round the UV point of v: across UV edges of length 0 the rotation goes on round the
      // vertex at their other end, in the same face (zero_uv_edges.h); when the direction is
      // found at another vertex, the line walks there along those edges first.
      if (!first_vertex) origin = v;
      auto detour = [&] {
        if (vert(c) == origin) return;
        std::vector<ZeroEdgeStep> steps;
        if (!zero_uv_path(M, origin, vert(c), &steps)) fail("cannot find its way around mesh vertex " + std::to_string(v));
        push_steps(steps, false);
      };
      // Of the mesh edges along d round the UV point (zero_uv_edges.h: the sides of a strip of
      // width 0 along d and its diagonals), the one the line reaches with the fewest UV edges of
      // length 0 walked, before it (from the vertex it is at) and after it (at its target's UV
      // point, counted twice: the cone there has others of its separatrices crossing to its
      // cluster's vertices, while away from the cones such an edge is crossed by a separatrix at
      // most); on a tie the first in rotation order from the one found. Two separatrices that
      // walk one such edge overlap (separatrix_meetings.h): the line keeps off them where it can.
      auto choose_edge = [&] {
        const std::vector<EdgeAlong> run = edges_along(M, f, c, d);
        if (run.size() < 2) return;
        long best_cost = -1;
        size_t best = 0;
        bool forced = false;
        if (first_vertex && start.first_face >= 0)
          for (size_t i = 0; i < run.size(); ++i)
            if (run[i].face == start.first_face && run[i].corner == start.first_corner) forced = true, best_cost = 0, best = i;
        for (size_t i = 0; !forced && i < run.size(); ++i) {
          const EdgeAlong& x = run[i];
          const int w = M.mesh.faces[x.face][x.corner], y = M.mesh.faces[x.face][(x.corner + 1) % 3];
          const int before = zero_uv_distance(M, origin, w);
          if (before < 0) continue;
          int after = 0;
          if (start.target >= 0 && M.uv(3 * x.face + (x.corner + 1) % 3) == x.to_face.apply(p1)) {
            after = zero_uv_distance(M, y, start.target);
            if (after < 0) continue;
          }
          const long cost = before + 2L * after;
          if (best_cost < 0 || cost < best_cost) best_cost = cost, best = i;
        }
        if (best_cost < 0 || best == 0) return;
        const EdgeAlong& x = run[best];
        p0 = x.to_face.apply(p0), p1 = x.to_face.apply(p1), d = x.to_face.apply_vector(d);
        f = x.face, c = x.corner;
      };
      const int max_tries = 4 * 64 + 8 + (has_zero_uv_edge(M, v) ? 4 * M.num_faces() : 0);
      while (!found) {
        if (++tries > max_tries) fail("cannot find its way around mesh vertex " + std::to_string(v));
        const Vec2 e1 = uvk(c + 1) - uvk(c), e2 = uvk(c + 2) - uvk(c);
        const int o1 = sgn_cross(e1, d), o2 = sgn_cross(d, e2);
        const int h = 3 * f + c;
        const bool along_next = o1 == 0 && dot(e1, d) > 0;  // along edge c -> c+1
        if (along_next || (o2 == 0 && dot(e2, d) > 0 && twin[3 * f + (c + 2) % 3] < 0)) {  // or boundary edge c -> c+2
          if (along_next) choose_edge();
          detour();
          const int to = (c + (along_next ? 1 : 2)) % 3;
          out.segments.push_back(CurveSegment{f, true, c, to, p0, p1});
          c = to;
          push_vertex_point();
          found = true;
          state = AT_VERTEX;
          break;
        }
        if (o1 > 0 && o2 > 0) {
          detour();
          state = FROM_VERTEX;
          found = true;
          break;
        }
        // rotate
        if (rotate == 0 && !boundary_vertex) way = 1;
        int g;
        if (way > 0 && uvk(c + 2) == uvk(c)) {  // the edge to cross has UV length 0
          c = (c + 2) % 3;
          continue;
        }
        if (way < 0 && uvk(c + 1) == uvk(c)) {
          c = (c + 1) % 3;
          continue;
        }
        if (way > 0) {
          int hp = 3 * f + (c + 2) % 3;  // arrives at v
          g = twin[hp];
          if (g >= 0) move(hp), f = g / 3, c = g % 3;
        } else {
          g = twin[h];
          if (g >= 0) move(h), f = g / 3, c = (g % 3 + 1) % 3;
        }
        if (g < 0) {
          if (rotate == 0 && way > 0) {  // open fan: try the other way from where we began
            way = -1;
            f = f0, c = c0, p0 = s0, p1 = s1, d = sd;
            continue;
          }
          // the direction leaves the surface here
          if (has_target || first_vertex) fail("leaves the surface at boundary vertex " + std::to_string(v));
          out.hit_boundary = true;
          return out;
        }
      }
      first_vertex = false;
      rotate = 0;
      if (state == AT_VERTEX) continue;
    }
    if (state == FROM_VERTEX || state == FROM_EDGE) {
      // target inside this face but not at a vertex?
      if (has_target) {
        int a0 = orient2d(uvk(0), uvk(1), p1), a1 = orient2d(uvk(1), uvk(2), p1), a2 = orient2d(uvk(2), uvk(0), p1);
        // (an edge-point target on an edge of this face: where the line leaves it, below)
        bool on_target_edge = false;
        for (int k = 0; k < 3 && start.target_edge >= 0; ++k)
          if (M.conn.edge_of[3 * f + k] == M.conn.edge_of[start.target_edge] && (k == 0 ? a0 : k == 1 ? a1 : a2) == 0)
            on_target_edge = true;
        if (a0 >= 0 && a1 >= 0 && a2 >= 0 && !(uvk(0) == p1 || uvk(1) == p1 || uvk(2) == p1) && !on_target_edge)
          fail(start.target >= 0 ? "does not end at a mesh vertex (its parametric end point lies in face " + std::to_string(f) +
                                       "): the developed displacement does not match its target vertex " +
                                       std::to_string(start.target)
                                 : "does not end on the edge of halfedge " + std::to_string(start.target_edge) +
                                       " (its parametric end point lies in face " + std::to_string(f) + ")");
      }
      int exit_h = -1, exit_vertex_corner = -1;
      if (state == FROM_VERTEX) {
        exit_h = 3 * f + (c + 1) % 3;  // edge opposite the vertex
      } else {
        const int k = c;  // entered through the edge k -> k+1
        const int w = (k + 2) % 3;
        const int sw = orient2d(p0, p1, uvk(w));
        if (sw == 0) exit_vertex_corner = w;
        else {
          const int sk = orient2d(p0, p1, uvk(k));
          exit_h = sk == sw ? 3 * f + (k + 1) % 3 : 3 * f + (k + 2) % 3;
        }
      }
      CurveSegment s{f, false, -1, -1, p0, p1};
      out.segments.push_back(s);
      if (exit_vertex_corner >= 0) {
        c = exit_vertex_corner;
        push_vertex_point();
        state = AT_VERTEX;
        continue;
      }
      const int k = exit_h % 3;
      if (start.target_edge >= 0 && M.conn.edge_of[exit_h] == M.conn.edge_of[start.target_edge] &&
          orient2d(uvk(k), uvk(k + 1), p1) == 0) {  // at its edge-point target (the line meets the edge there only)
        if (uvk(k) == p1 || uvk(k + 1) == p1) fail("its edge-point target is a vertex of its edge");
        out.points.push_back(edge_point(M, exit_h, lambda_on(M, exit_h, p1)));
        return out;
      }
      const double sa = approx_side(p0, p1, uvk(k)), sb = approx_side(p0, p1, uvk(k + 1));
      double lambda = sa == sb ? 0.5 : sa / (sa - sb);
      lambda = std::clamp(lambda, 0.0, 1.0);
      out.points.push_back(edge_point(M, exit_h, lambda));
      const int g = twin[exit_h];
      if (g < 0) {
        if (has_target) fail("leaves the surface through a boundary edge of face " + std::to_string(f));
        out.hit_boundary = true;
        return out;
      }
      move(exit_h);
      f = g / 3, c = g % 3;
      state = FROM_EDGE;
    }
  }
  fail("does not end (more than " + std::to_string(limit) + " steps)");
  return out;
}

}  // namespace

}  // namespace tmq::embed
