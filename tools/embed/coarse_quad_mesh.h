// The coarse quad mesh of a quantization (pipeline.md, "Embedding"): every
// T-mesh patch of quantized size Wq x Hq becomes Wq x Hq unit cells; the grid
// points on a patch side are the integer points of its arcs (an arc with q = 0
// is a single point); a union-find identifies the points that coincide (shared
// arcs, q = 0 arcs, the two long sides of a patch of quantized width or height
// 0). Cells remember their T-mesh patch, so that every halfedge carries the
// exact transition between the charts of the patches of its two cells (composed
// across the collapsed patches in between) and every path of cells has its
// parametric development.
#pragma once
#include <array>
#include <map>
#include <vector>

#include "formats/geometry.h"
#include "formats/tmesh.h"
#include "tools/embed/patch_frames.h"

namespace tmq::embed {

struct CoarseQuadMesh {
  struct Cell {
    int patch = -1;
    long i = 0, j = 0;           // position in the patch's quantized grid
    std::array<int, 4> v{};      // corners (i,j), (i+1,j), (i+1,j+1), (i,j+1): counter-clockwise
  };
  std::vector<Cell> cells;
  // Halfedge h = 4c + k runs from corner k to corner k+1 of cell c, in
  // direction k (0 +u, 1 +v, 2 -u, 3 -v) of the patch chart; the cell is on its left.
  std::vector<int> twin;               // -1 on the boundary
  std::vector<Transition> transition;  // chart of patch(cell(h)) -> chart of patch(cell(twin h))
  // The T-mesh arcs that transition[h] crosses, in order, as codes 2 * arc + from_left
  // (PatchFrames::across): entries crossed[crossed_start[h]] .. crossed[crossed_start[h + 1] - 1].
  std::vector<int> crossed_start, crossed;
  std::vector<int> boundary_arc;       // boundary halfedges: the T-mesh boundary arc it lies on, else -1
  int num_vertices = 0;
  std::vector<int> vertex_node;        // per vertex: smallest T-mesh node in it, or -1
  std::vector<int> vertex_singular;    // per vertex: its cone/corner node, or its feature node
                                       // (where a feature curve ends, turns or branches), or -1
  std::vector<char> vertex_feature_node;  // per vertex: vertex_singular is a feature node (a regular vertex)
  std::vector<char> feature_edge;      // per halfedge (both of an edge): on a T-mesh feature arc
  std::vector<int> valence;            // per vertex: incident cells
  std::vector<char> on_boundary;       // per vertex
  std::vector<int> vertex_halfedge;    // per vertex: an outgoing halfedge (boundary: the boundary one)
  std::vector<int> node_vertex;        // per T-mesh node: its vertex
  // Per singular vertex and each cell corner at it: the exact position of the
  // singularity in the chart of that cell's patch (indexed by halfedge 4c+k
  // leaving the vertex). Other entries are unset (NaN).
  std::vector<Vec2> singular_position;
  // How each of those positions was found: the code 2 * arc + left of an arc
  // the singularity is an end of (its position in that side's patch chart),
  // then the codes of the arcs crossed to reach the cell's patch.
  std::map<int, std::vector<int>> singular_chain;
  // Per arc and unit k (0..q-1, counted from the arc's `from`): a halfedge on
  // that unit segment and whether it runs along the arc (+) or against it.
  std::vector<std::vector<int>> unit_halfedge;
  std::vector<std::vector<char>> unit_forward;

  int num_cells() const { return static_cast<int>(cells.size()); }
  int from(int h) const { return cells[h / 4].v[h % 4]; }
  int to(int h) const { return cells[h / 4].v[(h + 1) % 4]; }
  static int next(int h) { return h - h % 4 + (h % 4 + 1) % 4; }
  static int prev(int h) { return h - h % 4 + (h % 4 + 3) % 4; }
  // Counter-clockwise next outgoing halfedge around from(h), -1 at the boundary.
  int rotate_ccw(int h) const { return twin[prev(h)]; }
};

// Builds the coarse quad mesh and checks it (exit 7, naming the element):
// manifold (every edge shared by at most two cells, consistent orientation,
// one fan per vertex), no two singular nodes merged, every cone/corner of the
// T-mesh a vertex of the same valence, every other vertex regular (4 cells
// inside, 2 on the boundary), the Euler characteristic of the T-mesh.
CoarseQuadMesh build_coarse_quad_mesh(const TMesh& t, const PatchFrames& frames);

}  // namespace tmq::embed
