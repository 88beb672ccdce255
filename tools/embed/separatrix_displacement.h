// The displacement of a layout separatrix between its two singularities,
// developed along its homotopy class (the cells of the coarse quad mesh it
// runs along): exact in the input parametrization, and as a linear form in
// the arc lengths (tools/embed/length_form.h) whose value at the quantization
// is its quantized displacement (its length along, 0 across).
// Both are in the frame of its start direction: (along, across), across
// counter-clockwise from along.
#pragma once
#include "formats/geometry.h"
#include "formats/tmesh.h"
#include "tools/embed/base_complex.h"
#include "tools/embed/coarse_quad_mesh.h"
#include "tools/embed/length_form.h"
#include "tools/embed/patch_frames.h"

namespace tmq::embed {

struct SeparatrixDisplacement {
  int from_node = -1, to_node = -1;  // T-mesh nodes (cones or corners)
  Vec2 exact;                        // (along, across) in the input parametrization
  LengthForm form;                   // (along, across) as a form in the arc lengths
  double degrees() const;            // atan(|across| / along), 90 if along <= 0
};

// For an interior separatrix (from a singularity to a singularity). With
// with_form, also the form, checked against the exact displacement and the
// quantization (AlgorithmError naming the separatrix when they disagree).
SeparatrixDisplacement separatrix_displacement(const TMesh& t, const PatchFrames& f, const CoarseQuadMesh& cq,
                                               const BaseSeparatrix& s, bool with_form);

}  // namespace tmq::embed
