// Writers of tmq-embed's geometric outputs (formats/FORMATS.md, "tmq-embed
// outputs"): the layout curves as OBJ `l` polylines, one group per arc.
#pragma once
#include <iosfwd>

#include "formats/layout.h"

namespace tmq::embed {

// `v x y z` for every polyline point (shared end nodes written once), then per
// arc `g arc_<id>` and `l i j ...` (1-based).
void write_curves_obj(std::ostream& out, const Layout& layout);

}  // namespace tmq::embed
