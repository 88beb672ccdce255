#include "tools/metrics/input_report.h"

#include <cmath>
#include <cstdio>
#include <ostream>

#include "formats/connectivity.h"
#include "formats/obj_io.h"
#include "formats/predicates.h"
#include "formats/text_io.h"
#include "tools/metrics/json_text.h"
#include "formats/validate.h"

namespace tmq {

InputReport make_input_report(const std::string& path, const InputReportOptions& options) {
  InputReport r;
  r.file = path;
  TriMesh mesh = read_mesh_file(path, MeshReadOptions{options.weld});
  r.welded_vertices = mesh.welded_vertices;
  r.isolated_vertices = count_isolated_vertices(mesh);
  SeamlessOptions so = options.seamless;
  so.keep_going = true;
  SeamlessMesh S = make_seamless_mesh(std::move(mesh), so);
  const TriMesh& m = S.mesh;
  const Connectivity& c = S.conn;
  r.vertices = m.num_vertices();
  r.faces = m.num_faces();
  r.edges = c.num_edges();
  for (int h = 0; h < 3 * r.faces; ++h) r.boundary_edges += c.twin[h] < 0;
  const auto loops = boundary_loops(m, c);
  r.boundary_loops = static_cast<int>(loops.size());
  for (char f : S.edge_is_feature) r.feature_edges += f;
  // components
  std::vector<int> comp;
  const int nc = face_components(m, c, &comp);
  r.components.assign(nc, {});
  for (int f = 0; f < r.faces; ++f) ++r.components[comp[f]].faces;
  for (int e = 0; e < r.edges; ++e) ++r.components[comp[c.edge_halfedge[e] / 3]].edges;
  for (int v = 0; v < r.vertices; ++v)
    if (c.vertex_halfedge[v] >= 0) ++r.components[comp[c.vertex_halfedge[v] / 3]].vertices;
  for (const auto& l : loops) ++r.components[comp[l[0] / 3]].boundary_loops;
  for (auto& ci : r.components) {
    ci.euler_characteristic = ci.vertices - ci.edges + ci.faces;
    ci.genus = (2 - ci.euler_characteristic - ci.boundary_loops) / 2;
    r.euler_characteristic += ci.euler_characteristic;
  }
  for (int v = 0; v < r.vertices; ++v) {
    if (c.vertex_halfedge[v] < 0) continue;
    if (S.vertex_kind[v] == VertexKind::cone) ++r.cones_by_valence[S.vertex_valence[v]];
    if (S.vertex_kind[v] == VertexKind::boundary_corner) ++r.boundary_corners_by_valence[S.vertex_valence[v]];
  }
  r.sanitize = S.report;
  r.holonomy_valence_mismatches = S.report.holonomy_valence_mismatches;
  r.folded_faces = S.folded_faces;
  r.degenerate_faces = S.degenerate_faces;
  r.distortion = measure_map_distortion(m);
  r.contract_violation = check_seamless_contract(S);
  r.defects = S.defects;
  if (!r.contract_violation.empty() && r.defects.empty())
    r.defects.push_back({ExitCode::algorithm, "sanitization broke its contract: " + r.contract_violation +
                                                  " (please report)"});
  r.exit_code = r.defects.empty() ? 0 : static_cast<int>(r.defects.front().code);
  return r;
}

namespace {

std::string g3(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

std::string histogram_text(const std::map<int, int>& h) {
  int total = 0;
  std::string s;
  for (const auto& [k, n] : h) {
    total += n;
    s += (s.empty() ? "" : ", ") + std::string("valence ") + std::to_string(k) + " x " + std::to_string(n);
  }
  return std::to_string(total) + (s.empty() ? "" : " (" + s + ")");
}

std::string ids_text(const std::vector<int>& ids, size_t n) {
  std::string s;
  for (size_t i = 0; i < ids.size() && i < n; ++i) s += (i ? " " : "") + std::to_string(ids[i]);
  if (ids.size() > n) s += " ...";
  return s;
}


std::string json_ids(const std::vector<int>& ids) {
  std::string s = "[";
  for (size_t i = 0; i < ids.size(); ++i) s += (i ? ", " : "") + std::to_string(ids[i]);
  return s + "]";
}

std::string verdict(const InputReport& r) {
  if (r.defects.empty()) return "ok: usable by the pipeline";
  return "refused (exit " + std::to_string(r.exit_code) + "): " + std::to_string(r.defects.size()) +
         " defect(s), see the error messages";
}

}  // namespace

void write_input_report_text(std::ostream& o, const InputReport& r) {
  const SanitizeReport& s = r.sanitize;
  auto line = [&](const std::string& k, const std::string& v) {
    o << k << std::string(k.size() < 22 ? 22 - k.size() : 1, ' ') << v << '\n';
  };
  line("file", r.file);
  line("vertices", std::to_string(r.vertices) + " (" + std::to_string(r.welded_vertices) + " welded, " +
                       std::to_string(r.isolated_vertices) + " isolated)");
  line("faces", std::to_string(r.faces));
  line("edges", std::to_string(r.edges) + " (" + std::to_string(r.boundary_edges) + " boundary, " +
                    std::to_string(s.num_cut_edges) + " seam/cut)");
  line("components", std::to_string(r.components.size()));
  for (size_t i = 0; i < r.components.size(); ++i) {
    const ComponentInfo& c = r.components[i];
    line("  component " + std::to_string(i),
         std::to_string(c.faces) + " faces, chi " + std::to_string(c.euler_characteristic) + ", " +
             std::to_string(c.boundary_loops) + " boundary loops, genus " + std::to_string(c.genus));
  }
  line("euler characteristic", std::to_string(r.euler_characteristic));
  line("boundary loops", std::to_string(r.boundary_loops));
  line("feature edges", std::to_string(r.feature_edges));
  line("cones", histogram_text(r.cones_by_valence));
  line("boundary corners", histogram_text(r.boundary_corners_by_valence));
  line("poincare-hopf", std::to_string(s.poincare_hopf_sum) + " (expected 4 x chi = " +
                            std::to_string(s.poincare_hopf_expected) + ")" +
                            (s.poincare_hopf_sum == s.poincare_hopf_expected ? "" : " MISMATCH"));
  line("uv extent", g3(s.uv_extent));
  line("seam residual before", g3(s.seam_residual_before) + " (relative " + g3(s.seam_residual_before / s.uv_extent) +
                                   ", " + std::to_string(s.num_seam_edges_above_tolerance) + " edges above tolerance)");
  line("seam residual after", g3(s.seam_residual_after));
  int ex;
  std::frexp(s.grid, &ex);
  line("grid", "2^" + std::to_string(ex - 1) + " = " + g3(s.grid));
  line("max uv displacement", g3(s.max_uv_displacement) + " (relative " + g3(s.max_uv_displacement / s.uv_extent) + ")");
  line("folded uv triangles", std::to_string(s.num_folded_faces) +
                                  (r.folded_faces.empty() ? "" : " (faces " + ids_text(r.folded_faces, 20) + ")"));
  line("degenerate uv triangles", std::to_string(s.num_degenerate_faces) +
                                      (r.degenerate_faces.empty() ? "" : " (faces " + ids_text(r.degenerate_faces, 20) + ")"));
  const MapDistortion& d = r.distortion;
  line("map distortion", "orthogonality " + g3(d.orthogonality) + " (5% of the area below " +
                             g3(d.orthogonality_p05) + "), conformal " + g3(d.conformal) +
                             ", log area scale std " + g3(d.log_area_scale_std) + " (" +
                             std::to_string(d.faces) + " faces, " + std::to_string(d.skipped) +
                             " skipped)");
  line("boundary alignment", "max misalignment " + g3(s.max_boundary_misalignment) + " (relative " +
                                 g3(s.max_boundary_misalignment / s.uv_extent) + ", ratio " +
                                 g3(s.max_boundary_misalignment_ratio) + "), " +
                                 std::to_string(s.unaligned_edges.size()) + " unaligned edges");
  line("contract", r.contract_violation.empty() ? "exact (formats/seamless.h holds)" : "VIOLATED: " + r.contract_violation);
  line("verdict", verdict(r));
}

void write_input_report_json(std::ostream& o, const InputReport& r) {
  const SanitizeReport& s = r.sanitize;
  o << "{\n";
  auto kv = [&](const std::string& k, const std::string& v, bool last = false) {
    o << "  " << json_string(k) << ": " << v << (last ? "\n" : ",\n");
  };
  kv("file", json_string(r.file));
  kv("vertices", std::to_string(r.vertices));
  kv("welded_vertices", std::to_string(r.welded_vertices));
  kv("isolated_vertices", std::to_string(r.isolated_vertices));
  kv("faces", std::to_string(r.faces));
  kv("edges", std::to_string(r.edges));
  kv("boundary_edges", std::to_string(r.boundary_edges));
  kv("cut_edges", std::to_string(s.num_cut_edges));
  std::string comps = "[";
  for (size_t i = 0; i < r.components.size(); ++i) {
    const ComponentInfo& c = r.components[i];
    comps += std::string(i ? ", " : "") + "{\"faces\": " + std::to_string(c.faces) +
             ", \"vertices\": " + std::to_string(c.vertices) + ", \"edges\": " + std::to_string(c.edges) +
             ", \"euler_characteristic\": " + std::to_string(c.euler_characteristic) +
             ", \"boundary_loops\": " + std::to_string(c.boundary_loops) + ", \"genus\": " + std::to_string(c.genus) + "}";
  }
  kv("components", comps + "]");
  kv("euler_characteristic", std::to_string(r.euler_characteristic));
  kv("boundary_loops", std::to_string(r.boundary_loops));
  kv("feature_edges", std::to_string(r.feature_edges));
  int ncones = 0, ncorners = 0;
  for (const auto& [k, n] : r.cones_by_valence) ncones += n;
  for (const auto& [k, n] : r.boundary_corners_by_valence) ncorners += n;
  kv("cones", std::to_string(ncones));
  kv("cones_by_valence", json_histogram(r.cones_by_valence));
  kv("boundary_corners", std::to_string(ncorners));
  kv("boundary_corners_by_valence", json_histogram(r.boundary_corners_by_valence));
  kv("poincare_hopf_sum", std::to_string(s.poincare_hopf_sum));
  kv("poincare_hopf_expected", std::to_string(s.poincare_hopf_expected));
  kv("holonomy_valence_mismatches", std::to_string(r.holonomy_valence_mismatches));
  kv("uv_extent", format_double(s.uv_extent));
  kv("seam_residual_before", format_double(s.seam_residual_before));
  kv("seam_residual_before_relative", format_double(s.seam_residual_before / s.uv_extent));
  kv("seam_edges_above_tolerance", std::to_string(s.num_seam_edges_above_tolerance));
  kv("seam_residual_after", format_double(s.seam_residual_after));
  kv("grid", format_double(s.grid));
  kv("max_uv_displacement", format_double(s.max_uv_displacement));
  kv("max_uv_displacement_relative", format_double(s.max_uv_displacement / s.uv_extent));
  kv("folded_uv_triangles", std::to_string(s.num_folded_faces));
  kv("folded_faces", json_ids(r.folded_faces));
  kv("degenerate_uv_triangles", std::to_string(s.num_degenerate_faces));
  kv("degenerate_faces", json_ids(r.degenerate_faces));
  kv("map_orthogonality", format_double(r.distortion.orthogonality));
  kv("map_orthogonality_p05", format_double(r.distortion.orthogonality_p05));
  kv("map_conformal_distortion", format_double(r.distortion.conformal));
  kv("map_log_area_scale_std", format_double(r.distortion.log_area_scale_std));
  kv("map_distortion_faces", std::to_string(r.distortion.faces));
  kv("map_distortion_skipped", std::to_string(r.distortion.skipped));
  kv("boundary_max_misalignment", format_double(s.max_boundary_misalignment));
  kv("boundary_max_misalignment_relative", format_double(s.max_boundary_misalignment / s.uv_extent));
  kv("boundary_max_misalignment_ratio", format_double(s.max_boundary_misalignment_ratio));
  kv("unaligned_edges", std::to_string(s.unaligned_edges.size()));
  kv("contract_ok", r.contract_violation.empty() ? "true" : "false");
  std::string d = "[";
  for (size_t i = 0; i < r.defects.size(); ++i)
    d += std::string(i ? ", " : "") + "{\"exit_code\": " + std::to_string(static_cast<int>(r.defects[i].code)) +
         ", \"message\": " + json_string(r.defects[i].message) + "}";
  kv("defects", d + "]");
  kv("usable", r.defects.empty() ? "true" : "false");
  kv("exit_code", std::to_string(r.exit_code));
  kv("verdict", json_string(verdict(r)), true);
  o << "}\n";
}

}  // namespace tmq
