#include "tools/param/crease_strips.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "formats/text_io.h"

namespace tmq {

namespace {

// The angle between two directions (0..pi), or between two lines (0..pi/2).
double direction_angle(Vec3 a, Vec3 b) {
  const double na = norm(a), nb = norm(b);
  if (na == 0 || nb == 0) return M_PI;
  return std::acos(std::clamp(dot(a, b) / (na * nb), -1.0, 1.0));
}
double line_angle(Vec3 a, Vec3 b) {
  const double t = direction_angle(a, b);
  return std::min(t, M_PI - t);
}

double point_segment_distance(Vec3 p, Vec3 a, Vec3 b) {
  const Vec3 ab = b - a;
  const double l2 = dot(ab, ab);
  const double t = l2 > 0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return norm(p - (a + t * ab));
}

struct Chain {
  std::vector<int> verts;  // verts[i], verts[i + 1] are the ends of edges[i]
  std::vector<int> edges;
  bool closed = false;     // then verts.back() == verts.front()
  double length = 0;
};

// One chain's vertex beside another chain.
struct Beside {
  int chain = -1;
  bool by_distance = false;
  double distance = 0;
};

class Strips {
 public:
  Strips(const TriMesh& mesh, const Connectivity& conn, const FaceFrames& frames,
         const CreaseStripOptions& o, const std::vector<char>& banned, std::vector<char>& fe,
         std::vector<char>& lost, std::vector<FeatureGraphChange>& changes)
      : mesh_(mesh), conn_(conn), frames_(frames), o_(o), fe_(fe), lost_(lost),
        changes_(changes) {
    const int ne = conn.num_edges(), nv = mesh.num_vertices();
    ea_.resize(ne), eb_.resize(ne);
    vedges_.resize(nv), vfaces_.resize(nv);
    for (int e = 0; e < ne; ++e) {
      const int h = conn.edge_halfedge[e];
      ea_[e] = vertex(h), eb_[e] = vertex(next_halfedge(h));
      vedges_[ea_[e]].push_back(e);
      vedges_[eb_[e]].push_back(e);
    }
    for (int f = 0; f < mesh.num_faces(); ++f)
      for (int v : mesh.faces[f]) vfaces_[v].push_back(f);
    used_.assign(ne, 0);
    for (int e = 0; e < ne; ++e) used_[e] = banned[e];
    degree_.assign(nv, 0);
    for (int e = 0; e < ne; ++e)
      if (fe_[e]) ++degree_[ea_[e]], ++degree_[eb_[e]];
  }

  CreaseStripCounts run() {
    if (o_.distance > 0)
      while (parallel_pass()) {
      }
    if (o_.bridge_dihedral > 0) bridge_gaps();
    straighten();
    return counts_;
  }

 private:
  int vertex(int h) const { return mesh_.faces[face_of(h)][h % 3]; }
  Vec3 pos(int v) const { return mesh_.positions[v]; }
  int other(int e, int v) const { return ea_[e] == v ? eb_[e] : ea_[e]; }
  double length(int e) const { return norm(pos(eb_[e]) - pos(ea_[e])); }
  double dihedral(int e) const {
    const int h = conn_.edge_halfedge[e], t = conn_.twin[h];
    if (t < 0) return 0;
    return std::acos(
        std::clamp(dot(frames_.normal[face_of(h)], frames_.normal[face_of(t)]), -1.0, 1.0));
  }
  // The interior edge a-b, or -1 (none, or on the boundary: never a feature).
  int edge_between(int a, int b) const {
    for (int e : vedges_[a])
      if (other(e, a) == b) return conn_.twin[conn_.edge_halfedge[e]] >= 0 ? e : -1;
    return -1;
  }
  std::string name(int e) const { return std::to_string(ea_[e]) + "-" + std::to_string(eb_[e]); }

  void drop(int e, FeatureGraphChange::Rule rule, const std::string& why) {
    fe_[e] = 0;
    used_[e] = 1;
    for (int v : {ea_[e], eb_[e]}) --degree_[v], lost_[v] = 1;
    changes_.push_back({rule, e, -1, "edge " + name(e) + " dropped: " + why});
  }
  void add(int e, FeatureGraphChange::Rule rule, const std::string& why) {
    fe_[e] = 1;
    for (int v : {ea_[e], eb_[e]}) ++degree_[v];
    FeatureGraphChange c{rule, e, -1, "edge " + name(e) + " added: " + why};
    c.added = true;
    changes_.push_back(c);
    added_.push_back(e);
  }

  // An added edge and a feature edge that meet at a corner of at least
  // 180 - parallel_angle degrees of a sliver cap (its third edge, the long one,
  // no feature; no other feature edge at that corner) would put the cap's three
  // corners on one iso-line: the long edge carries the crease instead (also
  // where an earlier rule dropped it). Each step removes a feature edge.
  void straighten() {
    for (size_t k = 0; k < added_.size(); ++k) {
      const int e = added_[k];
      if (!fe_[e]) continue;
      const int h0 = conn_.edge_halfedge[e];
      for (int h : {h0, conn_.twin[h0]}) {
        if (h < 0 || !fe_[e]) continue;
        const int f = face_of(h);
        for (int i = 0; i < 3; ++i) {
          const int c = 3 * f + i;  // corner at vertex m, between halfedges c and prev(c)
          const int m = vertex(c);
          const int e1 = conn_.edge_of[c], e2 = conn_.edge_of[prev_halfedge(c)];
          const int longe = conn_.edge_of[next_halfedge(c)];
          if (frames_.corner_angle[c] < M_PI - o_.parallel_angle || !fe_[e1] || !fe_[e2] ||
              fe_[longe] || conn_.twin[next_halfedge(c)] < 0 || degree_[m] != 2 ||
              (e1 != e && e2 != e))
            continue;
          const std::string why = "the added edge " + name(e) + " and edge " +
                                  name(e1 == e ? e2 : e1) + " meet at " +
                                  format_degrees_2(frames_.corner_angle[c]) + " deg at vertex " +
                                  std::to_string(m) + " of the sliver cap " + std::to_string(f) +
                                  " (its three corners would be on one iso-line)";
          drop(e1, FeatureGraphChange::Rule::bridge, why + "; its long edge carries the crease");
          drop(e2, FeatureGraphChange::Rule::bridge, why + "; its long edge carries the crease");
          add(longe, FeatureGraphChange::Rule::bridge, why + "; the long edge carries the crease");
          ++counts_.straightened;
          break;
        }
      }
    }
  }

  // The chains of the current graph: from curve ends and nodes (vertices with
  // other than two feature edges) in index order, then the closed curves.
  void build_chains() {
    chains_.clear();
    chain_of_.assign(conn_.num_edges(), -1);
    auto walk = [&](int v, int e) {
      Chain c;
      c.verts.push_back(v);
      while (true) {
        chain_of_[e] = static_cast<int>(chains_.size());
        c.edges.push_back(e);
        c.length += length(e);
        v = other(e, v);
        c.verts.push_back(v);
        if (v == c.verts.front()) {
          c.closed = true;
          break;
        }
        if (degree_[v] != 2) break;
        int next = -1;
        for (int f : vedges_[v])
          if (fe_[f] && f != e) next = f;
        if (next < 0 || chain_of_[next] >= 0) break;
        e = next;
      }
      chains_.push_back(std::move(c));
    };
    for (int v = 0; v < mesh_.num_vertices(); ++v) {
      if (degree_[v] == 0 || degree_[v] == 2) continue;
      std::vector<int> es;
      for (int e : vedges_[v])
        if (fe_[e]) es.push_back(e);
      std::sort(es.begin(), es.end());
      for (int e : es)
        if (chain_of_[e] < 0) walk(v, e);
    }
    for (int e = 0; e < conn_.num_edges(); ++e)
      if (fe_[e] && chain_of_[e] < 0) walk(std::min(ea_[e], eb_[e]), e);
  }

  // Per vertex of chain c (index i), the chains it is beside.
  std::vector<std::vector<Beside>> beside_lists(int c) const {
    const Chain& ch = chains_[c];
    const int nvert = static_cast<int>(ch.verts.size()), m = static_cast<int>(ch.edges.size());
    std::vector<std::vector<Beside>> out(nvert);
    for (int i = 0; i < nvert; ++i) {
      const int v = ch.verts[i];
      std::vector<int> own;  // c's edges at v
      if (i > 0) own.push_back(ch.edges[i - 1]);
      if (i < m) own.push_back(ch.edges[i]);
      if (ch.closed && (i == 0 || i == m)) own = {ch.edges[0], ch.edges[m - 1]};
      auto note = [&](int d, bool by_distance, double dist) {
        for (Beside& b : out[i])
          if (b.chain == d) {
            if (by_distance && (!b.by_distance || dist < b.distance))
              b.by_distance = true, b.distance = dist;
            return;
          }
        out[i].push_back({d, by_distance, dist});
      };
      for (int e : vedges_[v])
        if (fe_[e] && chain_of_[e] != c) note(chain_of_[e], false, 0);
      for (int f : vfaces_[v])
        for (int a : mesh_.faces[f]) {
          if (a == v) continue;
          for (int e : vedges_[a]) {
            if (!fe_[e] || chain_of_[e] == c || ea_[e] == v || eb_[e] == v) continue;
            const double dist = point_segment_distance(pos(v), pos(ea_[e]), pos(eb_[e]));
            if (dist > o_.distance) continue;
            bool parallel = false;
            for (int g : own)
              parallel |= line_angle(pos(eb_[g]) - pos(ea_[g]), pos(eb_[e]) - pos(ea_[e])) <=
                          o_.parallel_angle;
            if (parallel) note(chain_of_[e], true, dist);
          }
        }
    }
    return out;
  }

  static const Beside* find(const std::vector<Beside>& list, int d) {
    for (const Beside& b : list)
      if (b.chain == d) return &b;
    return nullptr;
  }

  // Chain c's edges beside chain d: the run (both ends beside, one by
  // distance) and the edges with an end beside d.
  struct Side {
    std::vector<int> run;        // edge indices into the chain
    double run_length = 0, near_length = 0, near_dihedral = 0, max_distance = 0;
    bool whole = false;
    int leaves = 0;  // edges with one end beside d: where the chain leaves the strip
  };
  Side side(int c, int d, const std::vector<std::vector<Beside>>& lists) const {
    const Chain& ch = chains_[c];
    Side s;
    for (size_t i = 0; i < ch.edges.size(); ++i) {
      const Beside* p = find(lists[i], d);
      const Beside* q = find(lists[i + 1], d);
      if (!p && !q) continue;
      if (!p || !q) ++s.leaves;
      const double len = length(ch.edges[i]);
      s.near_length += len;
      s.near_dihedral += len * dihedral(ch.edges[i]);
      if (p && q && (p->by_distance || q->by_distance)) {
        s.run.push_back(static_cast<int>(i));
        s.run_length += len;
        for (const Beside* b : {p, q})
          if (b->by_distance) s.max_distance = std::max(s.max_distance, b->distance);
      }
    }
    if (s.near_length > 0) s.near_dihedral /= s.near_length;
    s.whole = s.run.size() == ch.edges.size();
    return s;
  }
  bool qualifies(const Side& s) const {
    return !s.run.empty() && (s.whole || s.run_length >= o_.min_run);
  }

  std::string describe(int c) const {
    const Chain& ch = chains_[c];
    return "the chain of " + std::to_string(ch.edges.size()) + " edge(s) from vertex " +
           std::to_string(ch.verts.front()) + " to vertex " + std::to_string(ch.verts.back());
  }

  bool parallel_pass() {
    build_chains();
    const int nc = static_cast<int>(chains_.size());
    std::vector<std::vector<std::vector<Beside>>> lists(nc);
    for (int c = 0; c < nc; ++c) lists[c] = beside_lists(c);
    std::vector<char> touched(nc, 0);
    bool any = false;
    for (int c = 0; c < nc; ++c) {
      std::vector<int> partners;
      for (const auto& l : lists[c])
        for (const Beside& b : l)
          if (b.by_distance && b.chain > c) partners.push_back(b.chain);
      std::sort(partners.begin(), partners.end());
      partners.erase(std::unique(partners.begin(), partners.end()), partners.end());
      for (int d : partners) {
        if (touched[c] || touched[d]) continue;
        const Side sc = side(c, d, lists[c]), sd = side(d, c, lists[d]);
        const bool qc = qualifies(sc), qd = qualifies(sd);
        if (!qc && !qd) {
          if (crossover(c, d, lists[c], lists[d])) touched[c] = touched[d] = 1, any = true;
          continue;
        }
        bool drop_c;
        std::string why;
        if (qc != qd) {
          drop_c = qc;
          why = "only its run beside the other is long enough to be a doubled crease";
        } else if (sc.leaves != sd.leaves) {
          drop_c = sc.leaves < sd.leaves;
          why = "it leaves the strip at fewer places (" + std::to_string(std::min(sc.leaves, sd.leaves)) +
                " vs " + std::to_string(std::max(sc.leaves, sd.leaves)) + ")";
        } else if (sc.near_dihedral != sd.near_dihedral) {
          drop_c = sc.near_dihedral < sd.near_dihedral;
          why = "its mean dihedral angle there is the smaller (" +
                format_degrees_2(std::min(sc.near_dihedral, sd.near_dihedral)) + " vs " +
                format_degrees_2(std::max(sc.near_dihedral, sd.near_dihedral)) + " deg)";
        } else if (sc.run_length != sd.run_length) {
          drop_c = sc.run_length < sd.run_length;
          why = "its run is the shorter";
        } else {
          drop_c = chains_[c].edges.front() > chains_[d].edges.front();
          why = "equal runs: the chain of the larger first edge";
        }
        const int w = drop_c ? c : d, k = drop_c ? d : c;
        const Side& sw = drop_c ? sc : sd;
        merge(w, k, sw, lists[w], why);
        touched[c] = touched[d] = 1;
        any = true;
      }
    }
    return any;
  }

  // Drops chain w's run beside chain k; joins k's dead ends to where w leaves the strip.
  void merge(int w, int k, const Side& sw, const std::vector<std::vector<Beside>>& lw,
             const std::string& why) {
    const Chain& cw = chains_[w];
    const Chain& ck = chains_[k];
    const std::string reason = "with " + describe(k) + ", " + describe(w) +
                               " is one crease detected twice along a strip of slivers (" +
                               format_double(sw.run_length) + " long beside it, at most " +
                               format_double(sw.max_distance) + " from it); it goes: " + why;
    std::vector<char> in_run(cw.edges.size(), 0);
    for (int i : sw.run) in_run[i] = 1;
    for (int i : sw.run) drop(cw.edges[i], FeatureGraphChange::Rule::parallel, reason);
    ++counts_.strips;
    counts_.parallel_edges += static_cast<int>(sw.run.size());
    // Where w leaves the strip: edge (p, q) with p beside k and q not.
    for (size_t i = 0; i < cw.edges.size(); ++i) {
      if (in_run[i] || !fe_[cw.edges[i]]) continue;
      const bool b0 = find(lw[i], k) != nullptr, b1 = find(lw[i + 1], k) != nullptr;
      if (b0 == b1) continue;
      const int p = b0 ? cw.verts[i] : cw.verts[i + 1];
      const int q = b0 ? cw.verts[i + 1] : cw.verts[i];
      int best = -1, best_edge = -1;
      double best_len = 0;
      for (size_t j = 0; j < ck.verts.size(); ++j) {
        const int s = ck.verts[j];
        if (s == q || degree_[s] != 1) continue;
        const int e = edge_between(s, q);
        if (e < 0 || fe_[e] || used_[e]) continue;
        if (direction_angle(arrival(s), pos(q) - pos(s)) > o_.bridge_turn) continue;
        const double len = length(e);
        if (best < 0 || len < best_len || (len == best_len && s < best))
          best = s, best_edge = e, best_len = len;
      }
      if (best < 0) continue;
      const int pq = edge_between(p, q);
      drop(pq, FeatureGraphChange::Rule::parallel,
           reason + "; where it leaves the strip, vertex " + std::to_string(q) +
               " is joined to the kept chain's end " + std::to_string(best) + " instead");
      ++counts_.parallel_edges;
      add(best_edge, FeatureGraphChange::Rule::bridge,
          "it joins the end " + std::to_string(best) + " of " + describe(k) + " to vertex " +
              std::to_string(q) + ", where the chain dropped beside it left the strip (dihedral " +
              format_degrees_2(dihedral(best_edge)) + " deg)");
      ++counts_.joins;
    }
  }

  // Two chains whose dead ends overlap side by side: each end s, t lies beside
  // the other chain's last edge (within `distance`, parallel), the two
  // arriving in opposite directions. The last edge of smaller dihedral goes;
  // the other end is joined to the far end of the dropped edge.
  bool crossover(int c, int d, const std::vector<std::vector<Beside>>& lc,
                 const std::vector<std::vector<Beside>>& ld) {
    auto dead_ends = [&](int x, const std::vector<std::vector<Beside>>& l, int y) {
      std::vector<int> out;
      const Chain& ch = chains_[x];
      if (ch.closed) return out;
      for (size_t i : {size_t(0), ch.verts.size() - 1}) {
        const Beside* b = find(l[i], y);
        if (degree_[ch.verts[i]] == 1 && b && b->by_distance) out.push_back(ch.verts[i]);
      }
      return out;
    };
    auto last_edge = [&](int v) {
      for (int e : vedges_[v])
        if (fe_[e]) return e;
      return -1;
    };
    for (int s : dead_ends(c, lc, d))
      for (int t : dead_ends(d, ld, c)) {
        const int es = last_edge(s), et = last_edge(t);
        if (point_segment_distance(pos(s), pos(ea_[et]), pos(eb_[et])) > o_.distance ||
            point_segment_distance(pos(t), pos(ea_[es]), pos(eb_[es])) > o_.distance ||
            direction_angle(arrival(s), -1.0 * arrival(t)) > o_.parallel_angle)
          continue;
        // keep the edge of the larger dihedral (equal: the smaller edge id), or
        // else the other where only that one can be joined
        const bool prefer_s = dihedral(es) != dihedral(et) ? dihedral(es) > dihedral(et) : es < et;
        bool keep_s = prefer_s;
        int join = -1;
        for (int option = 0; option < 2 && join < 0; ++option) {
          keep_s = option == 0 ? prefer_s : !prefer_s;
          const int kept_end = keep_s ? s : t, drop_edge = keep_s ? et : es;
          const int far = other(drop_edge, keep_s ? t : s);
          const int e = edge_between(kept_end, far);
          if (e >= 0 && !fe_[e] && !used_[e] &&
              direction_angle(arrival(kept_end), pos(far) - pos(kept_end)) <= o_.bridge_turn)
            join = e;
        }
        if (join < 0) continue;
        const int kept_end = keep_s ? s : t, drop_edge = keep_s ? et : es;
        const int far = other(drop_edge, keep_s ? t : s);
        const std::string why =
            "the dead ends " + std::to_string(s) + " and " + std::to_string(t) +
            " overlap side by side (each beside the other's last edge, within " +
            format_double(o_.distance) + "): one crease detected twice along a strip of slivers";
        drop(drop_edge, FeatureGraphChange::Rule::parallel,
             why + "; its dihedral " + format_degrees_2(dihedral(drop_edge)) + " deg is the " +
                 (keep_s == prefer_s ? "smaller" : "larger, but only the other end can be joined"));
        add(join, FeatureGraphChange::Rule::bridge,
            why + "; it joins the end " + std::to_string(kept_end) + " to vertex " +
                std::to_string(far) + " instead of the dropped edge");
        ++counts_.strips;
        ++counts_.parallel_edges;
        ++counts_.joins;
        return true;
      }
    return false;
  }

  // The direction a dead end's chain arrives in.
  Vec3 arrival(int v) const {
    for (int e : vedges_[v])
      if (fe_[e]) return pos(v) - pos(other(e, v));
    return {};
  }

  void bridge_gaps() {
    for (int v = 0; v < mesh_.num_vertices(); ++v) {
      if (degree_[v] != 1) continue;
      const Vec3 d = arrival(v);
      std::vector<int> path{v}, edges, best_edges;
      double best_min = -1;
      int best_end = -1;
      // depth-first over paths of at most bridge_edges edges
      auto search = [&](auto&& self, double min_dihedral) -> void {
        const int x = path.back();
        for (int e : vedges_[x]) {
          const int y = other(e, x);
          if (fe_[e] || used_[e] || std::find(path.begin(), path.end(), y) != path.end()) continue;
          const double dh = dihedral(e);
          if (dh < o_.bridge_dihedral || direction_angle(pos(y) - pos(x), d) > o_.bridge_turn)
            continue;
          const double mn = std::min(min_dihedral, dh);
          edges.push_back(e);
          path.push_back(y);
          if (degree_[y] == 1) {
            if (direction_angle(arrival(y), -1.0 * d) <= o_.bridge_turn) {
              const bool better = best_end < 0 || edges.size() < best_edges.size() ||
                                  (edges.size() == best_edges.size() &&
                                   (mn > best_min || (mn == best_min && y < best_end)));
              if (better) best_edges = edges, best_min = mn, best_end = y;
            }
          } else if (degree_[y] == 0 && static_cast<int>(edges.size()) < o_.bridge_edges) {
            self(self, mn);
          }
          path.pop_back();
          edges.pop_back();
        }
      };
      search(search, M_PI);
      if (best_end < 0) continue;
      for (int e : best_edges)
        add(e, FeatureGraphChange::Rule::bridge,
            "the dead ends " + std::to_string(v) + " and " + std::to_string(best_end) +
                " continue one crease, broken where its dihedral fell below the threshold; a path of " +
                std::to_string(best_edges.size()) + " edge(s) with dihedral angles of at least " +
                format_degrees_2(best_min) + " deg joins them");
      ++counts_.bridges;
      counts_.bridge_edges += static_cast<int>(best_edges.size());
    }
  }

  const TriMesh& mesh_;
  const Connectivity& conn_;
  const FaceFrames& frames_;
  const CreaseStripOptions& o_;
  std::vector<char>& fe_;
  std::vector<char>& lost_;
  std::vector<FeatureGraphChange>& changes_;
  std::vector<int> ea_, eb_;
  std::vector<std::vector<int>> vedges_, vfaces_;
  std::vector<char> used_;  // dropped by any rule: never added back
  std::vector<int> degree_;
  std::vector<Chain> chains_;
  std::vector<int> chain_of_;
  std::vector<int> added_;  // edges added, in order
  CreaseStripCounts counts_;
};

}  // namespace

CreaseStripCounts merge_crease_strips(const TriMesh& mesh, const Connectivity& conn,
                                      const FaceFrames& frames, const CreaseStripOptions& options,
                                      const std::vector<char>& banned, std::vector<char>& fe,
                                      std::vector<char>& lost,
                                      std::vector<FeatureGraphChange>& changes) {
  Strips s(mesh, conn, frames, options, banned, fe, lost, changes);
  return s.run();
}

}  // namespace tmq
