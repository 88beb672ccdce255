#include "tools/quantize/lp_writer.h"

#include <cmath>
#include <cstdio>
#include <ostream>

#include "formats/text_io.h"
#include "tools/quantize/qgp_objective.h"

namespace tmq {

namespace {

constexpr int kTermsPerLine = 8;
constexpr int kIdsPerLine = 20;

std::string term(long coef, const std::string& name) {
  if (coef == 1) return "+" + name;
  if (coef == -1) return "-" + name;
  return (coef > 0 ? "+" : "") + std::to_string(coef) + " " + name;
}

std::string cost_term(double cost, const std::string& name) {
  return (cost < 0 ? "" : "+") + format_double(cost) + " " + name;
}

// "0 4 9 ..." (at most `limit` ids, then "... (N more)").
std::string id_list(const std::vector<int>& ids, size_t limit) {
  std::string s;
  for (size_t i = 0; i < ids.size() && i < limit; ++i) s += (i ? " " : "") + std::to_string(ids[i]);
  if (ids.size() > limit) s += " ... (" + std::to_string(ids.size() - limit) + " more)";
  return s;
}

std::string half_arcs(const std::vector<HalfArc>& side) {
  std::string s;
  for (size_t i = 0; i < side.size(); ++i) {
    if (i == 16) return s + " ... (" + std::to_string(side.size() - 16) + " more)";
    s += (i ? " " : "") + std::string(side[i].forward ? "+" : "-") + std::to_string(side[i].arc);
  }
  return s;
}

std::string degrees(double l_short, double l_long) {
  char buf[32];
  const double a = l_long > 0 ? std::atan(l_short / l_long) * 180.0 / M_PI : 90.0;
  std::snprintf(buf, sizeof buf, "%.4g", a);
  return buf;
}

void write_terms(std::ostream& o, const std::vector<std::string>& terms) {
  for (size_t i = 0; i < terms.size(); ++i) {
    if (i > 0) o << (i % kTermsPerLine == 0 ? "\n  " : " ");
    o << terms[i];
  }
}

std::string trace_comment(const IlpRow& r, const TMesh& t, const IlpModel& m) {
  const TTrace& tr = t.traces[r.trace];
  const TNode& origin = t.nodes[tr.origin];
  std::vector<int> prefix(tr.arcs.begin(), tr.arcs.begin() + r.prefix_arcs);
  std::string s = "trace " + std::to_string(r.trace) + " (" + to_string(tr.kind) + " from " + to_string(origin.kind) +
                  " node " + std::to_string(tr.origin) + ", alpha " +
                  format_double(tr.kind == TraceKind::motorcycle ? m.alpha : 0.0) + "): prefix of " +
                  std::to_string(r.prefix_arcs) + (r.prefix_arcs == 1 ? " arc [" : " arcs [") + id_list(prefix, 12) +
                  "] up to node " + std::to_string(r.node);
  if (r.kind == RowKind::end) {
    s += ", where it ends at a " + std::string(to_string(t.nodes[r.node].kind)) +
         "; no crossing before it is a candidate: the two are separated along it";
    return s;
  }
  const TCrossing& c = tr.crossings[r.crossing];
  s += ", crossing trace " + std::to_string(c.other) + " (l_self " + format_double(c.l_self) + ", l_other " +
       format_double(c.l_other) + ", ";
  if (r.kind == RowKind::validity)
    s += "the other trace was there first): S_" + std::to_string(r.trace) + "* validity, Eq. (3)";
  else
    s += "this trace was first, atan(l_self/l_other) = " + degrees(c.l_self, c.l_other) + " deg > alpha): layout, Eq. (4)";
  return s;
}

}  // namespace

void write_lp_text(std::ostream& o, const IlpModel& m, const TMesh& t) {
  o << "/* tmq-quantize: the quantization ILP of a T-mesh (paper Sections 4-5), lp_solve LP format.\n"
    << "   Format: formats/FORMATS.md, section \"tmq-quantize / LP file\".\n"
    << "   source: " << (m.source.empty() ? "-" : m.source) << " (traced with alpha " << format_double(m.traced_alpha)
    << ")\n"
    << "   alpha: " << format_double(m.alpha) << " degrees for motorcycle traces, 0 for boundary and feature traces\n"
    << "   T-mesh: " << m.n_arcs << " arcs, " << m.n_traces << " traces, " << m.n_patches << " patches\n"
    << "   variables: " << m.vars.size() << " integer, one per class of arcs that consistency forces equal;\n"
    << "     the " << m.n_zero_length_arcs << " arc(s) of parametric length 0 are no variables: their q is 0\n"
    << "   rows: " << m.count(RowKind::consistency) << " consistency (P<patch>_u, P<patch>_v), "
    << m.count(RowKind::validity) << " validity (T<trace>_valid),\n"
    << "         " << m.count(RowKind::layout) << " layout (T<trace>_layout), " << m.count(RowKind::end)
    << " end (T<trace>_end); " << m.traces_without_row << " trace(s) need no row, " << m.dropped_consistency
    << " consistency row(s) cancelled to 0 = 0\n";
  if (m.count(RowKind::separation) > 0)
    o << "         " << m.count(RowKind::separation)
      << " separation (S<k>_n<from>_n<to>), added by tmq-quantize solve for separatrices deviating more than alpha\n";
  if (m.objective == Objective::qgp)
    o << "         " << 3 * m.deviation.size() << " QGP deviation (E_a<k>_lo, E_a<k>_hi, E_a<k>_mid) with " << m.deviation.size()
      << " continuous columns e_a<k>; motorcycles have no layout rows (--objective qgp)\n";
  o
    << "   bounds: none written; lp_solve's default lower bound 0 is constraint (1), q >= 0.\n"
    << "   Solve: lp_solve -S4 FILE.lp > FILE.sol; tmq-quantize apply IN.tmesh FILE.sol -o OUT.tmesh */\n\n";

  if (m.objective == Objective::qgp)
    o << "/* Objective (QGP baseline, --objective qgp --edge-length " << format_double(m.edge_length)
      << "; paper Section 7.1, [CBK15]):\n"
      << "   minimize the sum over arcs of |q - length / " << format_double(m.edge_length)
      << "|, as sum of weight * e_a<k> where e_a<k> >= |q - target|\n"
      << "   (rows E_a<k>_lo, E_a<k>_hi, E_a<k>_mid; weight: the arcs of the class with that length). The q's are listed with\n"
      << "   cost 0 so that the columns keep the model's order. No layout rows (4) for motorcycle traces. */\n";
  else
    o << "/* Objective (5): minimize the sum over arcs of l_perp * q (a variable's cost is the sum over its arcs) */\n";
  o << "min: ";
  {
    std::vector<std::string> terms;
    for (const IlpVariable& v : m.vars) terms.push_back(cost_term(v.cost, v.name));
    for (const DeviationTerm& d : m.deviation) terms.push_back(cost_term(static_cast<double>(d.weight), d.name));
    write_terms(o, terms);
  }
  o << ";\n";

  // One section per group of rows: a header comment once, then per row its
  // provenance comment and "name: terms (= | >=) rhs;".
  auto section = [&](auto in_section, const char* header, auto comment) {
    bool first = true;
    for (const IlpRow& r : m.rows) {
      if (!in_section(r.kind)) continue;
      if (first) o << header;
      first = false;
      o << "/* " << comment(r) << " */\n";
      o << r.name << ": ";
      std::vector<std::string> terms;
      for (const IlpTerm& x : r.terms) terms.push_back(term(x.coef, m.vars[x.var].name));
      write_terms(o, terms);
      o << (r.equality ? " = " : " >= ") << r.rhs << ";\n";
    }
  };
  section([](RowKind k) { return k == RowKind::consistency; },
          "\n/* Consistency (2): opposite patch sides where a side has more than one arc */\n",
          [&](const IlpRow& r) {
            const TPatch& p = t.patches[r.patch];
            const int k = r.pair;
            return "patch " + std::to_string(r.patch) + " (W " + format_double(p.width) + " x H " +
                   format_double(p.height) + "), sides " + std::to_string(k) + " (" + half_arcs(p.sides[k]) +
                   ") and " + std::to_string(k + 2) + " (" + half_arcs(p.sides[k + 2]) + ")";
          });
  section([](RowKind k) { return k != RowKind::consistency && k != RowKind::separation; },
          "\n/* Validity (3) and layout (4): one row per trace, its shortest candidate prefix must be >= 1 */\n",
          [&](const IlpRow& r) { return trace_comment(r, t, m); });
  section([](RowKind k) { return k == RowKind::separation; },
          "\n/* Separation (tmq, formats/FORMATS.md): a separatrix of an earlier solution's layout joined two\n"
          "   singularities deviating more than alpha (or, with --mesh, that could not be embedded: without a\n"
          "   straight segment in its homotopy class, or making a patch corner reflex on the mesh); its\n"
          "   quantized displacement across (a sum of arc quantizations along its homotopy class) must be\n"
          "   >= 1 in the direction of the exact one */\n",
          [&](const IlpRow& r) {
            return "round " + std::to_string(r.round) + ": separatrix from node " + std::to_string(r.from_node) +
                   " to node " + std::to_string(r.to_node) + ", exact displacement " + format_double(r.along) +
                   " along, " + format_double(r.across) + " across (" + degrees(std::abs(r.across), r.along) + " deg" +
                   (r.embedding.empty() ? std::string() : "; " + r.embedding) + ")";
          });

  if (!m.deviation.empty()) {
    o << "\n/* QGP deviation: e_a<k> >= |q - length / " << format_double(m.edge_length)
      << "| for the arcs of a class with one length (k: the first of them); e_a<k> are continuous, >= 0;\n"
      << "   _lo, _hi: e >= -(q - t), e >= q - t; _mid: the chord through the integers floor(t), floor(t) + 1\n"
      << "   (holds for every integer q with e = |q - t|; it makes the LP relaxation tight) */\n";
    for (const DeviationTerm& d : m.deviation) {
      const std::string& q = m.vars[d.var].name;
      o << "/* " << q << ": " << d.weight << (d.weight == 1 ? " arc" : " arcs") << " of length "
        << format_double(d.length) << ", target " << format_double(d.target) << " */\n";
      for (const DeviationRow& r : deviation_rows(d)) {
        o << r.name << ": +" << d.name;
        if (r.q_coef == 1) o << " +" << q;
        else if (r.q_coef == -1) o << " -" << q;
        else if (r.q_coef != 0) o << " " << (r.q_coef > 0 ? "+" : "") << format_double(r.q_coef) << " " << q;
        o << " >= " << format_double(r.rhs) << ";\n";
      }
    }
  }

  if (!m.vars.empty()) {
    o << "\n/* Variables: q_a<r> is the quantization of every arc of its class (r = its smallest arc id) */\n";
    o << "int\n";
    for (size_t i = 0; i < m.vars.size(); ++i) {
      const IlpVariable& v = m.vars[i];
      o << "  " << v.name << (i + 1 < m.vars.size() ? "," : ";") << " /* arcs";
      for (size_t a = 0; a < v.arcs.size(); ++a) {
        if (a > 0 && a % kIdsPerLine == 0) o << "\n     ";
        o << " " << v.arcs[a];
      }
      o << " */\n";
    }
  }
}

}  // namespace tmq
