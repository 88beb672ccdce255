// From the embedded layout to the layout-aligned quad mesh: split the mesh
// along the arcs (mesh_split), map every patch onto its W x H rectangle
// (patch_param), sample k x k quads per unit (quad_sampling), mend inverted ones
// by moving their corners on the surface (quad_mend), write the 3 quads of a
// fold block at every cone of valence 1 (fold_block), and check that no
// quad is inverted (scaled Jacobian > 0 at every corner, in 3D).
#pragma once
#include <string>

#include "tools/embed/embed.h"
#include "tools/embed/mesh_split.h"
#include "tools/embed/quad_layout_param.h"
#include "tools/embed/quad_sampling.h"

namespace tmq::embed {

// The diagonal of the mesh's bounding box (3D; 0 for no vertex): tmq-embed --edge-length P%
// takes P % of it (1 %: about the density of the paper's depicted layout-aligned quad meshes,
// whose MSJ_avg its tables give, 10^4 quads on each of its models whatever their tessellation).
double bounding_box_diagonal(const SeamlessMesh& mesh);

// The most quads tmq-embed writes (a work and memory bound: about 2 GB of
// quad mesh); a density asking for more is a usage error (exit 2).
constexpr double kMaxQuads = 20e6;

struct QuadOptions {
  long target_quads = 0;     // > 0: choose k for about this many quads
  double edge_length = 0;    // > 0: choose k for about this 3D edge length
  // neither: about half as many quads as the input has triangles
  // the patch maps: optimized over the whole layout (quad_layout_param.h), else
  // each patch's own mean-value map with the arcs spread by their UV arc length
  bool optimize_param = true;
  // its energy's weights (quad_layout_param.h: the patch's aspect, reweightings; tmq-embed
  // --param-reweights)
  LayoutParamEnergy param_energy;
  // run_embed only: passes of the separatrix relaxation (separatrix_relax.h) after the quad
  // mesh; 0: the separatrices stay as embedded (tmq-embed --relax-passes)
  int relax_passes = 0;
  // run_embed only: where no route gives the quad mesh but one gives the layout, the first such
  // route's layout without quads (EmbedRun::quads_failed), not the error (tmq-embed --keep-layout)
  bool keep_layout = false;
};

struct QuadStats {
  int k = 0;                   // the resolution used (samples per unit)
  int k_asked = 0;             // the one the options asked for (k > k_asked: raised, see below)
  std::string raised_because;  // when raised: the inverted quad at k_asked
  long quads = 0, vertices = 0, split_faces = 0;
  double msj_avg = 0, msj_min = 0;
  int flipped_triangles = 0;   // triangles of the patch maps with area <= 0 (expected 0)
  long param_unknowns = 0;     // of the layout's optimized parametrization (0: not optimized)
  int param_arcs_blended = 0, param_patches_blended = 0;  // see LayoutParamStats
  int param_reweights = 0;     // reweightings of its energy done (LayoutParamStats)
  int param_weighted_kept = -1;  // 1: the weighted energy's map kept, 0: the plain Dirichlet one's (see below), -1: not asked
  double param_orthogonality = 0;  // its grid orthogonality (LayoutParamStats; 0: not optimized)
  int inverted_sampled = 0;    // at k: quads inverted as sampled, before mend_quads (quad_mend.h)
  int mended_vertices = 0;     // at k: vertices mend_quads moved to mend them
  int fold_blocks = 0;         // blocks of 3 quads at interior nodes of valence 1 (fold_block.h)
  double split_ms = 0, param_ms = 0, sample_ms = 0;
};

struct QuadOutputs {
  SplitMesh split;
  QuadMesh quads;
};

// The resolution k (samples per unit) comes from the options; quads inverted as
// sampled are mended on the surface first (quad_mend.h); when a quad is still
// inverted at it, the next finer resolutions are tried, up to
// k + max(k, kMaxExtraResolution) (a coarse quad spanning a strongly curved or
// distorted part of a patch can be non-convex where finer ones are not).
// At a cone of valence 1 the 2 x 2 cells of the patch's corner are written as a
// fold block (fold_block.h; k at least fold_min_resolution).
// Throws AlgorithmError naming the quad, its patch and cell, and the patch's
// corner angles when a quad is inverted at all of them.
constexpr int kMaxExtraResolution = 4;
// The layout's optimized map with the weighted energy (quad_layout_param.h) is compared with the
// plain Dirichlet energy's by their quads at the asked resolution: it is kept when its MSJ_avg is
// higher, it inverts no quad the other does not, and its msj_min is at least this share of the
// other's (the weights can bunch an arc's samples next to a wide cone corner); else the plain one.
constexpr double kWeightedMinShare = 0.5;
QuadOutputs make_quad_mesh(const SeamlessMesh& mesh, const EmbedResult& embedded, const QuadOptions& options,
                           QuadStats* stats = nullptr);

}  // namespace tmq::embed
