#include "tools/embed/patch_frames.h"

#include <string>

#include "formats/errors.h"

namespace tmq::embed {

Vec2 patch_corner(const TPatch& p, int k) {
  switch (k & 3) {
    case 0: return {0, 0};
    case 1: return {p.width, 0};
    case 2: return {p.width, p.height};
    default: return {0, p.height};
  }
}

Transition PatchFrames::across(int arc, bool from_left) const {
  const Transition& a = from_left ? face_to_left[arc] : face_to_right[arc];
  const Transition& b = from_left ? face_to_right[arc] : face_to_left[arc];
  return a.inverse().then(b);
}

PatchFrames build_patch_frames(const TMesh& t) {
  if (!t.quantized())
    throw AlgorithmError("the T-mesh is not quantized (arcs without q): run tmq-quantize solve first");
  const int A = static_cast<int>(t.arcs.size());
  const int P = static_cast<int>(t.patches.size());
  PatchFrames f;
  f.wq.assign(P, 0);
  f.hq.assign(P, 0);
  f.left.assign(A, {});
  f.right.assign(A, {});
  f.face_to_left.assign(A, {});
  f.face_to_right.assign(A, {});
  for (int p = 0; p < P; ++p) {
    const TPatch& patch = t.patches[p];
    long len[4];
    for (int s = 0; s < 4; ++s) {
      long q = 0;
      double off = 0;
      const Vec2 c = patch_corner(patch, s);
      const Vec2 e = direction_vector(s);
      for (size_t i = 0; i < patch.sides[s].size(); ++i) {
        const HalfArc& h = patch.sides[s][i];
        const TArc& a = t.arcs[h.arc];
        ArcSide as{p, s, q, off, static_cast<int>(i)};
        Transition tr;
        if (h.forward) {
          tr.r = ((s - a.dir) % 4 + 4) % 4;
          tr.t = c + off * e - rotate(a.uv, tr.r);
        } else {
          tr.r = ((s + 2 - a.dir) % 4 + 4) % 4;
          tr.t = c + (off + a.length) * e - rotate(a.uv, tr.r);
        }
        if (h.forward) f.left[h.arc] = as, f.face_to_left[h.arc] = tr;
        else f.right[h.arc] = as, f.face_to_right[h.arc] = tr;
        q += a.q;
        off += a.length;
      }
      len[s] = q;
    }
    if (len[0] != len[2] || len[1] != len[3])
      throw AlgorithmError("inconsistent quantization: patch " + std::to_string(p) + " has quantized sides " +
                           std::to_string(len[0]) + ", " + std::to_string(len[1]) + ", " + std::to_string(len[2]) +
                           ", " + std::to_string(len[3]) + " (opposite sides must be equal)");
    f.wq[p] = len[0];
    f.hq[p] = len[1];
  }
  return f;
}

}  // namespace tmq::embed
