#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "formats/errors.h"
#include "formats/predicates.h"
#include "formats/text_io.h"
#include "tools/embed/boundary_end.h"
#include "tools/embed/chord_route.h"
#include "tools/embed/embed_stages.h"
#include "tools/embed/separatrix_displacement.h"
#include "tools/embed/zero_uv_edges.h"

namespace tmq::embed {
namespace {

// Bent routes round at most this many cones (more: the separatrix is refused).
constexpr size_t kMaxBentCones = 8;

}  // namespace

void Embedding::fail(const std::string& m) { throw AlgorithmError(m); }

Embedding::Embedding(const TMesh& t_, const QuantizedLayout& layout, const SeamlessMesh& M_, const EmbedOptions& opt_)
    : t(t_), M(M_), opt(opt_), frames(layout.frames), cq(layout.cq), bc(layout.bc) {
  alpha = opt.alpha > 0 ? opt.alpha : t.alpha;
  tan_alpha = tan_degrees(alpha);
  S = static_cast<int>(bc.separatrices.size());
  lines.resize(S);
  lseps.resize(S);
  bent.assign(S, 0);
  iso_turn.assign(S, {0, 0});
  routes.resize(S);
  split_moves.assign(S, 0);
  unsplit.resize(S);
  strip_moved.assign(S, 0);
}

std::string Embedding::node_name(int ln) const {
  return std::string(to_string(bc.node_kind[ln])) + " node " + std::to_string(ln);
}

std::string Embedding::sep_name(int s) const {
  const auto& sp = bc.separatrices[s];
  return "separatrix " + std::to_string(s) + " (" + to_string(sp.kind) + ", from " +
         node_name(bc.vertex_node[sp.from]) + " to " + node_name(bc.vertex_node[sp.to]) + ")";
}

TracedLine Embedding::trace_separatrix(int s, const std::vector<Waypoint>& way, const std::string& name) {
  const SeparatrixRoute& R = routes[s];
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
}

// The cones of the patches along separatrix s that the straight segment from pa to pb (in its
// development) passes on the other side than the layout has them; `wrong` lists the first five.
std::vector<WrongCone> Embedding::wrong_cones_of(int s, Vec2 pa, Vec2 pb, std::string* wrong) const {
  const BaseSeparatrix& sp = bc.separatrices[s];
  const Vec2 D = pb - pa;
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
        if (wrong && count++ < 5)
          *wrong += (wrong->empty() ? "" : ", ") + std::to_string(node) + " (" +
                    format_double(std::abs(cross(D, pos - pa)) / norm(D)) + " across)";
      }
    }
    if (i + 1 < sp.halfedges.size()) T = T.then(cq.transition[CoarseQuadMesh::next(h)]);
  }
  return wrong_cones;
}

void Embedding::embed_separatrices() {
  const std::map<int, StartFrame>& start_frame = starts.frame;
  const std::map<int, double>& start_angle = starts.angle;
  std::vector<BoundaryEnd> ends;  // of the to_boundary separatrices (boundary_end.h), when one is met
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
      if (!opt.chords) {
        // its iso-line, unless that misses the boundary arc the layout ends it on (boundary_end.h)
        if (ends.empty()) ends = boundary_ends(t, frames, cq, bc);
        const BoundaryEnd& be = ends[s];
        if (be.moved) {
          D = be.end - cq.singular_position[h1];
          const Vec2 x = rotate(D, -(h1 % 4));
          ls.displacement = x;
          ls.d = std::atan2(std::abs(x.v), x.u) * 180 / M_PI;
          if (!(x.u > 0) || !within_alpha(std::abs(x.v), x.u, tan_alpha))
            fail(sep_name(s) + ": its iso-line reaches the boundary off the boundary arc the layout ends it on "
                 "(at offset " + format_double(be.iso_offset) + " of its patch side, the arc spans " +
                 format_double(be.arc_from) + " to " + format_double(be.arc_to) + "), and the nearest end on the arc "
                 "deviates " + format_double(ls.d) + " degrees, more than alpha = " + format_double(alpha));
          ++moved_boundary_ends;
        }
      }
    }
    SeparatrixRoute& R = routes[s];
    R.start_vertex = t.nodes[cq.vertex_singular[sp.from]].vertex;
    R.start_face = sf->second.face;
    R.start_dir = sf->second.dir;
    R.r = ((sf->second.dir - h1 % 4) % 4 + 4) % 4;
    R.start_angle = start_angle.at(h1);
    R.target = target;
    R.e = e;
    R.pa = cq.singular_position[h1];
    R.pb = R.pa + D;
    auto trace_route = [&](const std::vector<Waypoint>& way, const std::string& name) {
      return trace_separatrix(s, way, name);
    };
    if (opt.chords) {  // the chord route (chord_route.h): through its grid points on the T-mesh arcs
      const std::vector<Waypoint>& way = opt.chords->ways[s];
      if (sp.kind == SeparatrixKind::to_boundary && !way.empty()) R.pb = way.back().dev + opt.chords->end_direction[s];
      lines[s] = trace_route(way, sep_name(s) + " (chord route)");
      R.way = way;
      continue;
    }
    const Vec2 pa = R.pa, pb = R.pb;
    // A bent route: through a mesh vertex next to each given cone, on the layout's side of it
    // (inside the cone's corner of the patch that has it), straight in between. Its deviation
    // d is the same (the displacement between its ends). False when there is none.
    const auto bend_round = [&](const std::vector<WrongCone>& wrong_cones) {
      std::vector<Waypoint> way;
      if (wrong_cones.empty() || wrong_cones.size() > kMaxBentCones ||
          !bent_route_waypoints(t, frames, M, pa, pb, wrong_cones, way))
        return false;
      try {
        lines[s] = trace_route(way, sep_name(s));
      } catch (const AlgorithmError&) {
        return false;
      }
      routes[s].way = way;
      bent[s] = 1;
      return true;
    };
    // its end moved off the iso-line: bent round the cones the segment to it passes on the
    // wrong side (else its straight segment below)
    if (sp.kind == SeparatrixKind::to_boundary && ends[s].moved && bend_round(wrong_cones_of(s, pa, pb, nullptr)))
      continue;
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
      const std::vector<WrongCone> wrong_cones = wrong_cones_of(s, pa, pb, &wrong);
      if (bend_round(wrong_cones)) continue;  // else no bent route either: refused below
      const std::string why = wrong.empty() ? ": its straight segment is not in its homotopy class"
                                            : "; its straight segment passes cone node(s) " + wrong +
                                                  " on the other side than the layout has them, so no straight segment "
                                                  "is in its homotopy class";
      // One per call: separating its ends changes the quantization enough that others often
      // embed then (rows for all of them at once made tmq-quantize's rounds diverge on the horse).
      throw SeparatrixError(std::string(err.what()) + why + kSeparateHint, {s}, kNoEmbedding);
    }
  }
}

}  // namespace tmq::embed
