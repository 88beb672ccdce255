// tmq-trace: the T-mesh assembly (paper Section 3, Figure 2). After the sweep,
// every trace's nodes (its origin, the live crossings and T-junctions on it,
// boundary hits, its end) are sorted along it; consecutive nodes give the arcs,
// whose paths are the halfedges the trace crossed or ran along; boundary
// loops without corners start at their first node. Then the rotation systems at the nodes, the patches (faces of
// the arc graph) with their four sides, and the invariants of the T-mesh.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "formats/errors.h"
#include "formats/predicates.h"
#include "formats/text_io.h"
#include "formats/timing.h"
#include "tools/trace/symbolic.h"
#include "tools/trace/tracer.h"

namespace tmq::trace::detail {

// ---- T-mesh assembly ------------------------------------------------------------
struct Entry {
  Sym dist;
  int node;
  int out_pos, in_pos;  // slot positions at the node: leaving forward / the reverse
  int seg;              // motorcycle: global segment id containing the node
  int face;             // face chart of the node for this trace
  Vec2 x;               // node point in that chart
  int dir;              // trace direction in that chart
  TCrossing rec;
  bool has_rec;
};

std::array<double, 3> barycentric(Vec2 a, Vec2 b, Vec2 c, Vec2 p) {
  double d = cross(b - a, c - a);
  if (d == 0) return {1.0 / 3, 1.0 / 3, 1.0 / 3};
  double l1 = cross(p - a, c - a) / d, l2 = cross(b - a, p - a) / d;
  return {1 - l1 - l2, l1, l2};
}

TMesh Tracer::build(TraceStats* stats) {
  auto t0 = Clock::now();
  TMesh T;
  T.input = M_.mesh.source;
  T.mesh_vertices = M_.num_vertices();
  T.mesh_faces = M_.num_faces();
  T.alpha = opt_.alpha;
  auto add_node = [&](NodeKind k, int valence, int vertex, int face, Vec2 x) {
    TNode n;
    n.kind = k;
    n.valence = valence;
    n.vertex = vertex;
    n.face = face;
    n.uv = x;
    n.bary = barycentric(uv(3 * face), uv(3 * face + 1), uv(3 * face + 2), x);
    T.nodes.push_back(n);
    return static_cast<int>(T.nodes.size()) - 1;
  };
  for (int v = 0; v < M_.num_vertices(); ++v) {
    VertexKind k = M_.vertex_kind[v];
    const int h = M_.conn.vertex_halfedge[v];
    if (k == VertexKind::cone || k == VertexKind::boundary_corner) {
      vertex_node_[v] = add_node(k == VertexKind::cone ? NodeKind::cone : NodeKind::corner, M_.vertex_valence[v], v,
                                 face_of(h), uv(h));
      // exactly the vertex's corner, also in a zero-area face (same numbers otherwise)
      T.nodes.back().bary = {0, 0, 0};
      T.nodes.back().bary[h % 3] = 1;
    } else if (feature_node_[v]) {  // a regular vertex where feature curves end, turn or meet
      vertex_node_[v] = add_node(node_kind_arcs_[v] == 3 ? NodeKind::tjunction : NodeKind::crossing,
                                 node_kind_arcs_[v] == 3 ? 3 : 4, v, face_of(h), uv(h));
    }
  }
  const int nm = static_cast<int>(mc_.size());
  const int ns = static_cast<int>(sides_.size());
  const int nf = static_cast<int>(features_.size());
  const int nt = nm + ns + nf;
  // trace ids in the T-mesh: motorcycles first, then boundary sides, then feature curves
  std::vector<std::vector<Entry>> E(nt);
  for (int t = 0; t < nm; ++t) {
    const Motorcycle& m = mc_[t];
    Entry e{};
    e.dist = Sym{};
    e.node = vertex_node_[m.vertex];
    e.out_pos = m.slot;
    e.in_pos = -1;
    e.seg = m.segs.front();
    e.face = m.start_face;
    e.x = segs_[m.segs.front()].origin;
    e.dir = segs_[m.segs.front()].dir;
    e.has_rec = false;
    E[t].push_back(e);
  }
  auto side_of = [](int d_self, int d_other) { return cross_dirs(d_self, d_other) < 0 ? 1 : -1; };
  for (size_t ci = 0; ci < crossings_.size(); ++ci) {
    const Crossing& c = crossings_[ci];
    if (!c.live) continue;
    const int da = segs_[c.seg_a].dir, db = segs_[c.seg_b].dir;
    const int node = add_node(c.t_end ? NodeKind::tjunction : NodeKind::crossing, c.t_end ? 3 : 4, -1, c.face, c.x);
    Entry ea{c.la, node, c.t_end ? -1 : da, (da + 2) % 4, c.seg_a, c.face, c.x, da, {}, true};
    ea.rec = TCrossing{node, c.b, c.la.value, c.lb.value, true, side_of(da, db), c.t_end, false};
    Entry eb{c.lb, node, db, (db + 2) % 4, c.seg_b, c.face, c.x, db, {}, true};
    eb.rec = TCrossing{node, c.a, c.lb.value, c.la.value, false, side_of(db, da), false, c.t_end};
    E[c.a].push_back(ea);
    E[c.b].push_back(eb);
  }
  for (int s = 0; s < ns; ++s) {
    const BoundarySide& bs = sides_[s];
    if (bs.closed) continue;  // its nodes are its hits, added below
    Entry e{};
    e.dist = Sym{};
    e.node = vertex_node_[bs.from_vertex];
    e.out_pos = 0;
    e.in_pos = -1;
    e.seg = 0;
    e.face = face_of(bs.hes.front());
    e.x = bs.origin.front();
    e.dir = bs.dir.front();
    E[nm + s].push_back(e);
    Entry z{};
    z.dist = Sym{bs.length};
    z.node = vertex_node_[bs.to_vertex];
    z.out_pos = -1;
    z.in_pos = M_.vertex_valence[bs.to_vertex];
    z.seg = static_cast<int>(bs.hes.size());
    z.face = -1;
    E[nm + s].push_back(z);
  }
  for (const Hit& h : hits_) {
    if (!h.live) continue;
    const int dm = segs_[h.seg].dir;
    const BoundarySide& bs = sides_[h.side];
    const int db = bs.dir[h.side_index];
    const int node = add_node(NodeKind::tjunction, 3, -1, h.face, h.x);
    Entry em{h.lm, node, -1, (dm + 2) % 4, h.seg, h.face, h.x, dm, {}, true};
    em.rec = TCrossing{node, nm + h.side, h.lm.value, h.lb.value, true, side_of(dm, db), true, false};
    Entry eb{h.lb, node, db, (db + 2) % 4, h.side_index, h.face, h.x, db, {}, true};
    eb.rec = TCrossing{node, h.m, h.lb.value, h.lm.value, false, side_of(db, dm), false, true};
    E[h.m].push_back(em);
    E[nm + h.side].push_back(eb);
  }
  for (int f = 0; f < nf; ++f) {
    const FeatureTrace& F = features_[f];
    Entry e{};
    e.dist = Sym{};
    e.node = vertex_node_[F.from_vertex];
    e.out_pos = F.out_slot;
    e.in_pos = -1;
    e.seg = 0;
    e.face = face_of(F.hes.front());
    e.x = fe_origin_[F.hes.front()];
    e.dir = fe_dir_[F.hes.front()];
    E[nm + ns + f].push_back(e);
    Entry z{};
    z.dist = Sym{F.length};
    z.node = vertex_node_[F.to_vertex];
    z.out_pos = -1;
    z.in_pos = F.in_slot;
    z.seg = static_cast<int>(F.hes.size());
    z.face = -1;
    E[nm + ns + f].push_back(z);
  }
  for (const FeatureCross& fc : fcross_) {
    if (!fc.live) continue;
    const int dm = segs_[fc.seg].dir, df = fe_dir_[fc.he];
    const int node =
        add_node(fc.t_end ? NodeKind::tjunction : NodeKind::crossing, fc.t_end ? 3 : 4, -1, fc.face, fc.x);
    const int ft = nm + ns + fc.feature;
    Entry em{fc.lm, node, fc.t_end ? -1 : dm, (dm + 2) % 4, fc.seg, fc.face, fc.x, dm, {}, true};
    em.rec = TCrossing{node, ft, fc.lm.value, fc.lf.value, true, side_of(dm, df), fc.t_end, false};
    Entry ef{fc.lf, node, df, (df + 2) % 4, fc.index, fc.face, fc.x, df, {}, true};
    ef.rec = TCrossing{node, fc.m, fc.lf.value, fc.lm.value, false, side_of(df, dm), false, fc.t_end};
    E[fc.m].push_back(em);
    E[ft].push_back(ef);
  }
  // closed boundary loops: start at their first hit, end there again
  for (int s = 0; s < ns; ++s) {
    const BoundarySide& bs = sides_[s];
    if (!bs.closed) continue;
    auto& L = E[nm + s];
    if (L.empty())
      throw ParametrizationError("a boundary loop without corners (through vertex " +
                                 std::to_string(M_.mesh.faces[face_of(bs.hes.front())][bs.hes.front() % 3]) +
                                 ") is reached by no trace: it cannot be part of a quad layout (e.g. a cylinder "
                                 "without cones)");
    std::stable_sort(L.begin(), L.end(), [](const Entry& a, const Entry& b) { return compare(a.dist, b.dist) < 0; });
    const double l0 = L.front().dist.value;
    for (Entry& e : L) {
      e.dist.value -= l0;
      e.rec.l_self -= l0;
    }
    L.front().dist = Sym{};  // the origin
    L.front().has_rec = false;
    Entry z = L.front();
    z.dist = Sym{bs.length};
    z.out_pos = -1;
    z.has_rec = false;
    L.push_back(z);
  }
  auto closed_trace = [&](int t) {
    return t >= nm && t < nm + ns && sides_[t - nm].closed;
  };
  // arcs along every trace
  struct Slot {
    int pos;
    HalfArc out;
  };
  std::vector<std::vector<Slot>> slots(T.nodes.size());
  T.traces.resize(nt);
  for (int t = 0; t < nt; ++t) {
    auto& L = E[t];
    if (!closed_trace(t))
      std::stable_sort(L.begin(), L.end(), [](const Entry& a, const Entry& b) { return compare(a.dist, b.dist) < 0; });
    for (size_t k = 1; k < L.size(); ++k)
      if (compare(L[k - 1].dist, L[k].dist) == 0)
        throw AlgorithmError("internal: two nodes at the same symbolic position on trace " + std::to_string(t) +
                             " (nodes " + std::to_string(L[k - 1].node) + " and " + std::to_string(L[k].node) +
                             ", distance " + format_double(L[k].dist.value) + " + " + std::to_string(L[k].dist.sign) +
                             " eps_" + std::to_string(L[k].dist.id) + ")");
    TTrace& tr = T.traces[t];
    const bool is_m = t < nm, is_f = t >= nm + ns;
    tr.kind = is_m ? TraceKind::motorcycle : is_f ? TraceKind::feature : TraceKind::boundary;
    tr.origin = L.front().node;
    tr.end = L.back().node;
    tr.stop = is_m ? mc_[t].reason : StopReason::extent;
    for (size_t k = 0; k + 1 < L.size(); ++k) {
      TArc a;
      a.trace = t;
      a.from = L[k].node;
      a.to = L[k + 1].node;
      a.length = L[k + 1].dist.value - L[k].dist.value;
      a.face = L[k].face;
      a.uv = L[k].x;
      a.dir = L[k].dir;
      if (is_m) {
        const int s0 = segs_[L[k].seg].index, s1 = segs_[L[k + 1].seg].index;
        for (int s = s0; s < s1; ++s) a.path.push_back(segs_[mc_[t].segs[s]].exit_he);
      } else if (is_f) {
        const FeatureTrace& F = features_[t - nm - ns];
        const int nh = static_cast<int>(F.hes.size());
        const int i0 = L[k].seg, i1 = std::min<int>(L[k + 1].seg, nh - 1);
        for (int s = i0; s <= i1; ++s) a.path.push_back(F.hes[s]);
        if (k == 0) a.face = face_of(F.hes.front());
      } else {
        const BoundarySide& bs = sides_[t - nm];
        const int nh = static_cast<int>(bs.hes.size());
        const int i0 = L[k].seg, i1 = std::min<int>(L[k + 1].seg, nh - 1);
        const bool wrap = bs.closed && k + 2 == L.size() && (i1 < i0 || (i1 == i0 && L.size() == 2));
        if (wrap) {
          for (int s = i0; s < nh; ++s) a.path.push_back(bs.hes[s]);
          for (int s = 0; s <= i1; ++s) a.path.push_back(bs.hes[s]);
        } else {
          for (int s = i0; s <= i1; ++s) a.path.push_back(bs.hes[s]);
        }
        if (k == 0) {
          a.face = face_of(bs.hes.front());
        }
      }
      const int id = static_cast<int>(T.arcs.size());
      T.arcs.push_back(a);
      tr.arcs.push_back(id);
      tr.length += a.length;  // in order: the exact sum check_tmesh recomputes
      slots[a.from].push_back({L[k].out_pos, {id, true}});
      slots[a.to].push_back({L[k + 1].in_pos, {id, false}});
    }
    for (size_t k = 1; k < L.size(); ++k)
      if (L[k].has_rec) tr.crossings.push_back(L[k].rec);
  }
  // rotation systems
  std::vector<int> total(T.nodes.size(), 4);
  std::vector<char> cyclic(T.nodes.size(), 1);
  for (size_t n = 0; n < T.nodes.size(); ++n) {
    const TNode& nd = T.nodes[n];
    if (nd.kind == NodeKind::cone) total[n] = nd.valence;
    if (nd.kind == NodeKind::corner) {
      total[n] = nd.valence + 1;
      cyclic[n] = 0;
    }
    auto& S = slots[n];
    std::sort(S.begin(), S.end(), [](const Slot& a, const Slot& b) { return a.pos < b.pos; });
    for (size_t k = 0; k < S.size(); ++k) {
      if (S[k].pos < 0 || S[k].pos >= total[n] || (k > 0 && S[k].pos == S[k - 1].pos))
        throw AlgorithmError("internal: inconsistent arc directions at node " + std::to_string(n));
    }
  }
  // position of every half-arc at its start node
  const int A = static_cast<int>(T.arcs.size());
  std::vector<int> pos_of(2 * A, -1), idx_of(2 * A, -1);
  auto hid = [](HalfArc h) { return 2 * h.arc + (h.forward ? 0 : 1); };
  for (size_t n = 0; n < T.nodes.size(); ++n)
    for (size_t k = 0; k < slots[n].size(); ++k) {
      pos_of[hid(slots[n][k].out)] = slots[n][k].pos;
      idx_of[hid(slots[n][k].out)] = static_cast<int>(k);
    }
  auto is_boundary_arc = [&](int a) { return T.traces[T.arcs[a].trace].kind == TraceKind::boundary; };
  // walk faces: next half-arc = clockwise neighbour of the reverse at the end node
  std::vector<char> visited(2 * A, 0);
  std::vector<int> left_patch(A, -1), right_patch(A, -1), left_side(A, -1), right_side(A, -1);
  for (int a = 0; a < A; ++a)
    for (int fw = 1; fw >= 0; --fw) {
      HalfArc start{a, fw == 1};
      if (visited[hid(start)] || (!start.forward && is_boundary_arc(a))) continue;
      std::vector<HalfArc> cycle;
      std::vector<int> sector;
      HalfArc h = start;
      const size_t guard = 2 * A + 8;
      do {
        if (visited[hid(h)])
          throw AlgorithmError("T-mesh faces are not well formed at arc " + std::to_string(h.arc));
        visited[hid(h)] = 1;
        cycle.push_back(h);
        const int n = half_arc_to(T, h);
        HalfArc rev{h.arc, !h.forward};
        const int k = idx_of[hid(rev)];
        const auto& S = slots[n];
        int kp;
        if (k > 0) kp = k - 1;
        else if (cyclic[n]) kp = static_cast<int>(S.size()) - 1;
        else
          throw AlgorithmError("T-mesh patch walk leaves the surface at corner node " + std::to_string(n));
        int sec = S[k].pos - S[kp].pos;
        if (sec <= 0) sec += total[n];
        sector.push_back(sec);
        h = S[kp].out;
        if (!h.forward && is_boundary_arc(h.arc))
          throw AlgorithmError("T-mesh patch walk crosses the boundary at node " + std::to_string(n));
        if (cycle.size() > guard) throw AlgorithmError("T-mesh patch walk does not close");
      } while (!(h == start));
      const int pid = static_cast<int>(T.patches.size());
      std::vector<int> corners;  // indices i such that cycle[i] ends at a corner
      for (size_t i = 0; i < cycle.size(); ++i) {
        if (sector[i] == 1) corners.push_back(static_cast<int>(i));
        else if (sector[i] != 2) {
          std::ostringstream os;
          os << "patch " << pid << " (arcs";
          for (auto& c : cycle) os << " " << (c.forward ? "+" : "-") << c.arc;
          os << ") turns by " << sector[i] << " quarter turns at node " << half_arc_to(T, cycle[i])
             << ": not a rectangle";
          throw AlgorithmError(os.str());
        }
      }
      if (corners.size() != 4) {
        std::ostringstream os;
        os << "patch " << pid << " has " << corners.size() << " corners, not 4 (arcs";
        for (size_t i = 0; i < cycle.size() && i < 40; ++i) os << " " << (cycle[i].forward ? "+" : "-") << cycle[i].arc;
        os << (cycle.size() > 40 ? " ..." : "") << ")";
        throw AlgorithmError(os.str());
      }
      // start after the corner whose following half-arc has the smallest id
      int best = -1;
      for (int ci : corners) {
        int s = (ci + 1) % static_cast<int>(cycle.size());
        if (best < 0 || hid(cycle[s]) < hid(cycle[(best + 1) % cycle.size()])) best = ci;
      }
      TPatch P;
      int side = 0;
      const int n = static_cast<int>(cycle.size());
      for (int i = 0; i < n; ++i) {
        int j = (best + 1 + i) % n;
        P.sides[side].push_back(cycle[j]);
        if (cycle[j].forward) { left_patch[cycle[j].arc] = pid; left_side[cycle[j].arc] = side; }
        else { right_patch[cycle[j].arc] = pid; right_side[cycle[j].arc] = side; }
        if (sector[j] == 1) ++side;
      }
      double w0 = 0, w2 = 0, h1 = 0, h3 = 0;
      for (auto& x : P.sides[0]) w0 += T.arcs[x.arc].length;
      for (auto& x : P.sides[2]) w2 += T.arcs[x.arc].length;
      for (auto& x : P.sides[1]) h1 += T.arcs[x.arc].length;
      for (auto& x : P.sides[3]) h3 += T.arcs[x.arc].length;
      if (w0 != w2 || h1 != h3)
        throw AlgorithmError("patch " + std::to_string(pid) + " is not a rectangle in the parametrization: sides " +
                             format_double(w0) + ", " + format_double(h1) + ", " + format_double(w2) + ", " +
                             format_double(h3));
      P.width = w0;
      P.height = h1;
      T.patches.push_back(std::move(P));
    }
  for (int a = 0; a < A; ++a) {
    auto ext = [&](int p, int s) { return s % 2 == 0 ? T.patches[p].height : T.patches[p].width; };
    double l = 0;
    if (left_patch[a] >= 0 && right_patch[a] >= 0) l = (ext(left_patch[a], left_side[a]) + ext(right_patch[a], right_side[a])) / 2;
    else if (left_patch[a] >= 0) l = ext(left_patch[a], left_side[a]) / 2;
    T.arcs[a].lperp = l;
  }
  // Euler characteristic: the patches are disks iff V - E + F = chi
  {
    // (vertices that no face uses are not part of the surface)
    const long chi = static_cast<long>(M_.num_vertices() - count_isolated_vertices(M_.mesh)) - M_.conn.num_edges() +
                     M_.num_faces();
    const long tchi = static_cast<long>(T.nodes.size()) - A + static_cast<long>(T.patches.size());
    if (tchi != chi)
      throw AlgorithmError("the T-mesh's patches are not all disks: V - E + F = " + std::to_string(tchi) +
                           " but the surface has Euler characteristic " + std::to_string(chi));
  }
  check_tmesh(T);
  if (stats) {
    stats->build_ms = ms_since(t0);
    stats->nodes = static_cast<int>(T.nodes.size());
    stats->arcs = A;
    stats->patches = static_cast<int>(T.patches.size());
  }
  return T;
}

}  // namespace tmq::trace::detail
