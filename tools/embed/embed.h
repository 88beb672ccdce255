// tmq-embed's algorithm (paper Section 6, route 1 of pipeline.md): the
// quantized T-mesh -> coarse quad mesh -> base complex (the conforming layout,
// combinatorially) -> every separatrix embedded as the straight segment in the
// input parametrization along its homotopy class (iso-line to the boundary;
// the boundary itself), traced exactly, or, when that segment passes cones on
// the wrong side, bent through a mesh vertex next to each of them -> the
// surface angle of every cone split among its patch corners (corner_split.h)
// -> convex patch corners at the cones -> regular nodes at the crossings, checked
// against the combinatorial layout -> the Layout (formats/layout.h).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "formats/layout.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/embed/line_tracer.h"
#include "tools/embed/quantized_layout.h"

namespace tmq::embed {

struct ChordRoutes;

struct EmbedOptions {
  double alpha = 0;  // the bound d_max must meet; 0: the T-mesh's alpha
  // Split the surface angle of the cones where a patch corner is wide (corner_split.h). Off by
  // default: tmq-quantize solve --mesh asks for the straight embedding, whose reflex corners it
  // separates (they also stand for strongly sheared patches, see its separation rows); tmq-embed
  // turns it on.
  bool split_corners = false;
  // The chord route (chord_route.h): every separatrix through the waypoints given for it there,
  // on the mesh given (the input with the route's grid points made vertices). Null: the straight
  // route (bent round cones where it must).
  const ChordRoutes* chords = nullptr;
  // run_embed (embed_run.h) only: the chord route at once, without the straight route first
  // (tmq-embed --chord-route).
  bool chord_route_only = false;
  // run_embed only: try the chord route where the straight route fails (tmq-quantize solve --mesh
  // stops trying it after 3 rounds it failed in, tools/quantize/quantize.cpp).
  bool chord_fallback = true;
};

struct EmbedStats {
  long cells = 0, coarse_vertices = 0;
  int separatrices = 0, nodes = 0, arcs = 0, patches = 0;
  int crossings = 0;
  int boundary_ends_moved = 0;  // to_boundary separatrices ending off their iso-line (boundary_end.h)
  int bent = 0;  // interior separatrices embedded by a bent route (no straight segment in their class)
  int split_ends = 0;  // separatrix ends moved onto another mesh edge at a cone to split its surface angle,
                       // and separatrices redrawn round a cone for that (corner_bend.h)
  // patch corners reflex on the surface even with both separatrices along their iso-lines (the
  // parametrization's own, no separatrix to blame: the quad check refuses their quads), and the
  // first described; checked by the straight embedding (cone_corners.cpp)
  int chart_reflex_corners = 0;
  std::string chart_reflex_corner;
  double d_max = 0, d_mean = 0;
  double combinatorial_ms = 0, embedding_ms = 0;
};

// A layout arc's curve on the mesh, for splitting the mesh along it.
struct ArcCurve {
  std::vector<CurvePoint> points;      // from the arc's `from` node to its `to` node
  std::vector<CurveSegment> segments;  // points.size() - 1 (boundary arcs: along edges)
};

struct EmbedResult {
  Layout layout;
  std::vector<ArcCurve> arc_curves;    // per layout arc
};

// Separatrices between two singularities that tmq-embed cannot embed: one
// that has no straight segment in its homotopy class, or those that make a
// patch corner at a cone or boundary corner reflex on the surface (wider than
// 180 degrees: no convex quad fits there), each time the one of the corner's
// two separatrices that deviates more. `separatrices` index the separatrices
// of build_base_complex on the same T-mesh; `reason` says which case, in a
// few words. tmq-quantize solve --mesh separates their ends and solves again
// (tools/quantize/separation.h).
struct SeparatrixError : AlgorithmError {
  std::vector<int> separatrices;
  std::string reason;
  SeparatrixError(const std::string& what, std::vector<int> s, std::string why)
      : AlgorithmError(what), separatrices(std::move(s)), reason(std::move(why)) {}
};

// Throws SeparatrixError for such separatrices, AlgorithmError naming the
// element when another check fails: the coarse quad mesh is not a valid quad
// mesh whose irregular vertices are exactly the cones and corners, a patch is
// not four-sided, a separatrix deviates more than alpha or cannot be embedded
// straight, or the embedded separatrices meet elsewhere than at the layout's
// nodes.
EmbedResult embed_layout(const TMesh& t, const SeamlessMesh& mesh, const EmbedOptions& options,
                         EmbedStats* stats = nullptr);
// The same on a layout already built from t (build_quantized_layout); it does
// not set stats->combinatorial_ms.
EmbedResult embed_layout(const TMesh& t, const QuantizedLayout& layout, const SeamlessMesh& mesh,
                         const EmbedOptions& options, EmbedStats* stats = nullptr);

}  // namespace tmq::embed
