// OFF (Object File Format) for plain triangle meshes (no UVs).
// Accepted: a header keyword OFF, optionally with the prefixes ST / C / N
// (STOFF, COFF, NOFF, CNOFF, ...: the extra per-vertex fields are ignored),
// optionally followed on the same line by the counts; then "#V #F #E";
// #V lines "x y z [extra ignored]"; #F lines "n i0 .. i(n-1) [colour ignored]"
// with 0-based indices. `#` starts a comment. See formats/FORMATS.md.
#pragma once
#include <iosfwd>
#include <string>

#include "formats/mesh.h"

namespace tmq {

// True when the first token of `text` (after comments) is an OFF header keyword.
bool looks_like_off(const std::string& text);

// Parses OFF text (no welding: read_mesh_file welds). Throws ParseError
// (file:line) on syntax errors, non-finite numbers and out-of-range indices,
// TopologyError (file:line) "not a triangle mesh" for a face with n != 3.
TriMesh read_off(const std::string& text, const std::string& file_name);

// Writes "OFF", "#V #F 0", the vertices and "3 a b c" faces (reals via
// format_double). UVs and feature edges are not representable and dropped.
void write_off(std::ostream& out, const TriMesh& mesh);

}  // namespace tmq
