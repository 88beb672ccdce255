// Writers of tmq-embed's geometric outputs (formats/FORMATS.md, "tmq-embed
// outputs"): the layout curves as OBJ `l` polylines, one group per arc; the
// quad mesh as OBJ with one group per patch; the split triangle mesh as ASCII
// PLY with a colour per patch.
#pragma once
#include <array>
#include <iosfwd>

#include "formats/layout.h"
#include "tools/embed/mesh_split.h"
#include "tools/embed/quad_sampling.h"

namespace tmq::embed {

// `v x y z` for every polyline point (shared end nodes written once), then per
// arc `g arc_<id>` and `l i j ...` (1-based).
void write_curves_obj(std::ostream& out, const Layout& layout);

// `v x y z`, then per patch `g patch_<id>` and its quads `f a b c d` (1-based, ccw).
void write_quads_obj(std::ostream& out, const QuadMesh& quads);

// ASCII PLY: vertex x y z (double), face vertex_indices + red green blue (uchar),
// the colour a function of the patch id only.
void write_split_ply(std::ostream& out, const SplitMesh& split);
std::array<int, 3> patch_colour(int patch);

}  // namespace tmq::embed
