#include "tools/param/iso_lines.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "tools/param/cones.h"
#include "tools/param/cut_graph.h"

namespace tmq {

namespace {
constexpr double kQuarter = M_PI / 2;

struct Sector {
  int first_edge = -1, last_edge = -1;  // bounding edges (ccw order)
  int first_halfedge = -1;              // outgoing from the vertex, opens the sector
  int last_halfedge = -1;               // incoming to the vertex, closes it
  int valence = 0;
  double surface_angle = 0;             // sum of its corner angles (radians)
};

std::vector<Sector> sectors_of(const Connectivity& conn, const FaceFrames& frames,
                               const std::vector<double>& angle, const std::vector<long>& snaps,
                               const std::vector<char>& iso, int v) {
  std::vector<Sector> out;
  const std::vector<int> fan = vertex_fan(conn, v);
  const int m = static_cast<int>(fan.size());
  if (m == 0) return out;
  const bool boundary = conn.vertex_on_boundary[v];
  auto stop = [&](int e) { return iso[e] != 0; };
  auto snap = [&](int h) { return snaps[h]; };
  for (int i = 0; i < m; ++i) {
    if (!((boundary && i == 0) || iso[conn.edge_of[fan[i]]])) continue;
    Sector s;
    s.first_edge = conn.edge_of[fan[i]];
    int last = -1;
    s.valence = sector_valence(conn, frames, angle, fan[i], stop, snap, &last);
    s.first_halfedge = fan[i];
    s.last_halfedge = last;
    s.last_edge = conn.edge_of[last];
    for (int h = fan[i];;) {
      s.surface_angle += frames.corner_angle[h];
      const int p = prev_halfedge(h);
      if (p == last) break;
      h = conn.twin[p];
    }
    out.push_back(s);
  }
  return out;
}

double edge_length(const TriMesh& mesh, const Connectivity& conn, int e) {
  const int h = conn.edge_halfedge[e];
  const auto& F = mesh.faces[face_of(h)];
  return norm(mesh.positions[F[(h % 3 + 1) % 3]] - mesh.positions[F[h % 3]]);
}
}  // namespace

int iso_reference_halfedge(const Connectivity& conn, const FieldConstraints& constraints, int e) {
  const int h = conn.edge_halfedge[e];
  const int t = conn.twin[h];
  if (constraints.primary_halfedge[face_of(h)] != h && t >= 0 &&
      constraints.primary_halfedge[face_of(t)] == t)
    return t;
  return h;
}

std::vector<long> iso_snaps(const Connectivity& conn, const FaceFrames& frames,
                            const std::vector<double>& field_angle,
                            const FieldConstraints& constraints) {
  std::vector<long> snaps(conn.twin.size(), 0);
  for (int e = 0; e < conn.num_edges(); ++e) {
    const int h = iso_reference_halfedge(conn, constraints, e);
    snaps[h] = snap_halfedge(frames, field_angle, h);
    const int t = conn.twin[h];
    if (t >= 0) snaps[t] = snaps[h] + 2 - period_jump(frames, conn, field_angle, h);
  }
  return snaps;
}

std::vector<int> sector_valences(const Connectivity& conn, const FaceFrames& frames,
                                 const std::vector<double>& field_angle,
                                 const std::vector<long>& snaps,
                                 const std::vector<char>& edge_is_iso, int v) {
  std::vector<int> out;
  for (const Sector& s : sectors_of(conn, frames, field_angle, snaps, edge_is_iso, v))
    out.push_back(s.valence);
  return out;
}

IsoRelaxation relax_iso_edges(const TriMesh& mesh, const Connectivity& conn,
                              const FaceFrames& frames, const std::vector<double>& field_angle,
                              const FieldConstraints& constraints,
                              const std::vector<char>& edge_is_feature) {
  IsoRelaxation r;
  r.snaps = iso_snaps(conn, frames, field_angle, constraints);
  std::vector<long>& snaps = r.snaps;
  const int ne = conn.num_edges();
  r.edge_is_iso.assign(ne, 0);
  for (int e = 0; e < ne; ++e)
    r.edge_is_iso[e] = edge_is_feature[e] || conn.twin[conn.edge_halfedge[e]] < 0;
  auto is_boundary_edge = [&](int e) { return conn.twin[conn.edge_halfedge[e]] < 0; };
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    while (true) {
      const std::vector<Sector> sectors = sectors_of(conn, frames, field_angle, snaps, r.edge_is_iso, v);
      int release = -1;
      for (const Sector& s : sectors) {
        if (s.valence > 0) continue;
        const bool fa = !is_boundary_edge(s.first_edge), fb = !is_boundary_edge(s.last_edge);
        if (!fa && !fb) continue;
        if (fa && fb)
          release = edge_length(mesh, conn, s.first_edge) <= edge_length(mesh, conn, s.last_edge)
                        ? s.first_edge
                        : s.last_edge;
        else
          release = fa ? s.first_edge : s.last_edge;
        break;
      }
      if (release < 0) break;
      r.edge_is_iso[release] = 0;
      r.released.push_back(release);
    }
  }
  // A face with two iso edges along the same field axis would have its three
  // corners on one iso-line (zero area): release one of its feature edges.
  for (int f = 0; f < mesh.num_faces(); ++f) {
    while (true) {
      int he[3], n = 0;
      for (int k = 0; k < 3; ++k)
        if (r.edge_is_iso[conn.edge_of[3 * f + k]]) he[n++] = 3 * f + k;
      if (n < 2) break;
      int release = -1;
      for (int i = 0; i < n && release < 0; ++i)
        for (int j = i + 1; j < n && release < 0; ++j) {
          if (((snaps[he[i]] - snaps[he[j]]) % 2) != 0) continue;
          const int ei = conn.edge_of[he[i]], ej = conn.edge_of[he[j]];
          const bool fi = !is_boundary_edge(ei), fj = !is_boundary_edge(ej);
          if (fi && fj)
            release = edge_length(mesh, conn, ei) <= edge_length(mesh, conn, ej) ? ei : ej;
          else if (fi || fj)
            release = fi ? ei : ej;
        }
      if (release < 0) break;
      r.edge_is_iso[release] = 0;
      r.released.push_back(release);
    }
  }
  // Boundary cusps (a sector of valence <= 0 between two boundary edges): turn
  // one of the two edges to the other axis, giving the sector a right angle;
  // the sector at that edge's other end gives up as much.
  auto sector_with_edge = [&](int w, int h, bool closing) {
    for (const Sector& s : sectors_of(conn, frames, field_angle, snaps, r.edge_is_iso, w))
      if ((closing ? s.last_halfedge : s.first_halfedge) == h) return s;
    return Sector{};
  };
  for (int pass = 0; pass < 4; ++pass) {
    bool changed = false;
    for (int v = 0; v < mesh.num_vertices(); ++v)
      for (const Sector& s : sectors_of(conn, frames, field_angle, snaps, r.edge_is_iso, v)) {
        // a sector of a single face is a triangle corner: exactly one quarter turn
        const bool ear = face_of(s.first_halfedge) == face_of(s.last_halfedge);
        if (!(s.valence <= 0 || (ear && s.valence >= 2)) || !is_boundary_edge(s.first_edge) ||
            !is_boundary_edge(s.last_edge))
          continue;
        const long d = 1 - s.valence;
        const int h0 = s.first_halfedge, p = s.last_halfedge;
        // h0 closes a sector at its end vertex; p opens one at its start vertex
        const int end_h0 = mesh.faces[face_of(h0)][(h0 % 3 + 1) % 3];
        const int start_p = mesh.faces[face_of(p)][p % 3];
        // Turn the edge that moves least from its field direction, unless that
        // would leave the neighbour sector (which gives up d) invalid, or
        // unfillable where the other neighbour would not be: a sector of k
        // quarter turns is the corner of k quads, which convex quads can fill
        // only when it spans less than k * 180 degrees on the surface (not a
        // 90-degree corner over 198 degrees). Turning by angle fit alone also
        // where both fit made folds (a flipped face on libcgal-demo's
        // mech-holes-shark): the field's choice is kept there.
        auto cost = [&](int h, long d_snap) {
          const double real = (frames.edge_angle[h] - field_angle[face_of(h)]) / kQuarter;
          const long cur = snaps[h] + 4 * std::lround((real - static_cast<double>(snaps[h])) / 4);
          return std::fabs(static_cast<double>(cur + d_snap) - real);
        };
        auto valid = [](int valence, bool single_face) {
          return valence >= 1 && (!single_face || valence == 1);
        };
        auto fillable = [&](const Sector& n) {
          return n.surface_angle < static_cast<double>(n.valence - d) * M_PI;
        };
        const Sector sa = sector_with_edge(end_h0, h0, true);
        const Sector sb = sector_with_edge(start_p, p, false);
        const int na = sa.valence - static_cast<int>(d);
        const int nb = sb.valence - static_cast<int>(d);
        const bool ok_a = valid(na, false), ok_b = valid(nb, false);
        const bool fill_a = fillable(sa), fill_b = fillable(sb);
        const double ca = cost(h0, -d), cb = cost(p, d);
        bool use_first = ca <= cb;
        if (ok_a != ok_b)
          use_first = ok_a;
        else if (fill_a != fill_b)
          use_first = fill_a;
        if (use_first)
          snaps[h0] -= d;
        else
          snaps[p] += d;
        r.turned.push_back(use_first ? s.first_edge : s.last_edge);
        changed = true;
        break;  // the sectors of v changed
      }
    if (!changed) break;
  }
  // Cusps left on the boundary.
  for (int v = 0; v < mesh.num_vertices(); ++v)
    for (const Sector& s : sectors_of(conn, frames, field_angle, snaps, r.edge_is_iso, v))
      if (s.valence <= 0 ||
          (s.valence >= 2 && face_of(s.first_halfedge) == face_of(s.last_halfedge)))
        ++r.cusps;
  return r;
}

int release_isolated_creases(const TriMesh& mesh, const Connectivity& conn,
                             const std::vector<char>& edge_is_feature, double max_length,
                             IsoRelaxation& r) {
  const int ne = conn.num_edges(), nv = mesh.num_vertices();
  auto ends = [&](int e) {
    const int h = conn.edge_halfedge[e];
    const auto& f = mesh.faces[face_of(h)];
    return std::array<int, 2>{f[h % 3], f[(h % 3 + 1) % 3]};
  };
  std::vector<int> iso_degree(nv, 0);
  std::vector<std::vector<int>> crease_edges(nv);  // feature iso edges at each vertex
  for (int e = 0; e < ne; ++e) {
    if (!r.edge_is_iso[e]) continue;
    for (int v : ends(e)) {
      ++iso_degree[v];
      if (edge_is_feature[e]) crease_edges[v].push_back(e);
    }
  }
  std::vector<char> seen(ne, 0);
  int released = 0;
  for (int e0 = 0; e0 < ne; ++e0) {
    if (seen[e0] || !edge_is_feature[e0] || !r.edge_is_iso[e0]) continue;
    // the feature curve through e0: walk its edges (a component of feature iso edges)
    std::vector<int> curve{e0}, stack{e0};
    seen[e0] = 1;
    bool path = true;
    int dead_ends = 0;
    double length = 0;
    while (!stack.empty()) {
      const int e = stack.back();
      stack.pop_back();
      const auto [a, b] = ends(e);
      length += norm(mesh.positions[b] - mesh.positions[a]);
      for (int v : {a, b}) {
        if (iso_degree[v] > 2 || static_cast<int>(crease_edges[v].size()) != iso_degree[v]) path = false;
        dead_ends += iso_degree[v] == 1;
        for (int g : crease_edges[v])
          if (!seen[g]) seen[g] = 1, curve.push_back(g), stack.push_back(g);
      }
    }
    if (!path || dead_ends != 2 || !(length < max_length)) continue;
    std::sort(curve.begin(), curve.end());
    for (int e : curve) r.edge_is_iso[e] = 0, r.released.push_back(e);
    released += static_cast<int>(curve.size());
  }
  r.isolated += released;
  return released;
}

IsoLines assign_iso_lines(const Connectivity& conn, const FaceFrames& frames,
                          const std::vector<double>& field_angle,
                          const std::vector<double>& combed_angle,
                          const FieldConstraints& constraints, const IsoRelaxation& relaxed) {
  const int ne = conn.num_edges();
  IsoLines iso;
  iso.halfedge.assign(ne, -1);
  iso.axis.assign(ne, -1);
  for (int e = 0; e < ne; ++e) {
    if (!relaxed.edge_is_iso[e]) continue;
    const int h = iso_reference_halfedge(conn, constraints, e);
    const int f = face_of(h);
    // the comb turned the face's field by a whole number of quarter turns
    const long comb = std::lround((combed_angle[f] - field_angle[f]) / kQuarter);
    const long q = relaxed.snaps[h] - comb;
    iso.halfedge[e] = h;
    iso.axis[e] = (q % 2 == 0) ? 1 : 0;  // along +-u: v constant; along +-v: u constant
    ++iso.count;
  }
  (void)frames;
  return iso;
}

}  // namespace tmq
