// The steps of make_seamless_mesh (formats/seamless.h), private to
// formats/seamless*.cpp and the unit tests. Numbered as in formats/FORMATS.md
// ("What make_seamless_mesh guarantees (sanitization)"):
//   seamless.cpp               input checks, 2. grid, the order of the steps
//   seamless_transitions.cpp   1. rotations, 3. exact translations
//   seamless_snap.cpp          5a. which boundary/feature edges are aligned,
//                              4 + 5b. corner UVs and exact snapping
//   seamless_slides.cpp        5c. conflicts repaired by slides
//   seamless_classify.cpp      transitions per halfedge, 7. folds, 6. classification
// Each step reads a SeamlessContext (the mesh as read) and writes what it names.
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include "formats/seamless.h"

namespace tmq::seamless_steps {

// "%.3g", as every message of make_seamless_mesh prints a measure.
std::string fmt(double x);

// Nearest multiple of g (a power of two): exact.
inline double round_to(double x, double g) { return std::nearbyint(x / g) * g; }
inline Vec2 round_to(Vec2 p, double g) { return {round_to(p.u, g), round_to(p.v, g)}; }

inline int vertex_at(const TriMesh& m, int corner) { return m.faces[corner / 3][corner % 3]; }

// "a-b": the vertices of halfedge h (from its corner to the next).
std::string edge_name(const TriMesh& m, int h);

// The vertices' fans in compressed form: h[begin[v] .. begin[v+1]) are the
// outgoing halfedges of v in counter-clockwise order, starting at
// conn.vertex_halfedge[v]. For an interior vertex the crossing from the i-th
// face to the next is halfedge prev(h[i]) (the last one leads back to the
// first face); a boundary vertex has one crossing fewer than corners.
struct Fans {
  std::vector<int> begin, h;
  int size(int v) const { return begin[v + 1] - begin[v]; }
  const int* of(int v) const { return h.data() + begin[v]; }
};
Fans build_fans(const TriMesh& m, const Connectivity& c);

// What every step reads. mesh holds the faces (its UVs are overwritten by
// step 4; the input's are uv_in).
struct SeamlessContext {
  const TriMesh& mesh;
  const Connectivity& conn;
  const Fans& fans;
  const std::vector<Vec2>& uv_in;  // the corner UVs as read
  const SeamlessOptions& opt;
  std::string file;                // mesh.source, for the messages
  double extent = 0;               // max |coordinate| of uv_in
  double grid = 0;                 // 2. the sanitization grid
  std::vector<SeamlessDefect>* defects = nullptr;  // with opt.keep_going

  // A parametrization defect: thrown, or recorded with opt.keep_going.
  void defect(ExitCode code, const std::string& msg) const;
};

// The transition of every halfedge: rotation from step 1, translation (one
// per edge, on conn.edge_halfedge[e]; its twin has the inverse) from step 3,
// changed by the slides of step 5c.
struct EdgeTransitions {
  const Connectivity* conn = nullptr;
  std::vector<int> rot;      // per halfedge, quarter turns
  std::vector<Vec2> t_edge;  // per edge

  bool is_canonical(int h) const { return conn->edge_halfedge[conn->edge_of[h]] == h; }
  Transition operator()(int h) const {
    const int e = conn->edge_of[h];
    const int c = conn->edge_halfedge[e];
    Transition T{rot[c], t_edge[e]};
    return h == c ? T : T.inverse();
  }
};

// Holonomy of an interior fan of v from its first face (the reference corner's).
Transition fan_holonomy(const Fans& fans, const EdgeTransitions& T, int v);

// ---- 1. rotation per interior edge (per halfedge; 0 on boundary halfedges).
// Sets R.num_cut_edges, seam_residual_before, seam_worst_edge,
// num_seam_edges_above_tolerance; defects: undetermined rotations, "not seamless".
std::vector<int> find_rotations(const SeamlessContext& cx, SanitizeReport& R);

// ---- 3. exact translations: the forest of pivot edges from the sinks.
struct SinkForest {
  std::vector<int> fan_rotation;    // per vertex: interior fan's rotation mod 4, 0 else
  std::vector<char> is_sink;        // boundary vertices and cones
  std::vector<char> is_constrained; // interior, fan rotation 0 (holonomy must be identity)
  std::vector<int> pivot;           // per constrained vertex: the edge to its BFS parent, -1 else
  std::vector<int> order;           // constrained vertices in BFS order (roots excepted)
  std::vector<int> roots;           // smallest vertex of each closed component without sinks
};
SinkForest build_sink_forest(const TriMesh& mesh, const Connectivity& conn, const Fans& fans,
                             const std::vector<int>& rot);

// Step 3 whole: the forest, the translations of T (T.rot set), the
// holonomy check of the sinkless roots (defect). Sets R.sinkless_components.
SinkForest solve_translations(const SeamlessContext& cx, EdgeTransitions& T, SanitizeReport& R);

// ---- 5a. boundary and feature edges (checked on the input UVs)
// Per edge: is it a feature edge (an `l` line)? ParseError for an `l` that is no edge.
std::vector<char> feature_edge_flags(const TriMesh& mesh, const Connectivity& conn,
                                     const std::string& file);

struct AlignedEdge {
  int h;     // canonical halfedge of the edge
  int axis;  // the coordinate that is constant along it (0: u, 1: v)
};
// The boundary and feature edges within opt.boundary_tolerance of an iso-line
// (to be snapped); sets R's boundary misalignment fields and unaligned_edges;
// defect "boundary not aligned to iso-lines" unless opt.allow_unaligned_boundary.
std::vector<AlignedEdge> check_alignment(const SeamlessContext& cx,
                                         const std::vector<char>& edge_is_feature, SanitizeReport& R);

// Weighted union-find over (vertex, axis) nodes: x_n = sign_n * x_parent + off_n.
struct AxisUnionFind {
  std::vector<int> parent;
  std::vector<int> sign;
  std::vector<double> off;
  explicit AxisUnionFind(int n);
  // Returns the root; sets s, o with x_n = s * x_root + o.
  int find(int n, int& s, double& o);
};

// A snapping constraint that cannot hold with the current translations.
struct Conflict {
  size_t index;   // in the aligned edges
  int node;       // (vertex, axis) node of its corner a
  double amount;  // cycle: the shift around the loop; tie: the difference of the two values
  bool cycle;
  std::string text;
};

// ---- 4 + 5b. corner UVs from one reference corner per vertex, then exact
// snapping of the aligned edges. Re-runnable: the slides (5c) change the
// translations of T and run it again.
class Placement {
 public:
  // uv: the corner UVs written (the mesh's); T is read at every run.
  Placement(const SeamlessContext& cx, const std::vector<AlignedEdge>& aligned,
            const std::vector<int>& fan_rotation, const EdgeTransitions& T, std::vector<Vec2>& uv);
  // Fills `conflicts`; with all_events also the tie / loop equations that hold.
  void run(std::vector<Conflict>& conflicts, bool all_events = false);

  const std::vector<char>& in_constraint() const { return in_constraint_; }  // per vertex
  const std::vector<int>& node_root() const { return node_root_; }  // per (vertex, axis), last run
  size_t num_aligned() const { return aligned_.size(); }

 private:
  void propagate(int v);
  const SeamlessContext& cx_;
  const std::vector<AlignedEdge>& aligned_;
  const std::vector<int>& fan_rotation_;
  const EdgeTransitions& T_;
  std::vector<Vec2>& uv_;
  std::vector<Vec2> ref_;
  std::vector<char> ref_fixed_;
  std::vector<char> in_constraint_;
  std::vector<int> node_root_;
};

// ---- 5c. repair of the conflicts by slides (changes T.t_edge; re-runs
// place). conflicts: those of place's last run in, those after the repair's
// last trial out (place's last run is then that of a trial: run it again).
void repair_by_slides(const SeamlessContext& cx, const std::vector<char>& is_sink, Placement& place,
                      EdgeTransitions& T, std::vector<Conflict>& conflicts);

// The integer system of the joint slide solve: rows A[r][0..ncol) k = A[r][ncol]
// (entries: 2 x the change of a tie/loop equation per grid step of a slide).
// Exact Gauss-Jordan elimination over the rationals (fraction-free rows), then
// the free steps chosen in {0, 1} for the parities (GF(2)). True with k (ncol
// steps) when an integer solution is found; false on overflow, an
// inconsistent system or one without an integer solution found this way.
bool solve_integer_steps(std::vector<std::vector<long long>> A, size_t ncol, std::vector<long long>& k);

// ---- after 5: displacement, S.transition per halfedge, seam residual after.
void set_transitions(const SeamlessContext& cx, const EdgeTransitions& T, const std::vector<Vec2>& uv,
                     SeamlessMesh& S);

// ---- 7. folds (exact orientation) and 6. classification with Poincaré–Hopf;
// their defects (collapsed, folded unless opt.allow_folds, Poincaré–Hopf).
// Sets S.vertex_kind, vertex_valence, folded_faces, degenerate_faces and R's counts.
void classify(const SeamlessContext& cx, const std::vector<Vec2>& uv, const std::vector<int>& fan_rotation,
              SeamlessMesh& S);

}  // namespace tmq::seamless_steps
