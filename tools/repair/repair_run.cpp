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

RepairRun repair_mesh(TriMesh input, const RepairOptions& options) {
  if (!input.has_uvs())
    throw ParametrizationError("the mesh has no UVs: nothing to repair (tmq-param makes a parametrization)",
                               input.source);
  RepairRun run;
  const auto t0 = Clock::now();
  SeamlessOptions so;
  so.allow_folds = true;
  const SeamlessMesh M = make_seamless_mesh(input, so);
  if (M.num_faces() != input.num_faces() || M.mesh.uvs.size() != input.uvs.size())
    throw AlgorithmError("the seamless model does not keep the input's corners", input.source);
  run.result = repair_folds(M, input.uvs, options);
  run.ms = ms_since(t0);
  if (!run.result.failures.empty()) {
    std::string s = std::to_string(run.result.failures.size()) + " of " +
                    std::to_string(run.result.failures.size() + run.result.regions.size()) +
                    " groups of folded triangles cannot be repaired locally:";
    for (const RepairFailure& f : run.result.failures) s += " [" + face_list(input, f.folded_faces) + ": " + f.reason + "]";
    s += "; a fold next to a cone usually means the input misplaced the cone: re-parametrize the mesh "
         "(tmq-param), or raise --max-rings / --max-region-faces; nothing written";
    throw ParametrizationError(s, input.source);
  }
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

std::string describe_regions(const RepairResult& r) {
  std::ostringstream s;
  for (size_t i = 0; i < r.regions.size(); ++i) {
    const RegionReport& g = r.regions[i];
    s << "region " << i << ": " << g.folded_faces.size() << " folded face" << (g.folded_faces.size() == 1 ? "" : "s")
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
