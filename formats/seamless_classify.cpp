// After step 5 of make_seamless_mesh: the transitions per halfedge, then
// steps 7 (folds) and 6 (classification, Poincaré–Hopf), as numbered in
// formats/FORMATS.md.
#include <algorithm>
#include <cmath>

#include "formats/connectivity.h"
#include "formats/predicates.h"
#include "formats/seamless_steps.h"
#include "formats/uv_corners.h"

namespace tmq::seamless_steps {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Faces with negative (folded), zero (degenerate) signed UV area, and those
// of the latter whose three corner UVs are equal (collapsed to a point).
struct FoldScan {
  std::vector<int> folded, degenerate, collapsed;
};

// ---- 7. folds (exact orientation); zero-area triangles are accepted
FoldScan find_folds(const std::vector<Vec2>& uv, int nf, SanitizeReport& R) {
  FoldScan F;
  for (int f = 0; f < nf; ++f) {
    const int o = orient2d(uv[3 * f], uv[3 * f + 1], uv[3 * f + 2]);
    if (o < 0) {
      F.folded.push_back(f);
      ++R.num_folded_faces;
    } else if (o == 0) {
      F.degenerate.push_back(f);
      ++R.num_degenerate_faces;
      if (uv[3 * f] == uv[3 * f + 1] && uv[3 * f] == uv[3 * f + 2]) F.collapsed.push_back(f);
    }
  }
  return F;
}

// ---- 6. classification, Poincaré–Hopf (corner angles: uv_corners.h)
void classify_vertices(const SeamlessContext& cx, const std::vector<Vec2>& uv,
                       const std::vector<int>& fan_rotation, SeamlessMesh& S) {
  const TriMesh& mesh = cx.mesh;
  const Connectivity& conn = cx.conn;
  SanitizeReport& R = S.report;
  const int nv = mesh.num_vertices(), nf = mesh.num_faces();
  std::vector<double> angle_sum(nv, 0);
  for (int c = 0; c < 3 * nf; ++c) {
    const Vec2 p = uv[c];
    double a = 0;
    if (uv_corner_angle(uv[next_halfedge(c)] - p, uv[prev_halfedge(c)] - p, a))
      angle_sum[vertex_at(mesh, c)] += a;
  }
  S.vertex_kind.assign(nv, VertexKind::regular);
  S.vertex_valence.assign(nv, 0);
  int ph = 0;
  for (int v = 0; v < nv; ++v) {
    if (conn.vertex_halfedge[v] < 0) continue;
    const int k = static_cast<int>(std::lround(angle_sum[v] / (kPi / 2)));
    S.vertex_valence[v] = k;
    if (conn.vertex_on_boundary[v]) {
      S.vertex_kind[v] = k == 2 ? VertexKind::boundary : VertexKind::boundary_corner;
      ph += 2 - k;
    } else {
      S.vertex_kind[v] = k == 4 ? VertexKind::regular : VertexKind::cone;
      ph += 4 - k;
      if (((fan_rotation[v] + k) % 4 + 4) % 4 != 0) ++R.holonomy_valence_mismatches;
    }
  }
  const int used = nv - count_isolated_vertices(mesh);
  R.poincare_hopf_sum = ph;
  R.poincare_hopf_expected = 4 * (used - conn.num_edges() + nf);
}

// The defects of steps 7 and 6, in this order: collapsed, folded, Poincaré–Hopf.
void report_folds_and_classification(const SeamlessContext& cx, const FoldScan& F, const SanitizeReport& R) {
  const TriMesh& mesh = cx.mesh;
  const int nf = mesh.num_faces();
  if (!F.collapsed.empty()) {
    std::string s = "UV triangles collapsed to a point: " + std::to_string(F.collapsed.size()) +
                    " face(s) have three equal corner UVs, so the angles at their vertices (the "
                    "valences) are undetermined: ";
    for (size_t i = 0; i < F.collapsed.size() && i < 20; ++i)
      s += (i ? ", " : "") + mesh.describe_face(F.collapsed[i]);
    if (F.collapsed.size() > 20) s += ", ...";
    s += "; zero-area triangles that are segments (strips of width 0) are accepted, points "
         "(two such strips crossing) are not";
    cx.defect(ExitCode::parametrization, s);
  }
  if (!F.folded.empty() && !cx.opt.allow_folds) {
    std::string s = "folded UV triangles: " + std::to_string(F.folded.size()) + " of " +
                    std::to_string(nf) + " faces have a negative signed UV area: ";
    for (size_t i = 0; i < F.folded.size() && i < 20; ++i)
      s += (i ? ", " : "") + mesh.describe_face(F.folded[i]);
    if (F.folded.size() > 20) s += ", ...";
    if (2 * F.folded.size() > static_cast<size_t>(nf))
      s += "; most faces are folded: the UV map seems mirrored (negate one UV coordinate)";
    s += "; repair them with tmq-repair (removes folds locally, keeping cones, transitions and seams) or "
         "re-parametrize with tmq-param (tmq-metrics input --allow-folds only reports them)";
    cx.defect(ExitCode::parametrization, s);
  }
  if (F.folded.empty() && F.collapsed.empty() && R.poincare_hopf_sum != R.poincare_hopf_expected)
    cx.defect(ExitCode::parametrization,
              "the UV angle sums fail the Poincare-Hopf check: sum of (4 - valence) over interior and "
              "(2 - valence) over boundary vertices is " + std::to_string(R.poincare_hopf_sum) +
                  ", expected 4 x Euler characteristic = " + std::to_string(R.poincare_hopf_expected) +
                  " (a broken parametrization)");
}

}  // namespace

void set_transitions(const SeamlessContext& cx, const EdgeTransitions& T, const std::vector<Vec2>& uv,
                     SeamlessMesh& S) {
  SanitizeReport& R = S.report;
  const int nh = 3 * cx.mesh.num_faces();
  // displacement
  for (int c = 0; c < nh; ++c) R.max_uv_displacement = std::max(R.max_uv_displacement, norm(uv[c] - cx.uv_in[c]));
  // transitions per halfedge, seam residual after
  S.transition.assign(nh, Transition{});
  for (int h = 0; h < nh; ++h) {
    const int t = cx.conn.twin[h];
    if (t < 0) continue;
    S.transition[h] = T(h);
    const Transition& Th = S.transition[h];
    R.seam_residual_after = std::max({R.seam_residual_after, norm(Th.apply(uv[h]) - uv[next_halfedge(t)]),
                                      norm(Th.apply(uv[next_halfedge(h)]) - uv[t])});
  }
}

void classify(const SeamlessContext& cx, const std::vector<Vec2>& uv, const std::vector<int>& fan_rotation,
              SeamlessMesh& S) {
  FoldScan F = find_folds(uv, cx.mesh.num_faces(), S.report);
  classify_vertices(cx, uv, fan_rotation, S);
  report_folds_and_classification(cx, F, S.report);
  S.folded_faces = std::move(F.folded);
  S.degenerate_faces = std::move(F.degenerate);
}

}  // namespace tmq::seamless_steps
