#include "tools/trace/motorcycle_graph.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <sstream>

#include "formats/errors.h"
#include "formats/predicates.h"
#include "formats/text_io.h"
#include "formats/timing.h"
#include "tools/trace/symbolic.h"

namespace tmq::trace {

namespace {

// ---- directions -----------------------------------------------------------
// dir 0 +u, 1 +v, 2 -u, 3 -v. A trace moving along u keeps v constant.
inline int const_axis(int dir) { return dir % 2 == 0 ? 1 : 0; }
inline int along_axis(int dir) { return dir % 2 == 0 ? 0 : 1; }
inline int along_sign(int dir) { return dir < 2 ? 1 : -1; }
// Sign of the infinitesimal shift of the constant coordinate (shift to the left).
inline int perturb_sign(int dir) {
  static const int s[4] = {+1, -1, -1, +1};
  return s[dir];
}
inline int cross_dirs(int a, int b) {  // sign of cross(direction a, direction b)
  int d = ((b - a) % 4 + 4) % 4;
  return d == 1 ? 1 : d == 3 ? -1 : 0;
}
inline int dir_of_vector(Vec2 e) {
  if (e.v == 0 && e.u != 0) return e.u > 0 ? 0 : 2;
  if (e.u == 0 && e.v != 0) return e.v > 0 ? 1 : 3;
  return -1;
}

// ---- tracing state ----------------------------------------------------------
struct Segment {
  int trace;
  int face;
  Vec2 origin;  // the trace's origin, transported into this face's chart
  int dir;      // direction in this face's chart
  int exit_he;  // halfedge (of `face`) through which the trace leaves
  int index;    // position along the trace (0 = first face)
};

struct Motorcycle {
  int vertex = -1;      // start vertex
  int start_face = -1;  // face and corner it starts in
  int start_corner = -1;
  int slot = 0;         // position among the directions at its origin
  // tracing frontier
  int face = -1, entry_he = -1, dir = 0;
  Vec2 origin;
  double traced = 0;    // (approximate) distance traced so far
  bool done_tracing = false;
  std::vector<int> segs;  // global segment ids in order
  // the sweep
  bool stopped = false;
  Sym stop;
  StopReason reason = StopReason::criterion;
  bool left = false, right = false;
};

struct Crossing {
  int a, b;          // traces; a is the later one (larger distance)
  int seg_a, seg_b;  // global segment ids
  Sym la, lb;        // distances along a and b
  Vec2 x;            // exact point (without infinitesimals) in the face chart
  int face;
  bool live = false, t_end = false;  // t_end: a ends here on b
};

struct BoundarySide {
  int from_vertex = -1, to_vertex = -1;  // corners; -1 for a closed loop without corners
  bool closed = false;
  std::vector<int> hes;      // boundary halfedges in order
  std::vector<Vec2> origin;  // the side's origin in each halfedge's face chart
  std::vector<int> dir;      // the side's direction in each halfedge's face chart
  double length = 0;
};

struct Hit {
  int m, seg, he;  // motorcycle, its segment, boundary halfedge crossed
  int side, side_index;  // boundary side and position of he in it
  Sym lm, lb;
  Vec2 x;
  int face;
  bool live = false;
};

// A feature curve between two feature nodes, along mesh edges (exact iso-lines).
struct FeatureTrace {
  int from_vertex = -1, to_vertex = -1;
  int out_slot = -1, in_slot = -1;  // slot positions at its two end nodes
  std::vector<int> hes;              // halfedges along it, in order
  double length = 0;
};

struct FeatureCross {
  int m, seg, he, feature;
  int index;  // position of the crossed edge along the feature
  Sym lm, lf;
  Vec2 x;
  int face;
  bool live = false, t_end = false;
};

// One iso-direction at a node vertex, in counter-clockwise order.
struct NodeDir {
  int slot;
  int start_he, start_dir;  // the perturbed trace's first face (corner) and direction there
  int feature_he = -1;      // the halfedge v -> w if the direction runs along a feature edge
};

struct Event {
  Sym key;
  int trace;
  int kind;  // 0 crossing, 1 boundary hit, 2 feature crossing
  int id;
};
struct EventLater {
  bool operator()(const Event& x, const Event& y) const {
    int c = compare(x.key, y.key);
    if (c != 0) return c > 0;
    if (x.trace != y.trace) return x.trace > y.trace;
    if (x.kind != y.kind) return x.kind > y.kind;
    return x.id > y.id;
  }
};

class Tracer {
 public:
  Tracer(const SeamlessMesh& m, const TraceOptions& o) : M_(m), opt_(o) {}

  TMesh run(TraceStats* stats);

 private:
  const SeamlessMesh& M_;
  TraceOptions opt_;
  double tan_alpha_ = 0;
  double cap_ = 0;
  std::vector<Motorcycle> mc_;
  std::vector<Segment> segs_;
  std::vector<std::vector<int>> face_segs_;
  std::vector<Crossing> crossings_;
  std::vector<BoundarySide> sides_;
  std::vector<int> he_side_, he_side_index_;  // per halfedge
  std::vector<Hit> hits_;
  std::vector<FeatureTrace> features_;
  std::vector<FeatureCross> fcross_;
  std::vector<int> fe_trace_, fe_index_, fe_dir_;  // per halfedge of a feature edge
  std::vector<Vec2> fe_origin_;
  std::vector<char> feature_node_;                // per vertex
  std::vector<int> node_kind_arcs_;               // per vertex: number of arcs at a regular feature node
  std::priority_queue<Event, std::vector<Event>, EventLater> events_;
  std::vector<int> vertex_node_;
  std::vector<std::string> warnings_;
  long candidates_ = 0;

  Vec2 uv(int corner) const { return M_.mesh.uvs[corner]; }

  void collect_boundary_sides();
  void start_motorcycles();
  std::vector<NodeDir> directions_at(int v, bool corner) const;
  void walk_feature(int v, const NodeDir& d, std::vector<std::vector<NodeDir>>& node_dirs);
  void apply_rule(int t, const Sym& l_self, double l_other, double l_other_len, int d_self, int d_other,
                  bool& t_end);
  void advance(int t);
  void detect_crossings(int s);
  int orient_sym(Vec2 p, Vec2 q, Vec2 x, int id_a, int ax_a, int s_a, int id_b, int ax_b, int s_b, int he) const;
  bool inside(int face, Vec2 x, int id_a, int ax_a, int s_a, int id_b, int ax_b, int s_b) const;
  void sweep();
  void process(const Event& e);
  bool alive_at(int t, const Sym& l) const {
    const Motorcycle& m = mc_[t];
    return !m.stopped || compare(m.stop, l) > 0;
  }
  TMesh build(TraceStats* stats);
};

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
std::vector<NodeDir> Tracer::directions_at(int v, bool corner) const {
  const auto& C = M_.conn;
  std::vector<NodeDir> out;
  int slot = corner ? 1 : 0;
  int h = C.vertex_halfedge[v];
  const int h0 = h;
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
        const int nx = C.twin[prev_halfedge(hh)];
        if (nx < 0 || guard > 64)
          throw AlgorithmError("internal: no first face for the trace from vertex " + std::to_string(v));
        dd = (dd + M_.transition[prev_halfedge(hh)].r) % 4;
        hh = nx;
      }
      nd.start_he = hh;
      nd.start_dir = dd;
      out.push_back(nd);
    }
    if (corner && C.twin[prev_halfedge(h)] < 0) break;
    h = C.twin[prev_halfedge(h)];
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
      ++fdeg[M_.mesh.faces[face_of(h)][h % 3]];
      ++fdeg[M_.mesh.faces[face_of(h)][(h + 1) % 3]];
    }
  std::vector<std::vector<NodeDir>> node_dirs(V);
  for (int v = 0; v < V; ++v) {
    const VertexKind k = M_.vertex_kind[v];
    const bool cone = k == VertexKind::cone, corner = k == VertexKind::boundary_corner;
    if (!cone && !corner && fdeg[v] == 0) continue;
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
        if (b - a == 2) continue;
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
    if (M_.edge_is_feature[e] && fe_trace_[C.edge_halfedge[e]] < 0) {
      int h = C.edge_halfedge[e];
      throw ParametrizationError("a closed feature curve (through vertex " +
                                     std::to_string(M_.mesh.faces[face_of(h)][h % 3]) +
                                     ") has no cone, corner or junction on it: not supported yet",
                                 M_.mesh.source);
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
    int g = next_halfedge(h);
    Vec2 Og = O;
    for (int k = 0;; ++k) {
      if (M_.edge_is_feature[C.edge_of[g]] && C.edge_of[g] != edge) break;
      const int t2 = C.twin[g];
      if (t2 < 0 || k > 64) throw AlgorithmError("internal: feature curve lost at vertex " + std::to_string(w));
      Og = M_.transition[g].apply(Og);
      g = next_halfedge(t2);
    }
    h = g;
    O = Og;
  }
  throw AlgorithmError("internal: feature curve from vertex " + std::to_string(v) + " does not end");
}

// ---- exact geometry -------------------------------------------------------------
int Tracer::orient_sym(Vec2 p, Vec2 q, Vec2 x, int id_a, int ax_a, int s_a, int id_b, int ax_b, int s_b,
                       int he) const {
  const double du = q.u - p.u, dv = q.v - p.v;
  int e = orient2d(p, q, x);
  if (e != 0) return e;
  auto coef = [&](int axis) { return axis == 0 ? -dv : du; };
  double ca = s_a * coef(ax_a), cb = s_b * coef(ax_b);
  if (id_a == id_b) {
    ca += cb;
    cb = 0;
  }
  if (id_a <= id_b) {
    if (ca != 0) return sgn(ca);
    if (cb != 0) return sgn(cb);
  } else {
    if (cb != 0) return sgn(cb);
    if (ca != 0) return sgn(ca);
  }
  // Fully degenerate (a self-crossing exactly on a diagonal edge): give the
  // point to the face of the smaller of the edge's two halfedges.
  int tw = M_.conn.twin[he];
  return (tw < 0 || he < tw) ? 1 : -1;
}

bool Tracer::inside(int f, Vec2 x, int id_a, int ax_a, int s_a, int id_b, int ax_b, int s_b) const {
  for (int k = 0; k < 3; ++k) {
    int h = 3 * f + k;
    if (orient_sym(uv(h), uv(next_halfedge(h)), x, id_a, ax_a, s_a, id_b, ax_b, s_b, h) <= 0) return false;
  }
  return true;
}

// One face of trace t: record the segment, find its crossings, move on.
void Tracer::advance(int t) {
  Motorcycle& m = mc_[t];
  const int f = m.face;
  const int ca = const_axis(m.dir);
  const double c = m.origin[ca];
  const int ps = perturb_sign(m.dir);
  auto side = [&](Vec2 p) {
    double x = p[ca];
    if (x != c) return x > c ? 1 : -1;
    return -ps;
  };
  int exit = -1;
  if (m.entry_he < 0) {
    // First face: the ray starts at v + eps*L inside the corner wedge [a, b)
    // at v. Seen from v it turns clockwise from L towards d, so it leaves
    // through the clockwise edge a = (v -> w) if d is clockwise of a (then a
    // lies between d and L), and otherwise through the opposite edge.
    const Vec2 dv = direction_vector(m.dir);
    const int hv = m.start_corner, ho = next_halfedge(hv);
    const Vec2 a = uv(next_halfedge(hv)) - uv(hv);
    if (cross(a, dv) < 0) exit = hv;
    else if (cross(uv(next_halfedge(ho)) - uv(ho), dv) < 0) exit = ho;
    if (exit < 0)
      throw AlgorithmError("internal: trace " + std::to_string(t) + " does not leave its first face");
  } else {
    for (int k = 0; k < 3; ++k) {
      int h = 3 * f + k;
      if (h == m.entry_he) continue;
      if (side(uv(h)) != side(uv(next_halfedge(h)))) {
        exit = h;
        break;
      }
    }
    if (exit < 0) {
      throw AlgorithmError("internal: trace " + std::to_string(t) + " finds no exit from face " + std::to_string(f));
    }
  }
  // approximate exit distance, for scheduling only
  {
    Vec2 p = uv(exit), q = uv(next_halfedge(exit));
    double lam = (c - p[ca]) / (q[ca] - p[ca]);
    int al = along_axis(m.dir);
    double along = p[al] + lam * (q[al] - p[al]);
    m.traced = std::max(m.traced, along_sign(m.dir) * (along - m.origin[al]));
  }
  // Where the trace meets its exit edge when that edge lies on the iso-line of a
  // feature or boundary trace (direction d, origin O in this face's chart): the
  // exact point, the distance along this trace and the one along the other.
  struct EdgeMeet {
    Vec2 x;
    Sym l_self, l_other;
  };
  auto meet_exit_edge = [&](int d, Vec2 O) {
    EdgeMeet r;
    r.x[ca] = c;
    r.x[const_axis(d)] = uv(exit)[const_axis(d)];
    r.l_self = Sym{along_sign(m.dir) * (r.x[along_axis(m.dir)] - m.origin[along_axis(m.dir)])};
    r.l_other = Sym{along_sign(d) * (r.x[along_axis(d)] - O[along_axis(d)]), t, along_sign(d) * ps};
    return r;
  };
  Segment s{t, f, m.origin, m.dir, exit, static_cast<int>(m.segs.size())};
  const int sid = static_cast<int>(segs_.size());
  segs_.push_back(s);
  m.segs.push_back(sid);
  detect_crossings(sid);
  face_segs_[f].push_back(sid);
  if (fe_trace_[exit] >= 0) {
    // crossing a feature curve (an exact iso-line along mesh edges)
    FeatureCross fc;
    fc.m = t;
    fc.seg = sid;
    fc.he = exit;
    fc.feature = fe_trace_[exit];
    fc.index = fe_index_[exit];
    fc.face = f;
    const EdgeMeet em = meet_exit_edge(fe_dir_[exit], fe_origin_[exit]);
    fc.x = em.x;
    fc.lm = em.l_self;
    fc.lf = em.l_other;
    const int fid = static_cast<int>(fcross_.size());
    fcross_.push_back(fc);
    events_.push(Event{fc.lm, t, 2, fid});
  }
  const int tw = M_.conn.twin[exit];
  if (tw < 0) {
    // boundary hit
    Hit hit;
    hit.m = t;
    hit.seg = sid;
    hit.he = exit;
    hit.side = he_side_[exit];
    hit.side_index = he_side_index_[exit];
    hit.face = f;
    const BoundarySide& bs = sides_[hit.side];
    // the boundary edge is an iso-line perpendicular to the trace
    const EdgeMeet em = meet_exit_edge(bs.dir[hit.side_index], bs.origin[hit.side_index]);
    hit.x = em.x;
    hit.lm = em.l_self;
    hit.lb = em.l_other;
    const int hid = static_cast<int>(hits_.size());
    hits_.push_back(hit);
    events_.push(Event{hit.lm, t, 1, hid});
    m.done_tracing = true;
    return;
  }
  const Transition& T = M_.transition[exit];
  m.origin = T.apply(m.origin);
  m.dir = (m.dir + T.r) % 4;
  m.face = face_of(tw);
  m.entry_he = tw;
}

void Tracer::detect_crossings(int sid) {
  const Segment& s = segs_[sid];
  const int ca = const_axis(s.dir);
  for (int oid : face_segs_[s.face]) {
    const Segment& o = segs_[oid];
    if (o.dir % 2 == s.dir % 2) continue;  // parallel: never meet (perturbation)
    ++candidates_;
    const int cb = const_axis(o.dir);
    Vec2 x;
    x[ca] = s.origin[ca];
    x[cb] = o.origin[cb];
    const int sa = perturb_sign(s.dir), sb = perturb_sign(o.dir);
    if (!inside(s.face, x, s.trace, ca, sa, o.trace, cb, sb)) continue;
    const int al_s = along_axis(s.dir), al_o = along_axis(o.dir);
    Sym ls{along_sign(s.dir) * (x[al_s] - s.origin[al_s]), o.trace, along_sign(s.dir) * sb};
    Sym lo{along_sign(o.dir) * (x[al_o] - o.origin[al_o]), s.trace, along_sign(o.dir) * sa};
    if (!(compare(ls, Sym{}) > 0 && compare(lo, Sym{}) > 0)) continue;
    Crossing cr;
    const bool s_later = compare(ls, lo) > 0;
    cr.a = s_later ? s.trace : o.trace;
    cr.b = s_later ? o.trace : s.trace;
    cr.seg_a = s_later ? sid : oid;
    cr.seg_b = s_later ? oid : sid;
    cr.la = s_later ? ls : lo;
    cr.lb = s_later ? lo : ls;
    cr.x = x;
    cr.face = s.face;
    const int cid = static_cast<int>(crossings_.size());
    crossings_.push_back(cr);
    events_.push(Event{cr.la, cr.a, 0, cid});
  }
}

// ---- the sweep ------------------------------------------------------------------
// The stopping rule at a live crossing of trace t (the later one, at l_self)
// with a trace that was there first (at l_other; l_other_len: that trace's
// length if it has a fixed extent, else -1).
void Tracer::apply_rule(int t, const Sym& l_self, double l_other, double l_other_len, int d_self, int d_other,
                        bool& t_end) {
  Motorcycle& m = mc_[t];
  auto stop = [&](StopReason r) {
    m.stopped = true;
    m.stop = l_self;
    m.reason = r;
    t_end = true;
  };
  if (l_other == 0 || l_other == l_other_len) {
    // the exact iso-line of t passes through the other trace's origin (or end)
    // node: t ran into that node and ends there
    stop(StopReason::singularity);
    return;
  }
  if (within_alpha(l_other, l_self.value, tan_alpha_)) {
    // the other trace's origin lies left of t's direction iff cross(d_self, d_other) < 0
    if (cross_dirs(d_self, d_other) < 0) m.left = true;
    else m.right = true;
  }
  if (m.left && m.right) {
    stop(StopReason::criterion);
  } else if (l_self.value > cap_) {
    stop(StopReason::cap);
    warnings_.push_back("trace " + std::to_string(t) + " (from vertex " + std::to_string(m.vertex) +
                        ") reached the safety cap of " + format_double(cap_) +
                        " parametric units and was ended at its next crossing");
  }
}

void Tracer::process(const Event& e) {
  if (e.kind == 1) {
    Hit& h = hits_[e.id];
    if (!alive_at(h.m, h.lm)) return;
    Motorcycle& m = mc_[h.m];
    m.stopped = true;
    m.stop = h.lm;
    m.reason = StopReason::boundary;
    h.live = true;
    return;
  }
  if (e.kind == 2) {
    FeatureCross& fc = fcross_[e.id];
    if (!alive_at(fc.m, fc.lm)) return;
    fc.live = true;
    apply_rule(fc.m, fc.lm, fc.lf.value, features_[fc.feature].length, segs_[fc.seg].dir,
               fe_dir_[fc.he], fc.t_end);
    return;
  }
  Crossing& c = crossings_[e.id];
  if (!alive_at(c.a, c.la)) return;
  if (c.a != c.b && !alive_at(c.b, c.lb)) return;
  c.live = true;
  apply_rule(c.a, c.la, c.lb.value, -1, segs_[c.seg_a].dir, segs_[c.seg_b].dir, c.t_end);
}

void Tracer::sweep() {
  // initial horizon: a few mean UV edge lengths
  double sum = 0;
  long n = 0;
  for (int f = 0; f < M_.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      sum += norm(uv(3 * f + (k + 1) % 3) - uv(3 * f + k));
      ++n;
    }
  double D = n ? 4 * sum / n : 1;
  if (!(D > 0)) D = 1;
  for (;;) {
    bool tracing = false;
    const double target = D * (1 + 1e-9) + 1e-300;
    for (size_t t = 0; t < mc_.size(); ++t) {
      Motorcycle& m = mc_[t];
      while (!m.stopped && !m.done_tracing && m.traced <= target) advance(static_cast<int>(t));
      if (!m.stopped && !m.done_tracing) tracing = true;
    }
    while (!events_.empty() && (!tracing || events_.top().key.value < D)) {
      Event e = events_.top();
      events_.pop();
      process(e);
    }
    bool any_alive = false;
    for (const Motorcycle& m : mc_) any_alive |= !m.stopped;
    if (!any_alive) break;
    if (!tracing)
      throw AlgorithmError("internal: a trace neither stopped nor reached the boundary");
    if (D > 4 * cap_) {
      for (size_t t = 0; t < mc_.size(); ++t)
        if (!mc_[t].stopped)
          throw AlgorithmError("trace " + std::to_string(t) + " (from vertex " + std::to_string(mc_[t].vertex) +
                               ") runs away: no crossing with an earlier trace within " + format_double(4 * cap_) +
                               " parametric units");
    }
    D *= 2;
  }
}

// ---- T-mesh assembly ------------------------------------------------------------
struct Entry {
  Sym dist;
  int node;
  int out_pos, in_pos;  // slot positions at the node: leaving forward / the reverse
  int seg;              // motorcycle: global segment id containing the node
  int face;             // face chart of the node for this trace
  Vec2 x;               // node point in that chart
  int dir;              // trace direction in that chart
  TCrossing rec;
  bool has_rec;
};

std::array<double, 3> barycentric(Vec2 a, Vec2 b, Vec2 c, Vec2 p) {
  double d = cross(b - a, c - a);
  if (d == 0) return {1.0 / 3, 1.0 / 3, 1.0 / 3};
  double l1 = cross(p - a, c - a) / d, l2 = cross(b - a, p - a) / d;
  return {1 - l1 - l2, l1, l2};
}

TMesh Tracer::build(TraceStats* stats) {
  auto t0 = Clock::now();
  TMesh T;
  T.input = M_.mesh.source;
  T.mesh_vertices = M_.num_vertices();
  T.mesh_faces = M_.num_faces();
  T.alpha = opt_.alpha;
  auto add_node = [&](NodeKind k, int valence, int vertex, int face, Vec2 x) {
    TNode n;
    n.kind = k;
    n.valence = valence;
    n.vertex = vertex;
    n.face = face;
    n.uv = x;
    n.bary = barycentric(uv(3 * face), uv(3 * face + 1), uv(3 * face + 2), x);
    T.nodes.push_back(n);
    return static_cast<int>(T.nodes.size()) - 1;
  };
  for (int v = 0; v < M_.num_vertices(); ++v) {
    VertexKind k = M_.vertex_kind[v];
    const int h = M_.conn.vertex_halfedge[v];
    if (k == VertexKind::cone || k == VertexKind::boundary_corner)
      vertex_node_[v] = add_node(k == VertexKind::cone ? NodeKind::cone : NodeKind::corner, M_.vertex_valence[v], v,
                                 face_of(h), uv(h));
    else if (feature_node_[v])  // a regular vertex where feature curves end, turn or meet
      vertex_node_[v] = add_node(node_kind_arcs_[v] == 3 ? NodeKind::tjunction : NodeKind::crossing,
                                 node_kind_arcs_[v] == 3 ? 3 : 4, v, face_of(h), uv(h));
  }
  const int nm = static_cast<int>(mc_.size());
  const int ns = static_cast<int>(sides_.size());
  const int nf = static_cast<int>(features_.size());
  const int nt = nm + ns + nf;
  // trace ids in the T-mesh: motorcycles first, then boundary sides, then feature curves
  std::vector<std::vector<Entry>> E(nt);
  for (int t = 0; t < nm; ++t) {
    const Motorcycle& m = mc_[t];
    Entry e{};
    e.dist = Sym{};
    e.node = vertex_node_[m.vertex];
    e.out_pos = m.slot;
    e.in_pos = -1;
    e.seg = m.segs.front();
    e.face = m.start_face;
    e.x = segs_[m.segs.front()].origin;
    e.dir = segs_[m.segs.front()].dir;
    e.has_rec = false;
    E[t].push_back(e);
  }
  auto side_of = [](int d_self, int d_other) { return cross_dirs(d_self, d_other) < 0 ? 1 : -1; };
  for (size_t ci = 0; ci < crossings_.size(); ++ci) {
    const Crossing& c = crossings_[ci];
    if (!c.live) continue;
    const int da = segs_[c.seg_a].dir, db = segs_[c.seg_b].dir;
    const int node = add_node(c.t_end ? NodeKind::tjunction : NodeKind::crossing, c.t_end ? 3 : 4, -1, c.face, c.x);
    Entry ea{c.la, node, c.t_end ? -1 : da, (da + 2) % 4, c.seg_a, c.face, c.x, da, {}, true};
    ea.rec = TCrossing{node, c.b, c.la.value, c.lb.value, true, side_of(da, db), c.t_end, false};
    Entry eb{c.lb, node, db, (db + 2) % 4, c.seg_b, c.face, c.x, db, {}, true};
    eb.rec = TCrossing{node, c.a, c.lb.value, c.la.value, false, side_of(db, da), false, c.t_end};
    E[c.a].push_back(ea);
    E[c.b].push_back(eb);
  }
  for (int s = 0; s < ns; ++s) {
    const BoundarySide& bs = sides_[s];
    if (bs.closed) continue;  // its nodes are its hits, added below
    Entry e{};
    e.dist = Sym{};
    e.node = vertex_node_[bs.from_vertex];
    e.out_pos = 0;
    e.in_pos = -1;
    e.seg = 0;
    e.face = face_of(bs.hes.front());
    e.x = bs.origin.front();
    e.dir = bs.dir.front();
    E[nm + s].push_back(e);
    Entry z{};
    z.dist = Sym{bs.length};
    z.node = vertex_node_[bs.to_vertex];
    z.out_pos = -1;
    z.in_pos = M_.vertex_valence[bs.to_vertex];
    z.seg = static_cast<int>(bs.hes.size());
    z.face = -1;
    E[nm + s].push_back(z);
  }
  for (const Hit& h : hits_) {
    if (!h.live) continue;
    const int dm = segs_[h.seg].dir;
    const BoundarySide& bs = sides_[h.side];
    const int db = bs.dir[h.side_index];
    const int node = add_node(NodeKind::tjunction, 3, -1, h.face, h.x);
    Entry em{h.lm, node, -1, (dm + 2) % 4, h.seg, h.face, h.x, dm, {}, true};
    em.rec = TCrossing{node, nm + h.side, h.lm.value, h.lb.value, true, side_of(dm, db), true, false};
    Entry eb{h.lb, node, db, (db + 2) % 4, h.side_index, h.face, h.x, db, {}, true};
    eb.rec = TCrossing{node, h.m, h.lb.value, h.lm.value, false, side_of(db, dm), false, true};
    E[h.m].push_back(em);
    E[nm + h.side].push_back(eb);
  }
  for (int f = 0; f < nf; ++f) {
    const FeatureTrace& F = features_[f];
    Entry e{};
    e.dist = Sym{};
    e.node = vertex_node_[F.from_vertex];
    e.out_pos = F.out_slot;
    e.in_pos = -1;
    e.seg = 0;
    e.face = face_of(F.hes.front());
    e.x = fe_origin_[F.hes.front()];
    e.dir = fe_dir_[F.hes.front()];
    E[nm + ns + f].push_back(e);
    Entry z{};
    z.dist = Sym{F.length};
    z.node = vertex_node_[F.to_vertex];
    z.out_pos = -1;
    z.in_pos = F.in_slot;
    z.seg = static_cast<int>(F.hes.size());
    z.face = -1;
    E[nm + ns + f].push_back(z);
  }
  for (const FeatureCross& fc : fcross_) {
    if (!fc.live) continue;
    const int dm = segs_[fc.seg].dir, df = fe_dir_[fc.he];
    const int node =
        add_node(fc.t_end ? NodeKind::tjunction : NodeKind::crossing, fc.t_end ? 3 : 4, -1, fc.face, fc.x);
    const int ft = nm + ns + fc.feature;
    Entry em{fc.lm, node, fc.t_end ? -1 : dm, (dm + 2) % 4, fc.seg, fc.face, fc.x, dm, {}, true};
    em.rec = TCrossing{node, ft, fc.lm.value, fc.lf.value, true, side_of(dm, df), fc.t_end, false};
    Entry ef{fc.lf, node, df, (df + 2) % 4, fc.index, fc.face, fc.x, df, {}, true};
    ef.rec = TCrossing{node, fc.m, fc.lf.value, fc.lm.value, false, side_of(df, dm), false, fc.t_end};
    E[fc.m].push_back(em);
    E[ft].push_back(ef);
  }
  // closed boundary loops: start at their first hit, end there again
  for (int s = 0; s < ns; ++s) {
    const BoundarySide& bs = sides_[s];
    if (!bs.closed) continue;
    auto& L = E[nm + s];
    if (L.empty())
      throw ParametrizationError("a boundary loop without corners (through vertex " +
                                 std::to_string(M_.mesh.faces[face_of(bs.hes.front())][bs.hes.front() % 3]) +
                                 ") is reached by no trace: it cannot be part of a quad layout (e.g. a cylinder "
                                 "without cones)");
    std::stable_sort(L.begin(), L.end(), [](const Entry& a, const Entry& b) { return compare(a.dist, b.dist) < 0; });
    const double l0 = L.front().dist.value;
    for (Entry& e : L) {
      e.dist.value -= l0;
      e.rec.l_self -= l0;
    }
    L.front().dist = Sym{};  // the origin
    L.front().has_rec = false;
    Entry z = L.front();
    z.dist = Sym{bs.length};
    z.out_pos = -1;
    z.has_rec = false;
    L.push_back(z);
  }
  // arcs along every trace
  struct Slot {
    int pos;
    HalfArc out;
  };
  std::vector<std::vector<Slot>> slots(T.nodes.size());
  T.traces.resize(nt);
  for (int t = 0; t < nt; ++t) {
    auto& L = E[t];
    if (!(t >= nm && t < nm + ns && sides_[t - nm].closed))
      std::stable_sort(L.begin(), L.end(), [](const Entry& a, const Entry& b) { return compare(a.dist, b.dist) < 0; });
    for (size_t k = 1; k < L.size(); ++k)
      if (compare(L[k - 1].dist, L[k].dist) == 0)
        throw AlgorithmError("internal: two nodes at the same symbolic position on trace " + std::to_string(t) +
                             " (nodes " + std::to_string(L[k - 1].node) + " and " + std::to_string(L[k].node) +
                             ", distance " + format_double(L[k].dist.value) + " + " + std::to_string(L[k].dist.sign) +
                             " eps_" + std::to_string(L[k].dist.id) + ")");
    TTrace& tr = T.traces[t];
    const bool is_m = t < nm, is_f = t >= nm + ns;
    tr.kind = is_m ? TraceKind::motorcycle : is_f ? TraceKind::feature : TraceKind::boundary;
    tr.origin = L.front().node;
    tr.end = L.back().node;
    tr.stop = is_m ? mc_[t].reason : StopReason::extent;
    for (size_t k = 0; k + 1 < L.size(); ++k) {
      TArc a;
      a.trace = t;
      a.from = L[k].node;
      a.to = L[k + 1].node;
      a.length = L[k + 1].dist.value - L[k].dist.value;
      a.face = L[k].face;
      a.uv = L[k].x;
      a.dir = L[k].dir;
      if (is_m) {
        const int s0 = segs_[L[k].seg].index, s1 = segs_[L[k + 1].seg].index;
        for (int s = s0; s < s1; ++s) a.path.push_back(segs_[mc_[t].segs[s]].exit_he);
      } else if (is_f) {
        const FeatureTrace& F = features_[t - nm - ns];
        const int i0 = L[k].seg, i1 = std::min<int>(L[k + 1].seg, static_cast<int>(F.hes.size()) - 1);
        for (int s = i0; s <= i1; ++s) a.path.push_back(F.hes[s]);
        if (k == 0) a.face = face_of(F.hes.front());
      } else {
        const BoundarySide& bs = sides_[t - nm];
        const int nh = static_cast<int>(bs.hes.size());
        const int i0 = L[k].seg, i1 = std::min<int>(L[k + 1].seg, nh - 1);
        const bool wrap = bs.closed && k + 2 == L.size() && (i1 < i0 || (i1 == i0 && L.size() == 2));
        if (wrap) {
          for (int s = i0; s < nh; ++s) a.path.push_back(bs.hes[s]);
          for (int s = 0; s <= i1; ++s) a.path.push_back(bs.hes[s]);
        } else {
          for (int s = i0; s <= i1; ++s) a.path.push_back(bs.hes[s]);
        }
        if (k == 0) {
          a.face = face_of(bs.hes.front());
        }
      }
      const int id = static_cast<int>(T.arcs.size());
      T.arcs.push_back(a);
      tr.arcs.push_back(id);
      tr.length += a.length;  // in order: the exact sum check_tmesh recomputes
      slots[a.from].push_back({L[k].out_pos, {id, true}});
      slots[a.to].push_back({L[k + 1].in_pos, {id, false}});
    }
    for (size_t k = 1; k < L.size(); ++k)
      if (L[k].has_rec) tr.crossings.push_back(L[k].rec);
  }
  // rotation systems
  std::vector<int> total(T.nodes.size(), 4);
  std::vector<char> cyclic(T.nodes.size(), 1);
  for (size_t n = 0; n < T.nodes.size(); ++n) {
    const TNode& nd = T.nodes[n];
    if (nd.kind == NodeKind::cone) total[n] = nd.valence;
    if (nd.kind == NodeKind::corner) {
      total[n] = nd.valence + 1;
      cyclic[n] = 0;
    }
    auto& S = slots[n];
    std::sort(S.begin(), S.end(), [](const Slot& a, const Slot& b) { return a.pos < b.pos; });
    for (size_t k = 0; k < S.size(); ++k) {
      if (S[k].pos < 0 || S[k].pos >= total[n] || (k > 0 && S[k].pos == S[k - 1].pos))
        throw AlgorithmError("internal: inconsistent arc directions at node " + std::to_string(n));
    }
  }
  // position of every half-arc at its start node
  const int A = static_cast<int>(T.arcs.size());
  std::vector<int> pos_of(2 * A, -1), idx_of(2 * A, -1);
  auto hid = [](HalfArc h) { return 2 * h.arc + (h.forward ? 0 : 1); };
  for (size_t n = 0; n < T.nodes.size(); ++n)
    for (size_t k = 0; k < slots[n].size(); ++k) {
      pos_of[hid(slots[n][k].out)] = slots[n][k].pos;
      idx_of[hid(slots[n][k].out)] = static_cast<int>(k);
    }
  auto is_boundary_arc = [&](int a) { return T.traces[T.arcs[a].trace].kind == TraceKind::boundary; };
  // walk faces: next half-arc = clockwise neighbour of the reverse at the end node
  std::vector<char> visited(2 * A, 0);
  std::vector<int> left_patch(A, -1), right_patch(A, -1), left_side(A, -1), right_side(A, -1);
  for (int a = 0; a < A; ++a)
    for (int fw = 1; fw >= 0; --fw) {
      HalfArc start{a, fw == 1};
      if (visited[hid(start)] || (!start.forward && is_boundary_arc(a))) continue;
      std::vector<HalfArc> cycle;
      std::vector<int> sector;
      HalfArc h = start;
      const size_t guard = 2 * A + 8;
      do {
        if (visited[hid(h)])
          throw AlgorithmError("T-mesh faces are not well formed at arc " + std::to_string(h.arc));
        visited[hid(h)] = 1;
        cycle.push_back(h);
        const int n = half_arc_to(T, h);
        HalfArc rev{h.arc, !h.forward};
        const int k = idx_of[hid(rev)];
        const auto& S = slots[n];
        int kp;
        if (k > 0) kp = k - 1;
        else if (cyclic[n]) kp = static_cast<int>(S.size()) - 1;
        else
          throw AlgorithmError("T-mesh patch walk leaves the surface at corner node " + std::to_string(n));
        int sec = S[k].pos - S[kp].pos;
        if (sec <= 0) sec += total[n];
        sector.push_back(sec);
        h = S[kp].out;
        if (!h.forward && is_boundary_arc(h.arc))
          throw AlgorithmError("T-mesh patch walk crosses the boundary at node " + std::to_string(n));
        if (cycle.size() > guard) throw AlgorithmError("T-mesh patch walk does not close");
      } while (!(h == start));
      const int pid = static_cast<int>(T.patches.size());
      std::vector<int> corners;  // indices i such that cycle[i] ends at a corner
      for (size_t i = 0; i < cycle.size(); ++i) {
        if (sector[i] == 1) corners.push_back(static_cast<int>(i));
        else if (sector[i] != 2) {
          std::ostringstream os;
          os << "patch " << pid << " (arcs";
          for (auto& c : cycle) os << " " << (c.forward ? "+" : "-") << c.arc;
          os << ") turns by " << sector[i] << " quarter turns at node " << half_arc_to(T, cycle[i])
             << ": not a rectangle";
          throw AlgorithmError(os.str());
        }
      }
      if (corners.size() != 4) {
        std::ostringstream os;
        os << "patch " << pid << " has " << corners.size() << " corners, not 4 (arcs";
        for (size_t i = 0; i < cycle.size() && i < 40; ++i) os << " " << (cycle[i].forward ? "+" : "-") << cycle[i].arc;
        os << (cycle.size() > 40 ? " ..." : "") << ")";
        throw AlgorithmError(os.str());
      }
      // start after the corner whose following half-arc has the smallest id
      int best = -1;
      for (int ci : corners) {
        int s = (ci + 1) % static_cast<int>(cycle.size());
        if (best < 0 || hid(cycle[s]) < hid(cycle[(best + 1) % cycle.size()])) best = ci;
      }
      TPatch P;
      int side = 0;
      const int n = static_cast<int>(cycle.size());
      for (int i = 0; i < n; ++i) {
        int j = (best + 1 + i) % n;
        P.sides[side].push_back(cycle[j]);
        if (cycle[j].forward) { left_patch[cycle[j].arc] = pid; left_side[cycle[j].arc] = side; }
        else { right_patch[cycle[j].arc] = pid; right_side[cycle[j].arc] = side; }
        if (sector[j] == 1) ++side;
      }
      double w0 = 0, w2 = 0, h1 = 0, h3 = 0;
      for (auto& x : P.sides[0]) w0 += T.arcs[x.arc].length;
      for (auto& x : P.sides[2]) w2 += T.arcs[x.arc].length;
      for (auto& x : P.sides[1]) h1 += T.arcs[x.arc].length;
      for (auto& x : P.sides[3]) h3 += T.arcs[x.arc].length;
      if (w0 != w2 || h1 != h3)
        throw AlgorithmError("patch " + std::to_string(pid) + " is not a rectangle in the parametrization: sides " +
                             format_double(w0) + ", " + format_double(h1) + ", " + format_double(w2) + ", " +
                             format_double(h3));
      P.width = w0;
      P.height = h1;
      T.patches.push_back(std::move(P));
    }
  for (int a = 0; a < A; ++a) {
    auto ext = [&](int p, int s) { return s % 2 == 0 ? T.patches[p].height : T.patches[p].width; };
    double l = 0;
    if (left_patch[a] >= 0 && right_patch[a] >= 0) l = (ext(left_patch[a], left_side[a]) + ext(right_patch[a], right_side[a])) / 2;
    else if (left_patch[a] >= 0) l = ext(left_patch[a], left_side[a]) / 2;
    T.arcs[a].lperp = l;
  }
  // Euler characteristic: the patches are disks iff V - E + F = chi
  {
    // (vertices that no face uses are not part of the surface)
    const long chi = static_cast<long>(M_.num_vertices() - count_isolated_vertices(M_.mesh)) - M_.conn.num_edges() +
                     M_.num_faces();
    const long tchi = static_cast<long>(T.nodes.size()) - A + static_cast<long>(T.patches.size());
    if (tchi != chi)
      throw AlgorithmError("the T-mesh's patches are not all disks: V - E + F = " + std::to_string(tchi) +
                           " but the surface has Euler characteristic " + std::to_string(chi));
  }
  check_tmesh(T);
  if (stats) {
    stats->build_ms = ms_since(t0);
    stats->nodes = static_cast<int>(T.nodes.size());
    stats->arcs = A;
    stats->patches = static_cast<int>(T.patches.size());
  }
  return T;
}

TMesh Tracer::run(TraceStats* stats) {
  if (!alpha_in_range(opt_.alpha))
    throw UsageError(std::string("--alpha ") + alpha_range_text() + ", got " + format_double(opt_.alpha));
  if (!M_.folded_faces.empty())
    throw ParametrizationError(std::to_string(M_.folded_faces.size()) +
                               " folded UV triangles: the motorcycle graph needs a fold-free parametrization");
  tan_alpha_ = tan_degrees(opt_.alpha);
  double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
  for (const Vec2& p : M_.mesh.uvs) {
    umin = std::min(umin, p.u); umax = std::max(umax, p.u);
    vmin = std::min(vmin, p.v); vmax = std::max(vmax, p.v);
  }
  cap_ = opt_.cap_factor * std::hypot(umax - umin, vmax - vmin);
  auto t0 = Clock::now();
  face_segs_.assign(M_.num_faces(), {});
  collect_boundary_sides();
  start_motorcycles();
  if (mc_.empty() && sides_.empty() && features_.empty())
    throw ParametrizationError(
        "the surface has no cones and no boundary corners: a quad layout needs at least one singular node "
        "(a closed surface without cones, like a flat torus, has no motorcycle graph)",
        M_.mesh.source);
  sweep();
  TraceStats local;
  TraceStats* st = stats ? stats : &local;
  st->trace_ms = ms_since(t0);
  TMesh T = build(st);
  for (int v = 0; v < M_.num_vertices(); ++v) {
    if (M_.vertex_kind[v] == VertexKind::cone) ++st->cones;
    if (M_.vertex_kind[v] == VertexKind::boundary_corner) ++st->corners;
  }
  st->motorcycles = static_cast<int>(mc_.size());
  st->boundary_traces = static_cast<int>(sides_.size());
  st->feature_traces = static_cast<int>(features_.size());
  st->segments = static_cast<long>(segs_.size());
  st->candidate_crossings = candidates_;
  for (const Motorcycle& m : mc_) st->capped += m.reason == StopReason::cap;
  st->warnings = warnings_;
  return T;
}

}  // namespace

TMesh build_tmesh(const SeamlessMesh& mesh, const TraceOptions& options, TraceStats* stats) {
  Tracer t(mesh, options);
  return t.run(stats);
}

}  // namespace tmq::trace
