// Wavefront OBJ for triangle meshes with per-corner UVs and feature edges,
// and the extension-dispatching mesh reader (.obj / .off / .ply).
// The conventions accepted are specified in formats/FORMATS.md ("OBJ").
#pragma once
#include <iosfwd>
#include <string>

#include "formats/mesh.h"

namespace tmq {

struct ObjReadOptions {
  bool weld = true;  // merge vertices with exactly equal positions (cut meshes)
};

// Parses OBJ text. `file_name` is used in messages and stored in mesh.source.
// Reads `v x y z` (extra fields ignored), `vt u v` (extra ignored), `f` with
// corners `v`, `v/vt`, `v/vt/vn`, `v//vn` (1-based or negative = relative),
// `l a b c ...` (feature edges: consecutive pairs); ignores `vn`, `vp`, `g`,
// `o`, `s`, `usemtl`, `mtllib` and any other keyword; `#` starts a comment.
// Output: positions, faces, uvs (3 per face, from the corners' vt, or empty
// when no face has vt), feature_edges, face_line / feature_line (1-based
// source lines), welded_vertices.
// Throws ParseError (file:line) for syntax errors, non-finite numbers, index
// 0 or out of range; TopologyError (file:line) "not a triangle mesh" for a
// face with other than 3 corners; ParametrizationError "missing UVs" listing
// faces when some faces have vt and others do not, or a face mixes both.
TriMesh read_obj(const std::string& text, const std::string& file_name,
                 const ObjReadOptions& options = {});

struct MeshReadOptions {
  bool weld = true;  // merge vertices with exactly equal positions
};

// Reads a mesh file, format chosen by extension (.obj, .off, .ply; case-
// insensitive). "-" reads OBJ from stdin. An unknown extension: the content
// decides ("ply" magic, an OFF header, otherwise OBJ). Throws IoError when the
// file cannot be read, and the readers' errors.
TriMesh read_mesh_file(const std::string& path, const MeshReadOptions& options = {});

struct ObjWriteOptions {
  bool write_uvs = true;            // when the mesh has UVs: vt lines and f v/vt
  bool share_identical_uvs = false; // false: one vt per corner (vt index = corner+1);
                                    // true: exactly equal UVs share one vt line
  bool write_feature_edges = true;  // one `l a b` line per feature edge
  std::string comment;              // written as leading "# " lines (may contain \n)
};

// Writes `v x y z`, `vt u v`, `f a/ta b/tb c/tc` (or `f a b c` without UVs),
// `l a b`, all indices 1-based, reals via format_double (shortest round trip).
void write_obj(std::ostream& out, const TriMesh& mesh, const ObjWriteOptions& options = {});

}  // namespace tmq
