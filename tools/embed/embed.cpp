#include "tools/embed/embed.h"

#include <string>

#include "formats/errors.h"
#include "formats/timing.h"
#include "tools/embed/embed_stages.h"

namespace tmq::embed {

EmbedResult embed_layout(const TMesh& t, const SeamlessMesh& M, const EmbedOptions& opt, EmbedStats* stats) {
  const auto t0 = Clock::now();
  const QuantizedLayout layout = build_quantized_layout(t);
  const double comb_ms = ms_since(t0);
  EmbedResult r = embed_layout(t, layout, M, opt, stats);
  if (stats) stats->combinatorial_ms = comb_ms;
  return r;
}

// The stages of embed_layout are in embed_stages.h, one file each.
EmbedResult embed_layout(const TMesh& t, const QuantizedLayout& layout, const SeamlessMesh& M, const EmbedOptions& opt,
                         EmbedStats* stats) {
  if (t.mesh_faces != M.num_faces() || t.mesh_vertices != M.num_vertices())
    throw ParseError("the T-mesh was traced from a mesh with " + std::to_string(t.mesh_vertices) + " vertices and " +
                         std::to_string(t.mesh_faces) + " faces, not this one (" + std::to_string(M.num_vertices()) +
                         ", " + std::to_string(M.num_faces()) + ")",
                     M.mesh.source);
  const auto t1 = Clock::now();
  Embedding E(t, layout, M, opt);
  E.starts = find_start_frames(t, layout.cq, M);
  E.embed_separatrices();
  if (opt.split_corners) E.split_corners_at_cones();
  // the straight embedding: corners before crossings, as tmq-quantize solve --mesh separates them;
  // with the corner split: after the crossings (match_crossings), which can give a split route back
  if (!opt.split_corners) E.check_corners();
  E.match_crossings();
  // corners made wide again by the crossings' repairs (cone_bends.cpp), bent and matched again
  if (opt.split_corners && E.bend_wide_cones()) E.match_crossings();
  if (opt.split_corners) E.check_corners();
  E.name_crossing_nodes();
  EmbedResult res = E.assemble_layout();
  if (stats) {
    E.fill_stats(res, stats);
    stats->embedding_ms = ms_since(t1);
  }
  return res;
}

}  // namespace tmq::embed
