#include "tools/metrics/tmesh_report.h"

#include <algorithm>
#include <ostream>

#include "formats/errors.h"
#include "formats/text_io.h"
#include "tools/metrics/json_text.h"

namespace tmq {

TMeshReport make_tmesh_report(const std::string& path) {
  TMeshReport r;
  r.file = path;
  const TMesh t = read_tmesh(read_text_file(path), path);
  r.input = t.input;
  r.alpha = t.alpha;
  r.mesh_vertices = t.mesh_vertices;
  r.mesh_faces = t.mesh_faces;
  r.nodes = static_cast<int>(t.nodes.size());
  r.traces = static_cast<int>(t.traces.size());
  r.arcs = static_cast<int>(t.arcs.size());
  r.patches = static_cast<int>(t.patches.size());
  for (const char* k : {"cone", "corner", "crossing", "tjunction"}) r.nodes_by_kind[k] = 0;
  for (const TNode& n : t.nodes) {
    ++r.nodes_by_kind[to_string(n.kind)];
    if (n.kind == NodeKind::cone) ++r.cones_by_valence[n.valence];
  }
  for (const char* k : {"motorcycle", "boundary", "feature"}) r.traces_by_kind[k] = 0;
  for (const TTrace& tr : t.traces) {
    ++r.traces_by_kind[to_string(tr.kind)];
    if (tr.kind == TraceKind::motorcycle) ++r.stops[to_string(tr.stop)];
    r.crossings += static_cast<int>(tr.crossings.size());
    r.total_trace_length += tr.length;
    r.max_trace_length = std::max(r.max_trace_length, tr.length);
  }
  for (const TArc& a : t.arcs) r.zero_length_arcs += a.length == 0;
  for (const TPatch& p : t.patches) r.degenerate_patches += p.width == 0 || p.height == 0;
  r.euler = r.nodes - r.arcs + r.patches;
  r.quantized = t.quantized();
  if (r.quantized) {
    r.quantization = check_quantization(t);
    r.defects = describe_defects(t, r.quantization);
    for (const TPatch& p : t.patches) {
      long w = 0, h = 0;
      for (const HalfArc& x : p.sides[0]) w += t.arcs[x.arc].q;
      for (const HalfArc& x : p.sides[1]) h += t.arcs[x.arc].q;
      r.quantized_patches_nonzero += w > 0 && h > 0;
    }
    if (!r.quantization.ok()) r.exit_code = static_cast<int>(ExitCode::algorithm);
  }
  return r;
}

namespace {


template <class K>
std::string hist_text(const std::map<K, int>& m) {
  std::string s;
  for (const auto& [k, v] : m) {
    if (!s.empty()) s += ", ";
    if constexpr (std::is_same_v<K, int>) s += "valence " + std::to_string(k) + " x " + std::to_string(v);
    else s += k + " " + std::to_string(v);
  }
  return s.empty() ? "none" : s;
}

}  // namespace

void write_tmesh_report_text(std::ostream& o, const TMeshReport& r) {
  auto line = [&](const std::string& k, const std::string& v) {
    o << k << std::string(k.size() < 22 ? 22 - k.size() : 1, ' ') << v << "\n";
  };
  line("file", r.file);
  line("traced from", r.input + " (" + std::to_string(r.mesh_vertices) + " vertices, " +
                          std::to_string(r.mesh_faces) + " faces)");
  line("alpha", format_double(r.alpha) + " deg");
  line("nodes", std::to_string(r.nodes) + " (" + hist_text(r.nodes_by_kind) + ")");
  line("cones", hist_text(r.cones_by_valence));
  line("traces", std::to_string(r.traces) + " (" + hist_text(r.traces_by_kind) + ")");
  line("motorcycles stopped", hist_text(r.stops));
  line("crossing records", std::to_string(r.crossings));
  line("arcs", std::to_string(r.arcs) + " (" + std::to_string(r.zero_length_arcs) + " of length 0)");
  line("patches", std::to_string(r.patches) + " (" + std::to_string(r.degenerate_patches) + " of width or height 0)");
  line("V - E + F", std::to_string(r.euler));
  line("trace length", "total " + format_double(r.total_trace_length) + ", longest " + format_double(r.max_trace_length));
  line("invariants", "ok (indices, arc chains, crossing records, closed four-sided patches, equal opposite sides)");
  if (!r.quantized) {
    line("quantization", "none (run tmq-quantize solve)");
  } else {
    const QuantizationReport& q = r.quantization;
    line("quantization", std::to_string(q.n_zero_arcs) + " arcs with q = 0, " + std::to_string(q.n_collapsed_patches) +
                             " patches collapsed, " + std::to_string(r.quantized_patches_nonzero) +
                             " patches of positive area");
    line("consistency", q.consistent() ? "pass" : "FAIL (" + std::to_string(q.n_inconsistent) + " patches)");
    line("validity", q.valid() ? "pass (no two singular nodes coincide)"
                               : "FAIL (" + std::to_string(q.n_collapsed_groups) + " groups of coinciding singular nodes)");
    for (const std::string& d : r.defects) line("  defect", d);
  }
}

void write_tmesh_report_json(std::ostream& o, const TMeshReport& r) {
  o << "{\n";
  o << "  \"file\": " << json_string(r.file) << ",\n";
  o << "  \"input\": " << json_string(r.input) << ",\n";
  o << "  \"mesh_vertices\": " << r.mesh_vertices << ",\n";
  o << "  \"mesh_faces\": " << r.mesh_faces << ",\n";
  o << "  \"alpha\": " << format_double(r.alpha) << ",\n";
  o << "  \"nodes\": " << r.nodes << ",\n";
  o << "  \"nodes_by_kind\": " << json_histogram(r.nodes_by_kind) << ",\n";
  o << "  \"cones_by_valence\": " << json_histogram(r.cones_by_valence) << ",\n";
  o << "  \"traces\": " << r.traces << ",\n";
  o << "  \"traces_by_kind\": " << json_histogram(r.traces_by_kind) << ",\n";
  o << "  \"motorcycle_stops\": " << json_histogram(r.stops) << ",\n";
  o << "  \"crossing_records\": " << r.crossings << ",\n";
  o << "  \"arcs\": " << r.arcs << ",\n";
  o << "  \"zero_length_arcs\": " << r.zero_length_arcs << ",\n";
  o << "  \"patches\": " << r.patches << ",\n";
  o << "  \"degenerate_patches\": " << r.degenerate_patches << ",\n";
  o << "  \"euler\": " << r.euler << ",\n";
  o << "  \"total_trace_length\": " << format_double(r.total_trace_length) << ",\n";
  o << "  \"max_trace_length\": " << format_double(r.max_trace_length) << ",\n";
  o << "  \"quantized\": " << (r.quantized ? "true" : "false");
  if (r.quantized) {
    const QuantizationReport& q = r.quantization;
    o << ",\n  \"zero_arcs\": " << q.n_zero_arcs << ",\n";
    o << "  \"collapsed_patches\": " << q.n_collapsed_patches << ",\n";
    o << "  \"positive_area_patches\": " << r.quantized_patches_nonzero << ",\n";
    o << "  \"consistent\": " << (q.consistent() ? "true" : "false") << ",\n";
    o << "  \"valid\": " << (q.valid() ? "true" : "false") << ",\n";
    o << "  \"defects\": [";
    for (size_t i = 0; i < r.defects.size(); ++i) o << (i ? ", " : "") << json_string(r.defects[i]);
    o << "]";
  }
  o << "\n}\n";
}

}  // namespace tmq
