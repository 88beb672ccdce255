#include "tools/embed/vertex_wedges.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "formats/errors.h"

namespace tmq::embed {
namespace {

double angle_between(Vec3 a, Vec3 b) { return std::atan2(norm(cross(a, b)), dot(a, b)); }
double angle_between(Vec2 a, Vec2 b) { return std::atan2(std::fabs(cross(a, b)), dot(a, b)); }

struct Fan {
  std::vector<FanFace> faces;
  std::map<int, int> index_of;  // face -> index in faces
  double total3 = 0, total2 = 0;
};

Fan build_fan(const SeamlessMesh& M, int v) {
  Fan fan;
  fan.faces = vertex_fan(M, v, fan.total3, fan.total2);
  for (size_t i = 0; i < fan.faces.size(); ++i) fan.index_of[fan.faces[i].face] = static_cast<int>(i);
  return fan;
}

FanPosition position_of(const Fan& fan, int v, const CurveEnd& e) {
  auto it = fan.index_of.find(e.face);
  if (it == fan.index_of.end())
    throw AlgorithmError("curve " + std::to_string(e.id) + " does not leave mesh vertex " + std::to_string(v) +
                         " into a face at it (face " + std::to_string(e.face) + ")");
  const FanFace& F = fan.faces[it->second];
  if (cross(F.e1, F.e2) == 0 && !(e.surface.x == 0 && e.surface.y == 0 && e.surface.z == 0))
    return {F.surface0 + std::clamp(angle_between(F.E1, e.surface), 0.0, angle_between(F.E1, F.E2)), F.chart0};
  return {F.surface0 + surface_angle(F, e.direction),
          F.chart0 + (cross(F.e1, e.direction) == 0 ? 0 : angle_between(F.e1, e.direction))};
}

}  // namespace

std::vector<FanFace> vertex_fan(const SeamlessMesh& M, int v, double& total3, double& total2) {
  std::vector<FanFace> fan;
  total3 = total2 = 0;
  const int h0 = M.conn.vertex_halfedge[v];
  for (int h = h0, steps = 0; h >= 0 && steps <= M.num_faces(); ++steps) {
    FanFace F;
    F.face = h / 3, F.corner = h % 3;
    const auto& fv = M.mesh.faces[F.face];
    const int c = F.corner;
    F.E1 = M.mesh.positions[fv[(c + 1) % 3]] - M.mesh.positions[fv[c]];
    F.E2 = M.mesh.positions[fv[(c + 2) % 3]] - M.mesh.positions[fv[c]];
    F.e1 = M.uv(3 * F.face + (c + 1) % 3) - M.uv(h), F.e2 = M.uv(3 * F.face + (c + 2) % 3) - M.uv(h);
    F.chart0 = total2, F.surface0 = total3;
    F.chart = angle_between(F.e1, F.e2), F.surface = angle_between(F.E1, F.E2);
    total2 += F.chart, total3 += F.surface;
    fan.push_back(F);
    h = M.conn.twin[prev_halfedge(h)];
    if (h == h0) break;
  }
  return fan;
}

double surface_angle(const FanFace& F, Vec2 d) {
  const double det = cross(F.e1, F.e2);
  if (det == 0) {
    // a corner of angle 0 in the charts (a face of zero area, next to a strip of width 0): a
    // direction along its second edge (and not along its first, e.g. of UV length 0) is at the
    // corner's end on the surface, any other at its start
    auto along = [&](Vec2 e) { return !(e == Vec2{0, 0}) && cross(d, e) == 0 && dot(d, e) > 0; };
    return along(F.e2) && !along(F.e1) ? F.surface : 0;
  }
  const double a = std::max(0.0, cross(d, F.e2) / det), b = std::max(0.0, cross(F.e1, d) / det);
  if (b == 0) return 0;
  return angle_between(F.E1, a * F.E1 + b * F.E2);
}

std::vector<FanPosition> end_positions(const SeamlessMesh& M, int v, const std::vector<CurveEnd>& ends) {
  const Fan fan = build_fan(M, v);
  std::vector<FanPosition> out;
  for (const CurveEnd& e : ends) out.push_back(position_of(fan, v, e));
  return out;
}

std::vector<FanEdge> fan_edges(const SeamlessMesh& M, int v, double* total_surface, double* total_chart) {
  const Fan fan = build_fan(M, v);
  std::vector<FanEdge> out;
  for (const FanFace& F : fan.faces)
    out.push_back({M.mesh.faces[F.face][(F.corner + 1) % 3], F.face, {F.surface0, F.chart0}});
  if (M.conn.vertex_on_boundary[v] && !fan.faces.empty()) {
    const FanFace& F = fan.faces.back();
    out.push_back({M.mesh.faces[F.face][(F.corner + 2) % 3], F.face, {fan.total3, fan.total2}});
  }
  if (total_surface) *total_surface = fan.total3;
  if (total_chart) *total_chart = fan.total2;
  return out;
}

std::vector<VertexWedge> vertex_wedges(const SeamlessMesh& M, int v, const std::vector<CurveEnd>& ends) {
  const Fan F0 = build_fan(M, v);
  const std::vector<FanFace>& fan = F0.faces;
  const double total3 = F0.total3, total2 = F0.total2;
  const bool open = M.conn.vertex_on_boundary[v];
  // a position around the vertex in the charts -> on the surface
  auto surface_at = [&](double chart) {
    if (open) chart = std::clamp(chart, 0.0, total2);
    else chart = std::fmod(std::fmod(chart, total2) + total2, total2);
    size_t i = 0;
    while (i + 1 < fan.size() && chart > fan[i].chart0 + fan[i].chart) ++i;
    const FanFace& F = fan[i];
    const double phi = std::clamp(chart - F.chart0, 0.0, F.chart);
    const Vec2 u = (1 / norm(F.e1)) * F.e1, w{-u.v, u.u};  // the face's corner is counter-clockwise from e1
    return std::pair{chart, F.surface0 + surface_angle(F, std::cos(phi) * u + std::sin(phi) * w)};
  };
  struct At {
    double surface, chart, turned_surface, turned_chart;
    int id;
  };
  std::vector<At> at;
  for (const CurveEnd& e : ends) {
    const FanPosition p = position_of(F0, v, e);
    const auto [tc, ts] = surface_at(p.chart + e.turn);
    at.push_back(At{p.surface, p.chart, ts, tc, e.id});
  }
  std::stable_sort(at.begin(), at.end(), [](const At& x, const At& y) { return x.surface < y.surface; });
  constexpr double deg = 180 / M_PI;
  // the turned wedge differs from the wedge by the two turns (each well below half a turn round the
  // vertex): of the values its turned positions allow modulo the full angle, the nearest to the wedge
  auto nearest = [&](double x, double to, double period) {
    if (open) return x;
    return x + period * std::round((to - x) / period);
  };
  std::vector<VertexWedge> out;
  auto wedge = [&](const At& x, const At& y, bool wrap) {
    VertexWedge w{x.id, y.id, y.surface - x.surface, y.chart - x.chart, 0, 0};
    if (wrap) w.surface += total3, w.chart += total2;
    w.turned_surface = nearest(y.turned_surface - x.turned_surface, w.surface, total3);
    w.turned_chart = nearest(y.turned_chart - x.turned_chart, w.chart, total2);
    w.surface *= deg, w.chart *= deg, w.turned_surface *= deg, w.turned_chart *= deg;
    out.push_back(w);
  };
  if (open) {  // from the boundary through the ends to the boundary
    std::vector<At> seq;
    seq.push_back(At{0, 0, 0, 0, -1});
    seq.insert(seq.end(), at.begin(), at.end());
    seq.push_back(At{total3, total2, total3, total2, -1});
    for (size_t i = 0; i + 1 < seq.size(); ++i) {
      if ((seq[i].id < 0 || seq[i + 1].id < 0) && !(seq[i + 1].surface > seq[i].surface)) continue;  // an end along the boundary
      wedge(seq[i], seq[i + 1], false);
    }
    return out;
  }
  for (size_t i = 0; i < at.size(); ++i) wedge(at[i], at[(i + 1) % at.size()], i + 1 == at.size());
  return out;
}

}  // namespace tmq::embed
