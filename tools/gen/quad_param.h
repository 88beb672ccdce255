// The seamless map of a quad mesh: every quad a rectangle of its strips'
// widths, charts laid out face by face.
//
// layout_quad_charts places the quads by breadth-first search over the dual
// graph (quad 0 first, neighbours in halfedge order; every further connected
// component starts anew at the origin): the root keeps its own frame
// (a,b,c,d) -> (0,0),(w,0),(w,h),(0,h); each newly reached quad is rotated by
// quarter turns and translated so that the shared edge coincides exactly with
// its parent's. So the dual spanning tree edges carry the identity transition
// (a contiguous chart, like a real cut mesh) and the other edges carry a
// rotation + translation. All arithmetic is exact for dyadic widths.
#pragma once
#include <array>
#include <vector>

#include "formats/mesh.h"
#include "tools/gen/quad_mesh.h"

namespace tmq {

// Per quad the UVs of its 4 corners (same order as QuadMesh::quads).
// edge_length: per undirected edge (QuadTopology numbering), >= 0 (0: a strip of
// width 0, whose quads become segments: zero-area UV triangles), equal on
// opposite edges of every quad. Throws AlgorithmError if it is not.
std::vector<std::array<Vec2, 4>> layout_quad_charts(const QuadMesh& mesh,
                                                    const QuadTopology& topo,
                                                    const std::vector<double>& edge_length);

// Triangulates: quad q = (a,b,c,d) becomes faces 2q = (a,b,c) and 2q+1 =
// (a,c,d) -- or (b,c,d), (b,d,a) if a-c is already an edge (a quad edge or an
// earlier quad's diagonal: two quads sharing three vertices around a valence-2
// vertex) -- with the per-corner UVs of `charts` (if not empty) and the feature
// edges of the quad mesh.
TriMesh triangulate_quads(const QuadMesh& mesh,
                          const std::vector<std::array<Vec2, 4>>& charts);

}  // namespace tmq
