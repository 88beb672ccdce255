// Internal to tmq-trace: the tracing state (motorcycles, segments, crossings,
// boundary sides, feature curves, the event queue) and the Tracer class whose
// members are implemented in motorcycle_graph.cpp (exact geometry, the sweep),
// trace_starts.cpp (boundary sides, the traces that start at cones, corners and
// feature nodes, feature curves) and tmesh_assembly.cpp (the T-mesh).
#pragma once
#include <queue>
#include <string>
#include <vector>

#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/trace/motorcycle_graph.h"
#include "tools/trace/symbolic.h"

namespace tmq::trace::detail {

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
  int next_corner_ccw(int h, int* crossed) const;
  void walk_feature(int v, const NodeDir& d, std::vector<std::vector<NodeDir>>& node_dirs);
  void record_feature_edge(int id, FeatureTrace& F, int h, const Vec2& O);
  int continue_feature(int h, Vec2& O) const;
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

}  // namespace tmq::trace::detail
