#include "tools/quantize/mps_writer.h"

#include <ostream>

#include "formats/text_io.h"
#include "tools/quantize/qgp_objective.h"

namespace tmq {

void write_mps_text(std::ostream& o, const IlpModel& m) {
  o << "* tmq-quantize: the quantization ILP of a T-mesh (paper Sections 4-5), free MPS.\n"
    << "* The same model as the LP file (tmq-quantize emit -o FILE.lp); row and column names match.\n"
    << "* source: " << (m.source.empty() ? "-" : m.source) << ", alpha " << format_double(m.alpha) << "\n"
    << "* " << m.vars.size() << " integer columns, " << m.rows.size() << " rows; minimize obj.\n"
    << "* Every column has the explicit bound 0 <= q < infinity (PL).\n";
  if (!m.deviation.empty())
    o << "* QGP objective (--objective qgp --edge-length " << format_double(m.edge_length) << "): " << m.deviation.size()
      << " continuous columns e_a<k> after INTEND, rows E_a<k>_lo/_hi/_mid last.\n";
  o << "NAME tmq_quantize\n";
  o << "ROWS\n N obj\n";
  for (const IlpRow& r : m.rows) o << " " << (r.equality ? "E" : "G") << " " << r.name << "\n";
  for (const DeviationTerm& d : m.deviation)
    for (const DeviationRow& r : deviation_rows(d)) o << " G " << r.name << "\n";
  // Column-wise entries.
  std::vector<std::vector<std::pair<int, long>>> col(m.vars.size());
  for (size_t i = 0; i < m.rows.size(); ++i)
    for (const IlpTerm& x : m.rows[i].terms) col[x.var].push_back({static_cast<int>(i), x.coef});
  o << "COLUMNS\n";
  // Data lines are indented by four blanks as in fixed MPS: CBC's reader takes
  // " RHS ..." with one blank for a section header.
  if (!m.vars.empty()) o << "    MARKER 'MARKER' 'INTORG'\n";
  size_t next_dev = 0;  // m.deviation is ordered by variable
  for (size_t v = 0; v < m.vars.size(); ++v) {
    const std::string& name = m.vars[v].name;
    o << "    " << name << " obj " << format_double(m.vars[v].cost) << "\n";
    for (auto [row, coef] : col[v]) o << "    " << name << " " << m.rows[row].name << " " << coef << "\n";
    for (; next_dev < m.deviation.size() && m.deviation[next_dev].var == static_cast<int>(v); ++next_dev)
      for (const DeviationRow& r : deviation_rows(m.deviation[next_dev]))
        if (r.q_coef != 0) o << "    " << name << " " << r.name << " " << format_double(r.q_coef) << "\n";
  }
  if (!m.vars.empty()) o << "    MARKER 'MARKER' 'INTEND'\n";
  for (const DeviationTerm& d : m.deviation) {
    o << "    " << d.name << " obj " << d.weight << "\n";
    for (const DeviationRow& r : deviation_rows(d)) o << "    " << d.name << " " << r.name << " 1\n";
  }
  o << "RHS\n";
  for (const IlpRow& r : m.rows)
    if (r.rhs != 0) o << "    RHS " << r.name << " " << r.rhs << "\n";
  for (const DeviationTerm& d : m.deviation)
    for (const DeviationRow& r : deviation_rows(d))
      if (r.rhs != 0) o << "    RHS " << r.name << " " << format_double(r.rhs) << "\n";
  o << "BOUNDS\n";
  for (const IlpVariable& v : m.vars) o << " PL BND " << v.name << "\n";
  for (const DeviationTerm& d : m.deviation) o << " PL BND " << d.name << "\n";
  o << "ENDATA\n";
}

}  // namespace tmq
