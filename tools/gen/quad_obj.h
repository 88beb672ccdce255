// A pure quad mesh read from an OBJ file (`v x y z`, `f a b c d` with corners
// `v`, `v/vt`, `v/vt/vn`, `v//vn`, 1-based or negative = relative; every other
// line ignored), for `tmq-gen --from-quads`: the integer-grid map (or the
// random-width / zero-strip map) of any quad mesh, e.g. tmq-embed's own output.
#pragma once
#include <string>

#include "tools/gen/quad_mesh.h"

namespace tmq {

// Throws IoError (cannot read), ParseError (file:line: a bad number, index 0 or
// out of range), TopologyError (file:line: a face with other than 4 corners, a
// repeated vertex; or, naming the quads, a non-manifold or inconsistently
// oriented mesh), each naming the file.
QuadMesh read_quad_obj(const std::string& path);

}  // namespace tmq
