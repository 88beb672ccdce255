// Cone alignment (issue 14, an experiment; tmq-param --align-cones DEG):
// after the seamless solve, pairs of cones (a, b) where an iso-line leaving
// cone a passes cone b closely are made to share that iso-line exactly, so
// that the separatrix between them has deviation 0 at any alpha.
//
// Finding the pairs (find_cone_alignments): from the faces of each cone a,
// a Dijkstra search over faces (UV length between face centroids, through
// the shared edge's midpoint, in each face's chart) up to 1.5 * max_along,
// carrying each face's chart into the chart of the face of a where the search
// started (the cut edges' rotations and translations, measured on the
// solution). At a face with a corner at another cone b, b's uv carried into
// a's chart is d = uv_b - uv_a: the larger coordinate of d is `along`, the
// other `across`. A candidate has 0 < |along| <= max_along and
// atan(|across| / |along|) <= max_angle. Candidates are chosen greedily by
// the smallest |across| (ties: smaller |along|, then cone ids), at most one
// per direction of a cone (the quarter turn of d at a, and of -d at b,
// counted round the cone's fan in UV angle) and one per pair of cones.
//
// Each chosen pair is an exact row of the seamless solver (AlignmentRow in
// seamless_solve.h): coordinate `across` of b carried along the same face
// path equals a's. Coefficients 0, +-1: the output stays exact.
#pragma once
#include <vector>

#include "formats/mesh.h"
#include "tools/param/comb.h"
#include "tools/param/cut_graph.h"
#include "tools/param/seamless_solve.h"

namespace tmq {

struct ConeAlignOptions {
  double max_angle_deg = 0;  // theta; 0 = off
  double max_along = 8;      // largest |along|, UV units (target edge lengths)
};

struct ConeAlignment {
  int cone_a = -1, cone_b = -1;  // vertices
  double across = 0, along = 0;  // d in a's chart, before the alignment
  int direction_a = 0, direction_b = 0;  // quarter turns round each cone's fan
  AlignmentRow row;
};

// Per cone vertex the quarter turn of direction `d` (in the chart of corner c
// of vertex v) counted from the first edge of v's fan (cut_graph.h
// vertex_fan), mod the vertex's UV valence.
int cone_direction(const TriMesh& mesh, const Connectivity& conn, const Wedges& wedges,
                   const std::vector<Vec2>& uv, int corner, Vec2 d);

// The uv of row.corner_b carried along row.crossings into the chart of
// face(row.corner_a), minus the uv of row.corner_a (the transitions measured
// on the solution's shared edges). After a solve with the row, its
// coordinate row.axis is 0.
Vec2 carried_offset(const Connectivity& conn, const CombedField& combed, const Wedges& wedges,
                    const std::vector<Vec2>& uv, const AlignmentRow& row);

// Input: one connected closed or open mesh with its solution (uv per wedge),
// the combed field (chart rotations), per vertex is_cone. Output: the chosen
// pairs, in the greedy order. Deterministic.
std::vector<ConeAlignment> find_cone_alignments(const TriMesh& mesh, const Connectivity& conn,
                                                const CombedField& combed, const Wedges& wedges,
                                                const std::vector<Vec2>& uv,
                                                const std::vector<char>& is_cone,
                                                const ConeAlignOptions& options);

}  // namespace tmq
