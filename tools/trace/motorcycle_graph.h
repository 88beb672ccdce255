// The motorcycle graph of a seamless parametrization with the paper's
// modified stopping rule (Section 3), traced exactly, and the T-mesh it
// defines (nodes, arcs, patches) — see formats/tmesh.h.
#pragma once
#include <string>
#include <vector>

#include "formats/seamless.h"
#include "formats/tmesh.h"

namespace tmq::trace {

struct TraceOptions {
  double alpha = 15;          // degrees, in (0, 45]
  // Safety cap: a trace longer than cap_factor * (diagonal of the UV bounding
  // box) ends at its next crossing with an earlier trace (with a warning).
  double cap_factor = 1000;
};

struct TraceStats {
  int cones = 0, corners = 0;
  int motorcycles = 0, boundary_traces = 0, feature_traces = 0;
  int nodes = 0, arcs = 0, patches = 0;
  long segments = 0;          // face visits of all traces
  long candidate_crossings = 0;
  int capped = 0;             // traces ended by the safety cap
  double trace_ms = 0;        // motorcycle sweep
  double build_ms = 0;        // nodes, arcs, patches, checks
  std::vector<std::string> warnings;
};

// Traces the motorcycle graph and builds the T-mesh. Throws ParametrizationError
// for inputs it cannot take (no cones on a closed surface, folds...) and
// AlgorithmError naming the element when an invariant check fails (every patch
// must be a disk with four corners and equal opposite sides).
TMesh build_tmesh(const SeamlessMesh& mesh, const TraceOptions& options, TraceStats* stats = nullptr);

}  // namespace tmq::trace
