// The angles of the patch corners at a singular vertex of the layout: the
// wedges between consecutive curves leaving a mesh vertex, measured on the
// surface (3D, through each triangle's linear map) and in the parametrization
// (the charts). A patch corner wider than 180 degrees on the surface is
// reflex: no convex quad fits there, whatever map the patch gets.
#pragma once
#include <vector>

#include "formats/geometry.h"
#include "formats/seamless.h"

namespace tmq::embed {

// A curve leaving the vertex: into `face` (a face at the vertex) along
// `direction` (in that face's chart, inside the face's corner or along one of
// its two edges there). `turn` (radians, counter-clockwise in the charts) is
// a second direction for the same curve, measured from this one around the
// vertex: for a separatrix, minus its deviation gives its iso-line. `id` is
// the caller's name for the curve. In a face whose corner at the vertex has
// no angle in the charts (zero area: a strip of width 0) the chart direction
// does not say where the curve runs on the surface: `surface`, when not zero,
// is its 3D direction there (a chord of that face, strip_separation.h).
struct CurveEnd {
  int id = -1;
  int face = -1;
  Vec2 direction;
  double turn = 0;
  Vec3 surface{0, 0, 0};
};

// The wedge from curve end `from` counter-clockwise to `to` (ids of CurveEnd,
// -1 for the mesh boundary at a boundary vertex), in degrees: between the
// directions, and between the turned directions (`turned_*`).
struct VertexWedge {
  int from = -1, to = -1;
  double surface = 0, chart = 0;
  double turned_surface = 0, turned_chart = 0;
};

// All wedges around vertex v between the given ends (ordered by their
// directions), counter-clockwise: at an interior vertex one per end
// (cyclically), at a boundary vertex also from the boundary to the first end
// and from the last end to the boundary, unless that wedge is empty (an end
// along the boundary). Turned directions are clamped to the fan of a boundary
// vertex. Throws AlgorithmError when an end's face is not at v.
std::vector<VertexWedge> vertex_wedges(const SeamlessMesh& mesh, int v, const std::vector<CurveEnd>& ends);

// A position round vertex v: radians counter-clockwise from the first edge of
// its fan (the one of mesh.conn.vertex_halfedge[v]), on the surface and in the
// charts.
struct FanPosition {
  double surface = 0, chart = 0;
};
// The positions of the given ends (as vertex_wedges measures them; turns not used).
std::vector<FanPosition> end_positions(const SeamlessMesh& mesh, int v, const std::vector<CurveEnd>& ends);

// The fan of vertex v, counter-clockwise from its first halfedge
// (mesh.conn.vertex_halfedge[v]): per face its corner at v, its two edges there
// in the chart and in 3D, where it starts round v and its angle, in the chart
// and on the surface (radians).
struct FanFace {
  int face = -1, corner = -1;
  Vec2 e1, e2;
  Vec3 E1, E2;
  double chart0 = 0, chart = 0, surface0 = 0, surface = 0;
};
// The fan and its total angles (radians) on the surface and in the charts.
std::vector<FanFace> vertex_fan(const SeamlessMesh& mesh, int v, double& total_surface, double& total_chart);
// Chart direction d (inside F's corner) -> its angle from E1 on the surface. In a corner of angle 0
// in the charts (a face of zero area): the corner's whole surface angle for d along its second edge
// (and not along its first, as when the first has UV length 0), else 0.
double surface_angle(const FanFace& F, Vec2 d);

// An edge leaving v: its other vertex, a face at v that has it as its first
// edge there counter-clockwise (the last edge of an open fan: as its second),
// and its position round v.
struct FanEdge {
  int vertex = -1, face = -1;
  FanPosition at;
};
// Every edge leaving v, counter-clockwise; the totals of the fan's angles (radians).
std::vector<FanEdge> fan_edges(const SeamlessMesh& mesh, int v, double* total_surface = nullptr,
                               double* total_chart = nullptr);

}  // namespace tmq::embed
