#include "tools/embed/mesh_split.h"

#include <algorithm>
#include <map>
#include <string>
#include <tuple>

#include "formats/errors.h"

namespace tmq::embed {
namespace {

[[noreturn]] void fail(const std::string& m) { throw AlgorithmError("splitting the mesh along the layout: " + m); }

Vec2 lerp2(Vec2 a, Vec2 b, double t) { return (1 - t) * a + t * b; }

bool inside_convex(const std::vector<Vec2>& poly, Vec2 p) {
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i)
    if (cross(poly[(i + 1) % n] - poly[i], p - poly[i]) < 0) return false;
  return true;
}

}  // namespace

SplitMesh split_mesh(const SeamlessMesh& M, const Layout& L, const std::vector<ArcCurve>& curves) {
  const int F = M.num_faces();
  SplitMesh out;
  out.mesh.positions = M.mesh.positions;
  out.mesh.source = M.mesh.source;
  // ---- vertices of the curve points
  const int A = static_cast<int>(L.arcs.size());
  std::map<std::pair<int, int>, int> node_or_point;  // (kind: 0 node / 1 arc point, id / packed) -> vertex
  std::vector<std::vector<int>> key(A);              // per arc point: its vertex
  auto new_vertex = [&](Vec3 x) {
    out.mesh.positions.push_back(x);
    return static_cast<int>(out.mesh.positions.size()) - 1;
  };
  out.node_vertex.assign(L.nodes.size(), -1);
  for (int a = 0; a < A; ++a) {
    const auto& pts = curves[a].points;
    const int n = static_cast<int>(pts.size());
    key[a].resize(n);
    for (int i = 0; i < n; ++i) {
      const CurvePoint& p = pts[i];
      int v;
      if (p.kind == CurvePoint::Kind::vertex) {
        v = p.vertex;
      } else if (i == 0 || i == n - 1) {
        const int node = i == 0 ? L.arcs[a].from : L.arcs[a].to;
        auto it = node_or_point.find({0, node});
        v = it != node_or_point.end() ? it->second : (node_or_point[{0, node}] = new_vertex(p.at.x));
      } else {
        v = new_vertex(p.at.x);
      }
      key[a][i] = v;
    }
    out.node_vertex[L.arcs[a].from] = key[a][0];
    out.node_vertex[L.arcs[a].to] = key[a][n - 1];
    out.arc_vertices.push_back(key[a]);
  }
  // chart position of a curve point in face f
  auto uv_in = [&](const CurvePoint& p, int f) -> Vec2 {
    if (p.kind == CurvePoint::Kind::vertex) {
      for (int k = 0; k < 3; ++k)
        if (M.mesh.faces[f][k] == p.vertex) return M.uv(3 * f + k);
      fail("curve point at vertex " + std::to_string(p.vertex) + " is not in face " + std::to_string(f));
    }
    if (p.kind == CurvePoint::Kind::edge) {
      int h = p.halfedge;
      double l = p.lambda;
      if (h / 3 != f) h = M.conn.twin[h], l = 1 - l;
      if (h < 0 || h / 3 != f) fail("curve point on an edge is not on face " + std::to_string(f));
      return lerp2(M.uv(h), M.uv(3 * f + (h % 3 + 1) % 3), l);
    }
    const auto& b = p.at.bary;
    const int g = p.at.face;
    Vec2 uv = b[0] * M.uv(3 * g) + b[1] * M.uv(3 * g + 1) + b[2] * M.uv(3 * g + 2);
    return uv;  // inside points lie in the face of their chord
  };
  // ---- points on mesh edges (canonical lambda along edge_halfedge)
  std::vector<std::vector<std::pair<double, int>>> edge_points(M.conn.num_edges());
  std::map<int, std::pair<int, int>> point_of_vertex;  // split vertex -> (arc, index) of a curve point
  for (int a = 0; a < A; ++a)
    for (size_t i = 0; i < curves[a].points.size(); ++i) {
      const CurvePoint& p = curves[a].points[i];
      point_of_vertex.emplace(key[a][i], std::make_pair(a, static_cast<int>(i)));
      if (p.kind != CurvePoint::Kind::edge) continue;
      const int e = M.conn.edge_of[p.halfedge];
      const double l = M.conn.edge_halfedge[e] == p.halfedge ? p.lambda : 1 - p.lambda;
      auto& v = edge_points[e];
      bool dup = false;
      for (auto& q : v) dup |= q.second == key[a][i];
      if (!dup) v.push_back({l, key[a][i]});
    }
  for (auto& v : edge_points) std::sort(v.begin(), v.end());
  // ---- chords per face, as chains of vertices
  std::map<std::tuple<int, int, double, double, double, double>, std::vector<std::pair<int, int>>> pieces;
  for (int a = 0; a < A; ++a) {
    const auto& c = curves[a];
    for (size_t j = 0; j < c.segments.size(); ++j) {
      const CurveSegment& g = c.segments[j];
      if (g.along_edge) continue;
      pieces[{g.face, L.arcs[a].separatrix, g.p0.u, g.p0.v, g.p1.u, g.p1.v}].push_back({key[a][j], key[a][j + 1]});
    }
  }
  std::vector<std::vector<std::vector<int>>> face_chords(F);
  for (auto& [k, list] : pieces) {
    // chain the pieces: each starts where another ends, except the first
    std::map<int, int> next;
    std::map<int, int> indeg;
    for (auto [u, w] : list) next[u] = w, ++indeg[w];
    int start = -1;
    for (auto [u, w] : list)
      if (!indeg.count(u)) start = u;
    if (start < 0) fail("a closed chord in face " + std::to_string(std::get<0>(k)));
    std::vector<int> chain{start};
    while (next.count(chain.back()) && chain.size() <= list.size()) chain.push_back(next[chain.back()]);
    if (chain.size() != list.size() + 1) fail("broken chord in face " + std::to_string(std::get<0>(k)));
    face_chords[std::get<0>(k)].push_back(chain);
  }
  // ---- split every face
  std::map<int, Vec2> pos2;  // per face (reset), vertex -> chart position
  for (int f = 0; f < F; ++f) {
    const auto& fv = M.mesh.faces[f];
    bool touched = !face_chords[f].empty();
    for (int k = 0; k < 3 && !touched; ++k) touched = !edge_points[M.conn.edge_of[3 * f + k]].empty();
    if (!touched) {
      out.mesh.faces.push_back(fv);
      out.face_origin.push_back(f);
      continue;
    }
    pos2.clear();
    std::vector<int> boundary;
    for (int k = 0; k < 3; ++k) {
      boundary.push_back(fv[k]);
      pos2[fv[k]] = M.uv(3 * f + k);
      const int h = 3 * f + k, e = M.conn.edge_of[h];
      const bool fwd = M.conn.edge_halfedge[e] == h;
      auto pts = edge_points[e];
      if (!fwd) std::reverse(pts.begin(), pts.end());
      for (auto& [l, v] : pts) {
        boundary.push_back(v);
        pos2[v] = lerp2(M.uv(h), M.uv(3 * f + (k + 1) % 3), fwd ? l : 1 - l);
      }
    }
    auto position = [&](int v) -> Vec2 {
      auto it = pos2.find(v);
      if (it != pos2.end()) return it->second;
      auto pp = point_of_vertex.find(v);
      if (pp == point_of_vertex.end()) fail("vertex " + std::to_string(v) + " has no position in face " + std::to_string(f));
      Vec2 uv = uv_in(curves[pp->second.first].points[pp->second.second], f);
      pos2[v] = uv;
      return uv;
    };
    std::vector<std::vector<int>> polys{boundary};
    // A chord that ends inside the face on another chord waits until that chord is in; chords
    // that go in at once keep their order.
    std::vector<std::pair<const std::vector<int>*, size_t>> waiting;
    for (const auto& ch : face_chords[f]) waiting.push_back({&ch, 0});
    while (!waiting.empty()) {
      std::vector<std::pair<const std::vector<int>*, size_t>> later;
      bool progress = false;
      for (auto [chain_ptr, i] : waiting) {
        const auto& chain = *chain_ptr;
        const size_t i0 = i;
        bool wait = false;
        while (i + 1 < chain.size()) {
          const int u = chain[i];
          bool placed = false;  // u is a vertex of a polygon (else it lies on a chord not in yet)
          for (const auto& P : polys) placed = placed || std::find(P.begin(), P.end(), u) != P.end();
          if (!placed) {
            wait = true;
            break;
          }
          // the polygon the piece u -> chain[i+1] enters
          const Vec2 pu = position(u), pn = position(chain[i + 1]);
          const Vec2 mid = 0.5 * (pu + pn);
          int pi = -1;
          bool along = false;
          for (size_t q = 0; q < polys.size() && pi < 0; ++q) {
            const auto& P = polys[q];
            auto it = std::find(P.begin(), P.end(), u);
            if (it == P.end()) continue;
            const size_t iu = it - P.begin();
            if (P[(iu + 1) % P.size()] == chain[i + 1] || P[(iu + P.size() - 1) % P.size()] == chain[i + 1]) {
              along = true;
              break;
            }
            std::vector<Vec2> pts;
            for (int v : P) pts.push_back(position(v));
            if (inside_convex(pts, mid)) pi = static_cast<int>(q);
          }
          if (along) { ++i; continue; }
          if (pi < 0) fail("a layout arc cannot be inserted into face " + std::to_string(f));
          std::vector<int> P = polys[pi];
          size_t j = i + 1;
          std::vector<int> inter;
          while (j < chain.size() && std::find(P.begin(), P.end(), chain[j]) == P.end()) inter.push_back(chain[j++]);
          if (j == chain.size()) {
            wait = true;
            break;
          }
          const int w = chain[j];
          const size_t n = P.size();
          const size_t iu = std::find(P.begin(), P.end(), u) - P.begin();
          const size_t iw = std::find(P.begin(), P.end(), w) - P.begin();
          std::vector<int> P1, P2;
          for (size_t k = iu;; k = (k + 1) % n) { P1.push_back(P[k]); if (k == iw) break; }
          for (auto it = inter.rbegin(); it != inter.rend(); ++it) P1.push_back(*it);
          for (size_t k = iw;; k = (k + 1) % n) { P2.push_back(P[k]); if (k == iu) break; }
          for (int v : inter) P2.push_back(v);
          polys[pi] = P1;
          polys.push_back(P2);
          i = j;
        }
        if (wait) later.push_back({chain_ptr, i});
        progress = progress || !wait || i != i0;
      }
      if (!progress) fail("a layout arc ends inside face " + std::to_string(f));
      waiting = std::move(later);
    }
    for (const auto& P : polys) {
      if (P.size() < 3) fail("a degenerate piece in face " + std::to_string(f));
      if (P.size() == 3) {
        out.mesh.faces.push_back({P[0], P[1], P[2]});
        out.face_origin.push_back(f);
        continue;
      }
      Vec3 c{0, 0, 0};
      for (int v : P) c = c + out.mesh.positions[v];
      const int cv = new_vertex((1.0 / static_cast<double>(P.size())) * c);
      for (size_t k = 0; k < P.size(); ++k) {
        out.mesh.faces.push_back({cv, P[k], P[(k + 1) % P.size()]});
        out.face_origin.push_back(f);
      }
    }
  }
  // ---- label the patches: flood fill between the arcs
  const int SF = static_cast<int>(out.mesh.faces.size());
  std::map<std::pair<int, int>, int> arc_of_edge;  // directed (u, w) along an arc -> arc
  for (int a = 0; a < A; ++a)
    for (size_t i = 0; i + 1 < key[a].size(); ++i) arc_of_edge[{key[a][i], key[a][i + 1]}] = a;
  std::map<std::pair<int, int>, int> face_of_directed;
  for (int f = 0; f < SF; ++f)
    for (int k = 0; k < 3; ++k) {
      auto e = std::make_pair(out.mesh.faces[f][k], out.mesh.faces[f][(k + 1) % 3]);
      if (!face_of_directed.emplace(e, f).second)
        fail("the split mesh is not manifold at edge " + std::to_string(e.first) + "-" + std::to_string(e.second));
    }
  std::vector<int> left_patch(A, -1), right_patch(A, -1);
  for (size_t p = 0; p < L.patches.size(); ++p)
    for (const auto& side : L.patches[p].sides)
      for (const LayoutHalfArc& h : side) (h.forward ? left_patch : right_patch)[h.arc] = static_cast<int>(p);
  out.face_patch.assign(SF, -1);
  out.patch_faces.assign(L.patches.size(), {});
  std::vector<int> region_of_patch(L.patches.size(), -1);
  int regions = 0;
  for (int f0 = 0; f0 < SF; ++f0) {
    if (out.face_patch[f0] >= 0) continue;
    // flood the region, find its patch from an arc edge on its border
    std::vector<int> stack{f0}, faces;
    out.face_patch[f0] = -2;
    int patch = -1;
    while (!stack.empty()) {
      int f = stack.back();
      stack.pop_back();
      faces.push_back(f);
      for (int k = 0; k < 3; ++k) {
        const int u = out.mesh.faces[f][k], w = out.mesh.faces[f][(k + 1) % 3];
        auto fw = arc_of_edge.find({u, w});
        auto bw = arc_of_edge.find({w, u});
        if (fw != arc_of_edge.end() || bw != arc_of_edge.end()) {
          int p = fw != arc_of_edge.end() ? left_patch[fw->second] : right_patch[bw->second];
          if (p < 0) fail("a face lies outside the layout next to arc " + std::to_string(fw != arc_of_edge.end() ? fw->second : bw->second));
          if (patch >= 0 && p != patch)
            fail("patches " + std::to_string(patch) + " and " + std::to_string(p) + " are not separated by the arcs on the surface");
          patch = p;
          continue;
        }
        auto nb = face_of_directed.find({w, u});
        if (nb == face_of_directed.end()) continue;  // mesh boundary (always on a boundary arc)
        if (out.face_patch[nb->second] == -1) out.face_patch[nb->second] = -2, stack.push_back(nb->second);
      }
    }
    if (patch < 0) fail("a region of the surface touches no layout arc");
    if (region_of_patch[patch] >= 0) fail("patch " + std::to_string(patch) + " falls apart into several regions on the surface");
    region_of_patch[patch] = regions++;
    for (int f : faces) out.face_patch[f] = patch;
    std::sort(faces.begin(), faces.end());
    out.patch_faces[patch] = std::move(faces);
  }
  for (size_t p = 0; p < L.patches.size(); ++p)
    if (region_of_patch[p] < 0)
      fail("patch " + std::to_string(p) + " has no region on the surface");
  return out;
}

}  // namespace tmq::embed
