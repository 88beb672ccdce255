#include "tools/param/cones.h"

#include <cmath>
#include <string>

#include "formats/errors.h"

namespace tmq {

namespace {
constexpr double kQuarter = M_PI / 2;
double reduce_quarter(double a) {  // to (-pi/4, pi/4]
  return a - kQuarter * std::round(a / kQuarter);
}
}  // namespace

int snap_quarter(double relative_angle) {
  const long k = std::lround(relative_angle / kQuarter);
  return static_cast<int>(((k % 4) + 4) % 4);
}

double field_delta(const FaceFrames& frames, const Connectivity& conn,
                   const std::vector<double>& angle, int h) {
  const int t = conn.twin[h];
  return reduce_quarter(angle[face_of(t)] - angle[face_of(h)] - frames.transport_angle(h, conn.twin));
}

ConeSet compute_cones(const TriMesh& mesh, const Connectivity& conn, const FaceFrames& frames,
                      const std::vector<double>& angle) {
  const int nv = mesh.num_vertices();
  ConeSet cs;
  cs.valence.assign(nv, 0);
  cs.is_cone.assign(nv, 0);
  int used_vertices = 0;
  for (int v = 0; v < nv; ++v) {
    const int start = conn.vertex_halfedge[v];
    if (start < 0) continue;
    ++used_vertices;
    if (!conn.vertex_on_boundary[v]) {
      double sum_alpha = 0, sum_delta = 0;
      int h = start;
      do {
        sum_alpha += frames.corner_angle[h];
        // from face(h) across edge prev(h) into the next face of the fan
        const int p = prev_halfedge(h);
        sum_delta += field_delta(frames, conn, angle, p);
        h = conn.twin[p];
      } while (h != start);
      const double idx = (2 * M_PI - sum_alpha + sum_delta) / kQuarter;
      const double r = std::round(idx);
      cs.max_index_deviation = std::max(cs.max_index_deviation, std::fabs(idx - r));
      if (std::fabs(idx - r) > 1e-6)
        throw AlgorithmError("cross field: the index of vertex " + std::to_string(v) + " is " +
                                 std::to_string(idx) +
                                 " quarter turns, not an integer (internal sign error)",
                             mesh.source);
      cs.valence[v] = 4 - static_cast<int>(r);
      if (cs.valence[v] != 4) cs.is_cone[v] = 1, ++cs.num_cones;
      cs.index_sum += 4 - cs.valence[v];
    } else {
      // Unfold the fan around v: the first boundary edge (start, outgoing) is at
      // unfolded angle 0; the field of the first face at phi0 relative to it.
      int h = start;
      const int f0 = face_of(h);
      const double phi0 = angle[f0] - frames.edge_angle[h];
      double sum_alpha = 0, psi = phi0;
      int last = h;
      while (true) {
        sum_alpha += frames.corner_angle[h];
        last = h;
        const int p = prev_halfedge(h);
        if (conn.twin[p] < 0) break;
        psi += field_delta(frames, conn, angle, p);
        h = conn.twin[p];
      }
      (void)last;
      // Edge directions relative to the (continuously unfolded) field.
      const double a0 = -phi0;
      const double am = sum_alpha - psi;
      const long k0 = std::lround(a0 / kQuarter);
      const long km = std::lround(am / kQuarter);
      cs.valence[v] = static_cast<int>(km - k0);
      if (cs.valence[v] != 2) ++cs.num_boundary_corners;
      cs.index_sum += 2 - cs.valence[v];
    }
  }
  const int chi = used_vertices - conn.num_edges() + mesh.num_faces();
  cs.euler_characteristic = chi;
  if (cs.index_sum != 4 * chi)
    throw AlgorithmError("cross field: Poincare-Hopf fails: the cone indices sum to " +
                             std::to_string(cs.index_sum) + " quarter turns, expected 4 chi = " +
                             std::to_string(4 * chi) + " (internal error)",
                         mesh.source);
  return cs;
}

}  // namespace tmq
