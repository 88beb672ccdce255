// PLY (Stanford polygon format) reader for plain triangle meshes:
// `format ascii 1.0`, `binary_little_endian 1.0` and `binary_big_endian 1.0`;
// element `vertex` with properties x y z (others ignored), element `face`
// with a list property `vertex_indices` (or `vertex_index`); other elements
// and properties are skipped. See formats/FORMATS.md.
#pragma once
#include <string>

#include "formats/mesh.h"

namespace tmq {

// Parses PLY bytes (no welding: read_mesh_file welds). Throws ParseError
// (file:line for ascii) on malformed headers/data, non-finite coordinates,
// out-of-range indices; TopologyError "not a triangle mesh" for a face with
// other than 3 corners.
TriMesh read_ply(const std::string& bytes, const std::string& file_name);

}  // namespace tmq
