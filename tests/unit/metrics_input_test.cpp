// tmq-metrics input: the report on small meshes written to a temporary file.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "formats/errors.h"
#include "tools/metrics/input_report.h"

namespace tmq {
namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// 2x2-cell disk, a cut down the middle (positions duplicated), the right half
// rotated by a quarter turn; a feature line along y = 1.
const char* kDisk =
    "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\nv 0 2 0\nv 1 2 0\nv 2 2 0\n"
    "v 1 0 0\nv 1 1 0\nv 1 2 0\n"
    "vt 0 0\nvt 1 0\nvt 2 0\nvt 0 1\nvt 1 1\nvt 2 1\nvt 0 2\nvt 1 2\nvt 2 2\n"
    "vt 10 1\nvt 9 1\nvt 8 1\nvt 10 2\nvt 9 2\nvt 8 2\n"
    "f 1/1 2/2 5/5\nf 1/1 5/5 4/4\nf 4/4 5/5 8/8\nf 4/4 8/8 7/7\n"
    "f 10/10 3/13 6/14\nf 10/10 6/14 11/11\nf 11/11 6/14 9/15\nf 11/11 9/15 12/12\n"
    "l 4 5 6\n";

TEST(MetricsInput, DiskReport) {
  const InputReport r = make_input_report(write_temp("disk.obj", kDisk));
  EXPECT_EQ(r.vertices, 9);
  EXPECT_EQ(r.welded_vertices, 3);
  EXPECT_EQ(r.faces, 8);
  EXPECT_EQ(r.edges, 16);
  EXPECT_EQ(r.boundary_edges, 8);
  EXPECT_EQ(r.boundary_loops, 1);
  EXPECT_EQ(r.feature_edges, 2);
  ASSERT_EQ(r.components.size(), 1u);
  EXPECT_EQ(r.components[0].euler_characteristic, 1);
  EXPECT_EQ(r.components[0].genus, 0);
  EXPECT_TRUE(r.cones_by_valence.empty());
  EXPECT_EQ(r.boundary_corners_by_valence, (std::map<int, int>{{1, 4}}));
  EXPECT_EQ(r.sanitize.num_cut_edges, 2);
  EXPECT_EQ(r.sanitize.seam_residual_after, 0);
  EXPECT_EQ(r.contract_violation, "");
  EXPECT_TRUE(r.defects.empty());
  EXPECT_EQ(r.exit_code, 0);
  std::ostringstream t, j;
  write_input_report_text(t, r);
  write_input_report_json(j, r);
  EXPECT_NE(t.str().find("boundary corners      4 (valence 1 x 4)\n"), std::string::npos) << t.str();
  EXPECT_NE(t.str().find("verdict               ok: usable by the pipeline\n"), std::string::npos) << t.str();
  EXPECT_NE(j.str().find("\"boundary_corners_by_valence\": {\"1\": 4},\n"), std::string::npos) << j.str();
  EXPECT_LT(j.str().find("\"file\""), j.str().find("\"vertices\""));
  EXPECT_EQ(j.str().substr(j.str().size() - 2), "}\n");
}

// The same disk in one chart, with the UV of the interior vertex (1,1) moved
// to (1.8, 0.2): face 3 folds over.
const char* kFoldedDisk =
    "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\nv 0 2 0\nv 1 2 0\nv 2 2 0\n"
    "vt 0 0\nvt 1 0\nvt 2 0\nvt 0 1\nvt 1.8 0.2\nvt 2 1\nvt 0 2\nvt 1 2\nvt 2 2\n"
    "f 1/1 2/2 5/5\nf 1/1 5/5 4/4\nf 2/2 3/3 6/6\nf 2/2 6/6 5/5\n"
    "f 4/4 5/5 8/8\nf 4/4 8/8 7/7\nf 5/5 6/6 9/9\nf 5/5 9/9 8/8\n";

TEST(MetricsInput, FoldIsReportedAndRefused) {
  const std::string text = kFoldedDisk;
  const InputReport r = make_input_report(write_temp("fold.obj", text));
  EXPECT_EQ(r.sanitize.num_folded_faces, 1);
  EXPECT_EQ(r.folded_faces, (std::vector<int>{3}));
  ASSERT_EQ(r.defects.size(), 1u);
  EXPECT_EQ(r.exit_code, 6);
  EXPECT_NE(r.defects[0].message.find("face 3 (line 22)"), std::string::npos) << r.defects[0].message;
  InputReportOptions allow;
  allow.seamless.allow_folds = true;
  EXPECT_EQ(make_input_report(write_temp("fold.obj", text), allow).exit_code, 0);
}

TEST(MetricsInput, TopologyErrorsThrow) {
  const std::string path =
      write_temp("nm.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv -1 0 0\nv 0 -1 0\nf 1 2 3\nf 1 4 5\n");
  EXPECT_THROW(make_input_report(path), TopologyError);
  EXPECT_THROW(make_input_report(::testing::TempDir() + "/does-not-exist.obj"), IoError);
}

}  // namespace
}  // namespace tmq
