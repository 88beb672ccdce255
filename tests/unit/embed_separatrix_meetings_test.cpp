// Unit tests of the meetings of traced separatrices (separatrix_meetings.h): two lines that
// overlap are refused with an OverlapError naming both, so that the embedding can undo the moves
// (corner splits) that put them there (separatrix_crossings.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "formats/errors.h"
#include "formats/seamless.h"
#include "tests/unit/gen_models.h"
#include "tools/embed/line_tracer.h"
#include "tools/embed/separatrix_meetings.h"
#include "tools/gen/generate.h"

namespace tmq {
namespace {

// The line from corner c of face f along the face's edge to the next corner.
embed::TracedLine along_edge(const SeamlessMesh& m, int f, int c) {
  embed::LineStart st;
  st.vertex = m.mesh.faces[f][c];
  st.halfedge = 3 * f + c;
  st.direction = m.uv(3 * f + (c + 1) % 3) - m.uv(3 * f + c);
  st.target = m.mesh.faces[f][(c + 1) % 3];
  return embed::trace_line(m, st, "test line");
}

TEST(EmbedSeparatrixMeetings, OverlappingLinesAreNamedInTheError) {
  const SeamlessMesh m = test::generated_mesh(Family::cube, 2);
  auto name = [](int u) { return "line " + std::to_string(u); };
  // the edge of corner 0 of face 0, and the other edge of that corner (a different direction)
  const embed::TracedLine a = along_edge(m, 0, 0);
  const embed::TracedLine b = along_edge(m, 0, 2);  // from corner 2 to corner 0: shares only the vertex
  ASSERT_FALSE(a.segments.empty());
  ASSERT_TRUE(a.segments.front().along_edge);
  // lines that share an end only: no meeting, no error
  EXPECT_TRUE(embed::find_meetings(m, {a, b}, name).empty());
  // the same edge twice (lines 1 and 3; 0 and 2 empty or elsewhere): an OverlapError naming 1 and 3
  const std::vector<embed::TracedLine> lines = {{}, a, b, a};
  try {
    embed::find_meetings(m, lines, name);
    FAIL() << "no error for two lines along one mesh edge";
  } catch (const embed::OverlapError& e) {
    EXPECT_EQ(std::min(e.lines[0], e.lines[1]), 1);
    EXPECT_EQ(std::max(e.lines[0], e.lines[1]), 3);
    const std::string what = e.what();
    EXPECT_NE(what.find("line 1"), std::string::npos) << what;
    EXPECT_NE(what.find("line 3"), std::string::npos) << what;
  }
  // an OverlapError is an AlgorithmError (callers that do not undo anything report it as before)
  EXPECT_THROW(embed::find_meetings(m, lines, name), AlgorithmError);
}

}  // namespace
}  // namespace tmq
