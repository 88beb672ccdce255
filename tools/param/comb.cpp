#include "tools/param/comb.h"

#include <cmath>
#include <string>

#include "formats/errors.h"

namespace tmq {

CombedField comb_field(const TriMesh& mesh, const Connectivity& conn, const FaceFrames& frames,
                       const std::vector<double>& field_angle, const CutGraph& cut) {
  const int nf = mesh.num_faces();
  const double quarter = M_PI / 2;
  CombedField c;
  c.angle = field_angle;
  for (int f : cut.face_order) {
    const int hp = cut.parent_halfedge[f];
    if (hp < 0) continue;
    const int parent = face_of(conn.twin[hp]);
    // transported parent direction, in f's frame
    const double target = c.angle[parent] + frames.transport_angle(conn.twin[hp], conn.twin);
    c.angle[f] = field_angle[f] + quarter * std::round((target - field_angle[f]) / quarter);
  }
  c.rotation.assign(3 * nf, 0);
  for (int h = 0; h < 3 * nf; ++h) {
    const int t = conn.twin[h];
    if (t < 0) continue;
    const double x = c.angle[face_of(t)] - c.angle[face_of(h)] - frames.transport_angle(h, conn.twin);
    const long p = std::lround(x / quarter);
    const int jump = static_cast<int>(((p % 4) + 4) % 4);
    if (!cut.edge_is_cut[conn.edge_of[h]]) {
      if (jump != 0)
        throw AlgorithmError("comb: uncut edge " + std::to_string(conn.edge_of[h]) +
                                 " keeps a period jump of " + std::to_string(jump) +
                                 " (internal error)",
                             mesh.source);
      continue;
    }
    c.rotation[h] = (4 - jump) % 4;
  }
  for (size_t i = 0; i < cut.chains.size(); ++i) {
    const auto& hs = cut.chains[i].halfedges;
    for (int h : hs)
      if (c.rotation[h] != c.rotation[hs[0]])
        throw AlgorithmError("comb: the rotation along cut chain " + std::to_string(i) +
                                 " is not constant (internal error)",
                             mesh.source);
  }
  return c;
}

}  // namespace tmq
