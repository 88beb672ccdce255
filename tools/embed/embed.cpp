#include "tools/embed/embed.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

#include "formats/errors.h"
#include "formats/predicates.h"
#include "formats/text_io.h"
#include "formats/timing.h"
#include "tools/embed/base_complex.h"
#include "tools/embed/bent_route.h"
#include "tools/embed/coarse_quad_mesh.h"
#include "tools/embed/corner_split.h"
#include "tools/embed/patch_frames.h"
#include "tools/embed/separatrix_displacement.h"
#include "tools/embed/separatrix_meetings.h"
#include "tools/embed/strip_corners.h"
#include "tools/embed/vertex_wedges.h"
#include "tools/embed/zero_uv_edges.h"

namespace tmq::embed {
namespace {

[[noreturn]] void fail(const std::string& m) { throw AlgorithmError(m); }

// SeparatrixError's reason for a separatrix without an embedding, and the hint of its messages.
const char* const kNoEmbedding = "no straight segment in its homotopy class on the mesh";
const char* const kSeparateHint = "; tmq-quantize solve --mesh separates the ends of such separatrices and solves again";
// Bent routes round at most this many cones (more: the separatrix is refused).
constexpr size_t kMaxBentCones = 8;
// A cone's separatrix ends are moved to split its surface angle when a patch corner there spans
// this many degrees or more on the surface (corner_split.h).
constexpr double kSplitCornersFrom = 170;

// Per outgoing coarse halfedge at a singular vertex: the T-mesh trace it continues.
struct StartFrame {
  int trace = -1;
  int face = -1;
  int dir = 0;
};

double signed_angle(Vec2 a, Vec2 b) { return std::atan2(cross(a, b), dot(a, b)); }  // in (-pi, pi]

double angle_of(Vec2 a, Vec2 b) {  // ccw angle from a to b in [0, 2pi)
  double x = std::atan2(cross(a, b), dot(a, b));
  return x < 0 ? x + 2 * M_PI : x;
}

}  // namespace

EmbedResult embed_layout(const TMesh& t, const SeamlessMesh& M, const EmbedOptions& opt, EmbedStats* stats) {
  const auto t0 = Clock::now();
  const QuantizedLayout layout = build_quantized_layout(t);
  const double comb_ms = ms_since(t0);
  EmbedResult r = embed_layout(t, layout, M, opt, stats);
  if (stats) stats->combinatorial_ms = comb_ms;
  return r;
}

EmbedResult embed_layout(const TMesh& t, const QuantizedLayout& layout, const SeamlessMesh& M, const EmbedOptions& opt,
                         EmbedStats* stats) {
  if (t.mesh_faces != M.num_faces() || t.mesh_vertices != M.num_vertices())
    throw ParseError("the T-mesh was traced from a mesh with " + std::to_string(t.mesh_vertices) + " vertices and " +
                         std::to_string(t.mesh_faces) + " faces, not this one (" + std::to_string(M.num_vertices()) +
                         ", " + std::to_string(M.num_faces()) + ")",
                     M.mesh.source);
  const double alpha = opt.alpha > 0 ? opt.alpha : t.alpha;
  const double tan_alpha = tan_degrees(alpha);
  const PatchFrames& frames = layout.frames;
  const CoarseQuadMesh& cq = layout.cq;
  const BaseComplex& bc = layout.bc;
  const auto t1 = Clock::now();

  const int S = static_cast<int>(bc.separatrices.size());
  auto node_name = [&](int ln) {
    return std::string(to_string(bc.node_kind[ln])) + " node " + std::to_string(ln);
  };
  auto sep_name = [&](int s) {
    const auto& sp = bc.separatrices[s];
    return "separatrix " + std::to_string(s) + " (" + to_string(sp.kind) + ", from " +
           node_name(bc.vertex_node[sp.from]) + " to " + node_name(bc.vertex_node[sp.to]) + ")";
  };

  // ---- start frames: which T-mesh direction every outgoing halfedge at a singular vertex continues.
  // Directions at a node: the arcs leaving it (start frame), and the feature/boundary arcs arriving
  // at it (reversed, at the last mesh edge they run along).
  struct Direction {
    int face = -1, dir = 0;
    double angle_in_face = 0;  // signed angle from the face's first edge at the vertex
    int out_halfedge = -1;     // coarse halfedge of its first positive unit, leaving the node (or -1)
  };
  std::map<int, StartFrame> start_frame;  // by outgoing coarse halfedge
  std::map<int, double> start_angle;      // by outgoing coarse halfedge: angle_in_face of its direction
  {
    std::vector<std::vector<int>> leaving(t.nodes.size()), arriving(t.nodes.size());
    for (size_t a = 0; a < t.arcs.size(); ++a) {
      leaving[t.arcs[a].from].push_back(static_cast<int>(a));
      if (t.traces[t.arcs[a].trace].kind != TraceKind::motorcycle) arriving[t.arcs[a].to].push_back(static_cast<int>(a));
    }
    auto dir_of = [](Vec2 v) { return v.u > 0 ? 0 : v.v > 0 ? 1 : v.u < 0 ? 2 : 3; };
    for (int cv = 0; cv < cq.num_vertices; ++cv) {
      const int n = cq.vertex_singular[cv];
      if (n < 0) continue;
      const int mv = t.nodes[n].vertex;
      std::map<int, std::pair<double, Vec2>> face_angle;  // face -> (angle at its first edge, first edge)
      double total = 0;
      {
        // round the UV point of the node, as tmq-trace starts its traces: across a UV edge of
        // length 0 (a strip of width 0) on round the vertex at its other end, in the same face
        // (zero_uv_edges.h); corners with such an edge span no angle in the chart
        const int h0 = M.conn.vertex_halfedge[mv];
        int h = h0;
        double acc = 0;
        for (int steps = 0; steps < 4 * M.num_faces() + 1000 && h >= 0; ++steps) {
          const int f = h / 3, c = h % 3;
          const Vec2 e1 = M.uv(3 * f + (c + 1) % 3) - M.uv(h), e2 = M.uv(3 * f + (c + 2) % 3) - M.uv(h);
          if (!(e1 == Vec2{} || e2 == Vec2{})) {
            face_angle[f] = {acc, e1};
            acc += angle_of(e1, e2);
          }
          const int p = prev_halfedge(h);
          h = M.uv(p) == M.uv(h) ? p : M.conn.twin[p];
          if (h == h0) break;
        }
        total = acc;
      }
      const bool open_fan = M.conn.vertex_on_boundary[mv];
      std::vector<std::pair<double, Direction>> sorted;
      auto add_direction = [&](int face, int dir, int out_h) {
        auto it = face_angle.find(face);
        if (it == face_angle.end()) fail("a T-mesh arc at node " + std::to_string(n) + " does not start in a face of its vertex");
        // the start face is next to the direction (symbolic perturbation), not always around it
        Direction d{face, dir, signed_angle(it->second.second, direction_vector(dir)), out_h};
        double theta = it->second.first + d.angle_in_face;
        if (!open_fan) theta = std::fmod(theta + 2 * total, total);
        sorted.push_back({theta, d});
      };
      auto leaving_unit = [&](int a, long k, bool toward_from) {  // coarse halfedge of unit k, leaving the node
        int h = cq.unit_halfedge[a][k];
        const bool along = cq.unit_forward[a][k];
        return (along != toward_from) ? h : cq.twin[h];
      };
      for (int a : leaving[n]) {
        const TTrace& tr = t.traces[t.arcs[a].trace];
        int out_h = -1;
        auto it = std::find(tr.arcs.begin(), tr.arcs.end(), a);
        for (; it != tr.arcs.end(); ++it)
          if (t.arcs[*it].q > 0) { out_h = leaving_unit(*it, 0, false); break; }
        add_direction(t.arcs[a].face, t.arcs[a].dir, out_h);
      }
      for (int a : arriving[n]) {
        const TArc& arc = t.arcs[a];
        if (arc.path.empty()) continue;
        const int h = arc.path.back();  // the last mesh edge it runs along, ending at the node
        const int f = h / 3;
        if (M.mesh.faces[f][(h % 3 + 1) % 3] != mv) continue;
        const TTrace& tr = t.traces[arc.trace];
        int out_h = -1;
        auto it = std::find(tr.arcs.rbegin(), tr.arcs.rend(), a);
        for (; it != tr.arcs.rend(); ++it)
          if (t.arcs[*it].q > 0) { out_h = leaving_unit(*it, t.arcs[*it].q - 1, true); break; }
        add_direction(f, dir_of(M.uv(h) - M.uv(3 * f + (h % 3 + 1) % 3)), out_h);
      }
      std::stable_sort(sorted.begin(), sorted.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      std::vector<int> out;  // outgoing coarse halfedges ccw
      for (int c = 0, h = cq.vertex_halfedge[cv]; c < cq.valence[cv] && h >= 0; ++c, h = cq.rotate_ccw(h)) out.push_back(h);
      const int k = static_cast<int>(out.size());
      const bool corner = cq.on_boundary[cv];
      int shift = 0;
      if (!corner) {
        if (static_cast<int>(sorted.size()) != k)
          fail("cone node " + std::to_string(n) + " has " + std::to_string(sorted.size()) + " T-mesh directions but " +
               std::to_string(k) + " edges in the coarse quad mesh");
        int found = -1;
        for (int j = 0; j < k; ++j) {
          const int h = sorted[j].second.out_halfedge;
          auto pos = std::find(out.begin(), out.end(), h);
          if (h < 0 || pos == out.end()) continue;
          int sh = ((static_cast<int>(pos - out.begin()) - j) % k + k) % k;
          if (found >= 0 && sh != found)
            fail("cone node " + std::to_string(n) + ": its traces and its coarse quad mesh edges are in different cyclic orders");
          found = sh;
        }
        if (found < 0) fail("cone node " + std::to_string(n) + ": no trace of it has a positive arc, its separatrices cannot be oriented");
        shift = found;
      }
      for (int i = 0; i < k; ++i) {
        int j;
        if (corner) {
          if (i == 0) continue;  // the boundary separatrix
          j = i;
          if (j >= static_cast<int>(sorted.size())) fail("corner node " + std::to_string(n) + " has too few traces");
        } else {
          j = ((i - shift) % k + k) % k;
        }
        const Direction& d = sorted[j].second;
        start_frame[out[i]] = {-1, d.face, d.dir};
        start_angle[out[i]] = d.angle_in_face;
      }
    }
  }

  // ---- embed every separatrix but the boundary ones
  std::vector<TracedLine> lines(S);
  std::vector<LayoutSeparatrix> lseps(S);
  std::vector<char> bent(S, 0);  // embedded by a bent route
  // per traced separatrix: the turns from its direction at its start and at its end to its
  // iso-line (radians, counter-clockwise; 0 along the iso-line)
  std::vector<std::array<double, 2>> iso_turn(S, {0, 0});
  // per traced separatrix: where and how its route starts, and the waypoints it goes through
  struct Route {
    int start_vertex = -1, start_face = -1, start_dir = 0;
    int r = 0;                 // quarter turns from the development into the start face's chart
    double start_angle = 0;    // of the start direction, from the start face's first edge
    int target = -1;           // the end's mesh vertex, -1: the boundary
    Vec2 e, pa, pb;            // in the development: the start direction, the start and the end
    std::vector<Waypoint> way;
  };
  std::vector<Route> routes(S);
  // The route of separatrix s from its start through the waypoints (none: the straight segment)
  // to its end, every piece straight in the parametrization and traced exactly to its vertex (to
  // the boundary for a to_boundary separatrix); throws AlgorithmError when a piece fails. Sets the
  // separatrix's turns from its first and last pieces to the iso-line (e in the development).
  auto trace_separatrix = [&](int s, const std::vector<Waypoint>& way, const std::string& name) {
    const Route& R = routes[s];
    TracedLine all;
    Vec2 at = R.pa;
    for (size_t w = 0; w <= way.size(); ++w) {
      const Vec2 to = w < way.size() ? way[w].dev : R.pb;
      LineStart piece;
      if (w == 0) {  // from the start vertex along to - pa in the development
        piece.vertex = R.start_vertex;
        // (the start face may be at another vertex at the start's UV point: zero_uv_edges.h)
        piece.halfedge = 3 * R.start_face + cluster_corner(M, R.start_face, R.start_vertex);
        piece.direction = rotate(to - R.pa, R.r);
        // which way round the start vertex the direction lies from the start face's first edge
        const double ang = R.start_angle + signed_angle(direction_vector(R.start_dir), piece.direction);
        piece.rotate = ang < 0 ? -1 : 1;
      } else {
        const Waypoint& W = way[w - 1];
        piece.vertex = W.vertex;
        piece.halfedge = 3 * W.face + corner_of(M.mesh, W.face, W.vertex);
        piece.direction = W.face_to_dev.inverse().apply_vector(to - at);
      }
      piece.target = w < way.size() ? way[w].vertex : R.target;
      TracedLine part = trace_line(M, piece, way.empty() ? name : name + " (bent route, piece " + std::to_string(w) + ")");
      if (w == 0) {
        all = std::move(part);
      } else {
        all.points.insert(all.points.end(), part.points.begin() + 1, part.points.end());
        all.segments.insert(all.segments.end(), part.segments.begin(), part.segments.end());
      }
      at = to;
    }
    iso_turn[s] = {-signed_angle(R.e, (way.empty() ? R.pb : way.front().dev) - R.pa),
                   -signed_angle(R.e, R.pb - (way.empty() ? R.pa : way.back().dev))};
    return all;
  };
  for (int s = 0; s < S; ++s) {
    const BaseSeparatrix& sp = bc.separatrices[s];
    LayoutSeparatrix& ls = lseps[s];
    ls.kind = sp.kind;
    ls.from = bc.vertex_node[sp.from];
    ls.to = bc.vertex_node[sp.to];
    ls.arcs = bc.separatrix_arcs[s];
    if (sp.kind == SeparatrixKind::boundary) continue;
    const int h1 = sp.halfedges.front();
    auto sf = start_frame.find(h1);
    if (sf == start_frame.end()) fail(sep_name(s) + ": no T-mesh trace leaves its start in its direction");
    const Vec2 e = direction_vector(h1 % 4);
    Vec2 D = e;
    int target = -1;
    if (sp.kind == SeparatrixKind::interior) {
      const SeparatrixDisplacement sd = separatrix_displacement(t, frames, cq, sp, false);
      const double major = sd.exact.u, minor = sd.exact.v;
      D = rotate(sd.exact, h1 % 4);
      ls.displacement = {major, minor};
      if ((!(major > 0) || !within_alpha(std::abs(minor), major, tan_alpha)))
        throw SeparatrixError(sep_name(s) + " deviates " + format_double(sd.degrees()) +
                                  " degrees from the iso-lines, more than alpha = " + format_double(alpha) +
                                  " (parametric displacement " + format_double(major) + " along, " +
                                  format_double(minor) + " across)",
                              {s}, "deviates more than alpha");
      ls.d = sd.degrees();
      target = t.nodes[cq.vertex_singular[sp.to]].vertex;
    } else {
      ls.displacement = {1, 0};
    }
    Route& R = routes[s];
    R.start_vertex = t.nodes[cq.vertex_singular[sp.from]].vertex;
    R.start_face = sf->second.face;
    R.start_dir = sf->second.dir;
    R.r = ((sf->second.dir - h1 % 4) % 4 + 4) % 4;
    R.start_angle = start_angle[h1];
    R.target = target;
    R.e = e;
    R.pa = cq.singular_position[h1];
    R.pb = R.pa + D;
    const Vec2 pa = R.pa, pb = R.pb;
    auto trace_route = [&](const std::vector<Waypoint>& way, const std::string& name) {
      return trace_separatrix(s, way, name);
    };
    try {
      lines[s] = trace_route({}, sep_name(s) + (sp.kind == SeparatrixKind::interior
                                                    ? " [d " + format_double(ls.d) + ", " +
                                                          std::to_string(sp.halfedges.size()) + " edges]"
                                                    : std::string()));
    } catch (const AlgorithmError& err) {
      if (sp.kind != SeparatrixKind::interior) throw;
      // Diagnosis: cones of the patches along it that the straight segment passes on the
      // other side than the layout has them (then no straight segment is in its homotopy class).
      std::string wrong;
      int count = 0;
      Transition T;
      std::vector<int> seen;
      std::vector<WrongCone> wrong_cones;
      for (size_t i = 0; i < sp.halfedges.size(); ++i) {
        const int h = sp.halfedges[i];
        for (int lr = 0; lr < 2; ++lr) {
          const int hh = lr == 0 ? h : cq.twin[h];
          if (hh < 0) continue;
          const auto& cell = cq.cells[hh / 4];
          const TPatch& P = t.patches[cell.patch];
          const Transition Tc = lr == 0 ? T : T.then(cq.transition[h]);
          const double ci[4] = {0, 1, 1, 0}, cj[4] = {0, 0, 1, 1};
          const int k = hh % 4;
          const Vec2 q0{cell.i + ci[k], cell.j + cj[k]}, q1{cell.i + ci[(k + 1) % 4], cell.j + cj[(k + 1) % 4]};
          const double Wq = static_cast<double>(frames.wq[cell.patch]), Hq = static_cast<double>(frames.hq[cell.patch]);
          const Vec2 gc[4] = {{0, 0}, {Wq, 0}, {Wq, Hq}, {0, Hq}};
          for (int c = 0; c < 4; ++c) {
            const int node = half_arc_from(t, P.sides[c][0]);
            if (t.nodes[node].kind != NodeKind::cone || node == cq.vertex_singular[sp.from] ||
                node == cq.vertex_singular[sp.to] || std::find(seen.begin(), seen.end(), node) != seen.end())
              continue;
            int side = orient2d(q0, q1, gc[c]);
            if (lr == 1) side = -side;
            const Vec2 pos = Tc.inverse().apply(patch_corner(P, c));
            const double tt = dot(pos - pa, D) / dot(D, D);
            if (side == 0 || !(tt > 0 && tt < 1) || orient2d(pa, pb, pos) == side) continue;
            seen.push_back(node);
            wrong_cones.push_back({node, pos, tt, side, cell.patch, c, Tc});
            if (count++ < 5)
              wrong += (wrong.empty() ? "" : ", ") + std::to_string(node) + " (" +
                       format_double(std::abs(cross(D, pos - pa)) / norm(D)) + " across)";
          }
        }
        if (i + 1 < sp.halfedges.size()) T = T.then(cq.transition[CoarseQuadMesh::next(h)]);
      }
      // A bent route: through a mesh vertex next to each such cone, on the layout's side of it
      // (inside the cone's corner of the patch that has it), straight in between. Its deviation
      // d is the same (the displacement between its ends).
      std::vector<Waypoint> way;
      if (!wrong_cones.empty() && wrong_cones.size() <= kMaxBentCones &&
          bent_route_waypoints(t, frames, M, pa, pb, wrong_cones, way)) {
        try {
          lines[s] = trace_route(way, sep_name(s));
          routes[s].way = way;
          bent[s] = 1;
          continue;
        } catch (const AlgorithmError&) {
          // no bent route either: the separatrix is refused below
        }
      }
      const std::string why = wrong.empty() ? ": its straight segment is not in its homotopy class"
                                            : "; its straight segment passes cone node(s) " + wrong +
                                                  " on the other side than the layout has them, so no straight segment "
                                                  "is in its homotopy class";
      // One per call: separating its ends changes the quantization enough that others often
      // embed then (rows for all of them at once made tmq-quantize's rounds diverge on the horse).
      throw SeparatrixError(std::string(err.what()) + why + kSeparateHint, {s}, kNoEmbedding);
    }
  }

  // ---- split the surface angle at the cones: where a patch corner at a cone is too wide on the
  // surface, move separatrix ends onto other mesh edges there (corner_split.h; d is unchanged)
  auto corner_uv = [&](int f, int k) { return M.uv(3 * f + k); };
  // the direction of separatrix s leaving its start (at_start) or its end, in the chart of its face there
  auto end_direction = [&](int s, bool at_start) {
    const TracedLine& Lt = lines[s];
    const CurveSegment& g = at_start ? Lt.segments.front() : Lt.segments.back();
    if (at_start)
      return g.along_edge ? corner_uv(g.face, g.to_corner) - corner_uv(g.face, g.from_corner) : g.p1 - g.p0;
    return g.along_edge ? corner_uv(g.face, g.from_corner) - corner_uv(g.face, g.to_corner) : g.p0 - g.p1;
  };
  int split_ends = 0;
  std::vector<int> split_moves(S, 0);  // per separatrix: its ends moved
  struct Unsplit {                     // per separatrix with moved ends: its route before
    TracedLine line;
    std::vector<Waypoint> way;
    std::array<double, 2> turn{};
  };
  std::vector<Unsplit> unsplit(S);
  std::vector<char> strip_moved(S, 0);  // per separatrix: an end moved at a cone on a strip of width 0
  // Separatrix u back on its route from before its ends were moved.
  auto restore_route = [&](int u) {
    lines[u] = unsplit[u].line;
    routes[u].way = unsplit[u].way;
    iso_turn[u] = unsplit[u].turn;
    split_ends -= split_moves[u];
    split_moves[u] = 0;
    strip_moved[u] = 0;
  };
  // The ends at cone v on a strip of width 0 (straight routes, moved nowhere yet), each as a line
  // from the cone: a separatrix that ends there traced back from it; moved ends get the lines
  // retraced along other edges of their runs (strip_corners.h).
  auto split_strip_cone = [&](int v) {
    std::vector<StripConeEnd> ends;
    std::vector<std::pair<int, bool>> which;  // (separatrix, at its start)
    for (int s = 0; s < S; ++s) {
      const SeparatrixKind kind = bc.separatrices[s].kind;
      const TracedLine& Lt = lines[s];
      if (kind == SeparatrixKind::boundary || Lt.segments.empty() || !routes[s].way.empty() || split_moves[s] > 0) continue;
      const Route& R = routes[s];
      const bool at_start = Lt.points.front().vertex == v;
      const bool at_end = kind == SeparatrixKind::interior && Lt.points.back().vertex == v;
      if (at_start == at_end) continue;  // not at v, or a loop at v
      StripConeEnd e;
      if (at_start) {
        e.start.vertex = R.start_vertex;
        e.start.halfedge = 3 * R.start_face + cluster_corner(M, R.start_face, R.start_vertex);
        e.start.direction = rotate(R.pb - R.pa, R.r);
        const double ang = R.start_angle + signed_angle(direction_vector(R.start_dir), e.start.direction);
        e.start.rotate = ang < 0 ? -1 : 1;
        e.start.target = R.target;
        e.line = Lt;
      } else if (!strip_end_back(M, v, Lt, R.start_vertex, &e)) {
        continue;
      }
      ends.push_back(std::move(e));
      which.push_back({s, at_start});
    }
    const std::vector<StripEndMove> moves =
        split_strip_cone_corners(M, v, ends, kSplitCornersFrom, "a separatrix at cone vertex " + std::to_string(v));
    if (moves.empty()) return;
    // kept only when no moved line runs along a mesh edge that another line runs along
    std::vector<std::pair<int, TracedLine>> before;
    for (const StripEndMove& m : moves) {
      const auto [s, at_start] = which[m.end];
      before.push_back({s, lines[s]});
      lines[s] = at_start ? m.line : reversed(M, m.line);
    }
    bool shared = false;
    for (const auto& [s, unused] : before) shared = shared || shares_an_edge(M, lines, s);
    if (shared) {
      for (auto& [s, line] : before) lines[s] = std::move(line);
      return;
    }
    for (auto& [s, line] : before) {
      if (split_moves[s] == 0) unsplit[s] = {std::move(line), routes[s].way, iso_turn[s]};
      strip_moved[s] = 1;
      ++split_moves[s];
      ++split_ends;
    }
  };
  if (opt.split_corners) {
    auto is_cone = [&](int v) { return M.vertex_kind[v] == VertexKind::cone && !M.conn.vertex_on_boundary[v]; };
    std::map<int, char> cones;
    for (int s = 0; s < S; ++s) {
      const SeparatrixKind kind = bc.separatrices[s].kind;
      if (kind == SeparatrixKind::boundary || lines[s].segments.empty()) continue;
      if (is_cone(lines[s].points.front().vertex)) cones[lines[s].points.front().vertex] = 1;
      if (kind == SeparatrixKind::interior && is_cone(lines[s].points.back().vertex)) cones[lines[s].points.back().vertex] = 1;
    }
    for (const auto& [v, unused] : cones) {
      // a cone on a strip of width 0 shares its iso-directions with the vertices at its UV point,
      // whose separatrices leave it along UV edges of length 0: no waypoints, but the ends may take
      // other edges along their directions there (strip_corners.h)
      if (has_zero_uv_edge(M, v)) {
        split_strip_cone(v);
        continue;
      }
      std::vector<SeparatrixEnd> ends;
      for (int s = 0; s < S; ++s) {
        const SeparatrixKind kind = bc.separatrices[s].kind;
        if (kind == SeparatrixKind::boundary || lines[s].segments.empty()) continue;
        const Route& R = routes[s];
        if (lines[s].points.front().vertex == v) {
          const Vec2 next = R.way.empty() ? R.pb : R.way.front().dev;
          ends.push_back({s, true, lines[s].segments.front().face, end_direction(s, true), next - R.pa, R.pa, next,
                          kind == SeparatrixKind::interior});
        }
        if (kind == SeparatrixKind::interior && lines[s].points.back().vertex == v) {
          const Vec2 next = R.way.empty() ? R.pa : R.way.back().dev;
          ends.push_back({s, false, lines[s].segments.back().face, end_direction(s, false), next - R.pb, R.pb, next, true});
        }
      }
      const std::vector<EndMove> moves = split_cone_corners(M, v, ends, kSplitCornersFrom);
      if (moves.empty()) continue;
      // every moved separatrix traced again; when one fails, none of this cone's moves is kept
      std::map<int, std::vector<Waypoint>> way;
      for (const EndMove& m : moves) {
        const SeparatrixEnd& E = ends[m.end];
        auto it = way.find(E.separatrix);
        if (it == way.end()) it = way.emplace(E.separatrix, routes[E.separatrix].way).first;
        if (E.at_start) it->second.insert(it->second.begin(), m.waypoint);
        else it->second.push_back(m.waypoint);
      }
      std::map<int, TracedLine> traced;
      const auto turns = iso_turn;
      try {
        for (const auto& [s, w] : way) traced[s] = trace_separatrix(s, w, sep_name(s) + " (its ends split the corners at a cone)");
      } catch (const AlgorithmError&) {
        iso_turn = turns;
        continue;
      }
      for (auto& [s, line] : traced) {
        if (split_moves[s] == 0) unsplit[s] = {lines[s], routes[s].way, turns[s]};
        lines[s] = std::move(line);
        routes[s].way = way[s];
      }
      for (const EndMove& m : moves) ++split_moves[ends[m.end].separatrix];
      split_ends += static_cast<int>(moves.size());
    }
  }

  // ---- convex patch corners at the cones and boundary corners: a wedge between two consecutive
  // separatrices wider than 180 degrees on the surface fits no convex quad. When it would be narrower
  // with the two along their iso-lines, the one whose deviation opens it more is to blame (the
  // quantization can separate its ends); a reflex corner between iso-lines is the
  // parametrization's own (the quad check reports it).
  auto check_corners = [&] {
    std::map<int, std::vector<CurveEnd>> ends;  // by singular mesh vertex
    std::map<int, double> turn_of;               // curve end (2 s: start, 2 s + 1: end of separatrix s) -> turn to its iso-line
    for (int s = 0; s < S; ++s) {
      const TracedLine& Lt = lines[s];
      const SeparatrixKind kind = bc.separatrices[s].kind;
      if (kind == SeparatrixKind::boundary || Lt.segments.empty()) continue;
      const double turn = iso_turn[s][0], turn_end = iso_turn[s][1];
      turn_of[2 * s] = turn;
      ends[Lt.points.front().vertex].push_back({2 * s, Lt.segments.front().face, end_direction(s, true), turn});
      if (kind != SeparatrixKind::interior) continue;
      turn_of[2 * s + 1] = turn_end;
      ends[Lt.points.back().vertex].push_back({2 * s + 1, Lt.segments.back().face, end_direction(s, false), turn_end});
    }
    std::vector<int> blamed;
    std::string first;
    int reflex = 0;
    for (const auto& [v, e] : ends) {
      for (const VertexWedge& w : vertex_wedges(M, v, e)) {
        if (w.surface < 180 || !(w.turned_surface < 180)) continue;
        // how much each end's deviation opens the wedge
        const double open_from = w.from >= 0 ? turn_of[w.from] : 0, open_to = w.to >= 0 ? -turn_of[w.to] : 0;
        const int pick_end = open_from >= open_to ? w.from : w.to;
        if (pick_end < 0 || std::max(open_from, open_to) <= 0) continue;
        const int pick = pick_end / 2;
        ++reflex;
        if (std::find(blamed.begin(), blamed.end(), pick) == blamed.end()) blamed.push_back(pick);
        if (first.empty()) {
          auto side = [&](int id) { return id < 0 ? std::string("the boundary") : "separatrix " + std::to_string(id / 2); };
          const int n = pick_end % 2 == 0 ? lseps[pick].from : lseps[pick].to;
          first = "the patch corner at " + node_name(n) + " (mesh vertex " + std::to_string(v) + ") between " +
                  side(w.from) + " and " + side(w.to) + " spans " + format_tenths(w.surface) + " degrees on the surface (" +
                  format_tenths(w.chart) + " in the parametrization; " + format_tenths(w.turned_surface) +
                  " with both along their iso-lines): no convex quad fits there; " + sep_name(pick) + " deviates " +
                  format_double(lseps[pick].d) + " degrees";
        }
      }
    }
    if (!blamed.empty())
      throw SeparatrixError(first + (reflex > 1 ? " (and " + std::to_string(reflex - 1) + " more such corners)" : std::string()) +
                                kSeparateHint,
                            blamed, "it makes a patch corner reflex on the mesh");
  };

  // (the straight embedding: corners before crossings, as tmq-quantize solve --mesh separates them;
  // with the corner split: after the crossings, which can give a split route back)
  if (!opt.split_corners) check_corners();

  // ---- meetings of the traced separatrices, compared with the combinatorial crossings. A
  // separatrix whose ends were moved at a cone (corner split) that crosses otherwise than the
  // layout gets its route before the split back, and the meetings are found again.
  std::vector<Meeting> meetings;
  std::vector<std::vector<std::pair<Pos, std::pair<int, int>>>> along(S);  // (pos, (meeting, side))
  // per separatrix: the expected crossings along it, (node, other separatrix)
  std::vector<std::vector<std::pair<int, int>>> expect(S);
  for (int s = 0; s < S; ++s) {
    const BaseSeparatrix& sp = bc.separatrices[s];
    if (sp.kind == SeparatrixKind::boundary) continue;
    for (size_t i = 0; i + 1 < sp.halfedges.size(); ++i) {
      const int n = bc.vertex_node[cq.to(sp.halfedges[i])];
      if (n >= 0) expect[s].push_back({n, bc.halfedge_separatrix[CoarseQuadMesh::next(sp.halfedges[i])]});
    }
  }
  auto other = [&](const std::pair<Pos, std::pair<int, int>>& x) {
    return meetings[x.second.first].s[1 - x.second.second];
  };
  for (bool again = true; again;) {
    again = false;
    try {
      meetings = find_meetings(M, lines, sep_name);
    } catch (const AlgorithmError&) {
      // two lines overlap: with ends moved at cones on strips of width 0 (checked against the
      // lines of then, not against the routes some got back since), all of those routes back
      if (std::find(strip_moved.begin(), strip_moved.end(), 1) == strip_moved.end()) throw;
      for (int u = 0; u < S; ++u)
        if (strip_moved[u]) restore_route(u);
      again = true;
      continue;
    }
    along.assign(S, {});
    for (int m = 0; m < static_cast<int>(meetings.size()); ++m)
      for (int k = 0; k < 2; ++k) along[meetings[m].s[k]].push_back({meetings[m].pos[k], {m, k}});
    for (int s = 0; s < S; ++s) {
      auto& v = along[s];
      std::sort(v.begin(), v.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      for (size_t i = 1; i < v.size(); ++i)
        if (!(v[i - 1].first < v[i].first)) fail(sep_name(s) + ": three separatrices meet in one point");
    }
    for (int s = 0; s < S && !again; ++s) {
      if (bc.separatrices[s].kind == SeparatrixKind::boundary) continue;
      const auto& got = along[s];
      const auto& exp = expect[s];
      bool ok = exp.size() == got.size();
      for (size_t i = 0; ok && i < got.size(); ++i) ok = other(got[i]) == exp[i].second;
      if (ok) continue;
      // a corner split of this separatrix, else of one it meets more or less often than the layout has it
      std::vector<int> undo;
      if (split_moves[s] > 0) undo.push_back(s);
      for (size_t i = 0; undo.empty() && i < got.size(); ++i) {
        const int o = other(got[i]);
        const long n_got = std::count_if(got.begin(), got.end(), [&](const auto& x) { return other(x) == o; });
        const long n_exp = std::count_if(exp.begin(), exp.end(), [&](const auto& x) { return x.second == o; });
        if (split_moves[o] > 0 && n_got != n_exp) undo.push_back(o);
      }
      for (size_t i = 0; undo.empty() && i < got.size(); ++i)
        if (split_moves[other(got[i])] > 0) undo.push_back(other(got[i]));
      for (size_t i = 0; undo.empty() && i < exp.size(); ++i)
        if (split_moves[exp[i].second] > 0) undo.push_back(exp[i].second);
      if (!undo.empty()) {
        for (int u : undo) restore_route(u);
        again = true;
        continue;
      }
      auto list = [&](auto get, size_t count) {
        std::string r;
        size_t from = 0;
        while (from < got.size() && from < exp.size() && other(got[from]) == exp[from].second) ++from;
        from = from > 3 ? from - 3 : 0;
        if (from > 0) r = "... ";
        for (size_t i = from; i < count && i < from + 10; ++i) r += (i > from ? " " : "") + std::to_string(get(i));
        return r + (count > from + 10 ? " ..." : "");
      };
      const std::string what =
          sep_name(s) + " is not embedded like the layout: on the surface it meets the separatrices [" +
          list([&](size_t i) { return other(got[i]); }, got.size()) + "] in this order, the layout has it crossing [" +
          list([&](size_t i) { return exp[i].second; }, exp.size()) + "]";
      // a bent route (this one or one it meets) that crosses otherwise than the layout: no
      // embedding of that separatrix was found, as for one without a straight segment
      int culprit = bent[s] ? s : -1;
      for (size_t i = 0; culprit < 0 && i < got.size(); ++i)
        if (bent[other(got[i])]) culprit = other(got[i]);
      for (size_t i = 0; culprit < 0 && i < exp.size(); ++i)
        if (bent[exp[i].second]) culprit = exp[i].second;
      if (culprit >= 0)
        throw SeparatrixError(what + "; " + sep_name(culprit) +
                                  " has no straight segment in its homotopy class and its bent route does not cross "
                                  "like the layout" + kSeparateHint,
                              {culprit}, kNoEmbedding);
      fail(what);
    }
  }
  if (opt.split_corners) check_corners();

  // name the nodes
  for (int s = 0; s < S; ++s) {
    if (bc.separatrices[s].kind == SeparatrixKind::boundary) continue;
    const auto& got = along[s];
    for (size_t i = 0; i < got.size(); ++i) {
      Meeting& m = meetings[got[i].second.first];
      if (m.node >= 0 && m.node != expect[s][i].first)
        fail(sep_name(s) + ": its crossing with separatrix " + std::to_string(expect[s][i].second) +
             " lands on a different layout node than seen from the other one");
      m.node = expect[s][i].first;
    }
  }

  // ---- layout nodes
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
  if (stats) {
    stats->cells = cq.num_cells();
    stats->coarse_vertices = cq.num_vertices;
    stats->separatrices = S;
    stats->nodes = NN;
    stats->arcs = static_cast<int>(bc.arcs.size());
    stats->patches = static_cast<int>(bc.patches.size());
    int crossings = 0;
    for (int n = 0; n < NN; ++n) crossings += bc.node_kind[n] == LayoutNodeKind::crossing;
    stats->crossings = crossings;
    stats->bent = static_cast<int>(std::count(bent.begin(), bent.end(), 1));
    stats->split_ends = split_ends;
    stats->d_max = res.layout.d_max();
    stats->d_mean = res.layout.d_mean();
    stats->embedding_ms = ms_since(t1);
  }
  return res;
}

}  // namespace tmq::embed
