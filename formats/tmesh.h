// The T-mesh T = (nodes, arcs, patches) of the motorcycle graph (paper,
// Section 3), with everything later stages need: per trace its crossings
// with l_ij, l_ji, who got there first and on which side the other trace's
// origin lies (so a T-mesh traced with alpha serves any alpha' >= alpha);
// per arc its parametric length, l_perp, its start frame in a mesh-face chart
// and the mesh halfedges its embedding crosses; per patch its four sides;
// optionally the quantization q per arc. Text format: formats/FORMATS.md.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "formats/geometry.h"

namespace tmq {

enum class NodeKind : char {
  cone,       // interior singularity (valence != 4), at a mesh vertex
  corner,     // boundary corner (boundary valence != 2), at a mesh vertex
  crossing,   // two traces cross: regular valence-4 node
  tjunction,  // a trace ends on another trace (or on the boundary)
};

enum class TraceKind : char {
  motorcycle,  // starts at a cone or boundary corner, follows the stopping rule
  boundary,    // a boundary side between two corners (fixed extent, alpha = 0)
  feature,     // a feature curve (fixed extent, alpha = 0)
};

enum class StopReason : char {
  criterion,  // the alpha stopping rule ended it (T-junction)
  boundary,   // it reached the boundary (T-junction on a boundary trace)
  singularity,  // its exact iso-line runs into a cone or corner: it ends there (at
                // the crossing, infinitesimally close, with that node's trace)
  cap,        // the safety length cap ended it at its next crossing (warned)
  extent,     // boundary/feature trace: ends at its fixed end
};

// Directions in a chart: 0 = +u, 1 = +v, 2 = -u, 3 = -v (ccw quarter turns).
inline Vec2 direction_vector(int dir) { return rotate(Vec2{1, 0}, dir); }

struct TNode {
  NodeKind kind = NodeKind::crossing;
  int valence = 4;  // cones: UV angle sum in quarter turns; corners: boundary valence;
                    // crossing 4, tjunction 3 (number of incident arcs for regular nodes)
  int vertex = -1;  // mesh vertex for cones / corners, else -1
  int face = -1;    // a mesh face containing the node
  Vec2 uv;          // exact position in that face's chart (without the symbolic offsets)
  std::array<double, 3> bary{};  // barycentric coordinates in `face` (derived, for viewers)
};

// One crossing or touching of trace `self` with trace `other` at `node`,
// listed per trace in order along it.
struct TCrossing {
  int node = -1;
  int other = -1;         // the other trace (may be the same trace: self-crossing)
  double l_self = 0;      // parametric distance from self's origin to node (exact part)
  double l_other = 0;     // the same along the other trace
  bool other_first = false;  // the other trace got there first (l_other < l_self,
                             // ties decided by the symbolic perturbation)
  int side = 0;           // +1: the other's origin lies left of self's direction, -1: right
  bool ends_here = false; // self ends at this node (T-junction on `other`)
  bool other_ends_here = false;  // other ends here on self (T-junction on self)
};

struct TTrace {
  TraceKind kind = TraceKind::motorcycle;
  int origin = -1;     // node where it starts
  int end = -1;        // node where it ends (== origin for a closed boundary loop
                       // without corners: it starts and ends at its first hit)
  StopReason stop = StopReason::criterion;
  double length = 0;   // parametric length (exact part)
  std::vector<int> arcs;            // in order along the trace
  std::vector<TCrossing> crossings; // in order along the trace: every node after the
                                    // origin, except a cone/corner end and the end of a closed loop
};

struct TArc {
  int trace = -1;
  int from = -1, to = -1;  // nodes
  double length = 0;       // parametric length (exact part; 0 for infinitesimal arcs)
  double lperp = 0;        // objective weight l_perp (paper, Equation 5)
  // Start frame: the arc leaves `from` in mesh face `face`, at `uv` (that face's
  // chart), in direction `dir` (0..3, see direction_vector).
  int face = -1;
  Vec2 uv;
  int dir = 0;
  std::vector<int> path;   // mesh halfedges crossed, in order (each in the face being left)
  long q = -1;             // quantization, -1 = not quantized
};

// A half-arc: arc `arc` traversed forward (from -> to) or backward.
struct HalfArc {
  int arc = -1;
  bool forward = true;
  friend bool operator==(HalfArc a, HalfArc b) { return a.arc == b.arc && a.forward == b.forward; }
};

// A rectangular patch. Sides 0..3 in counter-clockwise order (patch on the
// left of each half-arc); side 0 starts at corner 0. In the patch's own chart
// side 0 runs along +u from (0,0) to (W,0), side 1 along +v to (W,H), etc.
struct TPatch {
  std::array<std::vector<HalfArc>, 4> sides;
  double width = 0, height = 0;  // exact parametric W (sides 0/2) and H (sides 1/3)
};

struct TMesh {
  std::string input;       // the seamless mesh file it was traced from (as given)
  int mesh_vertices = 0, mesh_faces = 0;  // to check it is used with the same mesh
  double alpha = 0;        // degrees, the bound it was traced with
  std::vector<TNode> nodes;
  std::vector<TTrace> traces;
  std::vector<TArc> arcs;
  std::vector<TPatch> patches;

  bool quantized() const;  // every arc has q >= 0
};

// Text I/O (formats/FORMATS.md, "T-mesh"). The reader validates every invariant
// (indices, arc chains of traces, closed patch boundaries with four corners,
// opposite sides of equal parametric length) and throws ParseError with file:line.
TMesh read_tmesh(const std::string& text, const std::string& file_name);
void write_tmesh(std::ostream& out, const TMesh& t);

// Structural check used by the reader and by the tracer before writing:
// throws AlgorithmError naming the element.
void check_tmesh(const TMesh& t);
// The same, for the reader: throws ParseError with the line of the record of
// the offending element (node, trace, arc or patch).
struct TMeshLines {
  std::vector<long> node, trace, arc, patch;
};
void check_tmesh(const TMesh& t, const TMeshLines* lines, const std::string& file_name);

// Side s of patch p, as the list of nodes along it (corner, ..., next corner).
std::vector<int> side_nodes(const TMesh& t, const TPatch& p, int s);
int half_arc_from(const TMesh& t, HalfArc h);
int half_arc_to(const TMesh& t, HalfArc h);

// The classes of arcs that consistency forces equal: arcs a and b are in one
// class when a patch has a as the only arc of a side and b as the only arc of
// the opposite side (transitively). Returns, per arc, the root of its class:
// the smallest arc id in it (the ILP names its variable q_a<root>).
std::vector<int> arc_classes(const TMesh& t);

// The range of alpha (degrees) every tool accepts. The lower bound bounds the
// work: the motorcycle graph grows like 1/alpha (the shared horse at 1 degree:
// 16 MB of T-mesh, 1.7 s to trace; at 0.01 degrees 1.4 GB and minutes).
constexpr double kAlphaMin = 1, kAlphaMax = 45;
inline bool alpha_in_range(double a) { return a >= kAlphaMin && a <= kAlphaMax; }
// "must be in [1, 45] degrees": for messages.
inline const char* alpha_range_text() { return "must be in [1, 45] degrees"; }
// The largest valence a T-mesh node may have (a cone of valence k has the
// angle k * 90 degrees).
constexpr long long kMaxValence = 1000;

// tan(alpha) for alpha in degrees, exactly 1 for 45.
double tan_degrees(double alpha);
// The paper's angle test for a crossing with legs l_short (the trace that was
// there first) and l_long: atan(l_short / l_long) <= alpha, decided exactly
// for the double value tan_degrees(alpha) (ties count as within).
bool within_alpha(double l_short, double l_long, double tan_alpha);

const char* to_string(NodeKind k);
const char* to_string(TraceKind k);
const char* to_string(StopReason k);

}  // namespace tmq
