// Polygon meshes from OBJ (the layout-aligned quad mesh that tmq-embed writes,
// with `g patch_<id>` groups) and the element quality the paper's Table 1
// reports: MSJ_avg, the mean over quads of the minimum scaled Jacobian of the
// quad's four corners, measured in 3D.
//
// Scaled Jacobian of quad corner i (corners q0..q3 in order):
//   e1 = q[i+1] - q[i], e2 = q[i-1] - q[i],  n = unit((q2 - q0) x (q3 - q1)),
//   SJ_i = ((e1 x e2) . n) / (|e1| |e2|)     in [-1, 1]; 1 for a rectangle.
// n is the quad's own normal (cross product of its diagonals), so a planar
// convex quad has every SJ_i > 0, a non-convex or self-intersecting one has
// some SJ_i <= 0 (inverted), and a quad with a zero-length edge gets 0.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "formats/geometry.h"

namespace tmq {

struct PolygonMesh {
  std::string source;
  std::vector<Vec3> positions;
  std::vector<std::vector<int>> faces;   // 0-based vertex indices, any size >= 3
  std::vector<int> face_group;           // per face: index into groups, -1 = none
  std::vector<std::string> groups;       // `g` names in order of first use
  std::vector<long> face_line;           // source line per face
};

// Reads `v`, `f` (corners v, v/vt, v/vt/vn, v//vn; negative = relative) and
// `g NAME` lines; every other keyword is ignored. Throws ParseError (file:line)
// for bad numbers and indices, faces with fewer than 3 corners.
PolygonMesh read_polygon_obj(const std::string& text, const std::string& file_name);

// Minimum scaled Jacobian over the four corners (see above).
double quad_min_scaled_jacobian(const std::array<Vec3, 4>& q);

struct QuadQuality {
  long quads = 0;              // faces with 4 corners
  long other_faces = 0;        // faces with another number of corners (not measured)
  double msj_avg = 0;          // mean of the per-quad minimum (0 when there are no quads)
  double msj_min = 0;          // the smallest per-quad minimum
  int worst_face = -1;         // the face of msj_min
  long inverted = 0;           // quads whose minimum is <= 0
  std::vector<int> inverted_faces;  // up to 10 of them
};
QuadQuality measure_quads(const PolygonMesh& mesh);

}  // namespace tmq
