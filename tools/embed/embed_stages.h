// The stages of embed_layout (embed.h), in the order it runs them, on one
// shared state (Embedding):
//   start_frames.cpp         which T-mesh trace every separatrix leaves its node along;
//   separatrix_routes.cpp    every separatrix traced as the straight segment of the input
//                            parametrization in its homotopy class, or bent round the cones
//                            it passes on the wrong side (bent_route.h);
//   cone_corners.cpp         the surface angle of the cones split among their patch corners
//                            (corner_split.h, strip_corners.h), and the check that every
//                            patch corner is convex on the surface;
//   cone_bends.cpp           where a corner is still too wide, the separatrices round the
//                            cone redrawn through a map of a disk onto itself (corner_bend.h);
//                            again after the crossings are matched, at cones not bent yet;
//   strip_ends_stage.cpp     ends sharing a cone's edge of UV length 0 moved apart
//                            (strip_separation.h);
//   separatrix_crossings.cpp where the traced separatrices meet, against the layout's
//                            crossings (a split that crosses otherwise is undone);
//   layout_assembly.cpp      the Layout: nodes, arc curves cut at the nodes, the boundary.
// Internal to tmq-embed's library; the public interface is embed.h.
#pragma once
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "formats/geometry.h"
#include "formats/layout.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/embed/base_complex.h"
#include "tools/embed/bent_route.h"
#include "tools/embed/coarse_quad_mesh.h"
#include "tools/embed/embed.h"
#include "tools/embed/line_tracer.h"
#include "tools/embed/patch_frames.h"
#include "tools/embed/quantized_layout.h"
#include "tools/embed/separatrix_meetings.h"

namespace tmq::embed {

// SeparatrixError's reason for a separatrix without an embedding, and the hint of its messages.
inline constexpr const char* kNoEmbedding = "no straight segment in its homotopy class on the mesh";
inline constexpr const char* kSeparateHint =
    "; tmq-quantize solve --mesh separates the ends of such separatrices and solves again";

inline double signed_angle(Vec2 a, Vec2 b) { return std::atan2(cross(a, b), dot(a, b)); }  // in (-pi, pi]

inline double angle_of(Vec2 a, Vec2 b) {  // ccw angle from a to b in [0, 2pi)
  const double x = std::atan2(cross(a, b), dot(a, b));
  return x < 0 ? x + 2 * M_PI : x;
}

// Per outgoing coarse halfedge at a singular vertex: the T-mesh trace it continues.
struct StartFrame {
  int trace = -1;
  int face = -1;
  int dir = 0;
};

struct StartFrames {
  std::map<int, StartFrame> frame;  // by outgoing coarse halfedge
  std::map<int, double> angle;      // by outgoing coarse halfedge: its direction's signed angle
                                    // from the start face's first edge at the vertex
};

// The directions at every node: the arcs leaving it, and the feature/boundary arcs arriving at it
// (reversed, at the last mesh edge they run along), sorted round the node's UV point and matched
// with the coarse quad mesh's edges there. Throws AlgorithmError when the cyclic orders differ.
StartFrames find_start_frames(const TMesh& t, const CoarseQuadMesh& cq, const SeamlessMesh& M);

// Where and how a separatrix's route starts, and the waypoints it goes through.
struct SeparatrixRoute {
  int start_vertex = -1, start_face = -1, start_dir = 0;
  int r = 0;                 // quarter turns from the development into the start face's chart
  double start_angle = 0;    // of the start direction, from the start face's first edge
  int target = -1;           // the end's mesh vertex, -1: the boundary
  Vec2 e, pa, pb;            // in the development: the start direction, the start and the end
  std::vector<Waypoint> way;
};

class Embedding {
 public:
  Embedding(const TMesh& t, const QuantizedLayout& layout, const SeamlessMesh& M, const EmbedOptions& opt);

  // the stages, in order
  void embed_separatrices();      // separatrix_routes.cpp
  void split_corners_at_cones();  // cone_corners.cpp (opt.split_corners)
  void check_corners();           // cone_corners.cpp
  void match_crossings();         // separatrix_crossings.cpp
  void name_crossing_nodes();     // separatrix_crossings.cpp
  EmbedResult assemble_layout();  // layout_assembly.cpp
  void fill_stats(const EmbedResult& res, EmbedStats* stats) const;

  const TMesh& t;
  const SeamlessMesh& M;
  const EmbedOptions& opt;
  const PatchFrames& frames;
  const CoarseQuadMesh& cq;
  const BaseComplex& bc;
  double alpha = 0, tan_alpha = 0;
  int S = 0;  // separatrices

  StartFrames starts;
  // per separatrix
  std::vector<TracedLine> lines;
  std::vector<LayoutSeparatrix> lseps;
  std::vector<char> bent;  // embedded by a bent route
  int moved_boundary_ends = 0;  // to_boundary separatrices not on their iso-line (boundary_end.h)
  // the turns from its direction at its start and at its end to its iso-line (radians,
  // counter-clockwise; 0 along the iso-line)
  std::vector<std::array<double, 2>> iso_turn;
  std::vector<SeparatrixRoute> routes;

  // the corner split: ends moved in all, per separatrix its moved ends, its route before, and
  // whether an end of it moved at a cone on a strip of width 0
  struct Unsplit {
    TracedLine line;
    std::vector<Waypoint> way;
    std::array<double, 2> turn{};
  };
  int split_ends = 0;
  // check_corners: patch corners reflex on the surface even with their separatrices along their
  // iso-lines (the parametrization's own: no separatrix to blame), and the first, described
  int chart_reflex_corners = 0;
  std::string chart_reflex_corner;
  std::vector<int> split_moves;
  std::vector<Unsplit> unsplit;
  std::vector<char> strip_moved;

  // where the traced separatrices meet; per separatrix its meetings along it, (pos, (meeting,
  // side)), and the crossings the layout expects along it, (node, other separatrix)
  std::vector<Meeting> meetings;
  std::vector<std::vector<std::pair<Pos, std::pair<int, int>>>> along;
  std::vector<std::vector<std::pair<int, int>>> expect;

  std::string node_name(int layout_node) const;
  std::string sep_name(int s) const;

  // The route of separatrix s from its start through the waypoints (none: the straight segment)
  // to its end, every piece straight in the parametrization and traced exactly to its vertex (to
  // the boundary for a to_boundary separatrix); throws AlgorithmError when a piece fails. Sets the
  // separatrix's turns from its first and last pieces to the iso-line (e in the development).
  TracedLine trace_separatrix(int s, const std::vector<Waypoint>& way, const std::string& name);
  // the cones separatrix s's straight segment pa -> pb passes on the other side than the layout
  // has them (separatrix_routes.cpp); `wrong`, when given, gets the first five named
  std::vector<WrongCone> wrong_cones_of(int s, Vec2 pa, Vec2 pb, std::string* wrong) const;
  std::vector<Waypoint> with_wrong_cones_bent(int s, const std::vector<Waypoint>& way) const;
  // the direction of separatrix s leaving its start (at_start) or its end, in the chart of its face there
  Vec2 end_direction(int s, bool at_start) const;
  // separatrix u back on its route from before its ends were moved
  void restore_route(int u);
  // Ends at cones on strips of width 0 that share the cone's edge of UV length 0, moved apart
  // onto the strip's sides (strip_separation.h; straight routes only, recorded as strip moves);
  // false when none moves. strip_ends_stage.cpp.
  bool separate_strip_ends();

  // the cones of these separatrices bent where a corner is wide again (after their routes were
  // taken back), and the separatrices to take back with every other one redrawn by the same bends
  // (cone_bends.cpp)
  void bend_cones_of(const std::vector<int>& separatrices);
  std::vector<int> with_bend_groups(const std::vector<int>& separatrices) const;
  // the separatrices (with their bend groups) back on their routes from before their ends were
  // moved at a cone, and their cones bent where a corner is wide again (cone_bends.cpp)
  void take_back_splits(const std::vector<int>& separatrices);
  // every cone not bent yet bent where a corner is wide (after match_crossings); true when one was
  bool bend_wide_cones();

  [[noreturn]] static void fail(const std::string& message);

 private:
  // candidates: the separatrices that may end at v, in increasing order (separatrices_by_end)
  void split_strip_cone(int v, const std::vector<int>& candidates);
  // cone_bends.cpp: the separatrices round a cone redrawn where a corner there is too wide
  // (corner_bend.h), at most once per cone (bent_cones: the cones bent)
  // candidates: the separatrices that may end at v (separatrices_by_end), in increasing order;
  // null: every one
  bool bend_cone(int v, const std::vector<int>* candidates = nullptr);
  std::map<int, std::vector<int>> separatrices_by_end() const;
  std::map<int, char> bent_cones;
  std::map<int, std::vector<int>> bend_groups;  // per separatrix redrawn by a bend: all of that bend
};

}  // namespace tmq::embed
