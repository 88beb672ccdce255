#include "tools/embed/separatrix_relax.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "formats/errors.h"
#include "formats/timing.h"
#include "tools/embed/embed_run.h"
#include "tools/embed/quad_layout_param.h"

namespace tmq::embed {
namespace {

bool no(std::string* why, const std::string& w) {
  if (why) *why = w;
  return false;
}

// one quarter turn counter-clockwise of the rectangle [0, W] x [0, H] onto [0, H] x [0, W]
Vec2 quarter(Vec2 p, double H) { return {H - p.v, p.u}; }

double cot3(Vec3 a, Vec3 b, Vec3 c) {  // cotangent of the angle at a
  const Vec3 x = b - a, y = c - a;
  const double s = norm(cross(x, y));
  return s > 0 ? dot(x, y) / s : 0;
}

// The union of two patches with one chart: the joint rectangle.
struct Joint {
  std::vector<Vec2> uv;        // per joint vertex
  std::vector<Vec3> pos;
  std::vector<char> fixed;
  std::vector<std::array<int, 3>> tris;
  std::vector<int> tri_origin;
  std::vector<std::array<Vec2, 3>> tri_chart;
  int bottom = -1, top = -1;   // the arc's ends: (x0, 0) and (x0, H)
  double x0 = 0;
};

bool positive(const Joint& J, const std::vector<Vec2>& uv) {
  for (const auto& t : J.tris)
    if (!(cross(uv[t[1]] - uv[t[0]], uv[t[2]] - uv[t[0]]) > 0)) return false;
  return true;
}

// Minimum scaled Jacobian of a quad in 3D (its normal: the cross product of its diagonals).
double min_sj(const std::array<Vec3, 4>& q) {
  const Vec3 d = cross(q[2] - q[0], q[3] - q[1]);
  const double dn = norm(d);
  if (!(dn > 0)) return 0;
  double m = 1;
  for (int i = 0; i < 4; ++i) {
    const Vec3 e1 = q[(i + 1) % 4] - q[i], e2 = q[(i + 3) % 4] - q[i];
    const double l = norm(e1) * norm(e2);
    m = std::min(m, l > 0 ? dot(cross(e1, e2), d) / (dn * l) : 0.0);
  }
  return m;
}

// MSJ_avg of the k x k quads per unit of the joint rectangle [0, Wt] x [0, Ht] sampled through
// the map uv of J (-1: a grid point outside every triangle).
double sampled_msj(const Joint& J, const std::vector<Vec2>& uv, double Wt, double Ht, int k) {
  const int nx = static_cast<int>(std::lround(Wt)) * k + 1, ny = static_cast<int>(std::lround(Ht)) * k + 1;
  std::vector<Vec3> at(static_cast<size_t>(nx) * ny);
  std::vector<char> found(at.size(), 0);
  const double h = 1.0 / k;
  for (const auto& t : J.tris) {
    const Vec2 a = uv[t[0]], b = uv[t[1]], c = uv[t[2]];
    const double area = cross(b - a, c - a);
    const int i0 = std::max(0, static_cast<int>(std::floor(std::min({a.u, b.u, c.u}) / h - 1e-7)));
    const int i1 = std::min(nx - 1, static_cast<int>(std::ceil(std::max({a.u, b.u, c.u}) / h + 1e-7)));
    const int j0 = std::max(0, static_cast<int>(std::floor(std::min({a.v, b.v, c.v}) / h - 1e-7)));
    const int j1 = std::min(ny - 1, static_cast<int>(std::ceil(std::max({a.v, b.v, c.v}) / h + 1e-7)));
    for (int i = i0; i <= i1; ++i)
      for (int j = j0; j <= j1; ++j) {
        const size_t id = static_cast<size_t>(i) * ny + j;
        if (found[id]) continue;
        const Vec2 p{i * h, j * h};
        const double wa = cross(b - p, c - p) / area, wb = cross(c - p, a - p) / area, wc = 1 - wa - wb;
        if (wa < -1e-9 || wb < -1e-9 || wc < -1e-9) continue;
        at[id] = wa * J.pos[t[0]] + wb * J.pos[t[1]] + wc * J.pos[t[2]];
        found[id] = 1;
      }
  }
  if (std::find(found.begin(), found.end(), 0) != found.end()) return -1;
  double sum = 0;
  long count = 0;
  for (int i = 0; i + 1 < nx; ++i)
    for (int j = 0; j + 1 < ny; ++j) {
      auto g = [&](int x, int y) { return at[static_cast<size_t>(x) * ny + y]; };
      sum += min_sj({g(i, j), g(i + 1, j), g(i + 1, j + 1), g(i, j + 1)});
      ++count;
    }
  return count ? sum / static_cast<double>(count) : -1;
}

// The patch maps of make_quad_mesh on E.
struct Maps {
  SplitMesh split;
  std::vector<PatchParam> params;
};
Maps maps_of(const SeamlessMesh& M, const EmbedResult& E, const QuadOptions& opt) {
  Maps m;
  m.split = split_mesh(M, E.layout, E.arc_curves);
  SplitCharts charts = split_charts(M, m.split);
  for (size_t p = 0; p < E.layout.patches.size(); ++p)
    m.params.push_back(parametrize_patch(m.split, charts, E.layout, static_cast<int>(p), !opt.optimize_param));
  if (opt.optimize_param) optimize_layout_param(m.split, charts, E.layout, m.params, nullptr, opt.param_energy);
  return m;
}

}  // namespace

bool relax_arc(const SeamlessMesh& M, const Layout& L, const SplitMesh& S, const std::vector<PatchParam>& params,
               const std::vector<ArcCurve>& curves, int arc, int k, ArcCurve* out, std::string* why) {
  (void)S;
  const LayoutArc& A = L.arcs[arc];
  const ArcCurve& old = curves[arc];
  if (L.separatrices[A.separatrix].kind == SeparatrixKind::boundary) return no(why, "on the boundary");
  if (A.from == A.to) return no(why, "a loop");
  for (const CurveSegment& g : old.segments) {
    if (!g.along_edge) continue;
    const int h = 3 * g.face + (g.to_corner == (g.from_corner + 1) % 3 ? g.from_corner : g.to_corner);
    const int e = M.conn.edge_of[h];
    if (M.conn.twin[h] < 0 || (!M.edge_is_feature.empty() && M.edge_is_feature[e]))
      return no(why, "runs along a feature or boundary edge");
  }
  // ---- its two patches, the arc a whole side of each
  int p1 = -1, s1 = -1, p2 = -1, s2 = -1, uses = 0;
  for (size_t p = 0; p < L.patches.size(); ++p)
    for (int s = 0; s < 4; ++s)
      for (const LayoutHalfArc& h : L.patches[p].sides[s]) {
        if (h.arc != arc) continue;
        ++uses;
        if (L.patches[p].sides[s].size() != 1) return no(why, "on a side of several arcs");
        (h.forward ? p1 : p2) = static_cast<int>(p), (h.forward ? s1 : s2) = s;
      }
  if (uses != 2 || p1 < 0 || p2 < 0 || p1 == p2) return no(why, "not between two patches");
  const LayoutPatch &P1 = L.patches[p1], &P2 = L.patches[p2];
  {
    std::set<int> c1(P1.corners.begin(), P1.corners.end()), c2(P2.corners.begin(), P2.corners.end());
    if (c1.size() != 4 || c2.size() != 4) return no(why, "a patch with a corner twice");
    int common = 0;
    for (int n : c1) common += c2.count(n) ? 1 : 0;
    if (common != 2) return no(why, "the patches meet at another node");
    std::set<int> a1;
    for (const auto& side : P1.sides)
      for (const LayoutHalfArc& h : side) a1.insert(h.arc);
    for (const auto& side : P2.sides)
      for (const LayoutHalfArc& h : side)
        if (h.arc != arc && a1.count(h.arc)) return no(why, "the patches share another arc");
  }
  const PatchParam &Q1 = params[p1], &Q2 = params[p2];
  // ---- the joint mesh
  Joint J;
  std::map<int, int> joint_of_global;  // P1's split-mesh vertices
  auto is_corner = [](const PatchParam& q, int v) {
    return std::find(q.corner_local.begin(), q.corner_local.end(), v) != q.corner_local.end();
  };
  auto on_boundary = [&](const PatchParam& q, int v) {
    return q.side_arc[v] >= 0 && (q.side_arc[v] != arc || is_corner(q, v));
  };
  auto place = [](const PatchParam& q, const LayoutPatch& P, int turns, int v) {
    Vec2 p = q.uv[v];
    double W = static_cast<double>(P.width), H = static_cast<double>(P.height);
    for (int t = 0; t < turns; ++t) p = quarter(p, H), std::swap(W, H);
    return p;
  };
  const int t1 = (1 - s1 + 4) % 4, t2 = (3 - s2 + 4) % 4;
  J.x0 = static_cast<double>(t1 % 2 ? P1.height : P1.width);
  const double scale = static_cast<double>(std::max({P1.width, P1.height, P2.width, P2.height}));
  for (size_t v = 0; v < Q1.pos.size(); ++v) {
    const int g = Q1.global[v];
    if (g >= 0 && !joint_of_global.emplace(g, static_cast<int>(v)).second) return no(why, "a patch touches itself");
    J.uv.push_back(place(Q1, P1, t1, static_cast<int>(v)));
    J.pos.push_back(Q1.pos[v]);
    J.fixed.push_back(on_boundary(Q1, static_cast<int>(v)));
  }
  std::vector<int> j2(Q2.pos.size(), -1);
  std::set<int> seen2;
  for (size_t v = 0; v < Q2.pos.size(); ++v) {
    const int g = Q2.global[v];
    if (g >= 0 && !seen2.insert(g).second) return no(why, "a patch touches itself");
    Vec2 p = place(Q2, P2, t2, static_cast<int>(v));
    p.u += J.x0;
    auto it = g >= 0 ? joint_of_global.find(g) : joint_of_global.end();
    if (it != joint_of_global.end()) {
      const bool on_arc = Q2.side_arc[v] == arc || is_corner(Q2, static_cast<int>(v));
      if (!on_arc || Q1.side_arc[it->second] < 0) return no(why, "the patches meet off the arc");
      if (norm(J.uv[it->second] - p) > 1e-7 * scale) return no(why, "the patch maps differ on the arc");
      j2[v] = it->second;
      J.fixed[it->second] = J.fixed[it->second] && on_boundary(Q2, static_cast<int>(v));
      continue;
    }
    j2[v] = static_cast<int>(J.uv.size());
    J.uv.push_back(p);
    J.pos.push_back(Q2.pos[v]);
    J.fixed.push_back(on_boundary(Q2, static_cast<int>(v)));
  }
  for (size_t t = 0; t < Q1.tris.size(); ++t) {
    J.tris.push_back(Q1.tris[t]);
    J.tri_origin.push_back(Q1.tri_origin[t]);
    J.tri_chart.push_back(Q1.tri_chart[t]);
  }
  for (size_t t = 0; t < Q2.tris.size(); ++t) {
    J.tris.push_back({j2[Q2.tris[t][0]], j2[Q2.tris[t][1]], j2[Q2.tris[t][2]]});
    J.tri_origin.push_back(Q2.tri_origin[t]);
    J.tri_chart.push_back(Q2.tri_chart[t]);
  }
  J.bottom = Q1.corner_local[s1], J.top = Q1.corner_local[(s1 + 1) % 4];
  if (J.bottom < 0 || J.top < 0) return no(why, "no corner vertex");
  if (!positive(J, J.uv)) return no(why, "the joint map is not injective");
  // ---- the cotangent-harmonic map (one solve per coordinate) with the outer boundary fixed
  const int n = static_cast<int>(J.uv.size());
  const double Wt = J.x0 + static_cast<double>(t2 % 2 ? P2.height : P2.width);
  const double Ht = static_cast<double>(t1 % 2 ? P1.width : P1.height);
  auto harmonic = [&](const std::vector<char>& fixed, bool v_coord, std::vector<double>* x) {
    std::vector<int> col(n, -1);
    int m = 0;
    for (int v = 0; v < n; ++v)
      if (!fixed[v]) col[v] = m++;
    x->resize(n);
    for (int v = 0; v < n; ++v) (*x)[v] = v_coord ? J.uv[v].v : J.uv[v].u;
    if (m == 0) return true;
    std::vector<Eigen::Triplet<double>> trip;
    Eigen::VectorXd b = Eigen::VectorXd::Zero(m);
    for (const auto& t : J.tris)
      for (int k = 0; k < 3; ++k) {
        const int a = t[k], c = t[(k + 1) % 3], o = t[(k + 2) % 3];
        const double w = 0.5 * cot3(J.pos[o], J.pos[a], J.pos[c]);  // for edge a-c
        for (auto [i, j] : {std::pair<int, int>{a, c}, std::pair<int, int>{c, a}}) {
          if (col[i] < 0) continue;
          trip.emplace_back(col[i], col[i], w);
          if (col[j] >= 0) trip.emplace_back(col[i], col[j], -w);
          else b[col[i]] += w * (*x)[j];
        }
      }
    Eigen::SparseMatrix<double> K(m, m);
    K.setFromTriplets(trip.begin(), trip.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(K);
    if (solver.info() != Eigen::Success) return false;
    const Eigen::VectorXd r = solver.solve(b);
    if (solver.info() != Eigen::Success || !r.allFinite()) return false;
    for (int v = 0; v < n; ++v)
      if (col[v] >= 0) (*x)[v] = r[col[v]];
    return true;
  };
  // the candidates: the harmonic map and the blends 1/2, 1/4 of the way to it from the current
  // one; the one whose k x k quads per unit sampled on the union have the highest MSJ_avg, if
  // above the current map's. (The harmonic map with the outer boundary sliding along the sides
  // samples far better quads in the union alone, but the neighbours' maps share those sides and
  // the whole layout's quads get worse: measured on the rocker arm.)
  std::vector<double> gu, gv;
  if (!harmonic(J.fixed, false, &gu) || !harmonic(J.fixed, true, &gv)) return no(why, "the harmonic solve failed");
  const double now = sampled_msj(J, J.uv, Wt, Ht, k);
  if (now < 0) return no(why, "the union cannot be sampled");
  std::vector<Vec2> uv;
  double best = now;
  for (double s = 1; s >= 0.25; s *= 0.5) {
    std::vector<Vec2> c = J.uv;
    for (int v = 0; v < n; ++v) c[v] = (1 - s) * J.uv[v] + s * Vec2{gu[v], gv[v]};
    if (!positive(J, c)) continue;
    const double m = sampled_msj(J, c, Wt, Ht, k);
    if (m > best + 1e-9) best = m, uv = std::move(c);
  }
  if (uv.empty()) return no(why, "no map samples better quads");
  // ---- the preimage of x = x0, from bottom to top (a value 0 counts as positive)
  std::vector<double> f(n);
  for (int v = 0; v < n; ++v) f[v] = uv[v].u - J.x0;
  f[J.bottom] = f[J.top] = 0;
  auto neg = [&](int v) { return f[v] < 0; };
  std::map<std::pair<int, int>, int> tri_of;  // directed edge -> triangle
  for (size_t t = 0; t < J.tris.size(); ++t)
    for (int k = 0; k < 3; ++k) tri_of[{J.tris[t][k], J.tris[t][(k + 1) % 3]}] = static_cast<int>(t);
  struct Crossing {
    int before, after;  // triangles
    int p, q;           // the edge, p positive
    double lambda;      // from p
  };
  std::vector<Crossing> path;
  int cur = -1, ep = -1, eq = -1;
  for (size_t t = 0; t < J.tris.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (J.tris[t][k] == J.bottom) {
        const int p = J.tris[t][(k + 1) % 3], q = J.tris[t][(k + 2) % 3];
        if (!neg(p) && neg(q) && p != J.top && q != J.top) {
          if (cur >= 0) return no(why, "the map is not a fan at the node");
          cur = static_cast<int>(t), ep = p, eq = q;
        }
      }
  if (cur < 0) return no(why, "no way out of the node");
  const int first_tri = cur;
  int last_tri = -1;
  for (size_t guard = 0; guard <= J.tris.size(); ++guard) {
    const double lambda = f[ep] / (f[ep] - f[eq]);
    if (!(lambda > 1e-9 && lambda < 1 - 1e-9)) return no(why, "the path passes a vertex");
    // the triangle across the edge ep-eq (directed eq -> ep there when cur has ep -> eq)
    auto it = tri_of.find({eq, ep});
    if (it == tri_of.end()) {
      it = tri_of.find({ep, eq});
      if (it == tri_of.end() || it->second == cur) return no(why, "the path leaves the union");
    }
    const int next = it->second;
    path.push_back({cur, next, ep, eq, lambda});
    const auto& T = J.tris[next];
    int r = -1;
    for (int k = 0; k < 3; ++k)
      if (T[k] != ep && T[k] != eq) r = T[k];
    if (r == J.top) {
      last_tri = next;
      break;
    }
    if (r == J.bottom) return no(why, "the path comes back to its start");
    if (neg(r)) eq = r;
    else ep = r;
    cur = next;
  }
  if (last_tri < 0) return no(why, "the path does not end");
  // ---- on the input mesh: the points where the path crosses input edges
  auto chart_at = [&](int t, int v) -> Vec2 {
    for (int k = 0; k < 3; ++k)
      if (J.tris[t][k] == v) return J.tri_chart[t][k];
    throw AlgorithmError("relaxing arc " + std::to_string(arc) + ": a vertex not in its triangle");
  };
  struct Pt {
    CurvePoint c;
    Vec2 uv_after;  // in the chart of the face after it
    int face_after;
  };
  std::vector<Pt> pts;
  Vec2 start_uv = chart_at(first_tri, J.bottom);
  int start_face = J.tri_origin[first_tri];
  for (const Crossing& c : path) {
    const int ga = J.tri_origin[c.before], gb = J.tri_origin[c.after];
    if (ga == gb) continue;
    const Vec2 ua = (1 - c.lambda) * chart_at(c.before, c.p) + c.lambda * chart_at(c.before, c.q);
    const Vec2 ub = (1 - c.lambda) * chart_at(c.after, c.p) + c.lambda * chart_at(c.after, c.q);
    int h = -1;
    double best = 0;
    for (int k = 0; k < 3; ++k) {
      const int hk = 3 * ga + k, tw = M.conn.twin[hk];
      if (tw < 0 || tw / 3 != gb) continue;
      const Vec2 a = M.uv(hk), b = M.uv(3 * ga + (k + 1) % 3);
      const double dist = std::abs(cross(b - a, ua - a)) / std::max(norm(b - a), 1e-300);
      if (h < 0 || dist < best) h = hk, best = dist;
    }
    if (h < 0) return no(why, "the path crosses no input edge between two faces");
    if ((pts.empty() ? start_face : pts.back().face_after) != ga) return no(why, "the path's faces do not chain");
    // back over the edge it came in through: the dip into the face it leaves is dropped
    if (!pts.empty() && M.conn.edge_of[pts.back().c.halfedge] == M.conn.edge_of[h]) {
      pts.pop_back();
      if ((pts.empty() ? start_face : pts.back().face_after) != gb) return no(why, "the path's faces do not chain");
      continue;
    }
    const double le = lambda_on(M, h, ua);
    if (!(le > 1e-9 && le < 1 - 1e-9)) return no(why, "the path passes a mesh vertex");
    pts.push_back({edge_point(M, h, le), ub, gb});
  }
  const int end_face = J.tri_origin[last_tri];
  const Vec2 end_uv = chart_at(last_tri, J.top);
  // ---- the curve
  const bool forward = P1.corners[s1] == A.from;  // bottom is `from`
  ArcCurve c;
  auto node_point = [&](CurvePoint p, int face) {
    if (p.kind == CurvePoint::Kind::vertex) {
      const int k = corner_of(M.mesh, face, p.vertex);
      if (k >= 0) p.at = corner_point(M, face, k);
    } else if (p.kind == CurvePoint::Kind::edge && p.halfedge / 3 != face) {
      const int tw = M.conn.twin[p.halfedge];
      if (tw >= 0 && tw / 3 == face) p = edge_point(M, tw, 1 - p.lambda);
    }
    return p;
  };
  const CurvePoint bottom_node = forward ? old.points.front() : old.points.back();
  const CurvePoint top_node = forward ? old.points.back() : old.points.front();
  c.points.push_back(node_point(bottom_node, start_face));
  Vec2 prev_uv = start_uv;
  int face = start_face;
  for (const Pt& p : pts) {
    const int h = p.c.halfedge;
    const int k = h % 3;
    const Vec2 here = (1 - p.c.lambda) * M.uv(h) + p.c.lambda * M.uv(3 * (h / 3) + (k + 1) % 3);
    CurveSegment g;
    g.face = face;
    g.p0 = prev_uv, g.p1 = here;
    c.segments.push_back(g);
    c.points.push_back(p.c);
    prev_uv = p.uv_after, face = p.face_after;
  }
  if (face != end_face) return no(why, "the path's faces do not chain");
  {
    CurveSegment g;
    g.face = face;
    g.p0 = prev_uv, g.p1 = end_uv;
    c.segments.push_back(g);
  }
  c.points.push_back(node_point(top_node, end_face));
  if (!forward) {
    TracedLine l{c.points, c.segments, false};
    l = reversed(M, l);
    c.points = l.points, c.segments = l.segments;
  }
  *out = std::move(c);
  return true;
}

void relax_separatrices(const SeamlessMesh& M, EmbedResult& E, const QuadOptions& opt, int passes, QuadOutputs& quads,
                        QuadStats& stats, RelaxStats* relax) {
  const auto t0 = Clock::now();
  RelaxStats rs;
  rs.msj_before = rs.msj_after = stats.msj_avg;
  const Layout& L = E.layout;
  const int A = static_cast<int>(L.arcs.size());
  // the patches beside each arc, and the batches: arcs with no patch in common, ascending
  std::vector<std::vector<int>> beside(A);
  for (size_t p = 0; p < L.patches.size(); ++p)
    for (const auto& side : L.patches[p].sides)
      for (const LayoutHalfArc& h : side) beside[h.arc].push_back(static_cast<int>(p));
  std::vector<std::vector<int>> batches;
  {
    std::vector<char> done(A, 0);
    for (int a = 0; a < A; ++a)
      if (beside[a].size() != 2 || L.separatrices[L.arcs[a].separatrix].kind == SeparatrixKind::boundary) done[a] = 1;
    // A node inside a face lies on the chords of its separatrices there, which mesh_split inserts
    // through it; one of them must stay straight through the node: the first arc (ascending) at
    // such a node claims it for its separatrix, and the other's arcs there stay.
    // (A separatrix may cross itself: the claim is for the pair of its arcs through the node.)
    std::map<int, std::pair<int, int>> claim;  // node -> the arcs through it that may bend there
    for (int a = 0; a < A; ++a) {
      if (done[a]) continue;
      const auto& pts = E.arc_curves[a].points;
      const auto& sa = L.separatrices[L.arcs[a].separatrix].arcs;
      const int i = static_cast<int>(std::find(sa.begin(), sa.end(), a) - sa.begin());
      auto through = [&](int j) {  // the pair of arcs a and sa[j] (-1 where the separatrix ends)
        const int b = j >= 0 && j < static_cast<int>(sa.size()) ? sa[j] : -1;
        return std::make_pair(std::min(a, b), std::max(a, b));
      };
      const std::pair<int, std::pair<int, int>> ends[2] = {{L.arcs[a].from, through(i - 1)}, {L.arcs[a].to, through(i + 1)}};
      const bool inside[2] = {pts.front().kind == CurvePoint::Kind::inside, pts.back().kind == CurvePoint::Kind::inside};
      bool ok = true;
      for (int e = 0; e < 2; ++e)
        if (inside[e] && claim.count(ends[e].first) && claim[ends[e].first] != ends[e].second) ok = false;
      if (!ok) {
        done[a] = 1;
        continue;
      }
      for (int e = 0; e < 2; ++e)
        if (inside[e]) claim.emplace(ends[e].first, ends[e].second);
    }
    for (;;) {
      std::vector<int> batch;
      std::set<int> used;
      for (int a = 0; a < A; ++a) {
        if (done[a] || used.count(beside[a][0]) || used.count(beside[a][1])) continue;
        used.insert(beside[a][0]), used.insert(beside[a][1]);
        batch.push_back(a), done[a] = 1;
      }
      if (batch.empty()) break;
      batches.push_back(std::move(batch));
    }
  }
  for (int pass = 0; pass < passes && !batches.empty(); ++pass) {
    ++rs.passes_tried;
    EmbedResult trial = E;
    int moved = 0;
    bool broken = false;
    for (const auto& batch : batches) {
      Maps maps;
      try {
        maps = maps_of(M, trial, opt);
      } catch (const AlgorithmError&) {
        broken = true;
        break;
      }
      for (int a : batch) {
        ArcCurve c;
        if (!relax_arc(M, trial.layout, maps.split, maps.params, trial.arc_curves, a, stats.k, &c)) continue;
        trial.layout.arcs[a].polyline.clear();
        for (const CurvePoint& p : c.points) trial.layout.arcs[a].polyline.push_back(p.at);
        trial.arc_curves[a] = std::move(c);
        ++moved;
      }
    }
    if (broken || moved == 0) break;
    // the pass kept when its MSJ_avg is higher and its msj_min no lower; else, twice at most, the
    // arcs whose two patches' MSJ_avg fell, or beside the patch of a worst quad worse than before,
    // taken back and tried again
    std::vector<int> moved_arcs;
    for (int a = 0; a < A; ++a)
      if (trial.arc_curves[a].points.size() != E.arc_curves[a].points.size() ||
          trial.layout.arcs[a].polyline.size() != E.layout.arcs[a].polyline.size() ||
          !std::equal(trial.layout.arcs[a].polyline.begin(), trial.layout.arcs[a].polyline.end(),
                      E.layout.arcs[a].polyline.begin(),
                      [](const SurfacePoint& x, const SurfacePoint& y) { return x.face == y.face && x.bary == y.bary; }))
        moved_arcs.push_back(a);
    bool kept = false;
    for (int round = 0; round < 3 && !moved_arcs.empty(); ++round) {
      QuadOutputs q;
      QuadStats qs;
      try {
        check_homotopy(M, trial.layout);
        q = make_quad_mesh(M, trial, opt, &qs);
      } catch (const AlgorithmError&) {
        break;
      }
      if (qs.k != stats.k) break;
      const bool min_kept = qs.msj_min >= stats.msj_min;
      if (qs.msj_avg > stats.msj_avg && min_kept) {
        E = std::move(trial);
        quads = std::move(q);
        stats = qs;
        ++rs.passes_kept;
        rs.arcs_moved += static_cast<int>(moved_arcs.size());
        rs.msj_after = stats.msj_avg;
        kept = true;
        break;
      }
      const auto per_patch = [&](const QuadMesh& qm) {
        std::vector<double> sum(L.patches.size(), 0), cnt(L.patches.size(), 0);
        for (size_t i = 0; i < qm.quads.size(); ++i)
          sum[qm.quad_patch[i]] += qm.min_scaled_jacobian[i], cnt[qm.quad_patch[i]] += 1;
        for (size_t p = 0; p < sum.size(); ++p) sum[p] /= std::max(1.0, cnt[p]);
        return sum;
      };
      const std::vector<double> before = per_patch(quads.quads), after = per_patch(q.quads);
      int worst = -1;  // the patch of the worst quad, when that got worse than the worst before
      if (!min_kept)
        for (size_t i = 0; i < q.quads.quads.size(); ++i)
          if (q.quads.min_scaled_jacobian[i] == qs.msj_min) {
            worst = q.quads.quad_patch[i];
            break;
          }
      std::vector<int> still;
      for (int a : moved_arcs) {
        const int p1 = beside[a][0], p2 = beside[a][1];
        if (after[p1] < before[p1] - 1e-4 || after[p2] < before[p2] - 1e-4 || p1 == worst || p2 == worst) {
          trial.arc_curves[a] = E.arc_curves[a];
          trial.layout.arcs[a].polyline = E.layout.arcs[a].polyline;
        } else {
          still.push_back(a);
        }
      }
      if (still.size() == moved_arcs.size()) break;
      moved_arcs = std::move(still);
    }
    if (!kept) break;
  }
  rs.ms = ms_since(t0);
  if (relax) *relax = rs;
}

}  // namespace tmq::embed
