#include "formats/connectivity.h"

#include <algorithm>
#include <numeric>
#include <tuple>

#include "formats/errors.h"

namespace tmq {

namespace {
std::string faces_text(const TriMesh& m, const std::vector<int>& faces) {
  std::string s;
  for (size_t i = 0; i < faces.size() && i < 10; ++i) {
    if (i) s += ", ";
    s += m.describe_face(faces[i]);
  }
  if (faces.size() > 10) s += ", ...";
  return s;
}
}  // namespace

Connectivity build_connectivity(const TriMesh& m) {
  const int nf = m.num_faces(), nv = m.num_vertices();
  const int nh = 3 * nf;
  for (int f = 0; f < nf; ++f) {
    const auto& F = m.faces[f];
    for (int k = 0; k < 3; ++k)
      if (F[k] < 0 || F[k] >= nv)
        throw TopologyError(m.describe_face(f) + " refers to vertex " + std::to_string(F[k]) +
                                " which does not exist (" + std::to_string(nv) + " vertices)",
                            m.source);
    if (F[0] == F[1] || F[1] == F[2] || F[0] == F[2])
      throw TopologyError("degenerate face: " + m.describe_face(f) + " uses vertex " +
                              std::to_string(F[0] == F[1] || F[0] == F[2] ? F[0] : F[1]) +
                              " twice (vertices " + std::to_string(F[0]) + " " +
                              std::to_string(F[1]) + " " + std::to_string(F[2]) +
                              "); remove the face" +
                              (m.welded_vertices ? " or read without welding (--no-weld)" : ""),
                          m.source);
  }
  Connectivity c;
  c.twin.assign(nh, -1);
  c.edge_of.assign(nh, -1);
  // Sort halfedges by undirected key.
  std::vector<std::tuple<int, int, int>> keys(nh);
  for (int h = 0; h < nh; ++h) {
    int a = m.faces[h / 3][h % 3], b = m.faces[h / 3][(h % 3 + 1) % 3];
    keys[h] = {std::min(a, b), std::max(a, b), h};
  }
  std::sort(keys.begin(), keys.end());
  std::vector<std::pair<int, int>> groups;  // (first halfedge, second or -1)
  for (size_t i = 0; i < keys.size();) {
    size_t j = i;
    while (j < keys.size() && std::get<0>(keys[j]) == std::get<0>(keys[i]) &&
           std::get<1>(keys[j]) == std::get<1>(keys[i]))
      ++j;
    const int a = std::get<0>(keys[i]), b = std::get<1>(keys[i]);
    if (j - i > 2) {
      std::vector<int> fs;
      for (size_t k = i; k < j; ++k) fs.push_back(std::get<2>(keys[k]) / 3);
      throw TopologyError("non-manifold edge " + std::to_string(a) + "-" + std::to_string(b) +
                              ": shared by " + std::to_string(j - i) + " faces (" +
                              faces_text(m, fs) + "); an edge may border at most 2 faces",
                          m.source);
    }
    const int h0 = std::get<2>(keys[i]);
    if (j - i == 2) {
      const int h1 = std::get<2>(keys[i + 1]);
      if (m.faces[h0 / 3][h0 % 3] == m.faces[h1 / 3][h1 % 3])
        throw TopologyError("non-orientable or inconsistently oriented mesh: edge " +
                                std::to_string(a) + "-" + std::to_string(b) +
                                " is used in the same direction by " + m.describe_face(h0 / 3) +
                                " and " + m.describe_face(h1 / 3) +
                                "; orient all faces consistently (counter-clockwise)",
                            m.source);
      c.twin[h0] = h1;
      c.twin[h1] = h0;
      groups.push_back({h0, h1});
    } else {
      groups.push_back({h0, -1});
    }
    i = j;
  }
  std::sort(groups.begin(), groups.end());
  c.edge_halfedge.resize(groups.size());
  for (size_t e = 0; e < groups.size(); ++e) {
    c.edge_of[groups[e].first] = static_cast<int>(e);
    if (groups[e].second >= 0) c.edge_of[groups[e].second] = static_cast<int>(e);
    c.edge_halfedge[e] = groups[e].first;  // a boundary edge has only this one
  }
  // Vertex fans.
  c.vertex_halfedge.assign(nv, -1);
  c.vertex_on_boundary.assign(nv, 0);
  std::vector<int> corner_count(nv, 0);
  for (int h = 0; h < nh; ++h) {
    const int v = m.faces[h / 3][h % 3];
    ++corner_count[v];
    if (c.twin[h] < 0) {
      c.vertex_on_boundary[v] = 1;
      if (c.vertex_halfedge[v] < 0 || c.twin[c.vertex_halfedge[v]] >= 0) c.vertex_halfedge[v] = h;
    } else if (c.vertex_halfedge[v] < 0) {
      c.vertex_halfedge[v] = h;
    }
  }
  for (int v = 0; v < nv; ++v) {
    const int start = c.vertex_halfedge[v];
    if (start < 0) continue;
    int count = 0;
    int h = start;
    do {
      ++count;
      const int t = c.twin[prev_halfedge(h)];
      if (t < 0) break;
      h = t;
    } while (h != start && count <= corner_count[v]);
    if (count != corner_count[v]) {
      // Collect the fans for the message.
      std::vector<char> seen(nh, 0);
      std::vector<std::vector<int>> fans;
      std::vector<int> outgoing;
      for (int g = 0; g < nh; ++g)
        if (m.faces[g / 3][g % 3] == v) outgoing.push_back(g);
      // boundary-started fans first, then closed ones
      std::stable_sort(outgoing.begin(), outgoing.end(),
                       [&](int x, int y) { return (c.twin[x] < 0) > (c.twin[y] < 0); });
      for (int s : outgoing) {
        if (seen[s]) continue;
        std::vector<int> fan;
        int g = s;
        while (!seen[g]) {
          seen[g] = 1;
          fan.push_back(g / 3);
          const int t = c.twin[prev_halfedge(g)];
          if (t < 0) break;
          g = t;
        }
        fans.push_back(fan);
      }
      std::string s = "non-manifold vertex " + std::to_string(v) + ": its " +
                      std::to_string(corner_count[v]) + " faces form " +
                      std::to_string(fans.size()) + " separate fans (";
      for (size_t i = 0; i < fans.size() && i < 4; ++i) {
        if (i) s += " | ";
        s += "faces";
        for (size_t k = 0; k < fans[i].size() && k < 8; ++k) s += " " + std::to_string(fans[i][k]);
        if (fans[i].size() > 8) s += " ...";
      }
      s += ", first: " + m.describe_face(fans[0][0]) + "); split the vertex";
      if (m.welded_vertices) s += " or read without welding (--no-weld)";
      throw TopologyError(s, m.source);
    }
  }
  return c;
}

int face_components(const TriMesh& m, const Connectivity& c, std::vector<int>* out) {
  const int nf = m.num_faces();
  std::vector<int> comp(nf, -1);
  int n = 0;
  std::vector<int> stack;
  for (int f = 0; f < nf; ++f) {
    if (comp[f] >= 0) continue;
    comp[f] = n;
    stack.push_back(f);
    while (!stack.empty()) {
      int g = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        int t = c.twin[3 * g + k];
        if (t >= 0 && comp[t / 3] < 0) {
          comp[t / 3] = n;
          stack.push_back(t / 3);
        }
      }
    }
    ++n;
  }
  if (out) *out = std::move(comp);
  return n;
}

std::vector<std::vector<int>> boundary_loops(const TriMesh& m, const Connectivity& c) {
  const int nh = 3 * m.num_faces();
  std::vector<char> seen(nh, 0);
  std::vector<std::vector<int>> loops;
  for (int h = 0; h < nh; ++h) {
    if (c.twin[h] >= 0 || seen[h]) continue;
    std::vector<int> loop;
    int g = h;
    while (!seen[g]) {
      seen[g] = 1;
      loop.push_back(g);
      // the boundary halfedge leaving the end vertex of g
      const int v = m.faces[next_halfedge(g) / 3][next_halfedge(g) % 3];
      g = c.vertex_halfedge[v];
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace tmq
