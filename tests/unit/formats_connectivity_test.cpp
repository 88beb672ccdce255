// build_connectivity, components, boundary loops, and the topology defects.
#include <gtest/gtest.h>

#include "formats/connectivity.h"
#include "formats/errors.h"
#include "formats/obj_io.h"
#include "formats/predicates.h"

namespace tmq {
namespace {

TriMesh tetrahedron() {
  TriMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.faces = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  return m;
}

// A strip of 4 triangles over 6 vertices: 0-1-2 bottom, 3-4-5 top.
TriMesh strip() {
  TriMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
  m.faces = {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}};
  return m;
}

void check_invariants(const TriMesh& m, const Connectivity& c) {
  const int nh = 3 * m.num_faces();
  ASSERT_EQ(static_cast<int>(c.twin.size()), nh);
  for (int h = 0; h < nh; ++h) {
    if (c.twin[h] >= 0) {
      EXPECT_EQ(c.twin[c.twin[h]], h);
      EXPECT_EQ(m.faces[h / 3][h % 3], m.faces[next_halfedge(c.twin[h]) / 3][next_halfedge(c.twin[h]) % 3]);
      EXPECT_EQ(c.edge_of[h], c.edge_of[c.twin[h]]);
    }
    EXPECT_EQ(c.edge_halfedge[c.edge_of[h]] == h || c.twin[c.edge_halfedge[c.edge_of[h]]] == h, true);
  }
  for (int v = 0; v < m.num_vertices(); ++v) {
    int h = c.vertex_halfedge[v];
    if (h < 0) continue;
    EXPECT_EQ(m.faces[h / 3][h % 3], v);
    if (c.vertex_on_boundary[v]) {
      EXPECT_LT(c.twin[h], 0);
    }
  }
}

TEST(Connectivity, ClosedTetrahedron) {
  TriMesh m = tetrahedron();
  Connectivity c = build_connectivity(m);
  check_invariants(m, c);
  EXPECT_EQ(c.num_edges(), 6);
  for (int t : c.twin) EXPECT_GE(t, 0);
  for (char b : c.vertex_on_boundary) EXPECT_FALSE(b);
  EXPECT_EQ(face_components(m, c), 1);
  EXPECT_TRUE(boundary_loops(m, c).empty());
  // fan of vertex 0 visits its 3 faces and returns
  int h = c.vertex_halfedge[0], n = 0;
  do {
    ++n;
    h = c.twin[prev_halfedge(h)];
  } while (h != c.vertex_halfedge[0] && n < 10);
  EXPECT_EQ(n, 3);
}

TEST(Connectivity, OpenStrip) {
  TriMesh m = strip();
  Connectivity c = build_connectivity(m);
  check_invariants(m, c);
  EXPECT_EQ(c.num_edges(), 9);
  for (char b : c.vertex_on_boundary) EXPECT_TRUE(b);
  auto loops = boundary_loops(m, c);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 6u);
  // the boundary fan of vertex 1 (faces 0, 3, 2 in ccw order, starting at the boundary edge 1->2)
  int h = c.vertex_halfedge[1];
  EXPECT_EQ(h / 3, 2);
  std::vector<int> fan;
  while (h >= 0) {
    fan.push_back(h / 3);
    h = c.twin[prev_halfedge(h)];
  }
  EXPECT_EQ(fan, (std::vector<int>{2, 3, 0}));
  m.positions.push_back({9, 9, 9});  // an isolated vertex is fine
  c = build_connectivity(m);
  EXPECT_EQ(c.vertex_halfedge[6], -1);
  EXPECT_EQ(count_isolated_vertices(m), 1);
  TriMesh two = strip();
  two.faces.push_back({5, 2, 0});  // not connected through an edge? shares vertices only: non-manifold
  EXPECT_THROW(build_connectivity(two), TopologyError);
}

std::string topology_message(const TriMesh& m) {
  try {
    build_connectivity(m);
  } catch (const TopologyError& e) {
    EXPECT_EQ(e.code(), ExitCode::topology);
    return e.what();
  }
  ADD_FAILURE() << "no TopologyError";
  return {};
}

TEST(Connectivity, NonManifoldEdge) {
  TriMesh m = strip();
  m.positions.push_back({1, 0, 1});
  m.faces.push_back({1, 4, 6});  // third face on edge 1-4
  std::string s = topology_message(m);
  EXPECT_NE(s.find("non-manifold edge 1-4"), std::string::npos) << s;
  EXPECT_NE(s.find("face 4"), std::string::npos) << s;
}

TEST(Connectivity, InconsistentOrientation) {
  TriMesh m = strip();
  m.faces[3] = {1, 4, 5};  // reversed
  std::string s = topology_message(m);
  EXPECT_NE(s.find("non-orientable or inconsistently oriented"), std::string::npos) << s;
  EXPECT_NE(s.find("edge 1-4"), std::string::npos) << s;
}

TEST(Connectivity, NonManifoldVertex) {
  // two triangles touching at vertex 0 only
  TriMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  m.faces = {{0, 1, 2}, {0, 3, 4}};
  std::string s = topology_message(m);
  EXPECT_NE(s.find("non-manifold vertex 0"), std::string::npos) << s;
  EXPECT_NE(s.find("2 separate fans"), std::string::npos) << s;
}

TEST(Connectivity, DegenerateFace) {
  TriMesh m = read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 2\n", "d.obj");
  std::string s = topology_message(m);
  EXPECT_NE(s.find("degenerate face: face 1 (line 5)"), std::string::npos) << s;
}

TEST(Predicates, Orient2dExact) {
  EXPECT_EQ(orient2d({0, 0}, {1, 0}, {0, 1}), 1);
  EXPECT_EQ(orient2d({0, 0}, {0, 1}, {1, 0}), -1);
  EXPECT_EQ(orient2d({0, 0}, {1, 1}, {2, 2}), 0);
  // nearly collinear: a naive double evaluation gets this wrong
  const double e = std::ldexp(1.0, -52);
  EXPECT_EQ(orient2d({0.5, 0.5}, {12, 12}, {24, 24}), 0);
  EXPECT_EQ(orient2d({0.5 + e, 0.5}, {12, 12}, {24, 24}), -1);
  EXPECT_EQ(orient2d({0.5, 0.5 + e}, {12, 12}, {24, 24}), 1);
}

}  // namespace
}  // namespace tmq
