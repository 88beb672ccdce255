// OBJ / OFF / PLY readers and writers, welding.
#include <gtest/gtest.h>

#include <sstream>

#include "formats/errors.h"
#include "formats/obj_io.h"
#include "formats/off_io.h"
#include "formats/ply_io.h"
#include "tests/unit/test_util.h"

namespace tmq {
namespace {

using test::catch_error;

TEST(ObjRead, CornerVariantsAndNegativeIndices) {
  const char* text =
      "# a comment\n"
      "mtllib x.mtl\n"
      "o thing\n"
      "v 0 0 0\nv 1 0 0 1\nv 0 1 0 0.5 0.5 0.5\nv 1 1 0\n"
      "vt 0 0\nvt 1 0 0\nvt 0 1\nvt 1 1\n"
      "vn 0 0 1\n"
      "g grp\ns off\nusemtl m\n"
      "f 1/1/1 2/2/1 3/3/1  # trailing comment\n"
      "f -3/-3 -1/-1 -2/-2\n"
      "l 1 2 4\n";
  TriMesh m = read_obj(text, "t.obj");
  ASSERT_EQ(m.num_vertices(), 4);
  ASSERT_EQ(m.num_faces(), 2);
  EXPECT_EQ(m.faces[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(m.faces[1], (std::array<int, 3>{1, 3, 2}));
  ASSERT_EQ(m.uvs.size(), 6u);
  EXPECT_EQ(m.uvs[3], (Vec2{1, 0}));
  EXPECT_EQ(m.uvs[4], (Vec2{1, 1}));
  EXPECT_EQ(m.uvs[5], (Vec2{0, 1}));
  ASSERT_EQ(m.feature_edges.size(), 2u);
  EXPECT_EQ(m.feature_edges[0], (std::array<int, 2>{0, 1}));
  EXPECT_EQ(m.feature_edges[1], (std::array<int, 2>{1, 3}));
  EXPECT_EQ(m.face_line[0], 16);
  EXPECT_EQ(m.feature_line[1], 18);
  EXPECT_EQ(m.welded_vertices, 0);
}

TEST(ObjRead, VDoubleSlashVnAndNoUvs) {
  TriMesh m = read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\n", "t.obj");
  EXPECT_EQ(m.num_faces(), 1);
  EXPECT_FALSE(m.has_uvs());
}

TEST(ObjRead, WeldingOnAndOff) {
  // two triangles with the shared edge duplicated (a cut mesh)
  const char* text =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
      "vt 0 0\nvt 1 0\nvt 0 1\nvt 5 0\nvt 4 1\nvt 5 1\n"
      "f 1/1 2/2 3/3\nf 4/4 6/6 5/5\nl 4 6\n";
  TriMesh w = read_obj(text, "t.obj");
  EXPECT_EQ(w.num_vertices(), 4);
  EXPECT_EQ(w.welded_vertices, 2);
  EXPECT_EQ(w.faces[1], (std::array<int, 3>{1, 3, 2}));
  EXPECT_EQ(w.feature_edges[0], (std::array<int, 2>{1, 3}));
  EXPECT_EQ(w.uvs[3], (Vec2{5, 0}));  // UVs untouched
  TriMesh n = read_obj(text, "t.obj", ObjReadOptions{false});
  EXPECT_EQ(n.num_vertices(), 6);
  EXPECT_EQ(n.welded_vertices, 0);
  EXPECT_EQ(n.faces[1], (std::array<int, 3>{3, 5, 4}));
}

TEST(ObjRead, NegativeZeroWeldsWithZero) {
  TriMesh m = read_obj("v 0 0 0\nv -0 0 0\nv 1 0 0\nv 0 1 0\nf 1 3 4\nf 2 3 4\n", "t.obj");
  EXPECT_EQ(m.welded_vertices, 1);
}

TEST(ObjRead, Defects) {
  Error e = catch_error([] { read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 4 3\n", "q.obj"); });
  EXPECT_EQ(e.code(), ExitCode::topology);
  EXPECT_EQ(e.line(), 5);
  EXPECT_NE(std::string(e.what()).find("not a triangle mesh"), std::string::npos);

  e = catch_error([] { read_obj("v 0 0 0\nv 1 0 0\nf 1 2 3\n", "r.obj"); });
  EXPECT_EQ(e.code(), ExitCode::parse);
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos);

  e = catch_error([] { read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "r.obj"); });
  EXPECT_EQ(e.code(), ExitCode::parse);

  e = catch_error([] { read_obj("v 0 0 0\nv 1 nan 0\n", "n.obj"); });
  EXPECT_EQ(e.code(), ExitCode::parse);
  EXPECT_EQ(e.line(), 2);
  EXPECT_NE(std::string(e.what()).find("not a finite number"), std::string::npos);

  e = catch_error([] { read_obj("v 0 0 0\nvt 1 inf\n", "n.obj"); });
  EXPECT_EQ(e.code(), ExitCode::parse);

  e = catch_error([] {
    read_obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nf 1/1 2/1 3/1\nf 2 4 3\n", "m.obj");
  });
  EXPECT_EQ(e.code(), ExitCode::parametrization);
  EXPECT_NE(std::string(e.what()).find("missing UVs"), std::string::npos);
  EXPECT_NE(std::string(e.what()).find("face 1 (line 7"), std::string::npos);
}

TEST(ObjWrite, RoundTripBytesStable) {
  const char* text =
      "v 0.1 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
      "vt 0.3333333333333333 0\nvt 1 0\nvt 0 1\nvt 1 1\n"
      "f 1/1 2/2 3/3\nf 2/2 4/4 3/3\nl 1 2\n";
  TriMesh m = read_obj(text, "t.obj");
  std::ostringstream a;
  write_obj(a, m);
  TriMesh m2 = read_obj(a.str(), "a.obj");
  std::ostringstream b;
  write_obj(b, m2);
  EXPECT_EQ(a.str(), b.str());
  EXPECT_EQ(m2.uvs, m.uvs);
  EXPECT_EQ(m2.feature_edges, m.feature_edges);
  EXPECT_NE(a.str().find("f 2/4 4/5 3/6\n"), std::string::npos) << a.str();
  std::ostringstream s;
  write_obj(s, m, ObjWriteOptions{true, true, true, "made by test"});
  EXPECT_EQ(s.str().rfind("# made by test\n", 0), 0u);
  EXPECT_NE(s.str().find("f 2/2 4/4 3/3\n"), std::string::npos) << s.str();
  EXPECT_EQ(read_obj(s.str(), "s.obj").uvs, m.uvs);
}

TEST(OffIo, ReadVariantsAndWrite) {
  TriMesh m = read_off("OFF\n# c\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 3 2 255 0 0\n", "a.off");
  EXPECT_EQ(m.num_vertices(), 4);
  EXPECT_EQ(m.num_faces(), 2);
  EXPECT_EQ(m.face_line[1], 9);
  TriMesh c = read_off("COFF 3 1 0\n0 0 0 1 1 1 1\n1 0 0 1 1 1 1\n0 1 0 1 1 1 1\n3 0 1 2\n", "c.off");
  EXPECT_EQ(c.num_faces(), 1);
  std::ostringstream o;
  write_off(o, m);
  EXPECT_EQ(read_off(o.str(), "o.off").faces, m.faces);
  Error e = catch_error([] { read_off("OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n4 0 1 3 2\n", "q.off"); });
  EXPECT_EQ(e.code(), ExitCode::topology);
  EXPECT_EQ(e.line(), 7);
  e = catch_error([] { read_off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "r.off"); });
  EXPECT_EQ(e.code(), ExitCode::parse);
  EXPECT_TRUE(looks_like_off("# x\nNOFF\n"));
  EXPECT_FALSE(looks_like_off("v 0 0 0\n"));
}

TEST(PlyIo, AsciiAndBinary) {
  const char* ascii =
      "ply\nformat ascii 1.0\ncomment x\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nproperty uchar red\nelement face 1\nproperty list uchar int vertex_indices\n"
      "end_header\n0 0 0 1\n1 0 0 2\n0 1 0 3\n3 0 1 2\n";
  TriMesh m = read_ply(ascii, "a.ply");
  EXPECT_EQ(m.num_vertices(), 3);
  EXPECT_EQ(m.faces[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(m.positions[1], (Vec3{1, 0, 0}));
  EXPECT_EQ(m.face_line[0], 15);

  std::string bin =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\n"
      "property double y\nproperty double z\nelement face 1\n"
      "property list uchar uint vertex_indices\nend_header\n";
  double xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0.25};
  bin.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
  bin.push_back(3);
  uint32_t idx[3] = {0, 1, 2};
  bin.append(reinterpret_cast<const char*>(idx), sizeof idx);
  TriMesh b = read_ply(bin, "b.ply");
  EXPECT_EQ(b.num_faces(), 1);
  EXPECT_EQ(b.positions[2], (Vec3{0, 1, 0.25}));
}

}  // namespace
}  // namespace tmq
