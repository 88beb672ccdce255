#include "tools/repair/eigen_config.h"  // before Eigen: keep first
#include "tools/repair/realign.h"

#include <cmath>
#include <string>

#include "formats/connectivity.h"
#include "formats/errors.h"
#include "formats/text_io.h"
#include "formats/timing.h"
#include "tools/param/cones.h"
#include "tools/param/field_solve.h"
#include "tools/param/frames.h"

namespace tmq::repair {

std::vector<Vec2> realign_boundary(const SeamlessMesh& M, RealignReport& report,
                                   const RealignOptions& options) {
  const auto t0 = Clock::now();
  const TriMesh& mesh = M.mesh;
  const Connectivity& conn = M.conn;
  report.misaligned_before = static_cast<int>(M.report.unaligned_edges.size());
  report.misalignment_before = M.report.max_boundary_misalignment;
  report.misalignment_ratio_before = M.report.max_boundary_misalignment_ratio;
  report.uv_extent = M.report.uv_extent;
  const int ncomp = face_components(mesh, conn, nullptr);
  if (ncomp != 1)
    throw ParametrizationError(
        "the boundary is not on iso-lines (" + std::to_string(report.misaligned_before) +
            " edges) and the mesh has " + std::to_string(ncomp) +
            " connected components: re-aligning works on one component only; re-parametrize the mesh "
            "(tmq-param), or pass --no-align; nothing written",
        mesh.source);
  const FaceFrames frames = compute_face_frames(mesh);
  std::vector<double> angle = field_of_uv_map(frames, mesh.uvs);
  // Folded and zero-area UV triangles have no direction of their own: theirs is
  // carried in from a neighbour through the transition (period jump exact,
  // no turn against transport), breadth-first from the faces with a positive
  // area, in face order.
  const int nf = mesh.num_faces();
  std::vector<char> known(nf, 1);
  for (int f : M.folded_faces) known[f] = 0;
  for (int f : M.degenerate_faces) known[f] = 0;
  std::vector<int> queue;
  for (int f = 0; f < nf; ++f)
    if (known[f]) queue.push_back(f);
  if (queue.empty())
    throw ParametrizationError("cannot re-align the boundary: no UV triangle has a positive area; nothing written",
                               mesh.source);
  for (size_t i = 0; i < queue.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const int h = 3 * queue[i] + k, t = conn.twin[h];
      if (t < 0 || known[face_of(t)]) continue;
      const int f = face_of(t);
      angle[f] = wrap_angle(angle[queue[i]] + frames.transport_angle(h, conn.twin) -
                            M_PI / 2 * static_cast<double>(M.transition[h].r));
      known[f] = 1;
      queue.push_back(f);
    }
  std::vector<char> unreliable(mesh.num_vertices(), 0);  // a vertex of such a triangle
  for (int f : M.folded_faces)
    for (int v : mesh.faces[f]) unreliable[v] = 1;
  for (int f : M.degenerate_faces)
    for (int v : mesh.faces[f]) unreliable[v] = 1;
  // 1. the field's period jumps are the input's transitions
  for (int h = 0; h < 3 * mesh.num_faces(); ++h) {
    const int t = conn.twin[h];
    if (t < 0 || t < h) continue;
    const long p = period_jump(frames, conn, angle, h);
    if (((p + M.transition[h].r) % 4 + 4) % 4 != 0)
      throw ParametrizationError(
          "cannot re-align the boundary: across edge " + std::to_string(conn.edge_of[h]) + " (between " +
              mesh.describe_face(face_of(h)) + " and " + mesh.describe_face(face_of(t)) +
              ") the direction of grad u turns by " + std::to_string(p) +
              " quarter turns (rounded) where the input's transition turns by " +
              std::to_string((4 - M.transition[h].r) % 4) +
              ": the map turns by 45 degrees or more between the two faces, so a field made of it "
              "would not keep the input's cones; re-parametrize the mesh (tmq-param), or pass "
              "--no-align; nothing written",
          mesh.source);
  }
  // 2 + 3. snap, solve at the input's scale
  double uv_area = 0, area = 0;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Vec2 a = mesh.uvs[3 * f], b = mesh.uvs[3 * f + 1], c = mesh.uvs[3 * f + 2];
    uv_area += 0.5 * std::fabs(cross(b - a, c - a));
    area += frames.area[f];
  }
  if (!(uv_area > 0) || !(area > 0))
    throw ParametrizationError("cannot re-align the boundary: the UV map has no area; nothing written",
                               mesh.source);
  report.h = std::sqrt(uv_area / area);
  FieldSolveOptions fo;
  fo.stiffening_rounds = options.stiffening_rounds;
  FieldSolveResult r = solve_on_field(mesh, conn, frames, angle, M.edge_is_feature, report.h, fo);
  // the input's cones, with the input's valences
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (conn.vertex_halfedge[v] < 0 || conn.vertex_on_boundary[v]) continue;
    // (where a folded or zero-area triangle spoils the UV angle sum, the
    // transitions, kept exactly, fix the valence modulo 4)
    if (!unreliable[v] && r.cones.valence[v] != M.vertex_valence[v])
      throw ParametrizationError(
          "cannot re-align the boundary: vertex " + std::to_string(v) + " has valence " +
              std::to_string(r.cones.valence[v]) + " in the field of the input's map but its UV angle sum is " +
              std::to_string(M.vertex_valence[v]) +
              " quarter turns (folded triangles around it?); re-parametrize the mesh (tmq-param), or pass "
              "--no-align; nothing written",
          mesh.source);
    report.cones += r.cones.valence[v] != 4;
  }
  report.iso_edges = r.solver.num_iso_edges;
  report.released_features = static_cast<int>(r.relaxed.released.size());
  report.turned_edges = static_cast<int>(r.relaxed.turned.size());
  report.cusps = r.relaxed.cusps;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    if (conn.vertex_halfedge[v] < 0 || !conn.vertex_on_boundary[v]) continue;
    int valence = 0;
    for (int k : sector_valences(conn, frames, angle, r.relaxed.snaps, r.relaxed.edge_is_iso, v)) valence += k;
    report.corners += valence != 2;
  }
  report.iso_residual = r.iso_residual;
  report.exact = r.exact;
  report.flips = static_cast<int>(r.flipped.size());
  report.flips_per_round = r.flips_per_round;
  report.ms = ms_since(t0);
  return std::move(r.corner_uv);
}

}  // namespace tmq::repair
