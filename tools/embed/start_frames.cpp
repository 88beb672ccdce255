#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "formats/errors.h"
#include "tools/embed/embed_stages.h"

namespace tmq::embed {
namespace {

[[noreturn]] void fail(const std::string& m) { throw AlgorithmError(m); }

}  // namespace

StartFrames find_start_frames(const TMesh& t, const CoarseQuadMesh& cq, const SeamlessMesh& M) {
  struct Direction {
    int face = -1, dir = 0;
    double angle_in_face = 0;  // signed angle from the face's first edge at the vertex
    int out_halfedge = -1;     // coarse halfedge of its first positive unit, leaving the node (or -1)
  };
  StartFrames res;
  std::map<int, StartFrame>& start_frame = res.frame;
  std::map<int, double>& start_angle = res.angle;
  std::vector<std::vector<int>> leaving(t.nodes.size()), arriving(t.nodes.size());
  for (size_t a = 0; a < t.arcs.size(); ++a) {
    leaving[t.arcs[a].from].push_back(static_cast<int>(a));
    if (t.traces[t.arcs[a].trace].kind != TraceKind::motorcycle) arriving[t.arcs[a].to].push_back(static_cast<int>(a));
  }
  auto dir_of = [](Vec2 v) { return v.u > 0 ? 0 : v.v > 0 ? 1 : v.u < 0 ? 2 : 3; };
  for (int cv = 0; cv < cq.num_vertices; ++cv) {
    const int n = cq.vertex_singular[cv];
    if (n < 0) continue;
    const int mv = t.nodes[n].vertex;
    std::map<int, std::pair<double, Vec2>> face_angle;  // face -> (angle at its first edge, first edge)
    double total = 0;
    {
      // round the UV point of the node, as tmq-trace starts its traces: across a UV edge of
      // length 0 (a strip of width 0) on round the vertex at its other end, in the same face
      // (zero_uv_edges.h); corners with such an edge span no angle in the chart
      const int h0 = M.conn.vertex_halfedge[mv];
      int h = h0;
      double acc = 0;
      for (int steps = 0; steps < 4 * M.num_faces() + 1000 && h >= 0; ++steps) {
        const int f = h / 3, c = h % 3;
        const Vec2 e1 = M.uv(3 * f + (c + 1) % 3) - M.uv(h), e2 = M.uv(3 * f + (c + 2) % 3) - M.uv(h);
        if (!(e1 == Vec2{} || e2 == Vec2{})) {
          face_angle[f] = {acc, e1};
          acc += angle_of(e1, e2);
        }
        const int p = prev_halfedge(h);
        h = M.uv(p) == M.uv(h) ? p : M.conn.twin[p];
        if (h == h0) break;
      }
      total = acc;
    }
    const bool open_fan = M.conn.vertex_on_boundary[mv];
    std::vector<std::pair<double, Direction>> sorted;
    auto add_direction = [&](int face, int dir, int out_h) {
      auto it = face_angle.find(face);
      if (it == face_angle.end()) fail("a T-mesh arc at node " + std::to_string(n) + " does not start in a face of its vertex");
      // the start face is next to the direction (symbolic perturbation), not always around it
      Direction d{face, dir, signed_angle(it->second.second, direction_vector(dir)), out_h};
      double theta = it->second.first + d.angle_in_face;
      if (!open_fan) theta = std::fmod(theta + 2 * total, total);
      sorted.push_back({theta, d});
    };
    auto leaving_unit = [&](int a, long k, bool toward_from) {  // coarse halfedge of unit k, leaving the node
      int h = cq.unit_halfedge[a][k];
      const bool along = cq.unit_forward[a][k];
      return (along != toward_from) ? h : cq.twin[h];
    };
    for (int a : leaving[n]) {
      const TTrace& tr = t.traces[t.arcs[a].trace];
      int out_h = -1;
      auto it = std::find(tr.arcs.begin(), tr.arcs.end(), a);
      for (; it != tr.arcs.end(); ++it)
        if (t.arcs[*it].q > 0) { out_h = leaving_unit(*it, 0, false); break; }
      add_direction(t.arcs[a].face, t.arcs[a].dir, out_h);
    }
    for (int a : arriving[n]) {
      const TArc& arc = t.arcs[a];
      if (arc.path.empty()) continue;
      const int h = arc.path.back();  // the last mesh edge it runs along, ending at the node
      const int f = h / 3;
      if (M.mesh.faces[f][(h % 3 + 1) % 3] != mv) continue;
      const TTrace& tr = t.traces[arc.trace];
      int out_h = -1;
      auto it = std::find(tr.arcs.rbegin(), tr.arcs.rend(), a);
      for (; it != tr.arcs.rend(); ++it)
        if (t.arcs[*it].q > 0) { out_h = leaving_unit(*it, t.arcs[*it].q - 1, true); break; }
      add_direction(f, dir_of(M.uv(h) - M.uv(3 * f + (h % 3 + 1) % 3)), out_h);
    }
    std::stable_sort(sorted.begin(), sorted.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::vector<int> out;  // outgoing coarse halfedges ccw
    for (int c = 0, h = cq.vertex_halfedge[cv]; c < cq.valence[cv] && h >= 0; ++c, h = cq.rotate_ccw(h)) out.push_back(h);
    const int k = static_cast<int>(out.size());
    const bool corner = cq.on_boundary[cv];
    int shift = 0;
    if (!corner) {
      if (static_cast<int>(sorted.size()) != k)
        fail("cone node " + std::to_string(n) + " has " + std::to_string(sorted.size()) + " T-mesh directions but " +
             std::to_string(k) + " edges in the coarse quad mesh");
      int found = -1;
      for (int j = 0; j < k; ++j) {
        const int h = sorted[j].second.out_halfedge;
        auto pos = std::find(out.begin(), out.end(), h);
        if (h < 0 || pos == out.end()) continue;
        int sh = ((static_cast<int>(pos - out.begin()) - j) % k + k) % k;
        if (found >= 0 && sh != found)
          fail("cone node " + std::to_string(n) + ": its traces and its coarse quad mesh edges are in different cyclic orders");
        found = sh;
      }
      if (found < 0) fail("cone node " + std::to_string(n) + ": no trace of it has a positive arc, its separatrices cannot be oriented");
      shift = found;
    }
    for (int i = 0; i < k; ++i) {
      int j;
      if (corner) {
        if (i == 0) continue;  // the boundary separatrix
        j = i;
        if (j >= static_cast<int>(sorted.size())) fail("corner node " + std::to_string(n) + " has too few traces");
      } else {
        j = ((i - shift) % k + k) % k;
      }
      const Direction& d = sorted[j].second;
      start_frame[out[i]] = {-1, d.face, d.dir};
      start_angle[out[i]] = d.angle_in_face;
    }
  }
  return res;
}

}  // namespace tmq::embed
