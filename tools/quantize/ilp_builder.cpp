#include "tools/quantize/ilp_builder.h"

#include <algorithm>
#include <map>

#include "formats/errors.h"
#include "formats/text_io.h"
#include "tools/quantize/qgp_objective.h"

namespace tmq {

const char* to_string(RowKind k) {
  switch (k) {
    case RowKind::consistency: return "consistency";
    case RowKind::validity: return "validity";
    case RowKind::layout: return "layout";
    case RowKind::end: return "end";
    case RowKind::separation: return "separation";
  }
  return "?";
}

const char* to_string(Objective o) { return o == Objective::qgp ? "qgp" : "paper"; }

long IlpModel::count(RowKind k) const {
  return std::count_if(rows.begin(), rows.end(), [k](const IlpRow& r) { return r.kind == k; });
}

namespace {

std::vector<IlpTerm> to_terms(const std::map<int, long>& coefs) {
  std::vector<IlpTerm> out;
  for (auto [v, c] : coefs)
    if (c != 0) out.push_back({v, c});
  return out;
}

bool is_singular(NodeKind k) { return k == NodeKind::cone || k == NodeKind::corner; }

}  // namespace

IlpModel build_ilp(const TMesh& t, const IlpOptions& options, const std::string& source_name) {
  IlpModel m;
  m.source = source_name;
  m.traced_alpha = t.alpha;
  m.alpha = t.alpha;
  if (options.alpha) {
    const double a = *options.alpha;
    if (!(a > 0 && a <= 45)) throw UsageError("--alpha must be in (0, 45] degrees, got " + format_double(a));
    if (a < t.alpha)
      throw UsageError("--alpha " + format_double(a) + " is below the alpha the T-mesh was traced with (" +
                       format_double(t.alpha) + "): its traces are too short for a smaller bound; re-trace with "
                       "tmq-trace --alpha " + format_double(a));
    if (options.objective == Objective::qgp)
      throw UsageError("--alpha has no effect with --objective qgp (it has no layout rows): leave it out");
    m.alpha = a;
  }
  m.objective = options.objective;
  const int A = static_cast<int>(t.arcs.size());
  m.n_arcs = A;
  m.n_traces = static_cast<int>(t.traces.size());
  m.n_patches = static_cast<int>(t.patches.size());

  // Classes of arcs forced equal: patches whose opposite sides are single arcs.
  const std::vector<int> class_of = arc_classes(t);
  m.var_of_arc.assign(A, -1);
  std::vector<int> var_of_root(A, -1);
  for (int a = 0; a < A; ++a) {
    // An arc of parametric length 0 (between traces on the same iso-line: the
    // symbolic perturbation's zero-width strips) carries no distance and is
    // quantized to 0; giving it q > 0 would separate singularities in a
    // direction the parametrization does not, beyond the alpha analysis. Its
    // class is all of length 0 (opposite sides of a patch have equal length),
    // so the whole class is fixed: no variable.
    if (t.arcs[a].length == 0) {
      ++m.n_zero_length_arcs;
      continue;
    }
    const int r = class_of[a];
    if (var_of_root[r] < 0) {
      var_of_root[r] = static_cast<int>(m.vars.size());
      IlpVariable v;
      v.representative = r;  // == a: roots are the smallest arc of their class
      v.name = "q_a" + std::to_string(r);
      m.vars.push_back(std::move(v));
    }
    const int v = var_of_root[r];
    m.var_of_arc[a] = v;
    m.vars[v].arcs.push_back(a);
    m.vars[v].cost += t.arcs[a].lperp;
  }

  // Consistency rows where a side pair has more than one arc.
  for (size_t p = 0; p < t.patches.size(); ++p) {
    const TPatch& P = t.patches[p];
    for (int k = 0; k < 2; ++k) {
      if (P.sides[k].size() == 1 && P.sides[k + 2].size() == 1) continue;
      std::map<int, long> coefs;
      for (const HalfArc& h : P.sides[k])
        if (m.var_of_arc[h.arc] >= 0) coefs[m.var_of_arc[h.arc]] += 1;
      for (const HalfArc& h : P.sides[k + 2])
        if (m.var_of_arc[h.arc] >= 0) coefs[m.var_of_arc[h.arc]] -= 1;
      IlpRow row;
      row.kind = RowKind::consistency;
      row.terms = to_terms(coefs);
      if (row.terms.empty()) {
        ++m.dropped_consistency;
        continue;
      }
      row.name = "P" + std::to_string(p) + (k == 0 ? "_u" : "_v");
      row.equality = true;
      row.rhs = 0;
      row.patch = static_cast<int>(p);
      row.pair = k;
      m.rows.push_back(std::move(row));
    }
  }

  // One row per trace: its shortest candidate prefix.
  for (size_t j = 0; j < t.traces.size(); ++j) {
    const TTrace& tr = t.traces[j];
    const double alpha_j = tr.kind == TraceKind::motorcycle ? m.alpha : 0.0;
    const double tan_a = tan_degrees(alpha_j);
    // Layout rows (4) for every trace, except: with --no-layout-rows (an
    // ablation) and with the QGP objective (Section 7.1), motorcycle traces get
    // none; boundary and feature traces keep theirs (alpha 0: the layout
    // follows them, as QGP's feature constraints make it).
    const bool layout =
        (options.layout_rows && m.objective == Objective::paper) || tr.kind != TraceKind::motorcycle;
    if (tr.crossings.size() > tr.arcs.size())
      throw AlgorithmError("trace " + std::to_string(j) + " has more crossing records than arcs");
    int chosen = -1;
    for (size_t k = 0; k < tr.crossings.size(); ++k) {
      const TCrossing& c = tr.crossings[k];
      if (t.arcs[tr.arcs[k]].to != c.node)
        throw AlgorithmError("trace " + std::to_string(j) + ": crossing record " + std::to_string(k) +
                             " is not at the end of its arc " + std::to_string(tr.arcs[k]));
      const bool candidate = c.other_first || (layout && !within_alpha(c.l_self, c.l_other, tan_a));
      if (candidate) {
        chosen = static_cast<int>(k);
        break;
      }
    }
    IlpRow row;
    row.trace = static_cast<int>(j);
    if (chosen >= 0) {
      const TCrossing& c = tr.crossings[chosen];
      row.kind = c.other_first ? RowKind::validity : RowKind::layout;
      row.crossing = chosen;
      row.prefix_arcs = chosen + 1;
      row.node = c.node;
    } else if (is_singular(t.nodes[tr.end].kind) && tr.crossings.size() < tr.arcs.size()) {
      // No crossing qualifies, but the trace runs into a singular node: the
      // two singular nodes must be separated along it.
      row.kind = RowKind::end;
      row.prefix_arcs = static_cast<int>(tr.arcs.size());
      row.node = tr.end;
    } else {
      ++m.traces_without_row;
      continue;
    }
    std::map<int, long> coefs;
    for (int k = 0; k < row.prefix_arcs; ++k)
      if (m.var_of_arc[tr.arcs[k]] >= 0) coefs[m.var_of_arc[tr.arcs[k]]] += 1;
    row.terms = to_terms(coefs);
    if (row.terms.empty())
      throw AlgorithmError("trace " + std::to_string(j) + ": its " + to_string(row.kind) +
                           " prefix has parametric length 0, so no quantization can separate its nodes");
    row.name = "T" + std::to_string(j) + "_" +
               (row.kind == RowKind::validity ? "valid" : row.kind == RowKind::layout ? "layout" : "end");
    row.equality = false;
    row.rhs = 1;
    m.rows.push_back(std::move(row));
  }
  if (m.objective == Objective::qgp) add_qgp_objective(t, options.edge_length, m);
  return m;
}

long row_activity(const IlpRow& row, const std::vector<long>& x) {
  long s = 0;
  for (const IlpTerm& term : row.terms) s += term.coef * x[term.var];
  return s;
}

bool row_satisfied(const IlpRow& row, const std::vector<long>& x) {
  const long a = row_activity(row, x);
  return row.equality ? a == row.rhs : a >= row.rhs;
}

std::vector<int> violated_rows(const IlpModel& m, const std::vector<long>& x) {
  std::vector<int> out;
  for (size_t i = 0; i < m.rows.size(); ++i)
    if (!row_satisfied(m.rows[i], x)) out.push_back(static_cast<int>(i));
  return out;
}

double objective_value(const IlpModel& m, const std::vector<long>& x) {
  if (m.objective == Objective::qgp) return qgp_objective_value(m, x);
  double s = 0;
  for (size_t v = 0; v < m.vars.size(); ++v) s += m.vars[v].cost * static_cast<double>(x[v]);
  return s;
}

}  // namespace tmq
