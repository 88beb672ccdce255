// Parametric positions and displacements as linear forms in the arc lengths.
//
// Every position in a T-mesh patch chart (formats/tmesh.h: corner 0 at the
// origin, sides along +u, +v, -u, -v) is a sum of arc lengths: a corner is a
// sum of side lengths, a node on a side is its corner plus the lengths of the
// arcs before it. Transitions between neighbouring patch charts are then a
// quarter-turn rotation plus such a sum. Writing these sums as forms
// sum_a c_a * len(a), c_a in Z^2, gives the displacement between two nodes
// along a path of patches as a linear function of the lengths: evaluated at
// the parametric lengths it is the exact displacement in the input
// parametrization, evaluated at the quantization q it is the quantized one.
// tmq-quantize uses the quantized one to write rows on it.
#pragma once
#include <array>
#include <map>
#include <vector>

#include "formats/geometry.h"
#include "formats/tmesh.h"
#include "tools/embed/patch_frames.h"

namespace tmq::embed {

struct LengthForm {
  std::map<int, std::array<long, 2>> terms;  // arc -> (coefficient of u, coefficient of v); no zero entries

  void add(int arc, long cu, long cv);
  LengthForm& operator+=(const LengthForm& o);
  LengthForm& operator-=(const LengthForm& o);
  LengthForm rotated(int r) const;  // every coefficient vector rotated by r quarter turns ccw
  // Value for per-arc lengths (parametric: arc.length; quantized: arc.q).
  Vec2 eval(const std::vector<double>& length) const;
  std::array<long, 2> eval(const std::vector<long>& length) const;
};

// p -> rotate(p, r) + t, as forms (the counterpart of Transition).
struct FormTransition {
  int r = 0;
  LengthForm t;
  LengthForm apply(const LengthForm& p) const;
  FormTransition then(const FormTransition& b) const;
  FormTransition inverse() const;
};

// Corner k (0..3) of patch p in its own chart: (0,0), (W,0), (W,H), (0,H) with
// W the sum of side 0 and H the sum of side 1.
LengthForm corner_form(const TMesh& t, int p, int k);
// The position of the node at the start (end: at_end) of the index-th half-arc
// of side s of patch p, in p's chart.
LengthForm side_point_form(const TMesh& t, int p, int s, int index, bool at_end);
// The position of node `node` (an end of arc `arc`) in the chart of the patch
// on the left (from_left) or right of the arc.
LengthForm arc_end_form(const TMesh& t, const PatchFrames& f, int arc, bool left, int node);
// The form of PatchFrames::across(arc, from_left).
FormTransition across_form(const TMesh& t, const PatchFrames& f, int arc, bool from_left);

// Per-arc lengths of a T-mesh: parametric and quantized.
std::vector<double> parametric_lengths(const TMesh& t);
std::vector<long> quantized_lengths(const TMesh& t);

}  // namespace tmq::embed
