#include "tools/embed/corner_bend.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <utility>

#include "tools/embed/cone_disk.h"

namespace tmq::embed {
namespace {

constexpr double kDeg = M_PI / 180;
// R starts at this many mean chart edge lengths at the cone and shrinks while the redraw fails, as
// long as it is more than twice the first ring.
constexpr double kRings = 8;
// R starts no farther than kBendCleanMargin (corner_bend.h) of the distance to the nearest vertex
// that is not clean, and shrinks by kShrink per try
constexpr double kShrink = 0.75;
constexpr int kTries = 6;
constexpr int kSamples = 64;        // samples of a redrawn curve per R of its length, refined where needed
constexpr int kMaxBisect = 30;
// a mesh vertex the map moves less than this (edge lengths of its face) on the surface stays put
constexpr double kFixedVertex = 1e-6;

double angle_between(Vec2 a, Vec2 b) { return std::atan2(std::fabs(cross(a, b)), dot(a, b)); }
double smoothstep(double t) { return t * t * (3 - 2 * t); }
double wrapped(double d, double total) {  // into (-total/2, total/2]
  d = std::fmod(d, total);
  if (d > total / 2) d -= total;
  if (d <= -total / 2) d += total;
  return d;
}

using Sample = ConeSample;

Vec2 lerp2(Vec2 a, Vec2 b, double t) { return (1 - t) * a + t * b; }

struct Crossing {
  int halfedge = -1;  // in the face being left
  double lambda = 0;
  Vec2 uv;            // in that face's chart
};

}  // namespace

Vec2 curve_point_uv(const SeamlessMesh& M, const CurvePoint& p, int f) {
  if (p.kind == CurvePoint::Kind::vertex) {
    for (int k = 0; k < 3; ++k)
      if (M.mesh.faces[f][k] == p.vertex) return M.uv(3 * f + k);
    return {NAN, NAN};
  }
  if (p.kind == CurvePoint::Kind::edge) {
    int h = p.halfedge;
    double l = p.lambda;
    if (h / 3 != f) h = M.conn.twin[h], l = 1 - l;
    if (h < 0 || h / 3 != f) return {NAN, NAN};
    return lerp2(M.uv(h), M.uv(3 * f + (h % 3 + 1) % 3), l);
  }
  if (p.at.face != f) return {NAN, NAN};
  const auto& b = p.at.bary;
  return b[0] * M.uv(3 * f) + b[1] * M.uv(3 * f + 1) + b[2] * M.uv(3 * f + 2);
}

namespace {

// The part of line L from point j0 to point j1 redrawn through `map` (original face and uv -> the
// redrawn sample; false when it fails), with `first` as the first sample when given (the cone).
// Appends to `out` the points after j0 up to j1 and the chords; false when a chord would run
// along a mesh edge or the faces do not chain.
bool redraw(const SeamlessMesh& M, const TracedLine& L, size_t j0, size_t j1, const Sample* first,
            const std::function<bool(int, Vec2, Sample&)>& map, const std::function<bool(size_t)>& outside,
            double samples_per_unit, TracedLine& out) {
  // a part wholly outside the disk (between vertices the map leaves in place): as it is
  bool all_outside = !first;
  for (size_t k = j0; all_outside && k < j1; ++k) all_outside = outside(k);
  if (all_outside) {
    for (size_t k = j0; k < j1; ++k) {
      out.segments.push_back(L.segments[k]);
      out.points.push_back(L.points[k + 1]);
    }
    return true;
  }
  // A mesh vertex on the line (a waypoint of a bent or chord route) that the map leaves where it
  // is: the redrawn curve goes through it too, and is redrawn on either side of it (a curve
  // through a vertex has no chain of faces across edges there).
  for (size_t k = j0 + 1; k < j1; ++k) {
    const CurvePoint& p = L.points[k];
    if (p.kind != CurvePoint::Kind::vertex) continue;
    const int f = L.segments[k].face;
    const Vec2 uv = curve_point_uv(M, p, f);
    Sample s;
    if (std::isnan(uv.u) || !map(f, uv, s)) continue;  // (the sampling below fails there, or passes it)
    const Vec3 x = face_point(M, f, uv).x, y = face_point(M, s.face, s.uv).x;
    const auto& F = M.mesh.faces[f];
    const double scale = norm(M.mesh.positions[F[1]] - M.mesh.positions[F[0]]);
    if (norm(y - x) < kFixedVertex * scale)
      return redraw(M, L, j0, k, first, map, outside, samples_per_unit, out) &&
             redraw(M, L, k, j1, nullptr, map, outside, samples_per_unit, out);
  }
  // the original curve by its chart length
  std::vector<double> at{0};
  std::vector<Vec2> a, b;
  for (size_t k = j0; k < j1; ++k) {
    const int f = L.segments[k].face;
    a.push_back(curve_point_uv(M, L.points[k], f));
    b.push_back(curve_point_uv(M, L.points[k + 1], f));
    if (std::isnan(a.back().u) || std::isnan(b.back().u)) return false;
    at.push_back(at.back() + norm(b.back() - a.back()));
  }
  const double total = at.back();
  auto original = [&](double t, int& f, Vec2& uv) {
    size_t k = 0;
    while (k + 1 < a.size() && !(t < at[k + 1])) ++k;
    const double len = at[k + 1] - at[k];
    f = L.segments[j0 + k].face;
    uv = lerp2(a[k], b[k], len > 0 ? std::clamp((t - at[k]) / len, 0.0, 1.0) : 0.0);
  };
  auto sample_at = [&](double t, Sample& s) {
    int f;
    Vec2 uv;
    original(t, f, uv);
    if (!map(f, uv, s)) return false;
    s.t = t;
    return true;
  };
  std::vector<Crossing> crossings;
  std::function<bool(const Sample&, const Sample&, int)> connect = [&](const Sample& p, const Sample& q, int depth) {
    if (p.face == q.face) return true;
    for (int k = 0; k < 3; ++k) {
      const int h = 3 * p.face + k, tw = M.conn.twin[h];
      if (tw < 0 || tw / 3 != q.face) continue;
      const Vec2 Q = M.transition[tw].apply(q.uv);
      const Vec2 e0 = M.uv(h), e1 = M.uv(3 * p.face + (k + 1) % 3);
      const double den = cross(Q - p.uv, e1 - e0);
      if (den == 0) break;
      const double t = cross(e0 - p.uv, e1 - e0) / den, l = cross(e0 - p.uv, Q - p.uv) / den;
      if (t < 0 || t > 1 || l < kVertexGap || l > 1 - kVertexGap) break;
      crossings.push_back({h, l, lerp2(e0, e1, l)});
      return true;
    }
    if (depth >= kMaxBisect) return false;
    Sample m;
    if (!sample_at(0.5 * (p.t + q.t), m)) return false;
    return connect(p, m, depth + 1) && connect(m, q, depth + 1);
  };
  Sample prev;
  Sample cone_sample;
  if (first) {
    // the cone in the fan face the redrawn curve leaves it into
    cone_sample = *first;
    Sample s;
    if (sample_at(std::min(1e-3, 1e-3 * total), s)) {
      for (int c = 0; c < 3; ++c)
        if (M.mesh.faces[s.face][c] == L.points[j0].vertex) cone_sample = {0, s.face, M.uv(3 * s.face + c)};
    }
    first = &cone_sample;
  }
  if (first) prev = *first;
  else prev = {0, L.segments[j0].face, a.front()};
  const Sample last{total, L.segments[j1 - 1].face, b.back()};
  const int n = std::max(8, static_cast<int>(std::ceil(total * samples_per_unit)));
  for (int j = 1; j <= n; ++j) {
    Sample s;
    if (j == n) s = last;
    else if (!sample_at(total * j / n, s)) return false;
    if (!connect(prev, s, 0)) return false;
    prev = s;
  }
  // an excursion across an edge and straight back (two crossings of one edge in a row): left out
  for (bool again = true; again;) {
    again = false;
    for (size_t i = 0; i + 1 < crossings.size(); ++i)
      if (M.conn.twin[crossings[i].halfedge] == crossings[i + 1].halfedge) {
        crossings.erase(crossings.begin() + static_cast<long>(i), crossings.begin() + static_cast<long>(i) + 2);
        again = true;
        break;
      }
  }
  // the chords
  const CurvePoint& p0 = L.points[j0];
  const CurvePoint& p1 = L.points[j1];
  auto on_edge = [&](const CurvePoint& p, int h) {  // point p on the edge of halfedge h (its ends included)
    const int e = M.conn.edge_of[h];
    if (p.kind == CurvePoint::Kind::edge) return M.conn.edge_of[p.halfedge] == e;
    if (p.kind == CurvePoint::Kind::vertex)
      return M.mesh.faces[h / 3][h % 3] == p.vertex || M.mesh.faces[h / 3][(h % 3 + 1) % 3] == p.vertex;
    return false;
  };
  int f = first ? first->face : L.segments[j0].face;
  Vec2 from = first ? first->uv : a.front();
  // A redrawn curve that leaves a vertex end along a mesh edge (where the map is the identity, as
  // along the grid lines of an integer-grid map) crosses an edge at that vertex first: it leaves the
  // vertex into the face across instead (its first chord cut short, inside that face); the same at
  // the other end.
  if (p0.kind == CurvePoint::Kind::vertex)
    while (!crossings.empty() && on_edge(p0, crossings.front().halfedge)) {
      const int g = M.conn.twin[crossings.front().halfedge] / 3;
      const Vec2 uv = curve_point_uv(M, p0, g);
      if (std::isnan(uv.u)) break;
      f = g, from = uv;
      crossings.erase(crossings.begin());
    }
  int end_face = last.face;
  Vec2 end_uv = b.back();
  if (p1.kind == CurvePoint::Kind::vertex)
    while (!crossings.empty() && on_edge(p1, M.conn.twin[crossings.back().halfedge])) {
      const int g = crossings.back().halfedge / 3;
      const Vec2 uv = curve_point_uv(M, p1, g);
      if (std::isnan(uv.u)) break;
      end_face = g, end_uv = uv;
      crossings.pop_back();
    }
  for (size_t ci = 0; ci < crossings.size(); ++ci) {
    const Crossing& c = crossings[ci];
    if (c.halfedge / 3 != f || on_edge(ci == 0 ? p0 : out.points.back(), c.halfedge)) return false;
    CurvePoint p;
    p.kind = CurvePoint::Kind::edge;
    p.halfedge = c.halfedge;
    p.lambda = c.lambda;
    p.at = face_point(M, f, c.uv);
    out.segments.push_back({f, false, -1, -1, from, c.uv});
    out.points.push_back(p);
    from = M.transition[c.halfedge].apply(c.uv);
    f = M.conn.twin[c.halfedge] / 3;
  }
  if (f != end_face) return false;
  if (!crossings.empty() && on_edge(p1, M.conn.twin[crossings.back().halfedge])) return false;
  if (crossings.empty() && p0.kind == CurvePoint::Kind::vertex && p1.kind == CurvePoint::Kind::vertex) return false;
  out.segments.push_back({f, false, -1, -1, from, end_uv});
  out.points.push_back(p1);
  return true;
}

}  // namespace

CornerBend bend_cone_corners(const SeamlessMesh& M, int v, const std::vector<TracedLine>& lines,
                             const std::vector<ConeEnd>& ends, double bend_from) {
  CornerBend out;
  const int n = static_cast<int>(ends.size());
  const int NL = static_cast<int>(lines.size());
  out.turn.assign(n, 0);
  if (n < 2 || M.conn.vertex_on_boundary[v] || M.vertex_kind[v] != VertexKind::cone) return out;
  ConeDisk D(M, v);
  const double T3 = D.total3(), T2 = D.total2();
  // every line leaving the cone (those that end there: reversed; only those are copied, the
  // others are read in place: a copy of every line per cone made this stage quadratic, 3872
  // cones times every separatrix of the chord route on tmq-gen cones --n 44)
  std::vector<char> flipped(NL, 0), incident(NL, 0);
  for (const ConeEnd& e : ends) {
    if (incident[e.line]) return out;  // both ends at v
    incident[e.line] = 1;
    flipped[e.line] = !e.at_start;
  }
  std::map<int, TracedLine> reversed_lines;
  for (const ConeEnd& e : ends)
    if (flipped[e.line]) reversed_lines[e.line] = reversed(M, lines[e.line]);
  auto work = [&](int l) -> const TracedLine& { return flipped[l] ? reversed_lines.at(l) : lines[l]; };
  // positions of the ends round the cone
  std::vector<double> chart(n), surface(n);
  for (int i = 0; i < n; ++i) {
    const TracedLine& L = work(ends[i].line);
    if (L.segments.empty() || L.points.front().kind != CurvePoint::Kind::vertex || L.points.front().vertex != v)
      return out;
    const CurveSegment& g = L.segments.front();
    const int fi = D.fan_index(g.face);
    if (fi < 0) return out;
    const FanFace& F = D.fan()[fi];
    const Vec2 d = g.along_edge ? M.uv(3 * g.face + g.to_corner) - M.uv(3 * g.face + g.from_corner) : g.p1 - g.p0;
    chart[i] = F.chart0 + angle_between(F.e1, d);
    surface[i] = F.surface0 + surface_angle(F, d);
  }
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return surface[a] < surface[b]; });
  auto widest = [&](const std::vector<double>& pos, double total) {
    double w = 0;
    for (int j = 0; j < n; ++j) {
      const double a = pos[order[j]], b = j + 1 < n ? pos[order[j + 1]] : pos[order[0]] + total;
      w = std::max(w, b - a);
    }
    return w;
  };
  out.widest_before = out.widest_after = widest(surface, T3) / kDeg;
  if (out.widest_before < bend_from) return out;
  for (int j = 0; j + 1 < n; ++j)
    if (!(chart[order[j]] < chart[order[j + 1]])) return out;  // chart order = surface order
  // The new directions: the wedges scaled to the surface angle, turned as little as can be;
  // `pos` the ends' chart positions whose wedges are scaled (false when the order breaks).
  const double k = T3 / T2;
  auto split = [&](const std::vector<double>& pos, std::vector<double>& target, std::vector<double>& ts) {
    double shift = 0;
    for (int i = 0; i < n; ++i) shift += surface[i] - k * pos[i];
    shift /= n;
    target.assign(n, 0), ts.assign(n, 0);
    for (int i = 0; i < n; ++i) {
      const double s = shift + k * pos[i];
      ts[i] = surface[i] + wrapped(s - surface[i], T3);
      target[i] = chart[i] + wrapped(D.surface_to_chart(s) - chart[i], T2);
    }
    for (int j = 0; j + 1 < n; ++j)
      if (!(target[order[j]] < target[order[j + 1]])) return false;
    return target[order[n - 1]] < target[order[0]] + T2;
  };
  // the wedges between the ends as drawn; where that leaves a corner at least bend_from wide (an
  // end whose first chord is far off its iso-line, as the chord route's can be), the wedges
  // between the ends' iso-lines, when those narrow it more
  std::vector<double> target, ts;
  double after = 1e300;
  if (split(chart, target, ts)) after = widest(ts, T3) / kDeg;
  if (!(after < bend_from)) {
    std::vector<double> iso(n), target2, ts2;
    for (int i = 0; i < n; ++i) iso[i] = chart[i] + ends[i].iso_turn;
    bool ordered = true;
    for (int j = 0; j + 1 < n; ++j) ordered = ordered && iso[order[j]] < iso[order[j + 1]];
    ordered = ordered && iso[order[n - 1]] < iso[order[0]] + T2;
    if (ordered && split(iso, target2, ts2)) {
      const double after2 = widest(ts2, T3) / kDeg;
      if (after2 < after) target = std::move(target2), ts = std::move(ts2), after = after2;
    }
  }
  if (!(after < out.widest_before)) return out;
  // psi: the circle map through (chart[i] -> target[i]), as the turn delta(phi) = psi(phi) - phi
  auto delta = [&](double phi) {
    for (int j = 0; j < n; ++j) {
      const int a = order[j], b = order[(j + 1) % n];
      double x0 = chart[a], x1 = chart[b], y0 = target[a], y1 = target[b];
      if (j + 1 == n) x1 += T2, y1 += T2;
      double p = phi;
      while (p < x0) p += T2;
      while (p >= x0 + T2) p -= T2;
      if (p < x1) return y0 + (p - x0) * (y1 - y0) / (x1 - x0) - p;
    }
    return 0.0;
  };
  // r1: beyond the first ring along every new direction; R from kRings mean edges down
  double r1 = 0, mean_edge = 0;
  for (const FanFace& F : D.fan()) mean_edge += norm(F.e1);
  mean_edge /= static_cast<double>(D.fan().size());
  for (int i = 0; i < n; ++i) {
    const FanFace& F = D.fan()[D.fan_at_chart(target[i])];
    const double theta = std::fmod(std::fmod(target[i], T2) + T2, T2) - F.chart0;
    const Vec2 x = (1 / norm(F.e1)) * F.e1, y = rotate(x, 1), d = std::cos(theta) * x + std::sin(theta) * y;
    const double den = cross(d, F.e2 - F.e1);
    if (!(den > 0)) return out;
    r1 = std::max(r1, cross(F.e1, F.e2 - F.e1) / den);
  }
  r1 *= 1.05;
  double R = kRings * mean_edge;
  D.develop(1.5 * R);
  // no nearer than the nearest singular, boundary or feature vertex allows
  R = std::min(R, kBendCleanMargin * D.clean_radius());
  for (int attempt = 0; attempt < kTries && R > 2 * r1; ++attempt, R *= kShrink) {
    if (!D.clean(1.05 * R)) continue;
    auto s_of = [&](double r) { return smoothstep(std::clamp((r - r1) / (R - r1), 0.0, 1.0)); };
    const std::function<bool(int, Vec2, Sample&)> map = [&](int f, Vec2 uv, Sample& s) {
      double r, phi;
      if (!D.polar(f, uv, r, phi) || !(r < R)) {
        s.face = f, s.uv = uv;
        return true;
      }
      // the point must be where its polar coordinates lead (no other cone between it and v)
      Sample back;
      auto same = [&] {
        if (back.face == f) return norm(back.uv - uv) < 1e-6 * (1 + R);
        for (int k = 0; k < 3; ++k) {  // next to an edge: in the face across it
          const int tw = M.conn.twin[3 * back.face + k];
          if (tw >= 0 && tw / 3 == f) return norm(M.transition[3 * back.face + k].apply(back.uv) - uv) < 1e-6 * (1 + R);
        }
        // at a vertex (or across one): the same point on the surface
        const double scale = norm(D.fan().front().E1);
        return norm(face_point(M, back.face, back.uv).x - face_point(M, f, uv).x) < 1e-6 * scale;
      };
      if (!D.walk(phi, r, back) || !same()) return false;
      return D.walk(phi + (1 - s_of(r)) * delta(phi), r, s);
    };
    std::vector<std::pair<int, TracedLine>> redrawn;  // (line, its redrawn line)
    bool ok = true;
    int moved = 0;
    for (int l = 0; ok && l < NL; ++l) {
      const TracedLine& L = work(l);
      if (L.segments.empty()) continue;
      const size_t ns = L.segments.size();
      std::vector<char> touched(ns, 0);
      bool any = false;
      for (size_t j = 0; j < ns; ++j) {
        const int f = L.segments[j].face;
        const Vec2 a = curve_point_uv(M, L.points[j], f), b = curve_point_uv(M, L.points[j + 1], f);
        touched[j] = std::isnan(a.u) || std::isnan(b.u) ? 1 : D.chord_distance(f, a, b) < R;
        any = any || touched[j];
      }
      if (!any) continue;
      const std::vector<char> near = touched;  // the segments that come into the disk
      // one more segment at each end of a run, and more while that runs along a mesh edge: the run's
      // ends well outside the disk, where H is the identity, inside faces
      {
        std::vector<char> grown = touched;
        for (size_t j = 0; j < ns; ++j) {
          if (!touched[j] || (j > 0 && touched[j - 1])) continue;
          for (size_t k = j; k > 0 && !(k == 1 && incident[l]);) {
            grown[--k] = 1;
            if (!L.segments[k].along_edge) break;
          }
        }
        for (size_t j = ns; j-- > 0;) {
          if (!touched[j] || (j + 1 < ns && touched[j + 1])) continue;
          for (size_t k = j; k + 1 < ns;) {
            grown[++k] = 1;
            if (!L.segments[k].along_edge) break;
          }
        }
        touched = std::move(grown);
      }
      TracedLine N;
      N.hit_boundary = L.hit_boundary;
      N.points.push_back(L.points.front());
      for (size_t j = 0; ok && j < ns;) {
        if (!touched[j]) {
          N.segments.push_back(L.segments[j]);
          N.points.push_back(L.points[j + 1]);
          ++j;
          continue;
        }
        size_t j1 = j;
        while (j1 < ns && touched[j1]) ++j1;
        // the run's ends outside the disk, but the cone
        double r, phi;
        const bool from_cone = j == 0 && incident[l];
        auto outside = [&](size_t p, int f) {
          const Vec2 uv = curve_point_uv(M, L.points[p], f);
          return !std::isnan(uv.u) && (!D.polar(f, uv, r, phi) || !(r < R));
        };
        // (a run may reach a line's node other than the cone: a singular vertex, outside the disk,
        // where the map is the identity; only its first chord there is redrawn)
        if ((!from_cone && !outside(j, L.segments[j].face)) || !outside(j1, L.segments[j1 - 1].face)) {
          ok = false;
          break;
        }
        Sample cone;
        if (from_cone) {
          const int e = [&] {
            for (int i = 0; i < n; ++i)
              if (ends[i].line == l) return i;
            return 0;
          }();
          const FanFace& F0 = D.fan()[D.fan_at_chart(target[e])];
          cone = {0, F0.face, M.uv(3 * F0.face + F0.corner)};
        }
        ok = redraw(M, L, j, j1, from_cone ? &cone : nullptr, map,
                    [&](size_t k) { return !near[k]; }, kSamples / R, N);
        j = j1;
      }
      if (!ok) break;
      redrawn.emplace_back(l, flipped[l] ? reversed(M, N) : std::move(N));
      ++moved;
    }
    if (!ok) continue;
    out.lines.assign(NL, {});
    for (auto& [l, line] : redrawn) out.lines[l] = std::move(line);
    for (int i = 0; i < n; ++i) out.turn[i] = target[i] - chart[i];
    out.widest_after = after;
    out.radius = R;
    out.moved = moved;
    return out;
  }
  return out;
}

}  // namespace tmq::embed
