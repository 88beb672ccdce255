// Unit tests of the length forms (tools/embed/length_form.h), the separatrix
// displacements (tools/embed/separatrix_displacement.h) and the separation
// rows of tmq-quantize (tools/quantize/separation.h), on tmq-gen inputs traced
// and quantized by the ILP.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/unit/param_meshes.h"

#include "formats/errors.h"
#include "formats/seamless.h"
#include "formats/tmesh.h"
#include "tools/embed/base_complex.h"
#include "tools/embed/coarse_quad_mesh.h"
#include "tools/embed/embed_run.h"
#include "tools/embed/length_form.h"
#include "tools/embed/patch_frames.h"
#include "tools/embed/quantized_layout.h"
#include "tools/embed/separatrix_displacement.h"
#include "tools/gen/generate.h"
#include "tools/param/param.h"
#include "tools/quantize/quantize.h"
#include "tools/quantize/separation.h"
#include "tools/trace/motorcycle_graph.h"

namespace tmq {
namespace {

using namespace tmq::embed;

TMesh quantized(Family family, WidthMode widths, double alpha, bool separation = true) {
  GenerateOptions o;
  o.family = family;
  o.widths = widths;
  o.params.n = 2;
  TriMesh m = generate(o).mesh;
  m.source = "test";
  SeamlessMesh s = make_seamless_mesh(std::move(m));
  trace::TraceOptions to;
  to.alpha = alpha;
  TMesh t = trace::build_tmesh(s, to);
  QuantizeOptions qo;
  if (!separation) qo.max_rounds = 0;
  QuantizeRun run = run_quantize(t, "test", qo);
  EXPECT_TRUE(run.applied && run.report.ok());
  return t;
}

TEST(EmbedLengthForm, Arithmetic) {
  LengthForm a;
  a.add(3, 1, 0);
  a.add(5, 0, 2);
  a.add(3, -1, 0);  // cancels
  EXPECT_EQ(a.terms.size(), 1u);
  const LengthForm r = a.rotated(1);  // (0, 2) -> (-2, 0)
  EXPECT_EQ((r.terms.at(5)), (std::array<long, 2>{-2, 0}));
  std::vector<long> q(6, 0);
  q[5] = 3;
  EXPECT_EQ(r.eval(q), (std::array<long, 2>{-6, 0}));
  FormTransition T;
  T.r = 1;
  T.t.add(0, 1, 1);
  const FormTransition I = T.then(T.inverse());
  EXPECT_EQ(I.r, 0);
  EXPECT_TRUE(I.t.terms.empty());
}

// The form of every across-transition evaluates, at the parametric lengths,
// to the exact transition the patch frames compute from the mesh charts.
TEST(EmbedLengthForm, AcrossFormsMatchTheExactTransitions) {
  for (Family fam : {Family::cube, Family::genus2, Family::disk, Family::sphere}) {
    for (WidthMode w : {WidthMode::unit, WidthMode::random}) {
      const TMesh t = quantized(fam, w, 15);
      const PatchFrames f = build_patch_frames(t);
      const std::vector<double> len = parametric_lengths(t);
      int checked = 0;
      for (size_t a = 0; a < t.arcs.size(); ++a) {
        if (f.left[a].patch < 0 || f.right[a].patch < 0) continue;
        for (bool from_left : {true, false}) {
          const Transition T = f.across(static_cast<int>(a), from_left);
          const FormTransition F = across_form(t, f, static_cast<int>(a), from_left);
          ASSERT_EQ(F.r, T.r) << "arc " << a;
          const Vec2 x = F.t.eval(len);
          EXPECT_NEAR(x.u, T.t.u, 1e-9) << "arc " << a;
          EXPECT_NEAR(x.v, T.t.v, 1e-9) << "arc " << a;
          ++checked;
        }
      }
      EXPECT_GT(checked, 0);
    }
  }
}

// Every separatrix between two singularities: the form agrees with the exact
// development and, at q, with its length along and 0 across (checked inside,
// it throws otherwise); its deviation is within alpha after the separation rounds.
TEST(EmbedSeparatrixDisplacement, FormsAgreeOnEveryFamily) {
  for (Family fam : {Family::cube, Family::icosa, Family::genus2, Family::box, Family::disk, Family::sphere}) {
    for (WidthMode w : {WidthMode::unit, WidthMode::random}) {
      for (double alpha : {5.0, 35.0}) {
        const TMesh t = quantized(fam, w, alpha);
        const QuantizedLayout l = build_quantized_layout(t);
        for (const BaseSeparatrix& s : l.bc.separatrices) {
          if (s.kind != SeparatrixKind::interior) continue;
          SeparatrixDisplacement d;
          ASSERT_NO_THROW(d = separatrix_displacement(t, l.frames, l.cq, s, true));
          EXPECT_LE(d.degrees(), alpha + 1e-9);
          const auto q = d.form.eval(quantized_lengths(t));
          EXPECT_EQ(q[0], static_cast<long>(s.halfedges.size()));
          EXPECT_EQ(q[1], 0);
        }
      }
    }
  }
}

// With a smaller bound than the ILP was solved for, separatrices deviate more
// than it; each gets a row that the current solution violates (its quantized
// across is 0) and whose value at the exact lengths is |across| > 0.
TEST(QuantizeSeparation, RowsForSeparatricesBeyondTheBound) {
  // A cube blown up to a sphere, parametrized by tmq-param with the smoothest
  // field (no curvature alignment, which would put its cones on common
  // iso-lines): its cones are not on common iso-lines, so the layout's
  // separatrices deviate.
  TriMesh cube = test::subdivided_cube(6);
  for (Vec3& p : cube.positions) p = (1 / norm(p)) * p;
  ParamOptions smoothest;
  smoothest.curvature_weight = 0;
  ParamResult pr = parametrize(cube, smoothest);
  ASSERT_EQ(pr.flipped.size(), 0u);
  pr.mesh.source = "test";
  SeamlessMesh s = make_seamless_mesh(std::move(pr.mesh));
  trace::TraceOptions to;
  to.alpha = 35;
  TMesh t = trace::build_tmesh(s, to);
  QuantizeOptions qo;
  qo.max_rounds = 0;
  ASSERT_TRUE(run_quantize(t, "test", qo).report.ok());
  const IlpModel m = build_ilp(t, {}, "test");
  const QuantizedLayout layout = build_quantized_layout(t);
  const SeparationCheck none = separation_rows(t, layout, m, 45, 1, 0);
  EXPECT_TRUE(none.rows.empty());
  EXPECT_GT(none.separatrices, 0);
  const double tight = none.d_max / 2;
  ASSERT_GT(tight, 0) << "no separatrix deviates: the test needs a curved layout";
  const SeparationCheck c = separation_rows(t, layout, m, tight, 1, 7);
  ASSERT_FALSE(c.rows.empty());
  EXPECT_EQ(c.rows[0].name.rfind("S7_n", 0), 0u) << c.rows[0].name;
  std::vector<long> x(m.vars.size(), 0);
  for (size_t v = 0; v < m.vars.size(); ++v) x[v] = t.arcs[m.vars[v].arcs[0]].q;
  for (const IlpRow& r : c.rows) {
    EXPECT_EQ(r.kind, RowKind::separation);
    EXPECT_FALSE(row_satisfied(r, x)) << r.name;
    EXPECT_EQ(row_activity(r, x), 0) << r.name;
    EXPECT_GT(std::atan2(std::abs(r.across), r.along) * 180 / M_PI, tight) << r.name;
  }
}

// solve --mesh asks tmq-embed's own run (embed_run.h, with the quad mesh): rows
// for the embedding only while it refuses a solution, and the last one embeds.
// (The sphere with random widths at alpha 45 was refused until tmq-embed mended
// its quads inverted as sampled, quad_mend.h: now its ILP optimum embeds as it is.)
TEST(QuantizeSeparation, NoEmbeddingRowWhereTmqEmbedEmbedsTheOptimum) {
  for (const bool sphere : {false, true}) {
    GenerateOptions o;
    o.family = sphere ? Family::sphere : Family::icosa;
    o.widths = sphere ? WidthMode::random : WidthMode::unit;
    TriMesh m = generate(o).mesh;
    m.source = "test";
    const SeamlessMesh s = make_seamless_mesh(std::move(m));
    trace::TraceOptions to;
    to.alpha = 45;
    const TMesh traced = trace::build_tmesh(s, to);
    TMesh plain = traced, checked = traced;
    QuantizeOptions qo;
    qo.max_rounds = 0;
    ASSERT_TRUE(run_quantize(plain, "test", qo).report.ok());
    EmbedOptions eo;
    eo.split_corners = true;
    const QuadOptions quads;
    bool embeds_plain = true;
    try {
      run_embed(plain, s, eo, &quads);
    } catch (const AlgorithmError&) {
      embeds_plain = false;
    }
    EXPECT_TRUE(embeds_plain);
    QuantizeOptions with_mesh;
    with_mesh.mesh = &s;
    const QuantizeRun run = run_quantize(checked, "test", with_mesh);
    ASSERT_TRUE(run.report.ok());
    EXPECT_NE(run.embedding_check, "refused");
    EXPECT_NE(run.embedding_check, "");
    EXPECT_EQ(run.embedding_rows, 0);
    for (size_t a = 0; a < traced.arcs.size(); ++a) EXPECT_EQ(checked.arcs[a].q, plain.arcs[a].q) << "arc " << a;
    EXPECT_NO_THROW(run_embed(checked, s, eo, &quads));
  }
}

// Coinciding traces (tmq-gen cones --n 12, an integer-grid map with cone pairs on one iso-line,
// alpha 45): the straight embedding refuses the ILP's optimum (a separatrix with no straight
// segment in its homotopy class) and that separatrix's displacement across depends on no
// variable, so no row can separate it (embedding_rows throws). solve --mesh must still try
// tmq-embed's run, which embeds the optimum by the chord route: no row, no round.
TEST(QuantizeSeparation, InseparableSeparatrixIsLeftToTmqEmbedsRun) {
  GenerateOptions o;
  o.family = Family::cones;
  o.params.n = 12;
  TriMesh m = generate(o).mesh;
  m.source = "test";
  const SeamlessMesh s = make_seamless_mesh(std::move(m));
  trace::TraceOptions to;
  to.alpha = 45;
  const TMesh traced = trace::build_tmesh(s, to);
  TMesh plain = traced, checked = traced;
  QuantizeOptions qo;
  qo.max_rounds = 0;
  const QuantizeRun first = run_quantize(plain, "test", qo);
  ASSERT_TRUE(first.report.ok());
  const QuantizedLayout layout = build_quantized_layout(plain);
  EmbedOptions straight;
  straight.alpha = 45;
  std::vector<int> refused;
  std::string reason;
  try {
    embed_layout(plain, layout, s, straight);
  } catch (const SeparatrixError& e) {
    refused = e.separatrices;
    reason = e.reason;
  }
  ASSERT_FALSE(refused.empty()) << "the straight route embeds it: the input no longer has the case";
  EXPECT_THROW(embedding_rows(plain, layout, first.model, refused, reason, 1, 0), AlgorithmError);
  QuantizeOptions with_mesh;
  with_mesh.mesh = &s;
  const QuantizeRun run = run_quantize(checked, "test", with_mesh);
  ASSERT_TRUE(run.report.ok());
  EXPECT_EQ(run.embedding_check, "tmq-embed");
  EXPECT_EQ(run.rounds, 0);
  EXPECT_EQ(run.separation_rows, 0);
  EXPECT_TRUE(run.layout_problem.empty()) << run.layout_problem;
  for (size_t a = 0; a < traced.arcs.size(); ++a) EXPECT_EQ(checked.arcs[a].q, plain.arcs[a].q) << "arc " << a;
}

}  // namespace
}  // namespace tmq
