#include "tools/param/cones.h"

#include <cmath>
#include <string>

#include "formats/errors.h"

namespace tmq {

namespace {
constexpr double kQuarter = M_PI / 2;
double jump_angle(const FaceFrames& frames, const Connectivity& conn,
                  const std::vector<double>& angle, int h) {
  const int t = conn.twin[h];
  return angle[face_of(t)] - angle[face_of(h)] - frames.transport_angle(h, conn.twin);
}
}  // namespace

int snap_quarter(double relative_angle) {
  const long k = std::lround(relative_angle / kQuarter);
  return static_cast<int>(((k % 4) + 4) % 4);
}

long period_jump(const FaceFrames& frames, const Connectivity& conn,
                 const std::vector<double>& angle, int h) {
  return std::lround(jump_angle(frames, conn, angle, h) / kQuarter);
}

double field_delta(const FaceFrames& frames, const Connectivity& conn,
                   const std::vector<double>& angle, int h) {
  const double x = jump_angle(frames, conn, angle, h);
  return x - kQuarter * static_cast<double>(std::lround(x / kQuarter));
}

long snap_halfedge(const FaceFrames& frames, const std::vector<double>& angle, int h) {
  return std::lround((frames.edge_angle[h] - angle[face_of(h)]) / kQuarter);
}

int sector_valence(const Connectivity& conn, const FaceFrames& frames,
                   const std::vector<double>& angle, int h0,
                   const std::function<bool(int edge)>& stop,
                   const std::function<long(int halfedge)>& snap, int* last) {
  // Unfold the sector: the start edge at angle 0, the field of its face at
  // phi0 relative to it, carried along with the deltas (psi), while the
  // integer jumps between the faces' own field representatives add up in jumps.
  const double phi0 = angle[face_of(h0)] - frames.edge_angle[h0];
  double sum_alpha = 0, psi = phi0;
  long jumps = 0;
  int h = h0, p = -1;
  for (int guard = 0; guard < 1 << 20; ++guard) {
    sum_alpha += frames.corner_angle[h];
    p = prev_halfedge(h);
    if (conn.twin[p] < 0 || stop(conn.edge_of[p])) break;
    psi += field_delta(frames, conn, angle, p);
    jumps += period_jump(frames, conn, angle, p);
    h = conn.twin[p];
  }
  if (last) *last = p;
  // snap() is only meaningful modulo 4 (a transferred snap may differ from the
  // face's own by whole turns): take the representative nearest to the real.
  auto nearest = [](long s, double real) {
    return s + 4 * std::lround((real - static_cast<double>(s)) / 4);
  };
  const long s0 = nearest(snap(h0), -phi0 / kQuarter);
  // The closing edge, outgoing from v: relative to its face's own field
  // (reversed halfedge p: +2) ...
  const long local = nearest(snap(p) + 2, (frames.edge_angle[p] + M_PI - angle[face_of(p)]) / kQuarter);
  // ... and relative to the unfolded field (whole turns from the 2 pi ambiguity).
  const double unfolded = (sum_alpha - psi) / kQuarter;
  const long m = std::lround((unfolded - static_cast<double>(local + jumps)) / 4);
  return static_cast<int>(local + jumps + 4 * m - s0);
}

ConeSet compute_cones(const TriMesh& mesh, const Connectivity& conn, const FaceFrames& frames,
                      const std::vector<double>& angle) {
  const int nv = mesh.num_vertices();
  ConeSet cs;
  cs.valence.assign(nv, 0);
  cs.is_cone.assign(nv, 0);
  int used_vertices = 0;
  auto never = [](int) { return false; };
  auto snap = [&](int h) { return snap_halfedge(frames, angle, h); };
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
      cs.valence[v] = sector_valence(conn, frames, angle, start, never, snap);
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
