#include "tools/embed/embed_run.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>
#include <memory>

#include "formats/development.h"
#include "formats/errors.h"
#include "formats/text_io.h"
#include "tools/embed/chord_route.h"
#include "tools/embed/cone_rings.h"
#include "tools/embed/separatrix_relax.h"
#include "tools/embed/subdivide.h"

namespace tmq::embed {

// Every separatrix drawn as the layout has it (checked on every route's result, on the mesh it was
// embedded on, whose parametrization is the input's): its polyline, developed through the input's
// transitions, has the layout's d (0 for one that ends on the boundary: its iso-line), as
// tmq-metrics layout recomputes it. A chord-route polyline that passes a cone on the other side
// than its class would have another d. One exception, `chord` (the chord route's result, the layout written to): a
// separatrix to the boundary ends where its last chord meets its patch's boundary side, on the
// boundary arc the layout gives it but in general off its iso-line (the end slides along that
// side, the class is the same); its d is then that of the displacement to the end drawn, as for an
// end moved by boundary_end.h, kept only if it is at most alpha (else refused here), and stored in
// L (d and du dv); `moved` counts them.
namespace {

void check_homotopy_of(const SeamlessMesh& mesh, const Layout& L, Layout* chord, int* moved) {
  for (size_t s = 0; s < L.separatrices.size(); ++s) {
    const LayoutSeparatrix& sp = L.separatrices[s];
    if (sp.kind == SeparatrixKind::boundary) continue;
    std::vector<SurfacePoint> pts;
    for (int a : sp.arcs)
      for (const SurfacePoint& p : L.arcs[a].polyline)
        if (pts.empty() || p.face != pts.back().face || p.bary != pts.back().bary) pts.push_back(p);
    const double d = deviation_degrees(developed_displacement(mesh, pts, "separatrix " + std::to_string(s)));
    const double stored = sp.d;  // to the boundary: 0 on its iso-line, else to its end (boundary_end.h)
    if (chord && sp.kind == SeparatrixKind::to_boundary && std::abs(d - stored) > kHomotopyTolerance) {
      if (!(d <= L.alpha))
        throw AlgorithmError("separatrix " + std::to_string(s) + " (from node " + std::to_string(sp.from) +
                             ", to the boundary) is drawn by the chord route to an end on its boundary arc that "
                             "deviates " + format_double(d) + " degrees, more than alpha = " + format_double(L.alpha));
      const Vec2 D = developed_displacement(mesh, pts, "separatrix " + std::to_string(s));
      // along: the axis of the start chart nearest the displacement; across: signed, to its left
      const bool along_u = std::abs(D.u) >= std::abs(D.v);
      const Vec2 e = along_u ? Vec2{D.u >= 0 ? 1.0 : -1.0, 0.0} : Vec2{0.0, D.v >= 0 ? 1.0 : -1.0};
      chord->separatrices[s].d = d;
      chord->separatrices[s].displacement = {e.u * D.u + e.v * D.v, e.u * D.v - e.v * D.u};
      if (moved) ++*moved;
      continue;
    }
    if (std::abs(d - stored) > kHomotopyTolerance)
      throw AlgorithmError("separatrix " + std::to_string(s) + " (from node " + std::to_string(sp.from) + " to node " +
                           std::to_string(sp.to) + ") is drawn in another homotopy class: its polyline develops to d " +
                           format_double(d) + " degrees, the layout's d is " + format_double(stored) +
                           (sp.kind == SeparatrixKind::interior ? "" : " (it ends on the boundary)"));
  }
}

}  // namespace

void check_homotopy(const SeamlessMesh& mesh, const Layout& layout) { check_homotopy_of(mesh, layout, nullptr, nullptr); }

void check_chord_homotopy(const SeamlessMesh& mesh, Layout& layout, int* moved) {
  check_homotopy_of(mesh, layout, &layout, moved);
}

namespace {

// The routes of run_embed in their order; `layout_only` (keep_layout) gets the first route whose
// layout passed while its quad mesh failed, finished as that route finishes a run without quads.
EmbedRun embed_routes(const TMesh& t, const SeamlessMesh& mesh, const EmbedOptions& options,
                      const QuadOptions* quad_options, std::optional<EmbedRun>& layout_only) {
  QuadOptions qo;
  if (quad_options) {
    qo = *quad_options;
    if (qo.edge_length <= 0 && qo.target_quads <= 0) qo.target_quads = std::max<long>(1, mesh.num_faces() / 2);
  }
  // the quad mesh of r on m (with its relaxation); where it fails, r's layout kept first
  // (finished by `finish`, which may refuse it: then not kept) and the quads' error rethrown
  auto add_quads = [&](const SeamlessMesh& m, EmbedRun& r, const std::function<void(EmbedRun&)>& finish) {
    try {
      r.quads = make_quad_mesh(m, r.embedded, qo, &r.quad_stats);
    } catch (const AlgorithmError&) {
      if (qo.keep_layout && !layout_only) {
        EmbedRun l;
        l.embedded = std::move(r.embedded);
        l.stats = r.stats;
        try {
          finish(l);
          layout_only = std::move(l);
        } catch (const AlgorithmError&) {
        }
      }
      throw;
    }
    if (qo.relax_passes > 0) relax_separatrices(m, r.embedded, qo, qo.relax_passes, r.quads, r.quad_stats, &r.relax);
  };
  auto attempt = [&](const TMesh& tm, const SeamlessMesh& m, const std::function<void(EmbedRun&)>& finish) {
    EmbedRun r;
    r.embedded = embed_layout(tm, m, options, &r.stats);
    check_homotopy(m, r.embedded.layout);
    if (quad_options) add_quads(m, r, finish);
    finish(r);
    return r;
  };
  // the chord route, on the input with its grid points made vertices
  const std::vector<FacePoint>* ring_points = nullptr;  // made vertices too (cone_rings.h), when set
  auto chord_choice = [&](const std::string& because, ChordChoice how) {
    how.extra_points = ring_points;
    const ChordRoutes chords = chord_routes(t, build_quantized_layout(t), mesh, how);
    EmbedOptions co = options;
    co.chords = &chords;
    auto finish = [&](EmbedRun& r) {
      layout_to_input(chords.finer.finer, r.embedded.layout);
      check_chord_homotopy(mesh, r.embedded.layout, &r.stats.boundary_ends_moved);
      r.chord_route = true;
      r.chord_points = chords.points;
      r.chord_because = because;
      r.chord_ends_along = how.ends_along;
      r.chord_turns = how.turns;
      r.ring_points = ring_points ? static_cast<long>(ring_points->size()) : 0;
    };
    EmbedRun r;
    r.embedded = embed_layout(chords.finer.finer.tmesh, chords.finer.finer.mesh, co, &r.stats);
    if (quad_options) add_quads(chords.finer.finer.mesh, r, finish);
    finish(r);
    return r;
  };
  // the layout nodes' points chosen by length, else with the separatrices' first and last pieces
  // near their directions at their cones first
  auto chord_attempt = [&](const std::string& because) {
    std::string first;
    try {
      return chord_choice(because, {});
    } catch (const AlgorithmError& e) {
      first = e.what();
    }
    ChordChoice along;
    along.ends_along = true;
    std::string second;
    try {
      return chord_choice(because, along);
    } catch (const AlgorithmError& e) {
      second = e.what();
    }
    ChordChoice turns = along;
    turns.turns = true;
    try {
      return chord_choice(because, turns);
    } catch (const AlgorithmError& e) {
      throw AlgorithmError(first + "; with the separatrices' first and last pieces along their directions: " + second +
                           "; with no sharp turns at the nodes either: " + e.what());
    }
  };
  if (options.chord_route_only) return chord_attempt("");
  std::string why;
  try {
    return attempt(t, mesh, [](EmbedRun&) {});
  } catch (const SeparatrixError& e) {
    if (e.reason == "deviates more than alpha") throw;
    why = e.what();
  } catch (const AlgorithmError& e) {
    why = e.what();
  }
  // finer meshes, each from the last (the T-mesh carried along)
  std::vector<std::unique_ptr<Subdivision>> levels;
  std::string finest;
  for (int level = 1; level <= kMaxSubdivisions; ++level) {
    const SeamlessMesh& m = levels.empty() ? mesh : levels.back()->mesh;
    const TMesh& tm = levels.empty() ? t : levels.back()->tmesh;
    levels.push_back(std::make_unique<Subdivision>(subdivide(m, tm)));
    try {
      return attempt(levels.back()->tmesh, levels.back()->mesh, [&](EmbedRun& r) {
        for (int i = static_cast<int>(levels.size()) - 1; i >= 0; --i) layout_to_input(*levels[i], r.embedded.layout);
        r.subdivisions = level;
        r.subdivided_because = why;
      });
    } catch (const AlgorithmError& e) {
      finest = e.what();  // the next level, else the error below
    }
  }
  const std::string straight = why + "; on the input subdivided " + std::to_string(kMaxSubdivisions) +
                               (kMaxSubdivisions == 1 ? " time: " : " times: ") + finest;
  if (!options.chord_fallback) throw AlgorithmError(straight);
  std::string chord;
  try {
    return chord_attempt(straight);
  } catch (const AlgorithmError& e) {
    chord = e.what();
  }
  // cones with another singular vertex close by: the edges at them split near them too, so that
  // their corner bends have room (cone_rings.h), and the chord route again. (The straight route on
  // that mesh first embedded none of the runs this is for, the shared horse IGM at alpha 45 and
  // tmq-gen cones --n 18 / 22 at 45, and cost time in every tmq-quantize solve --mesh round that
  // still fails: it comes last, below.)
  const std::vector<FacePoint> ring = close_cone_ring_points(mesh);
  if (ring.empty()) throw AlgorithmError(straight + "; by the chord route: " + chord);
  const std::string ring_name = "close cones split (" + std::to_string(ring.size()) + " points)";
  std::string failed;
  try {
    ring_points = &ring;
    return chord_attempt(straight + "; by the chord route: " + chord);
  } catch (const AlgorithmError& e) {
    failed = straight + "; by the chord route: " + chord + "; by the chord route with the edges at " + ring_name +
             ": " + e.what();
  }
  // Last, the straight route (with the corner split and bends) on the input with those points made
  // vertices: where two cones are one edge apart, a corner at one of them that is reflex on the
  // surface between its separatrices' iso-lines (the parametrization's own) has no room for its
  // bend on the input, and the chord route's grid points can fold the quads there (the elk by
  // tmq-param --align-cones 20 --curvature-weight 0.005 at alpha 15: a corner of 227.7 degrees on
  // the surface, 102.1 in the chart, at a valence-3 cone next to another).
  try {
    PointInsertion on_ring = insert_points(mesh, t, ring);
    return attempt(on_ring.finer.tmesh, on_ring.finer.mesh, [&](EmbedRun& r) {
      layout_to_input(on_ring.finer, r.embedded.layout);
      r.ring_points = static_cast<long>(ring.size());
      r.ring_because = failed;
    });
  } catch (const AlgorithmError& e) {
    throw AlgorithmError(failed + "; by the straight route with the edges at " + ring_name + ": " + e.what());
  }
}

}  // namespace

EmbedRun run_embed(const TMesh& t, const SeamlessMesh& mesh, const EmbedOptions& options,
                   const QuadOptions* quad_options) {
  std::optional<EmbedRun> layout_only;
  try {
    return embed_routes(t, mesh, options, quad_options, layout_only);
  } catch (const AlgorithmError& e) {
    if (!layout_only) throw;
    layout_only->quads_failed = e.what();
    return std::move(*layout_only);
  }
}

}  // namespace tmq::embed
