#include "tools/param/cone_align.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <set>
#include <tuple>
#include <utility>

namespace tmq {

namespace {

Vec2 corner_uv(const Wedges& wedges, const std::vector<Vec2>& uv, int corner) {
  return uv[wedges.corner_wedge[corner]];
}

Vec2 centroid(const Wedges& wedges, const std::vector<Vec2>& uv, int f) {
  const Vec2 a = corner_uv(wedges, uv, 3 * f), b = corner_uv(wedges, uv, 3 * f + 1),
             c = corner_uv(wedges, uv, 3 * f + 2);
  return {(a.u + b.u + c.u) / 3, (a.v + b.v + c.v) / 3};
}

double corner_angle(const Wedges& wedges, const std::vector<Vec2>& uv, int c) {
  const Vec2 p = corner_uv(wedges, uv, c), q = corner_uv(wedges, uv, next_halfedge(c)),
             r = corner_uv(wedges, uv, prev_halfedge(c));
  return std::atan2(cross(q - p, r - p), dot(q - p, r - p));
}

struct Candidate {
  double across = 0, along = 0;
  int a = -1, b = -1, corner_a = -1, corner_b = -1, axis = 0;
  int dir_a = 0, dir_b = 0;
  std::vector<int> crossings;
};

}  // namespace

// Across halfedge h (in face f, interior): the chart map of face f into the
// chart of face(twin h), measured on the shared edge.
Transition chart_transition(const Connectivity& conn, const CombedField& combed,
                            const Wedges& wedges, const std::vector<Vec2>& uv, int h) {
  const int r = ((combed.rotation[h] % 4) + 4) % 4;
  const Vec2 pf = corner_uv(wedges, uv, h), pg = corner_uv(wedges, uv, next_halfedge(conn.twin[h]));
  return Transition{r, pg - rotate(pf, r)};
}

Vec2 carried_offset(const Connectivity& conn, const CombedField& combed, const Wedges& wedges,
                    const std::vector<Vec2>& uv, const AlignmentRow& row) {
  Vec2 p = corner_uv(wedges, uv, row.corner_b);
  for (int h : row.crossings) p = chart_transition(conn, combed, wedges, uv, h).apply(p);
  return p - corner_uv(wedges, uv, row.corner_a);
}

int cone_direction(const TriMesh& mesh, const Connectivity& conn, const Wedges& wedges,
                   const std::vector<Vec2>& uv, int corner, Vec2 d) {
  const int v = mesh.faces[face_of(corner)][corner % 3];
  const std::vector<int> fan = vertex_fan(conn, v);
  double total = 0, prefix = 0;
  bool found = false;
  for (int h : fan) {
    if (h == corner) {
      prefix = total;
      found = true;
    }
    total += corner_angle(wedges, uv, h);
  }
  if (!found || fan.empty()) return 0;
  const Vec2 e0 = corner_uv(wedges, uv, next_halfedge(fan[0])) - corner_uv(wedges, uv, fan[0]);
  const Vec2 ec = corner_uv(wedges, uv, next_halfedge(corner)) - corner_uv(wedges, uv, corner);
  const double rel = std::atan2(cross(ec, d), dot(ec, d));
  const double absolute = std::atan2(e0.v, e0.u) + prefix + rel;
  const int valence = std::max(1, static_cast<int>(std::lround(total / (M_PI / 2))));
  const int k = static_cast<int>(std::lround(absolute / (M_PI / 2)));
  return ((k % valence) + valence) % valence;
}

std::vector<ConeAlignment> find_cone_alignments(const TriMesh& mesh, const Connectivity& conn,
                                                const CombedField& combed, const Wedges& wedges,
                                                const std::vector<Vec2>& uv,
                                                const std::vector<char>& is_cone,
                                                const ConeAlignOptions& options) {
  std::vector<ConeAlignment> out;
  if (!(options.max_angle_deg > 0) || !(options.max_along > 0)) return out;
  const double tan_max = std::tan(options.max_angle_deg * M_PI / 180);
  const double reach = 1.5 * options.max_along;
  const int nf = mesh.num_faces();
  std::vector<Candidate> cands;
  // Per face of the search: distance, parent halfedge (in the parent face),
  // the start corner, and the map of its chart into the start chart.
  std::vector<double> dist(nf);
  std::vector<int> parent(nf), start(nf), stamp(nf, -1);
  std::vector<Transition> to_start(nf);
  for (int a = 0; a < mesh.num_vertices(); ++a) {
    if (!is_cone[a] || conn.vertex_halfedge[a] < 0) continue;
    using Item = std::tuple<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for (int h : vertex_fan(conn, a)) {
      const int f = face_of(h);
      stamp[f] = a;
      dist[f] = 0;
      parent[f] = -1;
      start[f] = h;
      to_start[f] = Transition{};
      queue.push({0.0, f});
    }
    std::vector<int> settled;
    while (!queue.empty()) {
      auto [df, f] = queue.top();
      queue.pop();
      if (df > dist[f]) continue;
      settled.push_back(f);
      for (int k = 0; k < 3; ++k) {
        const int h = 3 * f + k, t = conn.twin[h];
        if (t < 0) continue;
        const int g = face_of(t);
        // uv_g = rotate(uv_f, r) + s on the shared edge.
        const Vec2 pf = corner_uv(wedges, uv, h), pg = corner_uv(wedges, uv, next_halfedge(t));
        const Transition f_to_g = chart_transition(conn, combed, wedges, uv, h);
        const Transition g_to_start = f_to_g.inverse().then(to_start[f]);
        const Vec2 mid_f = 0.5 * (pf + corner_uv(wedges, uv, next_halfedge(h)));
        const Vec2 mid_g = 0.5 * (pg + corner_uv(wedges, uv, t));
        const double w = norm(mid_f - centroid(wedges, uv, f)) + norm(centroid(wedges, uv, g) - mid_g);
        const double dg = df + w;
        if (dg > reach) continue;
        if (stamp[g] == a && dg >= dist[g]) continue;
        stamp[g] = a;
        dist[g] = dg;
        parent[g] = h;
        start[g] = start[f];
        to_start[g] = g_to_start;
        queue.push({dg, g});
      }
    }
    // Per other cone b: the best candidate over the settled faces at b.
    std::sort(settled.begin(), settled.end());
    settled.erase(std::unique(settled.begin(), settled.end()), settled.end());
    for (int f : settled) {
      for (int k = 0; k < 3; ++k) {
        const int c = 3 * f + k, b = mesh.faces[f][k];
        if (b == a || !is_cone[b]) continue;
        const Vec2 pa = corner_uv(wedges, uv, start[f]);
        const Vec2 d = to_start[f].apply(corner_uv(wedges, uv, c)) - pa;
        const int axis = std::fabs(d.u) <= std::fabs(d.v) ? 0 : 1;  // the across coordinate
        const double across = axis == 0 ? d.u : d.v, along = axis == 0 ? d.v : d.u;
        if (!(std::fabs(along) > 0) || std::fabs(along) > options.max_along) continue;
        if (std::fabs(across) > tan_max * std::fabs(along)) continue;
        Candidate cand;
        cand.across = across;
        cand.along = along;
        cand.a = a;
        cand.b = b;
        cand.corner_a = start[f];
        cand.corner_b = c;
        cand.axis = axis;
        cand.dir_a = cone_direction(mesh, conn, wedges, uv, start[f], d);
        const Vec2 back = to_start[f].inverse().apply_vector(Vec2{-d.u, -d.v});
        cand.dir_b = cone_direction(mesh, conn, wedges, uv, c, back);
        for (int g = f; parent[g] >= 0; g = face_of(parent[g])) cand.crossings.push_back(conn.twin[parent[g]]);
        cands.push_back(std::move(cand));
      }
    }
  }
  std::stable_sort(cands.begin(), cands.end(), [](const Candidate& x, const Candidate& y) {
    const double ax = std::fabs(x.across), ay = std::fabs(y.across);
    if (ax != ay) return ax < ay;
    const double lx = std::fabs(x.along), ly = std::fabs(y.along);
    if (lx != ly) return lx < ly;
    return std::tie(x.a, x.b, x.corner_a, x.corner_b) < std::tie(y.a, y.b, y.corner_a, y.corner_b);
  });
  std::set<std::pair<int, int>> used_direction, used_pair;
  for (const Candidate& c : cands) {
    const std::pair<int, int> pair{std::min(c.a, c.b), std::max(c.a, c.b)};
    if (used_pair.count(pair) || used_direction.count({c.a, c.dir_a}) ||
        used_direction.count({c.b, c.dir_b}))
      continue;
    used_pair.insert(pair);
    used_direction.insert({c.a, c.dir_a});
    used_direction.insert({c.b, c.dir_b});
    ConeAlignment al;
    al.cone_a = c.a;
    al.cone_b = c.b;
    al.across = c.across;
    al.along = c.along;
    al.direction_a = c.dir_a;
    al.direction_b = c.dir_b;
    al.row.corner_a = c.corner_a;
    al.row.corner_b = c.corner_b;
    al.row.crossings = c.crossings;
    al.row.axis = c.axis;
    out.push_back(std::move(al));
  }
  return out;
}

}  // namespace tmq
