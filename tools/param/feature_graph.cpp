#include "tools/param/feature_graph.h"

#include <algorithm>
#include <cmath>

#include "formats/errors.h"
#include "formats/text_io.h"
#include "tools/param/crease_strips.h"

namespace tmq {

FeatureGraphCleaning clean_feature_graph(const TriMesh& mesh, const Connectivity& conn,
                                         const FaceFrames& frames,
                                         const std::vector<char>& feature,
                                         const FeatureGraphOptions& options) {
  if (!(options.sliver_angle_deg >= 0 && options.sliver_angle_deg < 60) ||
      !(options.spur_length >= 0) || !std::isfinite(options.spur_length))
    throw UsageError("the sliver angle must be in [0, 60) degrees and the spur length >= 0");
  FeatureGraphCleaning out;
  out.feature = feature;
  std::vector<char>& fe = out.feature;
  if (options.sliver_angle_deg == 0) return out;
  const double sliver = options.sliver_angle_deg * M_PI / 180.0;
  const int nf = mesh.num_faces();
  const int nv = mesh.num_vertices();
  auto vertex = [&](int c) { return mesh.faces[face_of(c)][c % 3]; };  // corner -> vertex
  auto edge_name = [&](int h) {
    return std::to_string(vertex(h)) + "-" + std::to_string(vertex(next_halfedge(h)));
  };
  auto length = [&](int h) { return norm(mesh.positions[vertex(next_halfedge(h))] - mesh.positions[vertex(h)]); };
  auto dihedral = [&](int h) {
    const int t = conn.twin[h];
    return std::acos(std::clamp(dot(frames.normal[face_of(h)], frames.normal[face_of(t)]), -1.0, 1.0));
  };
  std::vector<int> degree(nv, 0);
  for (int e = 0; e < conn.num_edges(); ++e)
    if (fe[e]) {
      const int h = conn.edge_halfedge[e];
      ++degree[vertex(h)];
      ++degree[vertex(next_halfedge(h))];
    }
  std::vector<char> lost(nv, 0);
  auto drop = [&](int h, FeatureGraphChange::Rule rule, int face, const std::string& why) {
    const int e = conn.edge_of[h];
    fe[e] = 0;
    for (int v : {vertex(h), vertex(next_halfedge(h))}) --degree[v], lost[v] = 1;
    out.changes.push_back({rule, e, face, "edge " + edge_name(h) + " dropped: " + why});
  };
  auto is_feature = [&](int h) { return fe[conn.edge_of[h]] != 0; };

  // 1. caps with three feature edges
  for (int f = 0; f < nf; ++f) {
    if (!is_feature(3 * f) || !is_feature(3 * f + 1) || !is_feature(3 * f + 2)) continue;
    int k = 0;
    for (int i = 1; i < 3; ++i)
      if (frames.corner_angle[3 * f + i] > frames.corner_angle[3 * f + k]) k = i;
    if (frames.corner_angle[3 * f + k] < M_PI - sliver) continue;
    const int base = 3 * f + (k + 1) % 3;  // the edge opposite the obtuse corner
    const int m = vertex(3 * f + k);
    const std::string cap = "face " + std::to_string(f) + " has three feature edges and an angle of " +
                            format_degrees_2(frames.corner_angle[3 * f + k]) + " deg at vertex " +
                            std::to_string(m) + " (a sliver cap)";
    if (degree[m] == 2) {
      // no curve leaves the cap at m: the crease runs straight past it, along the long edge
      for (int side : {3 * f + k, prev_halfedge(3 * f + k)})
        drop(side, FeatureGraphChange::Rule::cap, f,
             cap + " and no other feature edge at vertex " + std::to_string(m) +
                 "; the long edge carries the crease");
    } else {
      drop(base, FeatureGraphChange::Rule::cap, f,
           cap + " where another feature edge meets vertex " + std::to_string(m) +
               "; the other two edges carry the crease");
    }
    ++out.caps;
  }

  // 2. doubled creases: two feature edges meeting at a sliver corner
  for (bool changed = true; changed;) {
    changed = false;
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) {
        const int c = 3 * f + k;
        const int out_h = c, in_h = prev_halfedge(c);  // the two edges at corner c
        if (frames.corner_angle[c] >= sliver || !is_feature(out_h) || !is_feature(in_h)) continue;
        const int p = vertex(next_halfedge(out_h)), q = vertex(in_h);
        const bool dead_p = degree[p] == 1, dead_q = degree[q] == 1;
        int h = -1;
        std::string why;
        if (dead_p != dead_q) {
          h = dead_p ? out_h : in_h;
          why = "vertex " + std::to_string(dead_p ? p : q) + " is a dead end";
        } else {
          const double dp = dihedral(out_h), dq = dihedral(in_h);
          if (dp != dq) {
            h = dp > dq ? out_h : in_h;
            why = "its dihedral angle " + format_degrees_2(std::max(dp, dq)) + " deg exceeds the other's " +
                  format_degrees_2(std::min(dp, dq)) + " deg";
          } else {
            h = length(out_h) >= length(in_h) ? out_h : in_h;
            why = "the longer of the two";
          }
        }
        const int other = h == out_h ? in_h : out_h;
        drop(h, FeatureGraphChange::Rule::doubled, f,
             "it meets feature edge " + edge_name(other) + " at " + format_degrees_2(frames.corner_angle[c]) +
                 " deg in face " + std::to_string(f) + " (one crease drawn twice) and " + why);
        ++out.doubled;
        changed = true;
      }
  }

  // 3-4. creases detected twice along sliver strips; gaps below the threshold
  if (options.crease_strips) {
    std::vector<char> banned(fe.size(), 0);
    for (size_t e = 0; e < fe.size(); ++e) banned[e] = feature[e] && !fe[e];
    CreaseStripOptions so;
    so.distance = kStripDistanceFraction * options.spur_length;
    so.min_run = 0.5 * options.spur_length;
    so.parallel_angle = sliver;
    so.bridge_dihedral = kBridgeFraction * options.feature_angle_deg * M_PI / 180.0;
    so.bridge_turn = kBridgeTurnDeg * M_PI / 180.0;
    so.bridge_edges = kBridgeEdges;
    const CreaseStripCounts sc = merge_crease_strips(mesh, conn, frames, so, banned, fe, lost, out.changes);
    out.strips = sc.strips;
    out.parallel_edges = sc.parallel_edges;
    out.bridged_edges = sc.joins + sc.bridge_edges + sc.straightened;
    out.straightened = sc.straightened;
    std::fill(degree.begin(), degree.end(), 0);
    for (int e = 0; e < conn.num_edges(); ++e)
      if (fe[e]) {
        const int h = conn.edge_halfedge[e];
        ++degree[vertex(h)];
        ++degree[vertex(next_halfedge(h))];
      }
  }

  // 5. spurs left by rules 1-4
  if (options.spur_length > 0) {
    // the feature halfedge leaving v other than along `from` (an edge id, -1 = any)
    auto next_feature = [&](int v, int from) {
      const int start = conn.vertex_halfedge[v];
      int h = start;
      do {
        if (is_feature(h) && conn.edge_of[h] != from) return h;
        const int t = conn.twin[prev_halfedge(h)];
        if (t < 0) break;
        h = t;
      } while (h != start);
      return -1;
    };
    for (int v = 0; v < nv; ++v) {
      if (!lost[v] || degree[v] != 1) continue;
      std::vector<int> chain;
      double len = 0;
      int w = v, from = -1;
      while (true) {
        const int h = next_feature(w, from);
        if (h < 0) break;
        chain.push_back(h);
        len += length(h);
        from = conn.edge_of[h];
        w = vertex(next_halfedge(h));
        if (degree[w] != 2 || w == v) break;
      }
      if (chain.empty() || len >= options.spur_length) continue;
      const std::string why = "part of a dangling chain of " + std::to_string(chain.size()) +
                              " edge(s) from vertex " + std::to_string(v) + " to vertex " +
                              std::to_string(w) + ", " + format_double(len) +
                              " long (shorter than the spur length " +
                              format_double(options.spur_length) + ")";
      for (int h : chain) drop(h, FeatureGraphChange::Rule::spur, -1, why);
      out.spur_edges += static_cast<int>(chain.size());
    }
  }
  for (const FeatureGraphChange& c : out.changes) out.dropped += !c.added;
  return out;
}

}  // namespace tmq
