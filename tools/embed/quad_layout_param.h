// A parametrization of the whole layout optimized for the quads (the paper
// samples its quads from "an optimized harmonic parametrization" of the layout
// patches, [LCBK19] 6.2), built on the per-patch maps of patch_param:
//  1. one global solve of the 3D Dirichlet (cotangent) energy of all patch maps
//     together: every vertex inside a patch has two coordinates in its patch's
//     rectangle, every vertex inside an arc one parameter r along the arc, shared
//     by the arc's two patches (so the quad samples on the arc stay common and
//     the quads conforming), nodes fixed at the rectangle corners and T-junction
//     points. A map onto a fixed rectangle has Dirichlet energy >= twice its
//     area, equal for a conformal map, so the minimum is the most nearly angle-
//     preserving way to spread every arc's points (the input chart's arc length
//     decides nothing any more); only what the surface forces remains.
//  2. every arc takes the solve's parameters where they keep its points in order
//     along it, else the nearest blend towards its parametric (UV) arc length
//     that does (at worst the latter itself);
//  3. every patch takes the solve's map (its arcs' parameters as taken in 2)
//     where all its triangles are positive; else it is mapped again by
//     parametrize_patch (mean-value weights of the chart with the arcs' new
//     parameters on its sides: the boundary on the convex rectangle in order,
//     injective by Tutte/Floater) and its inside moves from there towards the
//     solve's by 1/2, 1/4, ..., 1/128 of the way, the first that leaves every
//     triangle positive (none: the mean-value map itself).
// So the result is injective whenever the input maps are; the arcs themselves
// (the separatrices on the surface) do not move.
//
// The energy of 1. is weighted per triangle, s |grad u|^2 + |grad v|^2 / s (the
// Dirichlet energy of (sqrt(s) u, v / sqrt(s))), which is least for a map that is
// conformal up to a stretch along the rectangle's axes, so that only the angle
// between the u- and v-lines costs, not the ratio of their spacings (a quad's
// scaled Jacobian is the sine of its corner's angle; its aspect ratio does not
// count). The unweighted energy (s = 1) also pulls every patch towards squares
// of the surface: a patch whose sides are twice as long along u as along v on the
// surface is pulled towards the wrong aspect, and between patches that disagree
// it pays for it with sheared grids. s starts at the patch's aspect (its 3D
// length per unit along u over that along v, from its sides); each reweighting
// moves every triangle's s halfway (geometrically) to its solved map's own
// |grad v| / |grad u| (within a factor kMaxReweight of the patch's aspect) and
// solves again. Measured (issue #14, FORMATS.md): MSJ_avg rocker arm at 15 degrees
// 0.947 -> 0.955 with the patch aspect, 0.960 with one reweighting.
#pragma once
#include <memory>
#include <vector>

#include "formats/layout.h"
#include "tools/embed/mesh_split.h"
#include "tools/embed/patch_param.h"

namespace tmq::embed {

// The weights of the energy (above).
struct LayoutParamEnergy {
  bool patch_aspect = true;      // false: s = 1 to start with (the plain Dirichlet energy)
  int reweights = 1;             // reweightings after the first solve (each one more solve)
};
constexpr int kMaxReweights = 5;
constexpr double kMaxReweight = 2;

struct LayoutParamStats {
  long unknowns = 0;             // of the global solve
  int reweights = 0;             // reweightings done
  int arcs_blended = 0;          // arcs whose solved parameters were blended back to keep their order
  int patches_blended = 0;       // patches mapped again (the solve's map had a triangle <= 0)
  int patches_kept = 0;          // of those, patches that kept the mean-value map
  // the final maps' grid orthogonality: the area-weighted mean over their triangles of the sine
  // of the angle between the u- and the v-lines on the surface (what MSJ_avg tends to as the quads
  // get finer; 1 for a map conformal up to an axis stretch)
  double orthogonality = 0;
};

// charts.arc_length becomes the optimized parameter of every arc (0 .. 1 along
// it, the convention of SplitCharts) and params the patch maps it gives.
// Throws AlgorithmError as parametrize_patch does, or when the solve fails.
void optimize_layout_param(const SplitMesh& split, SplitCharts& charts, const Layout& layout,
                           std::vector<PatchParam>& params, LayoutParamStats* stats = nullptr,
                           const LayoutParamEnergy& energy = {});

// The same, for several energies from the same starting maps: the global solve's unknowns, its
// matrix's pattern (and each term's entry in it) and the symbolic analysis of its factorization are
// made once, by the constructor, from the starting maps; each run assembles and factors only the
// values. run(charts, params, ...) with charts and params equal to the constructor's gives the same
// bits as optimize_layout_param on them (make_quad_mesh solves the weighted and the plain energy).
class LayoutParamSolver {
 public:
  // split and layout must outlive the solver
  LayoutParamSolver(const SplitMesh& split, const SplitCharts& charts, const Layout& layout,
                    const std::vector<PatchParam>& params);
  ~LayoutParamSolver();
  LayoutParamSolver(const LayoutParamSolver&) = delete;
  LayoutParamSolver& operator=(const LayoutParamSolver&) = delete;
  void run(SplitCharts& charts, std::vector<PatchParam>& params, LayoutParamStats* stats = nullptr,
           const LayoutParamEnergy& energy = {});

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tmq::embed
