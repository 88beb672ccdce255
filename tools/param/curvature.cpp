#include "tools/param/curvature.h"

#include "tools/param/geodesic_ball.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <queue>
#include <utility>

namespace tmq {

namespace {
using Sym3 = std::array<double, 6>;  // xx, xy, xz, yy, yz, zz
void add_outer(Sym3& t, Vec3 e, double s) {
  t[0] += s * e.x * e.x;
  t[1] += s * e.x * e.y;
  t[2] += s * e.x * e.z;
  t[3] += s * e.y * e.y;
  t[4] += s * e.y * e.z;
  t[5] += s * e.z * e.z;
}
double quad(const Sym3& t, Vec3 a, Vec3 b) {
  return a.x * (t[0] * b.x + t[1] * b.y + t[2] * b.z) +
         a.y * (t[1] * b.x + t[3] * b.y + t[4] * b.z) +
         a.z * (t[2] * b.x + t[4] * b.y + t[5] * b.z);
}
// Replaces every vertex's tensor and area by the sums over the vertices within
// geodesic distance `radius` (Dijkstra along edges; the vertex itself always).
void average_over_balls(const TriMesh& mesh, const Connectivity& conn, double radius,
                        std::vector<Sym3>& vt, std::vector<double>& varea) {
  const int nv = mesh.num_vertices();
  EdgeBalls balls(mesh, conn);
  std::vector<Sym3> out(nv, Sym3{0, 0, 0, 0, 0, 0});
  std::vector<double> out_area(nv, 0.0);
  for (int v = 0; v < nv; ++v) {
    if (balls.isolated(v)) continue;
    balls.visit(v, radius, [&](int u, double) {
      for (int i = 0; i < 6; ++i) out[v][i] += vt[u][i];
      out_area[v] += varea[u];
    });
  }
  vt = std::move(out);
  varea = std::move(out_area);
}

}  // namespace

std::vector<std::complex<double>> principal_direction_field(const TriMesh& mesh,
                                                            const Connectivity& conn,
                                                            const FaceFrames& frames,
                                                            const CurvatureOptions& options) {
  const int nf = mesh.num_faces(), nv = mesh.num_vertices();
  std::vector<Sym3> vt(nv, Sym3{0, 0, 0, 0, 0, 0});
  std::vector<double> varea(nv, 0.0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) varea[mesh.faces[f][k]] += frames.area[f] / 3;
  for (int e = 0; e < conn.num_edges(); ++e) {
    const int h = conn.edge_halfedge[e];
    const int t = conn.twin[h];
    if (t < 0) continue;
    const int f = face_of(h), g = face_of(t);
    const int a = mesh.faces[f][h % 3], b = mesh.faces[f][(h % 3 + 1) % 3];
    const int opp = mesh.faces[g][(t % 3 + 2) % 3];
    Vec3 d = mesh.positions[b] - mesh.positions[a];
    const double len = norm(d);
    d = (1.0 / len) * d;
    double c = std::clamp(dot(frames.normal[f], frames.normal[g]), -1.0, 1.0);
    double beta = std::acos(c);
    if (dot(frames.normal[f], mesh.positions[opp] - mesh.positions[a]) > 0) beta = -beta;
    add_outer(vt[a], d, 0.5 * beta * len);
    add_outer(vt[b], d, 0.5 * beta * len);
  }
  if (options.radius > 0) average_over_balls(mesh, conn, options.radius, vt, varea);
  std::vector<std::complex<double>> q(nf);
  double sum_abs = 0, sum_area = 0;
  for (int f = 0; f < nf; ++f) {
    Sym3 t{0, 0, 0, 0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.faces[f][k];
      const double w = varea[v] > 0 ? 1.0 / varea[v] : 0.0;
      for (int i = 0; i < 6; ++i) t[i] += w * vt[v][i] / 3;
    }
    const double s11 = quad(t, frames.e1[f], frames.e1[f]);
    const double s12 = quad(t, frames.e1[f], frames.e2[f]);
    const double s22 = quad(t, frames.e2[f], frames.e2[f]);
    const double aniso = std::hypot(s11 - s22, 2 * s12);
    const double phi = 0.5 * std::atan2(2 * s12, s11 - s22);
    const double weight = options.exponent == 1 ? aniso : std::pow(aniso, options.exponent);
    q[f] = std::polar(weight, 4 * phi);
    sum_abs += frames.area[f] * weight;
    sum_area += frames.area[f];
  }
  if (sum_abs > 0)
    for (auto& x : q) x *= sum_area / sum_abs;
  return q;
}

}  // namespace tmq
