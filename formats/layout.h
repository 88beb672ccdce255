// The conforming quad layout on the surface, as written by tmq-embed (paper,
// Section 6): nodes (cones, boundary corners, regular crossings of
// separatrices, T-points where a separatrix meets the boundary), arcs (pieces
// of separatrices between consecutive nodes, each a polyline on the mesh),
// separatrices (maximal straight curves from a singularity to a singularity or
// to the boundary, with their deviation d from the iso-lines), and patches
// (four sides of arcs, integer size W x H in units of the quantization).
// Text format: formats/FORMATS.md, section "Layout".
#pragma once
#include <array>
#include <iosfwd>
#include <string>
#include <vector>

#include "formats/geometry.h"

namespace tmq {

enum class LayoutNodeKind : char {
  cone,      // interior singularity (valence != 4), a mesh vertex
  corner,    // boundary corner (boundary valence != 2), a mesh vertex
  crossing,  // two separatrices cross (valence 4)
  boundary,  // a separatrix meets the boundary (valence 3)
};

enum class SeparatrixKind : char {
  interior,     // straight segment in the parametrization between two singularities
  to_boundary,  // iso-line from a singularity to the boundary (d = 0)
  boundary,     // along the mesh boundary, corner to corner (or a whole loop)
};

// A point on the surface: mesh face, barycentric coordinates, 3D position.
struct SurfacePoint {
  int face = -1;
  std::array<double, 3> bary{};
  Vec3 x;
};

struct LayoutNode {
  LayoutNodeKind kind = LayoutNodeKind::crossing;
  int valence = 4;     // incident arcs (cones/corners: their valence)
  int vertex = -1;     // mesh vertex for cones and corners, else -1
  SurfacePoint at;
};

struct LayoutArc {
  int from = -1, to = -1;   // nodes
  int separatrix = -1;      // the separatrix it is a piece of
  long length = 0;          // quantized length (edges of the coarse quad mesh), >= 1
  std::vector<SurfacePoint> polyline;  // from `from` to `to`, first/last = the nodes
};

struct LayoutSeparatrix {
  SeparatrixKind kind = SeparatrixKind::interior;
  int from = -1, to = -1;   // nodes (to == from for a closed boundary loop)
  double d = 0;             // deviation in degrees: atan(|minor| / |major|) of its
                            // parametric displacement (0 for to_boundary / boundary)
  Vec2 displacement;        // parametric displacement in the chart at `from`, along its
                            // direction's frame (major along +u); (0,0) when undefined
  std::vector<int> arcs;    // in order from `from`
};

// A half-arc: arc traversed forward (from -> to) or backward.
struct LayoutHalfArc {
  int arc = -1;
  bool forward = true;
};

struct LayoutPatch {
  long width = 0, height = 0;            // W (sides 0, 2) and H (sides 1, 3), in cells
  std::array<int, 4> corners{};          // corner nodes: side k starts at corners[k]
  std::array<std::vector<LayoutHalfArc>, 4> sides;  // counter-clockwise, patch on the left
};

struct Layout {
  std::string tmesh;        // the quantized T-mesh file (as given)
  std::string input;        // the seamless mesh file (as given)
  int mesh_vertices = 0, mesh_faces = 0;
  double alpha = 0;         // degrees: the T-mesh's bound
  std::vector<LayoutNode> nodes;
  std::vector<LayoutSeparatrix> separatrices;
  std::vector<LayoutArc> arcs;
  std::vector<LayoutPatch> patches;

  double d_max() const;
  double d_mean() const;   // over interior separatrices (0 if there are none)
};

// Text I/O. The reader checks indices, that arcs chain between their nodes,
// separatrices' arcs chain, and every patch boundary closes through its
// corners; throws ParseError with file:line (or naming the element).
void write_layout(std::ostream& out, const Layout& layout);
Layout read_layout(const std::string& text, const std::string& file_name);
void check_layout(const Layout& layout);  // throws AlgorithmError naming the element

const char* to_string(LayoutNodeKind k);
const char* to_string(SeparatrixKind k);

}  // namespace tmq
