// Separatrices relaxed on the surface for better quads (pipeline.md, route 2:
// "smoothing the paths afterwards, inside their corridors, never crossing,
// improves the quads without changing d"). The deviation d of a separatrix
// depends only on its end nodes and its homotopy class (paper Section 4), so
// an arc may run anywhere inside the union of its two patches:
//  1. the two patch maps side by side give the union (a disk) its joint
//     rectangle (W1 + W2) x H, the arc the straight line x = W1 in it;
//  2. the union's outer boundary stays where it is on that rectangle; its
//     inside, the arc's points too, takes the cotangent-harmonic map of the
//     3D triangles (the minimum of the Dirichlet energy, the most nearly
//     conformal map), or the first blend 1/2, 1/4, 1/8 of the way from the
//     current (injective) map towards it that keeps every triangle positive
//     (none: the arc is left as it is);
//  3. the arc is redrawn as the preimage of x = W1 under that map: a path
//     from node to node through the union's triangles, strictly inside the
//     union (the map is injective, the outer boundary meets x = W1 only at
//     the two nodes), so it keeps its homotopy class, its nodes and the order
//     of the arcs round them, and touches no other arc. It is written as the
//     input's chords between the points where that path crosses input edges
//     (mesh_split's form of an arc curve).
// relax_separatrices sweeps the arcs in passes; a pass is kept only if the
// quad mesh made from it (quad_pipeline.h) has a higher MSJ_avg and no lower
// msj_min at the same resolution and every check passes (the mesh splits into
// the layout's patches, no quad is inverted, every separatrix develops to its d).
#pragma once
#include <string>
#include <vector>

#include "formats/layout.h"
#include "formats/seamless.h"
#include "tools/embed/embed.h"
#include "tools/embed/mesh_split.h"
#include "tools/embed/patch_param.h"
#include "tools/embed/quad_pipeline.h"

namespace tmq::embed {

// Arc `arc`'s curve redrawn as above, from the patch maps params (one per layout patch, on the
// split mesh S of M along `curves`). False, with *why set, when the arc is left as it is: it is on
// the boundary or runs along a feature or boundary edge (those keep their place), one of its
// patches has it on a side of several arcs or touches itself or the other patch elsewhere, the
// map folds at every blend, or the new path would pass a mesh vertex.
bool relax_arc(const SeamlessMesh& M, const Layout& L, const SplitMesh& S, const std::vector<PatchParam>& params,
               const std::vector<ArcCurve>& curves, int arc, int k, ArcCurve* out, std::string* why = nullptr);

struct RelaxStats {
  int passes_tried = 0, passes_kept = 0;
  int arcs_moved = 0;      // arc redraws in the kept passes
  double msj_before = 0, msj_after = 0;
  double ms = 0;           // time of the relaxation, the rejected passes included
};

// Up to `passes` passes over the arcs (ascending, in batches of arcs with no patch in common,
// each batch on the maps of the last); a pass not kept is tried again twice without the arcs
// whose patches got worse quads, and ends the relaxation when it still is not kept. E, quads and
// stats become those of the last kept pass (unchanged when none is kept). `quads` and `stats`
// must be make_quad_mesh's on E.
void relax_separatrices(const SeamlessMesh& M, EmbedResult& E, const QuadOptions& options, int passes,
                        QuadOutputs& quads, QuadStats& stats, RelaxStats* relax = nullptr);

}  // namespace tmq::embed
