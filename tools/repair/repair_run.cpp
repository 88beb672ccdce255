#include "tools/repair/repair_run.h"

#include <sstream>

#include "formats/errors.h"
#include "formats/seamless.h"
#include "formats/text_io.h"
#include "formats/timing.h"

namespace tmq::repair {

namespace {

std::string face_list(const TriMesh& m, const std::vector<int>& faces) {
  std::string s;
  for (size_t i = 0; i < faces.size() && i < 12; ++i) s += (i ? ", " : "") + m.describe_face(faces[i]);
  if (faces.size() > 12) s += ", ... (" + std::to_string(faces.size()) + " in all)";
  return s;
}

}  // namespace

// Throws ParametrizationError naming every group of `r` that failed (none: returns).
void refuse_failures(const RepairResult& r, const TriMesh& input) {
  if (r.failures.empty()) return;
  std::string s = std::to_string(r.failures.size()) + " of " + std::to_string(r.failures.size() + r.regions.size()) +
                  " groups of folded triangles cannot be repaired locally:";
  for (const RepairFailure& f : r.failures) s += " [" + face_list(input, f.folded_faces) + ": " + f.reason + "]";
  s += "; a fold next to a cone usually means the input misplaced the cone: re-parametrize the mesh "
       "(tmq-param), or raise --max-rings / --max-region-faces; nothing written";
  throw ParametrizationError(s, input.source);
}

RepairRun repair_mesh(TriMesh input, const RepairOptions& options) {
  if (!input.has_uvs())
    throw ParametrizationError("the mesh has no UVs: nothing to repair (tmq-param makes a parametrization)",
                               input.source);
  RepairRun run;
  const auto t0 = Clock::now();
  SeamlessOptions so;
  so.allow_folds = true;
  if (options.align) {
    SeamlessOptions sa = so;
    sa.allow_unaligned_boundary = true;
    SeamlessMesh U = make_seamless_mesh(input, sa);
    if (!U.report.unaligned_edges.empty()) {
      // The field is read off the map: its folds first (the boundary stays where it is).
      if (!U.folded_faces.empty()) {
        run.before_align = repair_folds(U, input.uvs, options);
        refuse_failures(run.before_align, input);
        input.uvs = run.before_align.uvs;
        U = make_seamless_mesh(input, sa);  // (boundary and feature vertices did not move)
      }
      input.uvs = realign_boundary(U, run.align, options.realign);
      run.realigned = true;
    }
  }
  // (the re-aligned map is read as tmq-trace reads it: refused if still unaligned)
  const SeamlessMesh M = make_seamless_mesh(input, so);
  if (run.realigned) run.misaligned_after = static_cast<int>(M.report.unaligned_edges.size());
  if (M.num_faces() != input.num_faces() || M.mesh.uvs.size() != input.uvs.size())
    throw AlgorithmError("the seamless model does not keep the input's corners", input.source);
  run.result = repair_folds(M, input.uvs, options);
  run.ms = ms_since(t0);
  refuse_failures(run.result, input);
  input.uvs = run.result.uvs;
  // read back as tmq-trace will: sanitized, then the exact sign of every triangle
  run.folded_after = static_cast<int>(make_seamless_mesh(input, so).folded_faces.size());
  if (run.folded_after > 0)
    throw AlgorithmError(std::to_string(run.folded_after) +
                             " folded triangles after the repair (a bug in tmq-repair, please report); nothing written",
                         input.source);
  run.mesh = std::move(input);
  return run;
}

std::string describe_realignment(const RepairRun& run) {
  if (!run.realigned) return "";
  const RealignReport& a = run.align;
  std::ostringstream s;
  s << "boundary re-aligned on the input's field: " << a.misaligned_before
    << " boundary/feature edges off their iso-line before (misalignment up to "
    << format_double(a.misalignment_before) << " = " << format_double(a.misalignment_before / a.uv_extent)
    << " x UV extent, largest min(|du|,|dv|)/|d| " << format_double(a.misalignment_ratio_before) << "), " << run.misaligned_after << " after; " << a.iso_edges << " iso edges, " << a.corners
    << " boundary corners, " << a.turned_edges << " edges turned at cusps, " << a.cusps << " cusps left, "
    << a.released_features << " feature edges released; " << a.cones << " cones kept; scale "
    << format_double(a.h) << "; " << (a.exact ? "exact" : "not exact") << "; " << a.flips
    << " folded triangles after the solve (flips per solve:";
  for (int n : a.flips_per_round) s << " " << n;
  s << "); " << format_tenths(a.ms) << " ms";
  return s.str();
}

std::string describe_regions(const RepairResult& r, const std::string& prefix) {
  std::ostringstream s;
  for (size_t i = 0; i < r.regions.size(); ++i) {
    const RegionReport& g = r.regions[i];
    s << prefix << "region " << i << ": " << g.folded_faces.size() << " folded face" << (g.folded_faces.size() == 1 ? "" : "s")
      << " (";
    for (size_t k = 0; k < g.folded_faces.size() && k < 8; ++k) s << (k ? " " : "") << g.folded_faces[k];
    if (g.folded_faces.size() > 8) s << " ...";
    s << "), " << g.rings << " ring" << (g.rings == 1 ? "" : "s") << ", " << g.faces_changed << " faces changed, "
      << g.vertices_moved << " vertices moved, largest UV change " << format_double(g.max_uv_change)
      << ", angle distortion " << format_tenths(g.angle_distortion_before) << " -> "
      << format_tenths(g.angle_distortion_after) << " degrees, "
      << (g.untangled ? "untangled (" + std::to_string(g.untangle_iterations) + " iterations, smoothed " + std::to_string(g.smooth_iterations) + ")" : std::string("mean-value"));
    if (!g.cones_inside.empty()) {
      s << ", cones in it (valence in the folded chart>repaired):";
      for (size_t k = 0; k < g.cones_inside.size() && k < 8; ++k)
        s << " " << g.cones_inside[k] << " (" << g.cone_valence_before[k] << ">" << g.cone_valence_after[k] << ")";
      if (g.cones_inside.size() > 8) s << " ...";
    }
    s << ", " << format_tenths(g.ms) << " ms\n";
  }
  return s.str();
}

}  // namespace tmq::repair
