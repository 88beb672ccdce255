// The layout of a quantization, combinatorially (pipeline.md, "Embedding"):
// the patch charts, the coarse quad mesh and its base complex, built once and
// shared by tmq-embed's embedding and tmq-quantize's separation rounds.
#pragma once
#include "formats/tmesh.h"
#include "tools/embed/base_complex.h"
#include "tools/embed/coarse_quad_mesh.h"
#include "tools/embed/patch_frames.h"

namespace tmq::embed {

struct QuantizedLayout {
  PatchFrames frames;
  CoarseQuadMesh cq;
  BaseComplex bc;
};

// Throws AlgorithmError naming the element when the quantization has no valid
// layout (see build_coarse_quad_mesh, build_base_complex).
inline QuantizedLayout build_quantized_layout(const TMesh& t) {
  QuantizedLayout l;
  l.frames = build_patch_frames(t);
  l.cq = build_coarse_quad_mesh(t, l.frames);
  l.bc = build_base_complex(l.cq);
  return l;
}

}  // namespace tmq::embed
