// Where the traced separatrices meet on the surface: at mesh vertices they
// pass through, on mesh edges they cross or run along, and inside faces
// (chords crossing), every decision exact (rational arithmetic on the
// dyadic chart coordinates). tmq-embed compares them with the crossings of
// the combinatorial layout.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "formats/errors.h"
#include "formats/seamless.h"
#include "tools/embed/line_tracer.h"

namespace tmq::embed {

// Position along a traced line: points at 2*i, segment i at 2*i+1 with parameter mu.
struct Pos {
  long k = 0;
  double mu = 0;
  friend bool operator<(const Pos& a, const Pos& b) { return a.k != b.k ? a.k < b.k : a.mu < b.mu; }
};

// Two lines s[0], s[1] meet at pos[0] along the first, pos[1] along the second.
struct Meeting {
  int s[2] = {-1, -1};
  Pos pos[2];
  SurfacePoint at;
  int node = -1;  // the layout node it is (set by the caller)
};

// Two lines that overlap (run on one line through a face or along the same
// mesh edge): lines[0] and lines[1].
struct OverlapError : AlgorithmError {
  int lines[2];
  OverlapError(const std::string& what, int a, int b) : AlgorithmError(what), lines{a, b} {}
};

// Every meeting of two of the lines (empty lines are skipped; the lines'
// first and last points, their ends, are not meetings). Throws OverlapError
// (naming the lines by `name`) when two lines overlap (run on one line
// through a face or along the same mesh edge).
std::vector<Meeting> find_meetings(const SeamlessMesh& mesh, const std::vector<TracedLine>& lines,
                                   const std::function<std::string(int)>& name);

}  // namespace tmq::embed
