// tmq-embed's whole run on one input: the layout (embed.h) and, when asked,
// its quad mesh (quad_pipeline.h). Where the input's triangles near a cone
// are as large as the layout's patches, the corner split has no mesh edge to
// move a separatrix onto; then the run is repeated on the input subdivided
// (subdivide.h: the same parametrization, vertices twice as close), up to
// kMaxSubdivisions times (each level has four times the faces). Where that
// fails too, the layout is embedded by the chord route (chord_route.h: every
// separatrix a chain of straight chords of the T-mesh patches, on the input
// with their ends made vertices), which needs no straight segment in any
// separatrix's homotopy class. Where that fails too and some cone has another singular vertex too
// close for its corner bend's disk (cone_rings.h), the edges at such cones are split near them
// and the chord route is tried again with those points made vertices as well. Every route's polylines are checked to be in the layout's
// homotopy classes (their developed d equal to the layout's). The layout is always given on the input mesh.
#pragma once
#include <string>

#include "tools/embed/embed.h"
#include "tools/embed/quad_pipeline.h"
#include "tools/embed/separatrix_relax.h"

namespace tmq::embed {

constexpr int kMaxSubdivisions = 1;
// Every route's layout is checked: every separatrix's polyline but the boundary's, developed
// through the parametrization's transitions, must have the layout's d (0 for one to the boundary)
// within this many degrees (tmq-metrics layout's default tolerance); else that route fails
// (AlgorithmError naming the separatrix) and the next one is tried.
constexpr double kHomotopyTolerance = 1e-6;

// Throws AlgorithmError naming the first separatrix whose polyline (boundary separatrices aside)
// does not develop to the layout's d within kHomotopyTolerance on `mesh`.
void check_homotopy(const SeamlessMesh& mesh, const Layout& layout);
// The same for the chord route's result, where a separatrix to the boundary may end off its
// iso-line on its boundary arc: its measured d (at most alpha, else AlgorithmError) is stored in
// `layout` (d and du dv) and counted in `moved` (embed_run.cpp says why).
void check_chord_homotopy(const SeamlessMesh& mesh, Layout& layout, int* moved);

struct EmbedRun {
  EmbedResult embedded;   // its layout on the input mesh (its arc curves on the mesh used)
  QuadOutputs quads;      // empty unless asked
  EmbedStats stats;
  QuadStats quad_stats;
  RelaxStats relax;       // the separatrix relaxation (separatrix_relax.h; quads only)
  int subdivisions = 0;   // times the input was subdivided
  std::string subdivided_because;  // the error on the input, when subdivided
  bool chord_route = false;        // embedded by the chord route (chord_route.h)
  long chord_points = 0;           // its grid points inserted into the input
  std::string chord_because;       // the errors of the straight route, when it was used
  bool chord_ends_along = false;   // its second choice of the nodes' points (ChordChoice::ends_along)
  bool chord_turns = false;        // its third (ChordChoice::turns, node_turns.h)
  long ring_points = 0;            // points put on the edges at close cones (cone_rings.h)
  std::string quads_failed;        // QuadOptions::keep_layout: why no route gave the quad mesh
                                   // (quads empty; the rest as a run without quads gives it)
  std::string ring_because;        // the errors of every other route, when the straight route on
                                   // the input with those points made vertices was used (the last)
};

// quad_options null: no quad mesh. The quad density options refer to the
// input (the default: about half as many quads as the input has triangles).
// Throws AlgorithmError with the errors on the input, on the finest mesh, of
// the chord route and, where cones are close, of the chord route and the straight route with the
// edges at them split (cone_rings.h) when none of them gives the layout (and its quads); a separatrix deviating more than alpha is
// thrown as it is, not retried. With QuadOptions::keep_layout, where only the quads failed on some
// route, the first such route's layout is returned instead (quads_failed: that error): what a run
// without quads returns, the routes being tried in the same order.
EmbedRun run_embed(const TMesh& t, const SeamlessMesh& mesh, const EmbedOptions& options,
                   const QuadOptions* quad_options);

}  // namespace tmq::embed
