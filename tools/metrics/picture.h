// The pictures a person opens (issue 6): scenes for render.h.
//  - layout_scene: the conforming layout on the surface (paper, Figure 5):
//    the quad mesh's patches (`g patch_<id>` groups) in distinct colours
//    (adjacent patches differ), or without a quad mesh the input surface
//    coloured per pixel by the regions the layout's curves cut it into
//    (Scene::colour_regions); the layout arcs (separatrices) as dark curves;
//    cones and boundary
//    corners as discs coloured by valence, with a legend.
//  - tmesh_scene: the T-mesh over the input surface (paper, Figure 2): every
//    arc as a curve (motorcycle arcs dark blue, boundary and feature arcs black;
//    in a quantized T-mesh arcs with q = 0 red), cones by valence, T-junctions
//    as small dots.
#pragma once
#include <string>

#include "formats/layout.h"
#include "formats/mesh.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/metrics/quad_quality.h"
#include "tools/metrics/render.h"

namespace tmq {

struct PictureOptions {
  std::string title;          // first caption line (empty: none)
  bool quad_edges = false;    // layout: draw the quad mesh's edges as thin lines
  bool tjunctions = true;     // T-mesh: mark T-junction nodes
  double curve_width = 2.2;   // pixels of the final image
  double marker_radius = 5;   // pixels of the final image
};

// `quads` and `surface` may be null (at least one is needed for a surface;
// without either, only the curves and markers are drawn).
Scene layout_scene(const Layout& layout, const PolygonMesh* quads, const TriMesh* surface, const PictureOptions& opt);

Scene tmesh_scene(const TMesh& t, const SeamlessMesh& mesh, const PictureOptions& opt);

}  // namespace tmq
