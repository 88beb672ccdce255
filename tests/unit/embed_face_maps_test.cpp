// Unit tests of the re-parametrization route's first two steps: the T-mesh
// integrated into the triangle mesh (tmesh_integration.h + split_mesh) and the
// face maps onto rectangles of the new lengths q + eps * l (face_maps.h), on
// tmq-gen inputs quantized by the ILP: every map bijective, every boundary
// vertex on its rectangle's boundary, and both sides of every arc placing its
// vertices at the same offsets along it (the new parametrization is seamless).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "formats/errors.h"
#include "formats/predicates.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/embed/face_maps.h"
#include "tools/gen/generate.h"
#include "tools/quantize/quantize.h"
#include "tools/trace/motorcycle_graph.h"
#include "tests/unit/test_util.h"

namespace tmq {
namespace {

struct Model {
  SeamlessMesh mesh;
  TMesh t;
};

Model quantized(Family family, int n, WidthMode widths, double alpha) {
  GenerateOptions o;
  o.family = family;
  o.params.n = n;
  o.widths = widths;
  TriMesh m = generate(o).mesh;
  m.source = "test";
  Model r{make_seamless_mesh(std::move(m)), {}};
  trace::TraceOptions to;
  to.alpha = alpha;
  r.t = trace::build_tmesh(r.mesh, to);
  QuantizeOptions qo;
  qo.max_rounds = 0;
  EXPECT_TRUE(run_quantize(r.t, "test", qo).report.ok());
  return r;
}

// Checks the face maps of a quantized T-mesh; returns how many arcs have q = 0.
int check_face_maps(const Model& m) {
  const embed::FaceMaps fm = embed::map_tmesh_faces(m.t, m.mesh);
  EXPECT_GT(fm.eps, 0);
  EXPECT_LE(fm.eps, 1e-3);
  EXPECT_EQ(fm.faces.size(), m.t.patches.size());
  // every split face in exactly one T-mesh patch, every patch a nonempty region
  size_t faces = 0;
  for (size_t p = 0; p < fm.split.patch_faces.size(); ++p) {
    EXPECT_EQ(fm.split.patch_faces[p].empty(), static_cast<bool>(fm.on_surface.degenerate[p])) << "patch " << p;
    faces += fm.split.patch_faces[p].size();
  }
  EXPECT_EQ(faces, fm.split.mesh.faces.size());
  // per arc and patch side: the offsets of its split vertices along the arc, from its `from`
  std::map<std::pair<int, int>, std::vector<double>> offsets;  // (arc, side 0 = left / 1 = right)
  int zero = 0;
  for (size_t a = 0; a < m.t.arcs.size(); ++a) zero += m.t.arcs[a].q == 0;
  for (size_t p = 0; p < fm.faces.size(); ++p) {
    const embed::PatchParam& pp = fm.faces[p];
    const TPatch& P = m.t.patches[p];
    if (fm.on_surface.degenerate[p]) {  // no area on the surface: no faces, no map
      EXPECT_TRUE(fm.split.patch_faces[p].empty());
      EXPECT_TRUE(pp.tris.empty());
      continue;
    }
    double W = 0, H = 0;
    for (const HalfArc& h : P.sides[0]) W += fm.arc_length[h.arc];
    for (const HalfArc& h : P.sides[1]) H += fm.arc_length[h.arc];
    EXPECT_GT(W, 0);
    EXPECT_GT(H, 0);
    // bijective: every triangle positive (exactly), and their areas sum to the rectangle's
    double area = 0;
    EXPECT_EQ(pp.flipped, 0) << "patch " << p;
    for (const auto& tri : pp.tris) {
      EXPECT_GT(orient2d(pp.uv[tri[0]], pp.uv[tri[1]], pp.uv[tri[2]]), 0) << "patch " << p;
      area += 0.5 * cross(pp.uv[tri[1]] - pp.uv[tri[0]], pp.uv[tri[2]] - pp.uv[tri[0]]);
    }
    EXPECT_NEAR(area, W * H, 1e-9 * (1 + W * H)) << "patch " << p;
    // every local vertex inside the rectangle; the corners at its corners
    const double tol = 1e-9 * (1 + W + H);
    for (const Vec2& x : pp.uv) {
      EXPECT_GE(x.u, -tol);
      EXPECT_LE(x.u, W + tol);
      EXPECT_GE(x.v, -tol);
      EXPECT_LE(x.v, H + tol);
    }
    const Vec2 corner[4] = {{0, 0}, {W, 0}, {W, H}, {0, H}};
    for (int c = 0; c < 4; ++c) {
      if (pp.corner_local[c] < 0) {
        ADD_FAILURE() << "patch " << p << " has no corner " << c;
        continue;
      }
      EXPECT_NEAR(norm(pp.uv[pp.corner_local[c]] - corner[c]), 0, tol) << "patch " << p << " corner " << c;
    }
    // the arcs of each side on that side, at their offsets
    for (int s = 0; s < 4; ++s) {
      double off = 0;
      for (const HalfArc& h : P.sides[s]) {
        const auto& vs = fm.split.arc_vertices[h.arc];
        std::vector<double> along;
        for (int g : vs) {
          // the local vertex of g on this side: the one nearest to the side's line
          double best = 1e300, at = 0;
          for (size_t l = 0; l < pp.global.size(); ++l) {
            if (pp.global[l] != g) continue;
            const Vec2 x = pp.uv[l] - corner[s];
            const Vec2 e = direction_vector(s);
            const double across = std::fabs(cross(e, x));
            if (across < best) best = across, at = dot(e, x) - off;
          }
          EXPECT_LT(best, tol) << "patch " << p << " side " << s << " arc " << h.arc;
          along.push_back(h.forward ? at : fm.arc_length[h.arc] - at);
        }
        offsets[{h.arc, h.forward ? 0 : 1}] = along;
        off += fm.arc_length[h.arc];
      }
    }
  }
  // seamless: an arc with a patch on both sides has its vertices at the same offsets in both
  for (size_t a = 0; a < m.t.arcs.size(); ++a) {
    auto l = offsets.find({static_cast<int>(a), 0}), r = offsets.find({static_cast<int>(a), 1});
    if (l == offsets.end() || r == offsets.end()) continue;
    if (l->second.size() != r->second.size()) {
      ADD_FAILURE() << "arc " << a << " has " << l->second.size() << " vertices on one side, " << r->second.size() << " on the other";
      continue;
    }
    for (size_t i = 0; i < l->second.size(); ++i)
      EXPECT_NEAR(l->second[i], r->second[i], 1e-9 * (1 + fm.arc_length[a])) << "arc " << a << " vertex " << i;
    for (size_t i = 1; i < l->second.size(); ++i) EXPECT_LE(l->second[i - 1], l->second[i]);
  }
  // seamless, locally: every split edge between two patches has the same length in both maps
  // (the transitions between the new charts are rigid)
  std::map<std::pair<int, int>, std::vector<double>> edge_length;  // undirected split edge -> lengths
  for (size_t p = 0; p < fm.faces.size(); ++p) {
    const embed::PatchParam& pp = fm.faces[p];
    for (const auto& tri : pp.tris)
      for (int k = 0; k < 3; ++k) {
        const int a = pp.global[tri[k]], b = pp.global[tri[(k + 1) % 3]];
        if (a < 0 || b < 0) continue;
        auto& v = edge_length[std::minmax(a, b)];
        v.push_back(norm(pp.uv[tri[(k + 1) % 3]] - pp.uv[tri[k]]));
      }
  }
  for (const auto& [e, v] : edge_length)
    for (size_t i = 1; i < v.size(); ++i) EXPECT_NEAR(v[i], v[0], 1e-9 * (1 + v[0])) << "split edge " << e.first << "-" << e.second;
  return zero;
}

TEST(EmbedFaceMaps, RandomWidthsInputsMapEveryPatchBijectivelyAndSeamlessly) {
  for (Family f : {Family::disk, Family::feature, Family::slit})
    for (double alpha : {15.0, 45.0}) {
      SCOPED_TRACE(std::string(family_name(f)) + " alpha " + std::to_string(alpha));
      check_face_maps(quantized(f, 3, WidthMode::random, alpha));
    }
}

TEST(EmbedFaceMaps, ArcsOfQuantizationZeroBecomeThinStrips) {
  // the disk's sides are single arcs, so a whole class of arcs set to 0 stays consistent; the
  // patches across it get q-width 0 and new width eps * l > 0, and their maps stay bijective
  Model m = quantized(Family::disk, 3, WidthMode::random, 15);
  const std::vector<int> cls = arc_classes(m.t);
  for (const TPatch& p : m.t.patches) ASSERT_EQ(p.sides[1].size(), 1u);
  const int root = cls[m.t.patches[0].sides[1][0].arc];
  for (size_t a = 0; a < m.t.arcs.size(); ++a)
    if (cls[a] == root) m.t.arcs[a].q = 0;
  EXPECT_GT(check_face_maps(m), 0);
  const embed::FaceMaps fm = embed::map_tmesh_faces(m.t, m.mesh);
  const double H = fm.arc_length[m.t.patches[0].sides[1][0].arc];
  EXPECT_GT(H, 0);
  EXPECT_LE(H, 1e-3 * m.t.patches[0].height);
}

TEST(EmbedFaceMaps, DegenerateTMeshesOfConesOnSharedIsoLines) {
  // cones on one iso-line: traces run head-on along it (patches of width 0 between them, no
  // faces) and end next to cones (arcs of length 0: one vertex); integer-grid maps (unit) have
  // every trace along mesh edges, random widths through faces
  for (Family f : {Family::cube, Family::icosa, Family::box})
    for (WidthMode w : {WidthMode::unit, WidthMode::random})
      for (double alpha : {15.0, 45.0}) {
        SCOPED_TRACE(std::string(family_name(f)) + (w == WidthMode::unit ? " unit" : " random") + " alpha " + std::to_string(alpha));
        const Model m = quantized(f, 3, w, alpha);
        int degenerate = 0;
        for (const TPatch& p : m.t.patches) degenerate += !(p.width > 0) || !(p.height > 0);
        EXPECT_GT(degenerate, 0);
        check_face_maps(m);
      }
}

TEST(EmbedFaceMaps, ShearedStripOfWidthZeroIsRefused) {
  // tmq-gen cones at alpha 45: coinciding traces quantized differently along the patch of
  // width 0 between them; no seamless map with that strip collapsed exists
  const Model m = quantized(Family::cones, 3, WidthMode::unit, 45);
  const Error e = test::catch_error([&] { embed::map_tmesh_faces(m.t, m.mesh); });
  EXPECT_EQ(e.code(), ExitCode::algorithm);
  EXPECT_NE(std::string(e.what()).find("not seamless"), std::string::npos) << e.what();
}

TEST(EmbedFaceMaps, UnquantizedTMeshIsRefused) {
  Model m = quantized(Family::disk, 3, WidthMode::random, 15);
  m.t.arcs[0].q = -1;
  EXPECT_THROW(embed::map_tmesh_faces(m.t, m.mesh), AlgorithmError);
}

}  // namespace
}  // namespace tmq
