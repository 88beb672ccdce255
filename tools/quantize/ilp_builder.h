// The integer linear program of the T-mesh quantization (paper, Sections 4-5),
// in the reduced form of Section 5.2:
//   - one integer variable per class of arcs that consistency forces equal
//     (union-find over patches whose opposite sides are single arcs);
//   - consistency rows (2) only for side pairs with more than one arc, after
//     cancelling identical variables (rows that become 0 = 0 are dropped);
//   - at most one ">= 1" row per trace: the shortest candidate prefix among
//     the validity prefix S_j* (3) and the layout prefixes (4);
//   - objective (5): sum over arcs of l_perp * q, grouped by variable;
//     or, with Objective::qgp, the baseline of the paper's Section 7.1
//     (tools/quantize/qgp_objective.h): no layout rows, and the deviation of
//     q from the parametric arc lengths for a target edge length.
// Lower bounds q >= 0 (1) are implicit (every solver's default).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "formats/tmesh.h"

namespace tmq {

// paper: Equation (5), sum of l_perp * q, with the layout rows (4).
// qgp: the comparison of the paper's Section 7.1 (QGP [CBK15]): minimise the
// sum over arcs of |q - length / edge_length|, with the same consistency and
// validity rows and no layout rows (no alpha).
enum class Objective : char { paper, qgp };
const char* to_string(Objective o);

struct IlpOptions {
  // The angle bound for motorcycle traces in degrees; unset = the T-mesh's
  // alpha. It may only raise it (a T-mesh traced with alpha serves alpha' >=
  // alpha); a lower value throws UsageError. Boundary and feature traces always
  // use 0 (Section 4.4).
  std::optional<double> alpha;
  // false (an ablation, `solve --no-layout-rows`): motorcycle traces get only
  // their validity row (3), as at alpha 45, not the layout rows (4) of Section
  // 4.3; boundary and feature traces keep theirs. Only the separation rounds of
  // `solve` (separation.h) then bound the deviation by alpha.
  bool layout_rows = true;
  Objective objective = Objective::paper;
  // qgp: the target edge length in parametric units (> 0); unused otherwise.
  double edge_length = 0;
};

enum class RowKind : char {
  consistency,  // P<patch>_u / P<patch>_v: sum(side k) - sum(side k+2) = 0
  validity,     // T<trace>_valid: prefix up to n_j* (the other trace was first)
  layout,       // T<trace>_layout: prefix up to a crossing with l_self/l_other > tan alpha
  end,          // T<trace>_end: whole trace, it ends at a singular node without earlier candidate
  separation,   // S<from>_<to>: added by `solve` (tools/quantize/separation.h): the quantized
                // across-displacement of a separatrix that deviated more than alpha is >= 1
};
const char* to_string(RowKind k);

struct IlpTerm {
  int var = -1;
  long coef = 0;
  friend bool operator==(IlpTerm a, IlpTerm b) { return a.var == b.var && a.coef == b.coef; }
};

struct IlpRow {
  RowKind kind = RowKind::validity;
  std::string name;
  std::vector<IlpTerm> terms;  // sorted by variable, non-zero coefficients
  bool equality = false;       // true: "= rhs", false: ">= rhs"
  long rhs = 0;
  // Provenance.
  int patch = -1, pair = -1;   // consistency: patch and side pair (0: sides 0/2, 1: sides 1/3)
  int trace = -1;              // trace rows
  int crossing = -1;           // index into the trace's crossings (-1 for `end` rows)
  int prefix_arcs = 0;         // trace rows: number of arcs of the prefix
  int node = -1;               // trace rows: the node where the prefix ends
  // separation rows: the separatrix's singular nodes, its exact (along, across)
  // displacement, and the round of `solve` that added it (1, 2, ...)
  int from_node = -1, to_node = -1;
  double along = 0, across = 0;
  int round = 0;
  std::string embedding;   // added because tmq-embed could not embed it: why (embed::SeparatrixError::reason,
                           // for the LP comment); empty: added for its deviation
};

struct IlpVariable {
  std::string name;        // "q_a<representative>"
  int representative = -1; // smallest arc id of the class
  std::vector<int> arcs;   // the class, ascending
  double cost = 0;         // sum of the arcs' l_perp
};

// qgp: e_a<arc> >= |q_v - target| for the arcs of one class that have one
// parametric length (a class is all of one length, but nothing relies on it):
// rows E_a<arc>_lo (e - q >= -target) and E_a<arc>_hi (e + q >= target), the
// continuous column e_a<arc> with cost `weight` in the objective.
struct DeviationTerm {
  int var = -1;         // the class's variable
  int arc = -1;         // its smallest arc of this length (names e_a<arc>, E_a<arc>_*)
  double length = 0;    // parametric length of those arcs
  double target = 0;    // length / edge_length
  long weight = 0;      // how many arcs of the class have this length
  std::string name;     // "e_a<arc>"
};

struct IlpModel {
  std::string source;          // the T-mesh's file name (for comments)
  double traced_alpha = 0;     // the T-mesh's alpha
  double alpha = 0;            // the alpha used for motorcycle traces
  int n_arcs = 0, n_traces = 0, n_patches = 0;
  std::vector<IlpVariable> vars;     // ordered by representative
  std::vector<int> var_of_arc;       // arc -> variable, -1 for arcs of length 0 (q = 0)
  long n_zero_length_arcs = 0;       // arcs of parametric length 0: fixed q = 0, no variable
  std::vector<IlpRow> rows;          // consistency rows (by patch), then trace rows (by trace)
  long dropped_consistency = 0;      // multi-arc side pairs whose row cancelled to 0 = 0
  long traces_without_row = 0;
  Objective objective = Objective::paper;
  double edge_length = 0;              // qgp only
  std::vector<DeviationTerm> deviation;  // qgp only, ordered by variable, then arc

  long count(RowKind k) const;
};

// Builds the model. Throws UsageError for an alpha below the T-mesh's or
// outside (0, 45], AlgorithmError if the T-mesh breaks an invariant the
// construction needs (e.g. crossing records that do not follow the arcs).
IlpModel build_ilp(const TMesh& t, const IlpOptions& options, const std::string& source_name);

// Value of a row's left-hand side for per-variable values x.
long row_activity(const IlpRow& row, const std::vector<long>& x);
bool row_satisfied(const IlpRow& row, const std::vector<long>& x);
// Indices of the rows x violates (and of nothing else: x >= 0 is not checked).
std::vector<int> violated_rows(const IlpModel& m, const std::vector<long>& x);
// Objective value of x (for qgp: sum of weight * |x - target|).
double objective_value(const IlpModel& m, const std::vector<long>& x);

}  // namespace tmq
