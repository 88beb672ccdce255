// The QGP baseline objective (tmq-quantize --objective qgp --edge-length L):
// the quantization of Quantized Global Parametrization [CBK15], as the
// paper's Section 7.1 compares against it. It minimises
//   sum over arcs a of |q_a - l_a / L|
// (l_a the arc's parametric length, L the target edge length; l/L rounded to
// a multiple of 1/1024), linearised
// with one continuous column e >= 0 per class of arcs and length
// (IlpModel::deviation) and the rows, t = l/L, f = floor(t), c = 1 - 2 (t - f):
//   E_a<k>_lo:  e - q >= -t          E_a<k>_hi:  e + q >= t
//   E_a<k>_mid: e - c q >= (t - f) - c f
// The first two make e >= |q - t|; the third is the chord through the two
// integers around t, (f, t - f) and (f + 1, 1 - (t - f)): every integer q
// satisfies it with e = |q - t|, and with it the LP relaxation of each term
// is the convex hull of its integer points (measured on elk at 5 % of the
// diagonal: CBC 18.7 s -> 2.2 s of CPU, the same optimum). At an optimum
// e = |q - t|; the cost of e is the number of arcs it stands for, the q
// columns keep cost 0. build_ilp drops the motorcycles' layout rows for this
// objective (consistency and validity stay).
#pragma once
#include <string>
#include <vector>

#include "formats/tmesh.h"
#include "tools/quantize/ilp_builder.h"

namespace tmq {

// Fills m.deviation for the variables of m (after build_ilp made them) and
// sets every variable's cost to 0. UsageError for an edge length that is not
// positive and finite, or so small that a target exceeds kMaxQgpTarget.
void add_qgp_objective(const TMesh& t, double edge_length, IlpModel& m);

// Targets above this are refused: q must stay far inside the embedding's
// bounds, and the rows' numbers short (see kQgpTargetScale).
constexpr double kMaxQgpTarget = 1e6;
// Targets l/L are rounded to multiples of 1/kQgpTargetScale.
constexpr double kQgpTargetScale = 1024;

// One row of a deviation term: e + q_coef * q >= rhs (q_coef 0: e alone).
struct DeviationRow {
  std::string name;  // E_a<arc>_lo, E_a<arc>_hi, E_a<arc>_mid
  double q_coef = 0;
  double rhs = 0;
};
// The three rows of d, in the order the LP text and the programs have them.
std::vector<DeviationRow> deviation_rows(const DeviationTerm& d);

// sum of weight * |x[var] - target| over m.deviation.
double qgp_objective_value(const IlpModel& m, const std::vector<long>& x);

}  // namespace tmq
