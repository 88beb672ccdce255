#include "tools/metrics/layout_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <set>

#include "formats/errors.h"
#include "formats/obj_io.h"
#include "formats/quantization_check.h"
#include "formats/text_io.h"
#include "tools/metrics/json_text.h"
#include "tools/metrics/feature_coverage.h"
#include "tools/metrics/quad_base_complex.h"

namespace tmq {

const char* to_string(CheckStatus s) {
  switch (s) {
    case CheckStatus::pass: return "pass";
    case CheckStatus::fail: return "FAIL";
    case CheckStatus::skipped: return "skipped";
  }
  return "?";
}

bool LayoutReport::all_pass() const {
  return std::none_of(checks.begin(), checks.end(), [](const LayoutCheck& c) { return c.status == CheckStatus::fail; });
}

int count_arc_classes(const TMesh& t) {
  const std::vector<int> class_of = arc_classes(t);
  int n = 0;
  // classes of parametric length 0 are no variables of the ILP (their q is 0)
  for (size_t i = 0; i < t.arcs.size(); ++i) n += class_of[i] == static_cast<int>(i) && t.arcs[i].length > 0;
  return n;
}

// ---------------------------------------------------------------- the report

namespace {

std::string resolve(const std::string& given, const std::string& layout_path) {
  namespace fs = std::filesystem;
  if (given.empty() || given == "-") return {};
  std::error_code ec;
  if (fs::is_regular_file(given, ec)) return given;
  const fs::path alt = fs::path(layout_path).parent_path() / given;
  if (fs::path(given).is_relative() && fs::is_regular_file(alt, ec)) return alt.string();
  return {};
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

void add(LayoutReport& r, const std::string& name, CheckStatus s, const std::string& detail) {
  r.checks.push_back({name, s, detail});
}

}  // namespace

LayoutReport make_layout_report(const std::string& path, const LayoutReportOptions& opt) {
  LayoutReport r;
  r.file = path;
  const Layout L = read_layout(read_text_file(path), path);
  r.faces = L.mesh_faces;
  r.alpha = L.alpha;
  r.patches = static_cast<int>(L.patches.size());
  r.layout_nodes = static_cast<int>(L.nodes.size());
  r.layout_arcs = static_cast<int>(L.arcs.size());
  r.separatrices = static_cast<int>(L.separatrices.size());
  for (const LayoutSeparatrix& s : L.separatrices) r.interior_separatrices += s.kind == SeparatrixKind::interior;
  r.d_mean_stored = L.d_mean();
  r.d_max_stored = L.d_max();
  r.density = measure_layout_density(L, opt.long_separatrix_arcs);

  // Stats logs (times, the alpha quantize used).
  RunStats st;
  for (const std::string& f : opt.stats) parse_run_stats(read_text_file(f), st);
  r.t_mcg_ms = st.t_mcg_ms();
  r.t_ilp_ms = st.t_ilp_ms();
  if (auto a = st.number("quantize.alpha")) r.alpha = *a;

  r.input_file = resolve(opt.input.empty() ? L.input : opt.input, path);
  if (!opt.input.empty() && r.input_file.empty()) throw IoError("input mesh not found", opt.input);
  r.tmesh_file = resolve(opt.tmesh.empty() ? L.tmesh : opt.tmesh, path);
  if (!opt.tmesh.empty() && r.tmesh_file.empty()) throw IoError("T-mesh not found", opt.tmesh);
  r.quads_file = opt.quads;
  if (!opt.model.empty()) r.model = opt.model;
  else {
    const std::string base = !L.input.empty() && L.input != "-" ? L.input : path;
    r.model = std::filesystem::path(base).stem().string();
  }

  // Node degrees.
  std::vector<int> degree(L.nodes.size(), 0);
  for (const LayoutArc& a : L.arcs) ++degree[a.from], ++degree[a.to];

  // --- T-mesh: #traces, #arcs, #variables, consistency, validity.
  if (!r.tmesh_file.empty()) {
    const TMesh t = read_tmesh(read_text_file(r.tmesh_file), r.tmesh_file);
    r.traces = static_cast<int>(t.traces.size());
    r.arcs = static_cast<int>(t.arcs.size());
    r.variables = count_arc_classes(t);
    if (t.mesh_faces != L.mesh_faces)
      add(r, "T-mesh matches layout", CheckStatus::fail,
          "the T-mesh is of a mesh with " + std::to_string(t.mesh_faces) + " faces, the layout of one with " +
              std::to_string(L.mesh_faces));
    if (!t.quantized()) {
      add(r, "consistency", CheckStatus::fail, r.tmesh_file + " is not quantized (q missing)");
      add(r, "validity", CheckStatus::fail, r.tmesh_file + " is not quantized (q missing)");
    } else {
      const QuantizationReport q = check_quantization(t);
      const std::vector<std::string> d = describe_defects(t, q);
      add(r, "consistency", q.consistent() ? CheckStatus::pass : CheckStatus::fail,
          q.consistent() ? "opposite sides of all " + std::to_string(t.patches.size()) + " T-mesh patches have equal q-sums"
                         : std::to_string(q.n_inconsistent) + " patches inconsistent" + (d.empty() ? "" : ": " + d[0]));
      add(r, "validity", q.valid() ? CheckStatus::pass : CheckStatus::fail,
          q.valid() ? "no two of the " + std::to_string(q.n_singular) + " singular nodes coincide"
                    : std::to_string(q.n_collapsed_groups) + " groups of coinciding singular nodes" +
                          (d.empty() ? "" : ": " + d.back()));
    }
  } else {
    const std::string why = "no T-mesh (" + (L.tmesh.empty() ? std::string("-") : L.tmesh) + " not found; use --tmesh)";
    add(r, "consistency", CheckStatus::skipped, why);
    add(r, "validity", CheckStatus::skipped, why);
  }

  // --- No T-junctions: no patch side has a node of degree > 2 inside it.
  {
    long tj = 0;
    std::string first;
    for (size_t p = 0; p < L.patches.size() && true; ++p)
      for (int s = 0; s < 4; ++s) {
        const auto& side = L.patches[p].sides[s];
        for (size_t i = 0; i + 1 < side.size(); ++i) {
          const LayoutArc& a = L.arcs[side[i].arc];
          const int node = side[i].forward ? a.to : a.from;
          if (degree[node] > 2) {
            if (!tj) first = "node " + std::to_string(node) + " (" + to_string(L.nodes[node].kind) + ", " +
                             std::to_string(degree[node]) + " arcs) inside side " + std::to_string(s) + " of patch " +
                             std::to_string(p);
            ++tj;
          }
        }
      }
    add(r, "no T-junctions", tj ? CheckStatus::fail : CheckStatus::pass,
        tj ? std::to_string(tj) + " T-junctions, first: " + first
           : "no node inside a side of any of the " + std::to_string(L.patches.size()) + " patches");
  }

  // --- Node valences: crossings 4 arcs, boundary nodes 3, cones valence, corners valence + 1.
  {
    long bad = 0;
    std::string first;
    for (size_t i = 0; i < L.nodes.size(); ++i) {
      const LayoutNode& n = L.nodes[i];
      const int want = n.kind == LayoutNodeKind::crossing   ? 4
                       : n.kind == LayoutNodeKind::boundary ? 3
                       : n.kind == LayoutNodeKind::cone     ? n.valence
                                                            : n.valence + 1;
      if (degree[i] != want) {
        if (!bad) first = "node " + std::to_string(i) + " (" + to_string(n.kind) + " of valence " +
                          std::to_string(n.valence) + ") has " + std::to_string(degree[i]) + " arcs, expected " +
                          std::to_string(want);
        ++bad;
      }
    }
    add(r, "node valences", bad ? CheckStatus::fail : CheckStatus::pass,
        bad ? std::to_string(bad) + " nodes, first: " + first
            : "crossings 4 arcs, boundary nodes 3, cones their valence, corners valence + 1");
  }

  // --- Input mesh: singularities, Euler characteristic, d from the parametrization.
  for (const LayoutNode& n : L.nodes) {
    if (n.kind == LayoutNodeKind::cone) ++r.cones, ++r.cones_by_valence[n.valence];
    if (n.kind == LayoutNodeKind::corner) ++r.corners;
  }
  r.d_mean = r.d_mean_stored;
  r.d_max = r.d_max_stored;
  for (const LayoutSeparatrix& s : L.separatrices) r.d_values.push_back(s.d);
  long input_feature_edges = 0;  // feature curves give layout arcs the quads alone do not show
  if (!r.input_file.empty()) {
    SeamlessOptions so;
    so.keep_going = true;
    so.allow_folds = true;
    so.allow_unaligned_boundary = true;
    MeshReadOptions ro;
    ro.weld = opt.weld;
    const SeamlessMesh m = make_seamless_mesh(read_mesh_file(r.input_file, ro), so);
    if (m.num_faces() != L.mesh_faces || m.num_vertices() != L.mesh_vertices) {
      add(r, "input mesh matches layout", CheckStatus::fail,
          r.input_file + " has " + std::to_string(m.num_vertices()) + " vertices and " + std::to_string(m.num_faces()) +
              " faces, the layout names " + std::to_string(L.mesh_vertices) + " and " + std::to_string(L.mesh_faces));
    } else {
      // Singularities of the input vs the layout's cone and corner nodes.
      std::set<std::pair<int, int>> in_cones, in_corners, lay_cones, lay_corners;
      for (int v = 0; v < m.num_vertices(); ++v) {
        if (m.vertex_kind[v] == VertexKind::cone) in_cones.insert({v, m.vertex_valence[v]});
        if (m.vertex_kind[v] == VertexKind::boundary_corner) in_corners.insert({v, m.vertex_valence[v]});
      }
      for (const LayoutNode& n : L.nodes) {
        if (n.kind == LayoutNodeKind::cone) lay_cones.insert({n.vertex, n.valence});
        if (n.kind == LayoutNodeKind::corner) lay_corners.insert({n.vertex, n.valence});
      }
      r.cones = static_cast<int>(in_cones.size());
      r.corners = static_cast<int>(in_corners.size());
      r.cones_by_valence.clear();
      for (const auto& c : in_cones) ++r.cones_by_valence[c.second];
      std::string why;
      auto compare = [&](const std::set<std::pair<int, int>>& a, const std::set<std::pair<int, int>>& b,
                         const char* kind) {
        for (const auto& x : a)
          if (!b.count(x) && why.empty())
            why = std::string("input ") + kind + " at vertex " + std::to_string(x.first) + " (valence " +
                  std::to_string(x.second) + ") is not a layout node of that valence";
        for (const auto& x : b)
          if (!a.count(x) && why.empty())
            why = std::string("layout ") + kind + " at vertex " + std::to_string(x.first) + " (valence " +
                  std::to_string(x.second) + ") is no such singularity of the input";
      };
      compare(in_cones, lay_cones, "cone");
      compare(in_corners, lay_corners, "corner");
      add(r, "singularities", why.empty() ? CheckStatus::pass : CheckStatus::fail,
          why.empty() ? "every input cone (" + std::to_string(in_cones.size()) + ") and corner (" +
                            std::to_string(in_corners.size()) + ") is a layout node of its valence, and no other"
                      : why);
      // Feature curves: every feature edge of the input lies on a layout arc.
      const FeatureCoverage fc = feature_edges_on_layout(m, L);
      input_feature_edges = fc.feature_edges;
      if (fc.feature_edges == 0)
        add(r, "features on layout arcs", CheckStatus::skipped, "the input has no feature edges");
      else
        add(r, "features on layout arcs", fc.uncovered ? CheckStatus::fail : CheckStatus::pass,
            fc.uncovered ? std::to_string(fc.uncovered) + " of " + std::to_string(fc.feature_edges) +
                               " feature edges lie on no layout arc, e.g. the edge of vertices " +
                               std::to_string(fc.first_uncovered[0]) + " and " + std::to_string(fc.first_uncovered[1])
                         : "all " + std::to_string(fc.feature_edges) + " feature edges lie on layout arcs");
      // Euler characteristic: the patches are disks iff V - E + F of the layout equals the surface's.
      const int chi_layout = r.layout_nodes - r.layout_arcs + r.patches;
      const int chi_mesh = [&] {
        std::vector<char> used(m.num_vertices(), 0);
        for (const auto& f : m.mesh.faces)
          for (int v : f) used[v] = 1;
        return static_cast<int>(std::count(used.begin(), used.end(), 1)) - m.conn.num_edges() + m.num_faces();
      }();
      add(r, "patches are disks", chi_layout == chi_mesh ? CheckStatus::pass : CheckStatus::fail,
          "layout V - E + F = " + std::to_string(chi_layout) + ", surface Euler characteristic " + std::to_string(chi_mesh));
      // d from the parametrization.
      double worst = 0, sum = 0, dmax = 0;
      int n_int = 0, worst_s = -1;
      for (size_t s = 0; s < L.separatrices.size(); ++s) {
        const LayoutSeparatrix& sp = L.separatrices[s];
        if (sp.kind == SeparatrixKind::boundary) {
          r.d_values[s] = 0;
          continue;
        }
        std::vector<SurfacePoint> pts;
        for (int a : sp.arcs)
          for (const SurfacePoint& p : L.arcs[a].polyline)
            if (pts.empty() || p.face != pts.back().face || p.bary != pts.back().bary) pts.push_back(p);
        const double d = deviation_degrees(developed_displacement(m, pts, "separatrix " + std::to_string(s)));
        r.d_values[s] = d;
        const double stored = sp.d;  // 0 for one along its iso-line to the boundary
        if (std::abs(d - stored) > worst) worst = std::abs(d - stored), worst_s = static_cast<int>(s);
        dmax = std::max(dmax, d);
        if (sp.kind == SeparatrixKind::interior) sum += d, ++n_int;
      }
      r.d_recomputed = true;
      r.d_max = dmax;
      r.d_mean = n_int ? sum / n_int : 0;
      add(r, "d from the input parametrization",
          worst <= opt.d_tolerance ? CheckStatus::pass : CheckStatus::fail,
          worst <= opt.d_tolerance
              ? "developed polylines of " + std::to_string(L.separatrices.size()) + " separatrices agree with the layout's d (max difference " + fmt("%.2g", worst) + " deg)"
              : "separatrix " + std::to_string(worst_s) + ": d " + fmt("%.6f", r.d_values[worst_s]) +
                    " deg from its polyline, the layout says " + fmt("%.6f", L.separatrices[worst_s].d));
    }
  } else {
    add(r, "singularities", CheckStatus::skipped,
        "no input mesh (" + (L.input.empty() ? std::string("-") : L.input) + " not found; use --input)");
    add(r, "d from the input parametrization", CheckStatus::skipped, "no input mesh: d as stored in the layout");
  }

  add(r, "d_max <= alpha", r.d_max <= r.alpha ? CheckStatus::pass : CheckStatus::fail,
      "d_max " + fmt("%.4f", r.d_max) + " deg, alpha " + format_double(r.alpha) + " deg");

  // --- Quad mesh: MSJ, inverted quads, one group per patch.
  if (!opt.quads.empty()) {
    const PolygonMesh qm = read_polygon_obj(read_text_file(opt.quads), opt.quads);
    const QuadQuality qq = measure_quads(qm);
    r.quads = qq.quads;
    r.msj_avg = qq.msj_avg;
    r.msj_min = qq.msj_min;
    r.inverted_quads = qq.inverted;
    std::string detail;
    if (qq.quads == 0) detail = "no quads in " + opt.quads;
    else if (qq.inverted == 0)
      detail = "all " + std::to_string(qq.quads) + " quads have every corner's scaled Jacobian > 0 (min " +
               fmt("%.4f", qq.msj_min) + ")";
    else {
      detail = std::to_string(qq.inverted) + " inverted quads, e.g. face " + std::to_string(qq.inverted_faces[0]);
      if (qq.inverted_faces[0] < static_cast<int>(qm.face_line.size()))
        detail += " (line " + std::to_string(qm.face_line[qq.inverted_faces[0]]) + ")";
    }
    add(r, "no inverted quad", qq.quads > 0 && qq.inverted == 0 && qq.other_faces == 0 ? CheckStatus::pass : CheckStatus::fail,
        qq.other_faces ? detail + "; " + std::to_string(qq.other_faces) + " faces are not quads" : detail);
    // Quads grouped per patch (`g patch_<id>`): every patch has quads, no other group.
    std::set<int> seen;
    long stray = 0;
    for (size_t f = 0; f < qm.faces.size(); ++f) {
      const int g = qm.face_group[f];
      long long id = -1;
      if (g >= 0 && qm.groups[g].rfind("patch_", 0) == 0 && parse_int(qm.groups[g].substr(6), id) && id >= 0 &&
          id < r.patches)
        seen.insert(static_cast<int>(id));
      else ++stray;
    }
    if (seen.empty())
      add(r, "quads cover every patch", CheckStatus::skipped, "the quad mesh has no `g patch_<id>` groups");
    else
      add(r, "quads cover every patch",
          static_cast<int>(seen.size()) == r.patches && stray == 0 ? CheckStatus::pass : CheckStatus::fail,
          std::to_string(seen.size()) + " of " + std::to_string(r.patches) + " patches have quads" +
              (stray ? ", " + std::to_string(stray) + " quads outside any patch group" : ""));
    // The quads' own base complex: an independent count of #P.
    // (a fold block of tmq-embed at an interior node of valence 1 counted as that node: quad_base_complex.h)
    std::vector<Vec3> valence1;
    for (const LayoutNode& n : L.nodes)
      if (n.kind == LayoutNodeKind::cone && n.valence == 1) valence1.push_back(n.at.x);
    const QuadBaseComplex bc = quad_base_complex(qm, valence1);
    const std::string folds =
        valence1.empty() ? std::string()
                         : "; " + std::to_string(bc.fold_blocks) + " of the layout's " + std::to_string(valence1.size()) +
                               " cones of valence 1 found as fold blocks (a quad vertex with 2 quads, both with one "
                               "vertex of 3 quads) and counted as one irregular vertex with the one separatrix";
    if (!bc.manifold) {
      add(r, "quad mesh base complex = #P", CheckStatus::fail, "the quad mesh is not a manifold: " + bc.problem);
    } else if (input_feature_edges > 0) {
      // Not comparable, so no count is reported (quad_base_complex_patches null): a feature
      // node at a regular vertex (a curve ends, turns or meets another there) starts
      // separatrices in the layout that a regular quad vertex does not show.
      add(r, "quad mesh base complex = #P", CheckStatus::skipped,
          "the input has " + std::to_string(input_feature_edges) +
              " feature edges: the layout's separatrices from feature nodes at regular vertices (where a feature "
              "curve ends, turns or meets another) do not show in the quads alone, whose base complex (from their " +
              std::to_string(bc.irregular_vertices) + " irregular vertices) has " + std::to_string(bc.patches) +
              " patches, the layout " + std::to_string(r.patches) + folds);
    } else {
      r.quad_base_complex_patches = bc.patches;
      add(r, "quad mesh base complex = #P", bc.patches == r.patches ? CheckStatus::pass : CheckStatus::fail,
          "the base complex of the " + std::to_string(bc.quads) + " quads alone (" +
              std::to_string(bc.irregular_vertices) + " irregular vertices) has " + std::to_string(bc.patches) +
              " patches, the layout " + std::to_string(r.patches) + folds);
    }
  } else {
    add(r, "no inverted quad", CheckStatus::skipped, "no quad mesh given");
  }
  r.exit_code = r.all_pass() ? 0 : static_cast<int>(ExitCode::algorithm);
  return r;
}

// ---------------------------------------------------------------- output

namespace {


template <class T>
std::string json_opt(const std::optional<T>& v) {
  if (!v) return "null";
  if constexpr (std::is_floating_point_v<T>) return format_double(*v);
  else return std::to_string(*v);
}

std::string valence_text(const std::map<int, int>& m) {
  std::string s;
  for (const auto& [k, v] : m) s += (s.empty() ? "" : ", ") + std::string("valence ") + std::to_string(k) + " x " + std::to_string(v);
  return s;
}

}  // namespace

void write_layout_report_text(std::ostream& o, const LayoutReport& r) {
  auto line = [&](const std::string& k, const std::string& v) {
    o << k << std::string(k.size() < 40 ? 40 - k.size() : 1, ' ') << v << "\n";
  };
  auto opt_int = [](const auto& v) { return v ? std::to_string(*v) : std::string("-"); };
  auto ms = [](const std::optional<double>& v) { return v ? fmt("%.1f", *v) + " ms" : std::string("- (no --stats log)"); };
  line("file", r.file);
  line("model", r.model);
  line("#faces", std::to_string(r.faces));
  std::string cones = std::to_string(r.cones);
  if (!r.cones_by_valence.empty()) cones += " (" + valence_text(r.cones_by_valence) + ")";
  if (r.corners) cones += ", boundary corners " + std::to_string(r.corners);
  line("#cones", cones);
  line("alpha", format_double(r.alpha) + " deg");
  line("#traces", opt_int(r.traces));
  line("#arcs", opt_int(r.arcs));
  line("#variables", opt_int(r.variables));
  line("#P", std::to_string(r.patches));
  line("d_mean", fmt("%.2f", r.d_mean) + " deg (mean over the " + std::to_string(r.interior_separatrices) + " interior separatrices)");
  line("d_max", fmt("%.2f", r.d_max) + " deg" + (r.d_recomputed ? " (from the input parametrization)" : " (as stored in the layout)"));
  line("MSJ_avg", r.msj_avg ? fmt("%.3f", *r.msj_avg) + " (min " + fmt("%.3f", *r.msj_min) + ")" : std::string("- (no quad mesh)"));
  line("t_MCG", ms(r.t_mcg_ms));
  line("t_ILP", ms(r.t_ilp_ms));
  line("#quads", opt_int(r.quads));
  line("layout", std::to_string(r.layout_nodes) + " nodes, " + std::to_string(r.layout_arcs) + " arcs, " +
                     std::to_string(r.separatrices) + " separatrices");
  const LayoutDensity& dn = r.density;
  line("longest separatrix", dn.longest < 0 ? std::string("-")
                                            : std::to_string(dn.longest_arcs) + " arcs, " + std::to_string(dn.longest_cells) +
                                                  " cells (separatrix " + std::to_string(dn.longest) + "; most cells " +
                                                  std::to_string(dn.max_cells) + ")");
  line("long separatrices", std::to_string(dn.long_separatrices) + " of " + std::to_string(dn.separatrices) +
                                " with more than " + std::to_string(dn.long_bound) + " arcs");
  line("wrapping separatrices", std::to_string(dn.wrapping_separatrices) +
                                    " cross one separatrix more than once (most crossings of one pair " +
                                    std::to_string(dn.max_pair_crossings) + ")");
  line("cells", std::to_string(dn.cells) + " (W x H summed over the patches; #P / cells " +
                    fmt("%.2f", dn.cells ? static_cast<double>(r.patches) / dn.cells : 0.0) + ")");
  line("strips", std::to_string(dn.strips) + " (" + std::to_string(dn.closed_strips) + " closed), longest " +
                     std::to_string(dn.longest_strip) + " patches, " + std::to_string(dn.self_crossing_strips) +
                     " cross themselves");
  for (const LayoutCheck& c : r.checks) line("check " + c.name, std::string(to_string(c.status)) + ": " + c.detail);
  line("verdict", r.all_pass() ? "all checks pass" : "FAILED checks (exit 7)");
}

void write_layout_report_json(std::ostream& o, const LayoutReport& r) {
  o << "{\n";
  o << "  \"file\": " << json_string(r.file) << ",\n";
  o << "  \"model\": " << json_string(r.model) << ",\n";
  o << "  \"input\": " << json_string(r.input_file) << ",\n";
  o << "  \"tmesh\": " << json_string(r.tmesh_file) << ",\n";
  o << "  \"quad_mesh\": " << json_string(r.quads_file) << ",\n";
  o << "  \"faces\": " << r.faces << ",\n";
  o << "  \"cones\": " << r.cones << ",\n";
  o << "  \"cones_by_valence\": {";
  bool first = true;
  for (const auto& [k, v] : r.cones_by_valence) o << (first ? "" : ", ") << "\"" << k << "\": " << v, first = false;
  o << "},\n";
  o << "  \"corners\": " << r.corners << ",\n";
  o << "  \"alpha\": " << format_double(r.alpha) << ",\n";
  o << "  \"traces\": " << json_opt(r.traces) << ",\n";
  o << "  \"arcs\": " << json_opt(r.arcs) << ",\n";
  o << "  \"variables\": " << json_opt(r.variables) << ",\n";
  o << "  \"patches\": " << r.patches << ",\n";
  o << "  \"d_mean\": " << format_double(r.d_mean) << ",\n";
  o << "  \"d_max\": " << format_double(r.d_max) << ",\n";
  o << "  \"d_recomputed\": " << (r.d_recomputed ? "true" : "false") << ",\n";
  o << "  \"d_mean_stored\": " << format_double(r.d_mean_stored) << ",\n";
  o << "  \"d_max_stored\": " << format_double(r.d_max_stored) << ",\n";
  o << "  \"msj_avg\": " << json_opt(r.msj_avg) << ",\n";
  o << "  \"msj_min\": " << json_opt(r.msj_min) << ",\n";
  o << "  \"t_mcg_ms\": " << json_opt(r.t_mcg_ms) << ",\n";
  o << "  \"t_ilp_ms\": " << json_opt(r.t_ilp_ms) << ",\n";
  o << "  \"quads\": " << json_opt(r.quads) << ",\n";
  o << "  \"inverted_quads\": " << r.inverted_quads << ",\n";
  o << "  \"quad_base_complex_patches\": " << json_opt(r.quad_base_complex_patches) << ",\n";
  o << "  \"layout_nodes\": " << r.layout_nodes << ",\n";
  o << "  \"layout_arcs\": " << r.layout_arcs << ",\n";
  o << "  \"separatrices\": " << r.separatrices << ",\n";
  o << "  \"interior_separatrices\": " << r.interior_separatrices << ",\n";
  const LayoutDensity& dn = r.density;
  o << "  \"longest_separatrix_arcs\": " << dn.longest_arcs << ",\n";
  o << "  \"longest_separatrix_cells\": " << dn.longest_cells << ",\n";
  o << "  \"max_separatrix_cells\": " << dn.max_cells << ",\n";
  o << "  \"long_separatrix_bound\": " << dn.long_bound << ",\n";
  o << "  \"long_separatrices\": " << dn.long_separatrices << ",\n";
  o << "  \"wrapping_separatrices\": " << dn.wrapping_separatrices << ",\n";
  o << "  \"max_pair_crossings\": " << dn.max_pair_crossings << ",\n";
  o << "  \"cells\": " << dn.cells << ",\n";
  o << "  \"strips\": " << dn.strips << ",\n";
  o << "  \"closed_strips\": " << dn.closed_strips << ",\n";
  o << "  \"longest_strip\": " << dn.longest_strip << ",\n";
  o << "  \"self_crossing_strips\": " << dn.self_crossing_strips << ",\n";
  o << "  \"checks\": [";
  for (size_t i = 0; i < r.checks.size(); ++i)
    o << (i ? "," : "") << "\n    {\"name\": " << json_string(r.checks[i].name) << ", \"status\": \""
      << (r.checks[i].status == CheckStatus::pass ? "pass" : r.checks[i].status == CheckStatus::fail ? "fail" : "skipped")
      << "\", \"detail\": " << json_string(r.checks[i].detail) << "}";
  o << "\n  ],\n";
  o << "  \"all_pass\": " << (r.all_pass() ? "true" : "false") << ",\n";
  o << "  \"exit_code\": " << r.exit_code << "\n";
  o << "}\n";
}

}  // namespace tmq
