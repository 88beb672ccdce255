// Test helper: builds T-meshes of axis-aligned planar configurations (a
// rectangle with boundary corners, "cones" placed inside, traces as polylines
// through given nodes), computing what a tracer would record: arcs, crossing
// records (l_self, l_other, who was first by distance, side), patches by face
// walking (every face must be a rectangle), W/H and l_perp. The result passes
// check_tmesh. Geometry is planar, so "cones" are singular only by their
// kind; that is all the ILP and the checks look at.
#pragma once
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "formats/tmesh.h"

namespace tmq::test {

class PlanarTMesh {
 public:
  int node(double u, double v, NodeKind kind = NodeKind::crossing, int valence = 4) {
    TNode n;
    n.kind = kind;
    n.valence = valence;
    n.uv = {u, v};
    n.face = 0;
    n.bary = {1, 0, 0};
    if (kind == NodeKind::cone || kind == NodeKind::corner) n.vertex = next_vertex_++;
    nodes_.push_back(n);
    return static_cast<int>(nodes_.size()) - 1;
  }
  // A trace through the given nodes (consecutive ones on a common iso-line).
  int trace(TraceKind kind, std::vector<int> through, StopReason stop = StopReason::criterion) {
    traces_.push_back({kind, std::move(through), stop});
    return static_cast<int>(traces_.size()) - 1;
  }
  // Overrides "who was first" at a node for trace `self` (default: by distance,
  // ties to the lower trace index).
  void set_other_first(int self, int node, bool other_first) { first_override_[{self, node}] = other_first; }

  TMesh build(double alpha) const {
    TMesh t;
    t.input = "test";
    t.alpha = alpha;
    t.nodes = nodes_;
    const int N = static_cast<int>(nodes_.size());
    // Arcs.
    std::vector<std::vector<int>> arcs_at(N);
    for (size_t i = 0; i < traces_.size(); ++i) {
      const Spec& s = traces_[i];
      TTrace tr;
      tr.kind = s.kind;
      tr.stop = s.stop;
      tr.origin = s.nodes.front();
      tr.end = s.nodes.back();
      for (size_t k = 0; k + 1 < s.nodes.size(); ++k) {
        TArc a;
        a.trace = static_cast<int>(i);
        a.from = s.nodes[k];
        a.to = s.nodes[k + 1];
        Vec2 d = nodes_[a.to].uv - nodes_[a.from].uv;
        if (d.u != 0 && d.v != 0) throw std::logic_error("arc not axis-aligned");
        a.length = std::fabs(d.u) + std::fabs(d.v);
        a.dir = d.u > 0 ? 0 : d.v > 0 ? 1 : d.u < 0 ? 2 : 3;
        a.face = 0;
        a.uv = nodes_[a.from].uv;
        tr.arcs.push_back(static_cast<int>(t.arcs.size()));
        tr.length += a.length;
        arcs_at[a.from].push_back(static_cast<int>(t.arcs.size()));
        arcs_at[a.to].push_back(static_cast<int>(t.arcs.size()));
        t.arcs.push_back(a);
      }
      t.traces.push_back(tr);
    }
    // Regular node kinds from their degree.
    for (int n = 0; n < N; ++n) {
      TNode& nd = t.nodes[n];
      if (nd.kind == NodeKind::cone || nd.kind == NodeKind::corner) continue;
      nd.valence = static_cast<int>(arcs_at[n].size());
      nd.kind = nd.valence == 4 ? NodeKind::crossing : NodeKind::tjunction;
    }
    // Distance along trace i to node n (first visit).
    auto dist = [&](int i, int n) {
      const TTrace& tr = t.traces[i];
      if (tr.origin == n) return 0.0;
      double l = 0;
      for (int a : tr.arcs) {
        l += t.arcs[a].length;
        if (t.arcs[a].to == n) return l;
      }
      throw std::logic_error("node not on trace");
    };
    // Crossing records.
    for (size_t i = 0; i < t.traces.size(); ++i) {
      TTrace& tr = t.traces[i];
      double l = 0;
      for (size_t k = 0; k < tr.arcs.size(); ++k) {
        const TArc& a = t.arcs[tr.arcs[k]];
        l += a.length;
        const int n = a.to;
        const bool last = k + 1 == tr.arcs.size();
        if (last && (t.nodes[n].kind == NodeKind::cone || t.nodes[n].kind == NodeKind::corner)) continue;
        int other = -1;
        for (int b : arcs_at[n])
          if (t.arcs[b].trace != static_cast<int>(i)) other = other < 0 ? t.arcs[b].trace : std::min(other, t.arcs[b].trace);
        if (other < 0) other = static_cast<int>(i);
        TCrossing c;
        c.node = n;
        c.other = other;
        c.l_self = l;
        c.l_other = dist(other, n);
        auto it = first_override_.find({static_cast<int>(i), n});
        if (it != first_override_.end()) c.other_first = it->second;
        else c.other_first = c.l_other < c.l_self || (c.l_other == c.l_self && other < static_cast<int>(i));
        Vec2 dir = direction_vector(a.dir);
        Vec2 w = t.nodes[t.traces[other].origin].uv - t.nodes[n].uv;
        c.side = cross(dir, w) >= 0 ? 1 : -1;
        c.ends_here = last;
        c.other_ends_here = t.traces[other].end == n && other != static_cast<int>(i);
        tr.crossings.push_back(c);
      }
    }
    // Patches: walk faces keeping the face on the left.
    auto out_dir = [&](HalfArc h) {
      int d = t.arcs[h.arc].dir;
      return h.forward ? d : (d + 2) % 4;
    };
    std::vector<std::array<int, 4>> out(N);  // node -> half-arc code per direction (2*arc+backward), -1
    for (auto& o : out) o = {-1, -1, -1, -1};
    for (size_t a = 0; a < t.arcs.size(); ++a) {
      for (int back = 0; back < 2; ++back) {
        HalfArc h{static_cast<int>(a), back == 0};
        int from = half_arc_from(t, h);
        int d = out_dir(h);
        if (out[from][d] >= 0) throw std::logic_error("two arcs leave a node in the same direction");
        out[from][d] = static_cast<int>(2 * a + back);
      }
    }
    auto decode = [](int code) { return HalfArc{code / 2, code % 2 == 0}; };
    std::vector<char> used(2 * t.arcs.size(), 0);
    for (size_t start = 0; start < used.size(); ++start) {
      if (used[start]) continue;
      std::vector<HalfArc> cycle;
      int code = static_cast<int>(start);
      while (!used[code]) {
        used[code] = 1;
        HalfArc h = decode(code);
        cycle.push_back(h);
        int v = half_arc_to(t, h), d = out_dir(h);
        int next = -1;
        for (int turn : {1, 0, 3}) {
          int c2 = out[v][(d + turn) % 4];
          if (c2 >= 0) {
            next = c2;
            break;
          }
        }
        if (next < 0) throw std::logic_error("dead end");
        code = next;
      }
      // Signed area: keep counter-clockwise cycles (interior faces).
      double area = 0;
      for (const HalfArc& h : cycle) {
        Vec2 p = t.nodes[half_arc_from(t, h)].uv, q = t.nodes[half_arc_to(t, h)].uv;
        area += cross(p, q);
      }
      if (area <= 0) continue;
      // Rotate so that the cycle starts with the first +u half-arc after a turn.
      size_t s0 = 0;
      for (size_t k = 0; k < cycle.size(); ++k) {
        const HalfArc& prev = cycle[(k + cycle.size() - 1) % cycle.size()];
        if (out_dir(cycle[k]) == 0 && out_dir(prev) != 0) s0 = k;
      }
      std::rotate(cycle.begin(), cycle.begin() + s0, cycle.end());
      TPatch p;
      int side = 0;
      for (size_t k = 0; k < cycle.size(); ++k) {
        if (k > 0 && out_dir(cycle[k]) != out_dir(cycle[k - 1])) ++side;
        if (side > 3 || out_dir(cycle[k]) != side) throw std::logic_error("face is not a rectangle");
        p.sides[side].push_back(cycle[k]);
      }
      for (const HalfArc& h : p.sides[0]) p.width += t.arcs[h.arc].length;
      for (const HalfArc& h : p.sides[1]) p.height += t.arcs[h.arc].length;
      t.patches.push_back(p);
    }
    for (const TPatch& p : t.patches)
      for (int s = 0; s < 4; ++s)
        for (const HalfArc& h : p.sides[s]) t.arcs[h.arc].lperp += (s % 2 == 0 ? p.height : p.width) / 2;
    check_tmesh(t);
    return t;
  }

 private:
  struct Spec {
    TraceKind kind;
    std::vector<int> nodes;
    StopReason stop;
  };
  std::vector<TNode> nodes_;
  std::vector<Spec> traces_;
  std::map<std::pair<int, int>, bool> first_override_;
  int next_vertex_ = 0;
};

// The boundary of [0,W]x[0,H] as four boundary traces (bottom, right, top,
// left, ccw from (0,0)) through the given extra boundary nodes; returns the
// corner nodes {c00, cW0, cWH, c0H}. Extra nodes are sorted along each side.
inline std::array<int, 4> add_rectangle(PlanarTMesh& b, double W, double H, std::vector<std::pair<Vec2, int>> extra,
                                        std::vector<int>* boundary_traces = nullptr) {
  int c0 = b.node(0, 0, NodeKind::corner, 1), c1 = b.node(W, 0, NodeKind::corner, 1);
  int c2 = b.node(W, H, NodeKind::corner, 1), c3 = b.node(0, H, NodeKind::corner, 1);
  auto side = [&](int a, int z, auto on_side, auto key) {
    std::vector<std::pair<double, int>> mid;
    for (auto& [p, n] : extra)
      if (on_side(p)) mid.push_back({key(p), n});
    std::sort(mid.begin(), mid.end());
    std::vector<int> nodes{a};
    for (auto& [k, n] : mid) nodes.push_back(n);
    nodes.push_back(z);
    int tr = b.trace(TraceKind::boundary, nodes, StopReason::extent);
    if (boundary_traces) boundary_traces->push_back(tr);
  };
  side(c0, c1, [&](Vec2 p) { return p.v == 0 && p.u > 0 && p.u < W; }, [](Vec2 p) { return p.u; });
  side(c1, c2, [&](Vec2 p) { return p.u == W && p.v > 0 && p.v < H; }, [](Vec2 p) { return p.v; });
  side(c2, c3, [&](Vec2 p) { return p.v == H && p.u > 0 && p.u < W; }, [](Vec2 p) { return -p.u; });
  side(c3, c0, [&](Vec2 p) { return p.u == 0 && p.v > 0 && p.v < H; }, [](Vec2 p) { return -p.v; });
  return {c0, c1, c2, c3};
}

}  // namespace tmq::test
