// make_seamless_mesh: the input checks, the grid (step 2) and the order of
// the steps, numbered as in formats/FORMATS.md ("What make_seamless_mesh
// guarantees"); the steps themselves are in formats/seamless_*.cpp
// (formats/seamless_steps.h says which file holds which).
#include "formats/seamless.h"

#include <algorithm>
#include <cmath>

#include "formats/connectivity.h"
#include "formats/seamless_steps.h"
#include "formats/text_io.h"

namespace tmq {

namespace seamless_steps {

std::string fmt(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

std::string edge_name(const TriMesh& m, int h) {
  return std::to_string(vertex_at(m, h)) + "-" + std::to_string(vertex_at(m, next_halfedge(h)));
}

Fans build_fans(const TriMesh& m, const Connectivity& c) {
  Fans F;
  const int nv = m.num_vertices();
  F.begin.assign(nv + 1, 0);
  F.h.reserve(3 * m.num_faces());
  for (int v = 0; v < nv; ++v) {
    F.begin[v] = static_cast<int>(F.h.size());
    const int start = c.vertex_halfedge[v];
    if (start < 0) continue;
    int h = start;
    do {
      F.h.push_back(h);
      h = c.twin[prev_halfedge(h)];
    } while (h >= 0 && h != start);
  }
  F.begin[nv] = static_cast<int>(F.h.size());
  return F;
}

void SeamlessContext::defect(ExitCode code, const std::string& msg) const {
  if (!opt.keep_going) throw Error(code, msg, file);
  defects->push_back({code, msg});
}

Transition fan_holonomy(const Fans& fans, const EdgeTransitions& T, int v) {
  Transition H;
  for (int i = 0; i < fans.size(v); ++i) H = H.then(T(prev_halfedge(fans.of(v)[i])));
  return H;
}

namespace {

// Refuses what no step can work on: no faces, no or too few UVs, a
// non-finite UV or position (topology is checked by build_connectivity).
void check_input(const TriMesh& mesh, const std::string& file) {
  const int nf = mesh.num_faces(), nv = mesh.num_vertices(), nh = 3 * nf;
  if (!mesh.has_uvs())
    throw ParametrizationError(
        "missing UVs: the mesh has no texture coordinates (vt); a seamless "
        "parametrization is needed (make one with tmq-param)",
        file);
  if (static_cast<int>(mesh.uvs.size()) != nh)
    throw ParametrizationError("missing UVs: " + std::to_string(mesh.uvs.size()) +
                                   " corner UVs for " + std::to_string(nf) + " faces",
                               file);
  for (int c = 0; c < nh; ++c)
    if (!std::isfinite(mesh.uvs[c].u) || !std::isfinite(mesh.uvs[c].v))
      throw ParseError("non-finite UV at corner " + std::to_string(c % 3) + " of " +
                           mesh.describe_face(c / 3),
                       file, c / 3 < static_cast<int>(mesh.face_line.size()) ? mesh.face_line[c / 3] : 0);
  for (int v = 0; v < nv; ++v) {
    const Vec3& p = mesh.positions[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw ParseError("non-finite position of vertex " + std::to_string(v), file);
  }
}

// ---- 2. extent and grid: grid = 2^(ceil(log2(extent)) - 30). Sets R.uv_extent, R.grid.
double uv_extent_and_grid(const std::vector<Vec2>& uv_in, const std::string& file, SanitizeReport& R) {
  double extent = 0;
  for (const Vec2& p : uv_in) extent = std::max({extent, std::fabs(p.u), std::fabs(p.v)});
  if (extent == 0)
    throw ParametrizationError("degenerate parametrization: every UV is (0, 0)", file);
  // squares of coordinates (angles, areas) must stay normal doubles: the grid
  // below and every predicate rely on it
  if (extent > std::ldexp(1.0, 200) || extent < std::ldexp(1.0, -200))
    throw ParametrizationError("the UV coordinates reach " + format_double(extent) +
                                   " in absolute value: outside the range tmq computes in exactly (2^-200 to 2^200, "
                                   "about 6e-61 to 1.6e60); scale the parametrization (tmq quantizes its unit grid, "
                                   "so an integer-grid map must keep its scale)",
                               file);
  R.uv_extent = extent;
  int ex;
  const double mant = std::frexp(extent, &ex);  // extent = mant * 2^ex, mant in [0.5, 1)
  const int ceil_log2 = mant == 0.5 ? ex - 1 : ex;
  R.grid = std::ldexp(1.0, ceil_log2 - 30);
  return extent;
}

}  // namespace
}  // namespace seamless_steps

SeamlessMesh make_seamless_mesh(TriMesh mesh, const SeamlessOptions& opt) {
  using namespace seamless_steps;
  SeamlessMesh S;
  const std::string file = mesh.source;
  if (mesh.num_faces() == 0) throw TopologyError("the mesh has no faces", file);
  const Connectivity conn = build_connectivity(mesh);  // topology first
  check_input(mesh, file);

  const Fans fans = build_fans(mesh, conn);
  const std::vector<Vec2> uv_in = mesh.uvs;
  SanitizeReport& R = S.report;
  const double extent = uv_extent_and_grid(uv_in, file, R);
  const SeamlessContext cx{mesh, conn, fans, uv_in, opt, file, extent, R.grid, &S.defects};

  // ---- 1. rotations; 3. exact translations
  EdgeTransitions T;
  T.conn = &conn;
  T.rot = find_rotations(cx, R);
  SinkForest forest = solve_translations(cx, T, R);

  // ---- 5a. which boundary and feature edges are aligned (on the input UVs)
  S.edge_is_feature = feature_edge_flags(mesh, conn, file);
  const std::vector<AlignedEdge> aligned = check_alignment(cx, S.edge_is_feature, R);

  // ---- 4 + 5b. corner UVs and exact snapping; 5c. conflicts repaired by slides
  std::vector<Vec2>& uv = mesh.uvs;
  Placement place(cx, aligned, forest.fan_rotation, T, uv);
  std::vector<Conflict> conflicts;
  place.run(conflicts);
  repair_by_slides(cx, forest.is_sink, place, T, conflicts);
  place.run(conflicts);  // the state after the last trial
  if (!conflicts.empty()) {
    std::string s = "boundary/feature iso-lines cannot be made exact: ";
    for (size_t i = 0; i < conflicts.size() && i < 10; ++i) s += (i ? "; " : "") + conflicts[i].text;
    if (conflicts.size() > 10) s += "; ...";
    s += "; re-parametrize with consistently aligned boundaries and features";
    cx.defect(ExitCode::parametrization, s);
  }

  // ---- transitions per halfedge; 7. folds; 6. classification
  set_transitions(cx, T, uv, S);
  classify(cx, uv, forest.fan_rotation, S);
  S.fan_rotation = std::move(forest.fan_rotation);
  S.mesh = std::move(mesh);
  S.conn = conn;
  return S;
}

}  // namespace tmq
