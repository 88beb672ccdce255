// Polar coordinates of the chart round a cone (for corner_bend.h): the fan of
// the cone (vertex_wedges.h: per face its corner, its two edges there in the chart and in 3D,
// its start position round the cone on the surface and in the chart), the
// faces round it developed into the fan faces' charts with the polar angle
// lifted along the development, and straight walks from the cone in a given
// chart direction. Inside a disk round the cone that holds no other singular
// vertex a point has one polar position (r, phi): chart distance r from the
// cone, chart angle phi round it in [0, total chart angle).
#pragma once
#include <map>
#include <vector>

#include "formats/geometry.h"
#include "formats/seamless.h"
#include "tools/embed/vertex_wedges.h"

namespace tmq::embed {

// surface angle alpha from E1 (inside F's corner) -> its chart angle from e1
double chart_angle(const FanFace& F, double alpha);

// A point on the mesh: its face, its position in that face's chart, and t (the caller's parameter).
struct ConeSample {
  double t = 0;
  int face = -1;
  Vec2 uv;
};

// A crossing this close (edge parameter) to a mesh vertex is refused.
constexpr double kVertexGap = 1e-7;

class ConeDisk {
 public:
  ConeDisk(const SeamlessMesh& mesh, int v) : M(mesh), v_(v) { fan_ = vertex_fan(mesh, v, total3_, total2_); }

  const SeamlessMesh& M;
  double total3() const { return total3_; }
  double total2() const { return total2_; }
  const std::vector<FanFace>& fan() const { return fan_; }
  int fan_index(int face) const;         // -1: not a face of the fan
  int fan_at_chart(double phi) const;    // the fan face holding chart angle phi
  double surface_to_chart(double sigma) const;  // surface position round the cone -> chart position

  // every face with a vertex closer than `limit` to the cone, developed into a fan face's chart
  // (only where the straight ray from the cone reaches the face's centre; developed further only
  // from faces without singular or boundary vertices)
  void develop(double limit);
  // polar coordinates of a point of face f (uv in its chart); false when f is not developed
  bool polar(int f, Vec2 uv, double& r, double& phi) const;
  // the distance from the cone to the chord a-b of face f (1e300 when f is not developed)
  double chord_distance(int f, Vec2 a, Vec2 b) const;
  // the developed vertices closer than r to the cone (not the cone): all regular and interior, and
  // no feature edge at any of them
  bool clean(double r) const;
  // the chart distance from the cone to the nearest developed vertex that is not (1e300: none)
  double clean_radius() const;
  // The point at chart distance r from the cone along chart angle phi; false when the straight walk
  // there leaves through the boundary or passes a singular vertex (a regular vertex it passes
  // through, as along the grid lines of an integer-grid map, it walks on from, into the face whose
  // corner holds its direction).
  bool walk(double phi, double r, ConeSample& out) const;

 private:
  // a developed face: the fan face whose chart it is developed into, that map, and the polar angle
  // of its centre (lifted: continued along the development, not wrapped)
  struct Developed {
    int fan = -1;
    Transition to_fan;
    double ref = 0;
  };
  Vec2 cone_uv(int i) const { return M.uv(3 * fan_[i].face + fan_[i].corner); }
  // the polar angle of q (from the cone, in fan face i's chart), up to whole turns of the plane
  double raw_angle(int i, Vec2 q) const { return fan_[i].chart0 + std::atan2(cross(fan_[i].e1, q), dot(fan_[i].e1, q)); }
  bool pass_vertex(int& f, int c, Vec2& q, Vec2& p, int& only) const;
  static double unwrap(double a, double near) { return a + 2 * M_PI * std::round((near - a) / (2 * M_PI)); }
  int v_;
  std::vector<FanFace> fan_;
  double total3_ = 0, total2_ = 0;
  std::map<int, Developed> dev_;
};

}  // namespace tmq::embed
