#include "tools/gen/generate.h"

#include <algorithm>
#include <sstream>

#include "formats/errors.h"
#include "formats/text_io.h"
#include "formats/seamless.h"
#include "tools/gen/fold.h"
#include "tools/gen/quad_obj.h"
#include "tools/gen/quad_param.h"

namespace tmq {

std::string format_histogram(const std::map<int, int>& histogram) {
  if (histogram.empty()) return "none";
  std::string s;
  for (const auto& [valence, count] : histogram) {
    if (!s.empty()) s += ' ';
    s += std::to_string(valence) + ":" + std::to_string(count);
  }
  return s;
}

std::string describe_options(const GenerateOptions& o) {
  std::ostringstream s;
  if (!o.quads_file.empty()) s << "from-quads " << o.quads_file;
  else s << family_name(o.family) << " n=" << o.params.n << " sub=" << o.params.sub;
  s
    << " widths=" << (o.widths == WidthMode::unit ? "unit" : "random");
  if (o.zero_strips > 0) s << " zero-strips=" << o.zero_strips;
  if (o.hair_strips > 0) s << " hair-strips=" << o.hair_strips;
  if (o.fold_cones > 0) s << " fold-cones=" << o.fold_cones;
  if (o.sliver_caps > 0) s << " sliver-caps=" << o.sliver_caps;
  if (o.twist_cones > 0) s << " twist-cones=" << o.twist_cones;
  if (o.widths == WidthMode::random || o.zero_strips > 0 || o.hair_strips > 0 || o.fold_cones > 0 || o.sliver_caps > 0 ||
      o.twist_cones > 0)
    s << " seed=" << o.seed;
  return s.str();
}

std::string describe_stats(const GenerateStats& st) {
  std::ostringstream s;
  s << st.num_vertices << " vertices, " << st.num_quads << " quads -> " << st.num_triangles
    << " triangles, " << st.num_edges << " quad edges, " << st.num_strips << " strips (widths "
    << format_double(st.min_width) << ".." << format_double(st.max_width);
  if (st.num_zero_strips > 0) s << ", " << st.num_zero_strips << " of width 0";
  if (st.num_hair_strips > 0) s << ", " << st.num_hair_strips << " of width 2^-21";
  s << ")\n"
    << "euler characteristic " << st.euler_characteristic << ", " << st.num_boundary_loops
    << " boundary loops (" << st.num_boundary_edges << " edges), " << st.num_feature_edges
    << " feature edges\n"
    << "cones by valence: " << format_histogram(st.cones.interior_cones) << "\n"
    << "boundary corners by valence: " << format_histogram(st.cones.boundary_corners);
  if (!st.sliver_caps.empty()) {
    s << "\nsliver caps (crease edge a-b: vertex m, cap face):";
    for (const SliverCap& c : st.sliver_caps)
      s << " " << c.a << "-" << c.b << ": " << c.m << ", " << c.cap << ";";
  }
  if (!st.cone_folds.empty()) {
    s << "\nfolds injected: " << st.num_folded << " folded triangles; cone (vertices pushed over it):";
    for (const ConeFold& c : st.cone_folds) {
      s << " " << c.cone << " (";
      for (size_t i = 0; i < c.vertices.size(); ++i) s << (i ? " " : "") << c.vertices[i];
      s << ")";
    }
  }
  if (!st.cone_twists.empty()) {
    s << "\ncones twisted (vertices moved, widest patch corner on the surface):";
    for (const ConeTwist& c : st.cone_twists) s << " " << c.cone << " (" << c.moved << ", " << format_tenths(c.widest) << " degrees)";
  }
  return s.str();
}

namespace {

// The fold family (triangles, not quads): counts from the mesh, cones measured
// by make_seamless_mesh (an independent check of the construction).
GenerateResult generate_fold(const GenerateOptions& o) {
  if (o.params.sub != 1 || o.widths != WidthMode::unit || o.zero_strips > 0 || o.hair_strips > 0)
    throw UsageError("fold takes only --n or --size (no --sub, --widths random, --zero-strips or --hair-strips)");
  GenerateResult r;
  r.mesh = build_fold(o.params.n);
  const SeamlessMesh S = make_seamless_mesh(r.mesh);
  GenerateStats& st = r.stats;
  st.num_vertices = r.mesh.num_vertices();
  st.num_triangles = r.mesh.num_faces();
  st.euler_characteristic = st.num_vertices - S.conn.num_edges() + st.num_triangles;
  st.min_width = st.max_width = 1;
  for (int v = 0; v < st.num_vertices; ++v)
    if (S.vertex_kind[v] == VertexKind::cone) {
      ++st.cones.interior_cones[S.vertex_valence[v]];
      st.cones.index_sum += 4 - S.vertex_valence[v];
    }
  const ExpectedCones want = expected_cones(o.family, o.params);
  if (st.cones.interior_cones != want.interior || st.euler_characteristic != 2 ||
      S.report.max_uv_displacement != 0)
    throw AlgorithmError(describe_options(o) + ": cones " + format_histogram(st.cones.interior_cones) +
                         ", expected " + format_histogram(want.interior));
  return r;
}

}  // namespace

// The exact map, checked (expected cones, Poincare-Hopf).
static GenerateResult generate_exact(const GenerateOptions& o) {
  const bool from_file = !o.quads_file.empty();
  if (!from_file && o.family == Family::fold) return generate_fold(o);
  const QuadMesh quads = from_file ? read_quad_obj(o.quads_file) : build_family(o.family, o.params);
  const QuadTopology topo = build_quad_topology(quads);
  const QuadStrips strips = find_quad_strips(quads, topo);
  std::vector<double> width = strip_widths(strips.num_strips, o.widths, o.seed);
  if (o.zero_strips > 0 && o.hair_strips > 0) throw UsageError("give --zero-strips or --hair-strips, not both");
  const std::vector<int> zeroed =
      o.zero_strips > 0 ? zero_some_strips(quads, topo, strips, o.zero_strips, o.seed, width)
                        : std::vector<int>{};
  // hair strips: chosen as the zero strips (the same rules), then given their width
  const std::vector<int> haired =
      o.hair_strips > 0 ? zero_some_strips(quads, topo, strips, o.hair_strips, o.seed, width) : std::vector<int>{};
  for (int s : haired) width[s] = kHairWidth;
  std::vector<double> edge_length(topo.num_edges());
  for (int e = 0; e < topo.num_edges(); ++e) edge_length[e] = width[strips.strip_of_edge[e]];

  GenerateResult r;
  r.mesh = triangulate_quads(quads, layout_quad_charts(quads, topo, edge_length));
  GenerateStats& st = r.stats;
  st.num_vertices = quads.num_vertices();
  st.num_quads = quads.num_quads();
  st.num_triangles = r.mesh.num_faces();
  st.num_edges = topo.num_edges();
  st.num_strips = strips.num_strips;
  st.num_boundary_edges = topo.num_boundary_edges;
  st.num_boundary_loops = topo.num_boundary_loops;
  st.num_feature_edges = static_cast<int>(quads.feature_edges.size());
  st.euler_characteristic = topo.euler_characteristic();
  if (!width.empty()) {
    st.min_width = *std::min_element(width.begin(), width.end());
    st.max_width = *std::max_element(width.begin(), width.end());
  }
  st.cones = valence_histogram(topo);
  st.num_zero_strips = static_cast<int>(zeroed.size());
  st.num_hair_strips = static_cast<int>(haired.size());

  // Self-checks: a failure is a bug in the generator, not a user error.
  const std::string what = describe_options(o) + ": ";
  if (st.cones.index_sum != 4 * st.euler_characteristic)
    throw AlgorithmError(what + "Poincare-Hopf fails: index sum " +
                         std::to_string(st.cones.index_sum) + " != 4 chi");
  if (from_file) return r;  // a given quad mesh: its cones are what they are
  const ExpectedCones want = expected_cones(o.family, o.params);
  if (st.euler_characteristic != family_euler_characteristic(o.family))
    throw AlgorithmError(what + "Euler characteristic " + std::to_string(st.euler_characteristic) +
                         ", expected " + std::to_string(family_euler_characteristic(o.family)));
  if (st.cones.interior_cones != want.interior || st.cones.boundary_corners != want.boundary)
    throw AlgorithmError(what + "cones " + format_histogram(st.cones.interior_cones) +
                         " / boundary " + format_histogram(st.cones.boundary_corners) +
                         ", expected " + format_histogram(want.interior) + " / " +
                         format_histogram(want.boundary));
  return r;
}

GenerateResult generate(const GenerateOptions& o) {
  GenerateResult r = generate_exact(o);
  if (o.twist_cones > 0) r.stats.cone_twists = twist_cones(r.mesh, o.twist_cones, o.seed);
  if (o.fold_cones > 0) {
    r.stats.cone_folds = inject_cone_folds(r.mesh, o.fold_cones, o.seed);
    SeamlessOptions so;
    so.allow_folds = true;
    r.stats.num_folded = static_cast<int>(make_seamless_mesh(r.mesh, so).folded_faces.size());
    if (r.stats.num_folded == 0)
      throw AlgorithmError(describe_options(o) + ": --fold-cones folded no triangle");
  }
  if (o.sliver_caps > 0) {
    r.stats.sliver_caps = inject_sliver_caps(r.mesh, o.sliver_caps, o.seed);
    r.stats.num_vertices = r.mesh.num_vertices();
    r.stats.num_triangles = r.mesh.num_faces();
    r.stats.num_feature_edges = static_cast<int>(r.mesh.feature_edges.size());
  }
  return r;
}

}  // namespace tmq
