// Charts of the T-mesh patches and the transitions between them.
//
// Every patch of the T-mesh is a rectangle [0,W] x [0,H] in a chart of its own
// (formats/tmesh.h). Each arc's start frame (mesh face, exact uv, direction)
// fixes the transition from that face's chart into the chart of each patch on
// its sides; composing two of them gives the transition from one patch's
// chart to its neighbour's across the arc. Everything is exact (dyadic).
// Also: the quantized size Wq x Hq of every patch (sums of q on its sides).
#pragma once
#include <vector>

#include "formats/geometry.h"
#include "formats/tmesh.h"

namespace tmq::embed {

// Where a half-arc sits on a patch side.
struct ArcSide {
  int patch = -1;     // -1: none (boundary)
  int side = -1;      // 0..3
  long qoffset = 0;   // quantized offset of the half-arc's start along the side
  double poffset = 0; // exact parametric offset of the half-arc's start along the side
  int index = -1;     // position of the half-arc in the side's list
};

struct PatchFrames {
  std::vector<long> wq, hq;            // per patch: quantized W, H
  std::vector<ArcSide> left, right;    // per arc: the patch using +a / -a
  std::vector<Transition> face_to_left, face_to_right;  // chart of arc's start face -> patch chart

  bool degenerate(int patch) const { return wq[patch] == 0 || hq[patch] == 0; }
  long side_length(int patch, int side) const { return side % 2 == 0 ? wq[patch] : hq[patch]; }
  // Chart of patch `from` -> chart of the patch on the other side of `arc`
  // (`from` must be one of its sides; for an arc with the same patch on both
  // sides, from_left says which side we leave).
  Transition across(int arc, bool from_left) const;
};

// Throws AlgorithmError when the T-mesh is not quantized or a patch's opposite
// sides have different quantized lengths (inconsistent quantization).
PatchFrames build_patch_frames(const TMesh& t);

// Corner k of a W x H patch in its chart: (0,0), (W,0), (W,H), (0,H).
Vec2 patch_corner(const TPatch& p, int k);

}  // namespace tmq::embed
