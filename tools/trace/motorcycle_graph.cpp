// tmq-trace: the exact geometry of traces in faces and the sweep in distance
// order with the stopping rule (the state: tracer.h; where traces start:
// trace_starts.cpp; the T-mesh assembly: tmesh_assembly.cpp).
#include "tools/trace/motorcycle_graph.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <sstream>

#include "formats/errors.h"
#include "formats/predicates.h"
#include "formats/text_io.h"
#include "formats/timing.h"
#include "tools/trace/symbolic.h"
#include "tools/trace/tracer.h"

namespace tmq::trace {

namespace detail {

// ---- exact geometry -------------------------------------------------------------
int Tracer::orient_sym(Vec2 p, Vec2 q, Vec2 x, int id_a, int ax_a, int s_a, int id_b, int ax_b, int s_b,
                       int he) const {
  const double du = q.u - p.u, dv = q.v - p.v;
  int e = orient2d(p, q, x);
  if (e != 0) return e;
  auto coef = [&](int axis) { return axis == 0 ? -dv : du; };
  double ca = s_a * coef(ax_a), cb = s_b * coef(ax_b);
  if (id_a == id_b) {
    ca += cb;
    cb = 0;
  }
  if (id_a <= id_b) {
    if (ca != 0) return sgn(ca);
    if (cb != 0) return sgn(cb);
  } else {
    if (cb != 0) return sgn(cb);
    if (ca != 0) return sgn(ca);
  }
  // Fully degenerate (a self-crossing exactly on a diagonal edge): give the
  // point to the face of the smaller of the edge's two halfedges.
  int tw = M_.conn.twin[he];
  return (tw < 0 || he < tw) ? 1 : -1;
}

bool Tracer::inside(int f, Vec2 x, int id_a, int ax_a, int s_a, int id_b, int ax_b, int s_b) const {
  for (int k = 0; k < 3; ++k) {
    int h = 3 * f + k;
    if (orient_sym(uv(h), uv(next_halfedge(h)), x, id_a, ax_a, s_a, id_b, ax_b, s_b, h) <= 0) return false;
  }
  return true;
}

// One face of trace t: record the segment, find its crossings, move on.
void Tracer::advance(int t) {
  Motorcycle& m = mc_[t];
  const int f = m.face;
  const int ca = const_axis(m.dir);
  const double c = m.origin[ca];
  const int ps = perturb_sign(m.dir);
  auto side = [&](Vec2 p) {
    double x = p[ca];
    if (x != c) return x > c ? 1 : -1;
    return -ps;
  };
  int exit = -1;
  if (m.entry_he < 0) {
    // First face: the ray starts at v + eps*L inside the corner wedge [a, b)
    // at v. Seen from v it turns clockwise from L towards d, so it leaves
    // through the clockwise edge a = (v -> w) if d is clockwise of a (then a
    // lies between d and L), and otherwise through the opposite edge.
    const Vec2 dv = direction_vector(m.dir);
    const int hv = m.start_corner, ho = next_halfedge(hv);
    const Vec2 a = uv(next_halfedge(hv)) - uv(hv);
    if (cross(a, dv) < 0) exit = hv;
    else if (cross(uv(next_halfedge(ho)) - uv(ho), dv) < 0) exit = ho;
    if (exit < 0)
      throw AlgorithmError("internal: trace " + std::to_string(t) + " does not leave its first face");
  } else {
    for (int k = 0; k < 3; ++k) {
      int h = 3 * f + k;
      if (h == m.entry_he) continue;
      if (side(uv(h)) != side(uv(next_halfedge(h)))) {
        exit = h;
        break;
      }
    }
    if (exit < 0) {
      throw AlgorithmError("internal: trace " + std::to_string(t) + " finds no exit from face " + std::to_string(f));
    }
  }
  // approximate exit distance, for scheduling only
  {
    Vec2 p = uv(exit), q = uv(next_halfedge(exit));
    double lam = (c - p[ca]) / (q[ca] - p[ca]);
    int al = along_axis(m.dir);
    double along = p[al] + lam * (q[al] - p[al]);
    m.traced = std::max(m.traced, along_sign(m.dir) * (along - m.origin[al]));
  }
  // Where the trace meets its exit edge when that edge lies on the iso-line of a
  // feature or boundary trace (direction d, origin O in this face's chart): the
  // exact point, the distance along this trace and the one along the other.
  struct EdgeMeet {
    Vec2 x;
    Sym l_self, l_other;
  };
  auto meet_exit_edge = [&](int d, Vec2 O) {
    EdgeMeet r;
    r.x[ca] = c;
    r.x[const_axis(d)] = uv(exit)[const_axis(d)];
    r.l_self = Sym{along_sign(m.dir) * (r.x[along_axis(m.dir)] - m.origin[along_axis(m.dir)])};
    r.l_other = Sym{along_sign(d) * (r.x[along_axis(d)] - O[along_axis(d)]), t, along_sign(d) * ps};
    return r;
  };
  Segment s{t, f, m.origin, m.dir, exit, static_cast<int>(m.segs.size())};
  const int sid = static_cast<int>(segs_.size());
  segs_.push_back(s);
  m.segs.push_back(sid);
  detect_crossings(sid);
  face_segs_[f].push_back(sid);
  if (fe_trace_[exit] >= 0) {
    // crossing a feature curve (an exact iso-line along mesh edges)
    FeatureCross fc;
    fc.m = t;
    fc.seg = sid;
    fc.he = exit;
    fc.feature = fe_trace_[exit];
    fc.index = fe_index_[exit];
    fc.face = f;
    const EdgeMeet em = meet_exit_edge(fe_dir_[exit], fe_origin_[exit]);
    fc.x = em.x;
    fc.lm = em.l_self;
    fc.lf = em.l_other;
    const int fid = static_cast<int>(fcross_.size());
    fcross_.push_back(fc);
    events_.push(Event{fc.lm, t, 2, fid});
  }
  const int tw = M_.conn.twin[exit];
  if (tw < 0) {
    // boundary hit
    Hit hit;
    hit.m = t;
    hit.seg = sid;
    hit.he = exit;
    hit.side = he_side_[exit];
    hit.side_index = he_side_index_[exit];
    hit.face = f;
    const BoundarySide& bs = sides_[hit.side];
    // the boundary edge is an iso-line perpendicular to the trace
    const EdgeMeet em = meet_exit_edge(bs.dir[hit.side_index], bs.origin[hit.side_index]);
    hit.x = em.x;
    hit.lm = em.l_self;
    hit.lb = em.l_other;
    const int hid = static_cast<int>(hits_.size());
    hits_.push_back(hit);
    events_.push(Event{hit.lm, t, 1, hid});
    m.done_tracing = true;
    return;
  }
  const Transition& T = M_.transition[exit];
  m.origin = T.apply(m.origin);
  m.dir = (m.dir + T.r) % 4;
  m.face = face_of(tw);
  m.entry_he = tw;
}

void Tracer::detect_crossings(int sid) {
  const Segment& s = segs_[sid];
  const int ca = const_axis(s.dir);
  for (int oid : face_segs_[s.face]) {
    const Segment& o = segs_[oid];
    if (o.dir % 2 == s.dir % 2) continue;  // parallel: never meet (perturbation)
    ++candidates_;
    const int cb = const_axis(o.dir);
    Vec2 x;
    x[ca] = s.origin[ca];
    x[cb] = o.origin[cb];
    const int sa = perturb_sign(s.dir), sb = perturb_sign(o.dir);
    if (!inside(s.face, x, s.trace, ca, sa, o.trace, cb, sb)) continue;
    const int al_s = along_axis(s.dir), al_o = along_axis(o.dir);
    Sym ls{along_sign(s.dir) * (x[al_s] - s.origin[al_s]), o.trace, along_sign(s.dir) * sb};
    Sym lo{along_sign(o.dir) * (x[al_o] - o.origin[al_o]), s.trace, along_sign(o.dir) * sa};
    if (!(compare(ls, Sym{}) > 0 && compare(lo, Sym{}) > 0)) continue;
    Crossing cr;
    const bool s_later = compare(ls, lo) > 0;
    cr.a = s_later ? s.trace : o.trace;
    cr.b = s_later ? o.trace : s.trace;
    cr.seg_a = s_later ? sid : oid;
    cr.seg_b = s_later ? oid : sid;
    cr.la = s_later ? ls : lo;
    cr.lb = s_later ? lo : ls;
    cr.x = x;
    cr.face = s.face;
    const int cid = static_cast<int>(crossings_.size());
    crossings_.push_back(cr);
    events_.push(Event{cr.la, cr.a, 0, cid});
  }
}

// ---- the sweep ------------------------------------------------------------------
// The stopping rule at a live crossing of trace t (the later one, at l_self)
// with a trace that was there first (at l_other; l_other_len: that trace's
// length if it has a fixed extent, else -1).
void Tracer::apply_rule(int t, const Sym& l_self, double l_other, double l_other_len, int d_self, int d_other,
                        bool& t_end) {
  Motorcycle& m = mc_[t];
  auto stop = [&](StopReason r) {
    m.stopped = true;
    m.stop = l_self;
    m.reason = r;
    t_end = true;
  };
  if (l_other == 0 || l_other == l_other_len) {
    // the exact iso-line of t passes through the other trace's origin (or end)
    // node: t ran into that node and ends there
    stop(StopReason::singularity);
    return;
  }
  if (within_alpha(l_other, l_self.value, tan_alpha_)) {
    // the other trace's origin lies left of t's direction iff cross(d_self, d_other) < 0
    if (cross_dirs(d_self, d_other) < 0) m.left = true;
    else m.right = true;
  }
  if (m.left && m.right) {
    stop(StopReason::criterion);
  } else if (l_self.value > cap_) {
    stop(StopReason::cap);
    warnings_.push_back("trace " + std::to_string(t) + " (from vertex " + std::to_string(m.vertex) +
                        ") reached the safety cap of " + format_double(cap_) +
                        " parametric units and was ended at its next crossing");
  }
}

void Tracer::process(const Event& e) {
  if (e.kind == 1) {
    Hit& h = hits_[e.id];
    if (!alive_at(h.m, h.lm)) return;
    Motorcycle& m = mc_[h.m];
    m.stopped = true;
    m.stop = h.lm;
    m.reason = StopReason::boundary;
    h.live = true;
    return;
  }
  if (e.kind == 2) {
    FeatureCross& fc = fcross_[e.id];
    if (!alive_at(fc.m, fc.lm)) return;
    fc.live = true;
    apply_rule(fc.m, fc.lm, fc.lf.value, features_[fc.feature].length, segs_[fc.seg].dir,
               fe_dir_[fc.he], fc.t_end);
    return;
  }
  Crossing& c = crossings_[e.id];
  if (!alive_at(c.a, c.la)) return;
  if (c.a != c.b && !alive_at(c.b, c.lb)) return;
  c.live = true;
  apply_rule(c.a, c.la, c.lb.value, -1, segs_[c.seg_a].dir, segs_[c.seg_b].dir, c.t_end);
}

void Tracer::sweep() {
  // initial horizon: a few mean UV edge lengths
  double sum = 0;
  long n = 0;
  for (int f = 0; f < M_.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      sum += norm(uv(3 * f + (k + 1) % 3) - uv(3 * f + k));
      ++n;
    }
  double D = n ? 4 * sum / n : 1;
  if (!(D > 0)) D = 1;
  for (;;) {
    bool tracing = false;
    const double target = D * (1 + 1e-9) + 1e-300;
    for (size_t t = 0; t < mc_.size(); ++t) {
      Motorcycle& m = mc_[t];
      while (!m.stopped && !m.done_tracing && m.traced <= target) advance(static_cast<int>(t));
      if (!m.stopped && !m.done_tracing) tracing = true;
    }
    while (!events_.empty() && (!tracing || events_.top().key.value < D)) {
      Event e = events_.top();
      events_.pop();
      process(e);
    }
    bool any_alive = false;
    for (const Motorcycle& m : mc_) any_alive |= !m.stopped;
    if (!any_alive) break;
    if (!tracing)
      throw AlgorithmError("internal: a trace neither stopped nor reached the boundary");
    if (D > 4 * cap_) {
      for (size_t t = 0; t < mc_.size(); ++t)
        if (!mc_[t].stopped)
          throw AlgorithmError("trace " + std::to_string(t) + " (from vertex " + std::to_string(mc_[t].vertex) +
                               ") runs away: no crossing with an earlier trace within " + format_double(4 * cap_) +
                               " parametric units");
    }
    D *= 2;
  }
}


TMesh Tracer::run(TraceStats* stats) {
  if (!alpha_in_range(opt_.alpha))
    throw UsageError(std::string("--alpha ") + alpha_range_text() + ", got " + format_double(opt_.alpha));
  if (!M_.folded_faces.empty())
    throw ParametrizationError(std::to_string(M_.folded_faces.size()) +
                               " folded UV triangles: the motorcycle graph needs a fold-free parametrization");
  tan_alpha_ = tan_degrees(opt_.alpha);
  double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
  for (const Vec2& p : M_.mesh.uvs) {
    umin = std::min(umin, p.u); umax = std::max(umax, p.u);
    vmin = std::min(vmin, p.v); vmax = std::max(vmax, p.v);
  }
  cap_ = opt_.cap_factor * std::hypot(umax - umin, vmax - vmin);
  auto t0 = Clock::now();
  face_segs_.assign(M_.num_faces(), {});
  collect_boundary_sides();
  start_motorcycles();
  if (mc_.empty() && sides_.empty() && features_.empty())
    throw ParametrizationError(
        "the surface has no cones and no boundary corners: a quad layout needs at least one singular node "
        "(a closed surface without cones, like a flat torus, has no motorcycle graph)",
        M_.mesh.source);
  sweep();
  TraceStats local;
  TraceStats* st = stats ? stats : &local;
  st->trace_ms = ms_since(t0);
  TMesh T = build(st);
  for (int v = 0; v < M_.num_vertices(); ++v) {
    if (M_.vertex_kind[v] == VertexKind::cone) ++st->cones;
    if (M_.vertex_kind[v] == VertexKind::boundary_corner) ++st->corners;
  }
  st->motorcycles = static_cast<int>(mc_.size());
  st->boundary_traces = static_cast<int>(sides_.size());
  st->feature_traces = static_cast<int>(features_.size());
  st->segments = static_cast<long>(segs_.size());
  st->candidate_crossings = candidates_;
  for (const Motorcycle& m : mc_) st->capped += m.reason == StopReason::cap;
  st->warnings = warnings_;
  return T;
}

}  // namespace detail

TMesh build_tmesh(const SeamlessMesh& mesh, const TraceOptions& options, TraceStats* stats) {
  detail::Tracer t(mesh, options);
  return t.run(stats);
}

}  // namespace tmq::trace
