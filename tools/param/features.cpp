#include "tools/param/features.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "formats/errors.h"

namespace tmq {

std::vector<char> detect_feature_edges(const TriMesh& mesh, const Connectivity& conn,
                                       const FaceFrames& frames, const FeatureOptions& options) {
  const int ne = conn.num_edges();
  std::vector<char> feature(ne, 0);
  if (options.feature_angle_deg > 0) {
    const double cos_limit = std::cos(options.feature_angle_deg * M_PI / 180.0);
    for (int e = 0; e < ne; ++e) {
      const int h = conn.edge_halfedge[e];
      if (conn.twin[h] < 0) continue;
      const double c = dot(frames.normal[face_of(h)], frames.normal[face_of(conn.twin[h])]);
      if (c < cos_limit) feature[e] = 1;
    }
  }
  if (options.use_feature_lines && !mesh.feature_edges.empty()) {
    std::unordered_map<long long, int> edge_by_pair;
    const long long nv = mesh.num_vertices();
    for (int e = 0; e < ne; ++e) {
      const int h = conn.edge_halfedge[e];
      const int a = mesh.faces[face_of(h)][h % 3], b = mesh.faces[face_of(h)][(h % 3 + 1) % 3];
      edge_by_pair[std::min(a, b) * nv + std::max(a, b)] = e;
    }
    for (size_t i = 0; i < mesh.feature_edges.size(); ++i) {
      const int a = mesh.feature_edges[i][0], b = mesh.feature_edges[i][1];
      auto it = edge_by_pair.find(std::min(a, b) * nv + std::max(a, b));
      if (it == edge_by_pair.end()) {
        const long line = i < mesh.feature_line.size() ? mesh.feature_line[i] : 0;
        throw ParseError("feature edge " + std::to_string(a) + "-" + std::to_string(b) +
                             " (an `l` line) is not an edge of the mesh; `l` lines must "
                             "follow mesh edges",
                         mesh.source, line);
      }
      if (conn.twin[conn.edge_halfedge[it->second]] >= 0) feature[it->second] = 1;
    }
  }
  return feature;
}

FieldConstraints alignment_constraints(const TriMesh& mesh, const Connectivity& conn,
                                       const FaceFrames& frames,
                                       const std::vector<char>& edge_is_feature) {
  const int nf = mesh.num_faces();
  FieldConstraints c;
  c.fixed.assign(nf, 0);
  c.angle.assign(nf, 0.0);
  c.primary_halfedge.assign(nf, -1);
  for (int f = 0; f < nf; ++f) {
    double longest = -1;
    for (int k = 0; k < 3; ++k) {
      const int h = 3 * f + k;
      if (conn.twin[h] >= 0 && !edge_is_feature[conn.edge_of[h]]) continue;
      const Vec2 d = frames.corner_xy[f][(k + 1) % 3] - frames.corner_xy[f][k];
      const double len = norm(d);
      if (len > longest) longest = len, c.primary_halfedge[f] = h;
    }
    if (c.primary_halfedge[f] < 0) continue;
    c.fixed[f] = 1;
    ++c.num_fixed;
    c.angle[f] = frames.edge_angle[c.primary_halfedge[f]];
  }
  return c;
}

}  // namespace tmq
