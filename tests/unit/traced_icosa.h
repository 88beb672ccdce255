// The traced icosa of the embed unit tests: tmq-gen icosa --n 3, traced at
// alpha 15, quantized by q = round(arc length) (an integer-grid map: a valid,
// consistent quantization).
#pragma once
#include <cmath>

#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/gen/generate.h"
#include "tools/trace/motorcycle_graph.h"

namespace tmq::test {

struct TracedModel {
  SeamlessMesh mesh;
  TMesh t;
};

inline TracedModel traced_icosa() {
  GenerateOptions o;
  o.family = Family::icosa;
  o.params.n = 3;
  TriMesh m = generate(o).mesh;
  m.source = "test";
  TracedModel r{make_seamless_mesh(std::move(m)), {}};
  trace::TraceOptions to;
  to.alpha = 15;
  r.t = trace::build_tmesh(r.mesh, to);
  for (TArc& a : r.t.arcs) a.q = std::lround(a.length);
  return r;
}

}  // namespace tmq::test
