#include "tools/param/cone_select.h"

#include <chrono>
#include <sstream>

#include "formats/errors.h"
#include "formats/obj_io.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/embed/quantized_layout.h"
#include "tools/quantize/quantize.h"
#include "tools/trace/motorcycle_graph.h"

namespace tmq {

LayoutCount count_layout_patches(const TriMesh& mesh, double alpha, long reject_above) {
  LayoutCount out;
  const auto t0 = std::chrono::steady_clock::now();
  auto done = [&] {
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  try {
    // The bytes tmq-param writes and tmq-trace reads (same writer options as tmq-param's main).
    std::ostringstream text;
    ObjWriteOptions wo;
    wo.share_identical_uvs = true;
    write_obj(text, mesh, wo);
    const SeamlessMesh sm = make_seamless_mesh(read_obj(text.str(), mesh.source));
    trace::TraceOptions to;
    to.alpha = alpha;
    trace::TraceStats ts;
    TMesh t = build_tmesh(sm, to, &ts);
    out.cones = ts.cones;
    if (t.arcs.empty()) {
      out.problem = "the T-mesh has no arcs";
      return done();
    }
    QuantizeOptions qo;  // tmq-quantize solve's defaults
    qo.lp_text = false;
    qo.mesh = &sm;
    if (reject_above >= 0) {
      // The first solution only: the rounds after it never gave fewer patches than it
      // did (cone_select.h), but after a rise they gave fewer than at the top.
      bool first = true;
      qo.continue_rounds = [reject_above, first](const SeparationRound& r) mutable {
        const bool go = !first || r.patches <= reject_above;
        first = false;
        return go;
      };
    }
    const QuantizeRun run = run_quantize(t, mesh.source, qo);
    if (run.stopped) {
      out.rejected = true;
      out.rejected_patches = run.stopped_patches;
      out.problem = run.layout_problem;
      return done();
    }
    if (!run.applied || run.result.status != SolveStatus::optimal) {
      out.problem = "the ILP is not solved to optimality (" + std::string(to_string(run.result.status)) + ")";
      return done();
    }
    if (!run.report.ok()) {
      out.problem = "the quantization fails its check";
      return done();
    }
    if (!run.layout_problem.empty()) {
      out.problem = run.layout_problem;
      return done();
    }
    const embed::QuantizedLayout layout = embed::build_quantized_layout(t);
    out.patches = static_cast<long>(layout.bc.patches.size());
    out.d_max = run.d_max;
    out.ok = true;
  } catch (const Error& e) {
    out.problem = e.what();
  }
  return done();
}

int pick_cone_candidate(const std::vector<ConeCandidate>& c) {
  int best = -1;
  for (int i = 0; i < static_cast<int>(c.size()); ++i) {
    if (!c[i].count.ok) continue;
    if (best < 0) {
      best = i;
      continue;
    }
    const ConeCandidate &a = c[i], &b = c[best];
    if (a.count.patches != b.count.patches) {
      if (a.count.patches < b.count.patches) best = i;
    } else if (a.count.cones != b.count.cones) {
      if (a.count.cones < b.count.cones) best = i;
    } else if (a.radius < b.radius) {
      best = i;
    }
  }
  return best;
}

}  // namespace tmq
