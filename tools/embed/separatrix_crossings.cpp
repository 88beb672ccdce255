#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "formats/errors.h"
#include "formats/text_io.h"
#include "tools/embed/embed_stages.h"

namespace tmq::embed {

// The meetings of the traced separatrices, compared with the combinatorial crossings. A separatrix
// whose ends were moved at a cone (corner split) that crosses otherwise than the layout gets its
// route before the split back, and the meetings are found again.
void Embedding::match_crossings() {
  along.assign(S, {});
  expect.assign(S, {});
  for (int s = 0; s < S; ++s) {
    const BaseSeparatrix& sp = bc.separatrices[s];
    if (sp.kind == SeparatrixKind::boundary) continue;
    for (size_t i = 0; i + 1 < sp.halfedges.size(); ++i) {
      const int n = bc.vertex_node[cq.to(sp.halfedges[i])];
      if (n >= 0) expect[s].push_back({n, bc.halfedge_separatrix[CoarseQuadMesh::next(sp.halfedges[i])]});
    }
  }
  auto other = [&](const std::pair<Pos, std::pair<int, int>>& x) {
    return meetings[x.second.first].s[1 - x.second.second];
  };
  bool separated = false;  // ends sharing a cone's edge of UV length 0 were moved apart (once)
  for (bool again = true; again;) {
    again = false;
    try {
      meetings = find_meetings(M, lines, [this](int u) { return sep_name(u); });
    } catch (const OverlapError& e) {
      // two lines overlap: with ends moved at cones on strips of width 0 (checked against the
      // lines of then, not against the routes some got back since), all of those routes back;
      // else (with the corner split) ends that share a cone's edge of UV length 0 moved apart;
      // else the routes of the two from before their ends were moved at a cone (a corner split
      // that put an end onto a mesh edge another separatrix runs along: coinciding traces, as
      // in tmq-gen cones at --n 21), and the cones bent where a corner is wide again
      if (std::find(strip_moved.begin(), strip_moved.end(), 1) != strip_moved.end()) {
        for (int u = 0; u < S; ++u)
          if (strip_moved[u]) restore_route(u);
      } else if (!opt.split_corners || separated || !separate_strip_ends()) {
        std::vector<int> undo;
        for (int u : e.lines)
          if (split_moves[u] > 0) undo.push_back(u);
        if (undo.empty()) throw;
        take_back_splits(undo);
      }
      separated = separated || std::find(strip_moved.begin(), strip_moved.end(), 1) != strip_moved.end();
      again = true;
      continue;
    }
    along.assign(S, {});
    for (int m = 0; m < static_cast<int>(meetings.size()); ++m)
      for (int k = 0; k < 2; ++k) along[meetings[m].s[k]].push_back({meetings[m].pos[k], {m, k}});
    for (int s = 0; s < S && !again; ++s) {
      auto& v = along[s];
      std::sort(v.begin(), v.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      for (size_t i = 1; i < v.size() && !again; ++i)
        if (!(v[i - 1].first < v[i].first)) {
          // an end moved at a cone onto a mesh edge whose other vertex another separatrix passes
          // (a chord route's grid point, where two others cross: the shared block through
          // tmq-param --feature-angle 40 at alpha 25 to 45): that route back, as below
          std::vector<int> undo;
          for (int u : {s, other(v[i - 1]), other(v[i])})
            if (split_moves[u] > 0 && std::find(undo.begin(), undo.end(), u) == undo.end()) undo.push_back(u);
          if (!undo.empty()) {
            take_back_splits(undo);
            again = true;
            break;
          }
          // e.g. two layout nodes one point on the surface: a T-mesh patch of width 0 in the
          // input (coinciding traces) quantized to a width above 0, its two sides one curve
          const Meeting& m = meetings[v[i].second.first];
          fail(sep_name(s) + ": three separatrices meet in one point (it meets separatrices " +
               std::to_string(other(v[i - 1])) + " and " + std::to_string(other(v[i])) + " at (" +
               format_double(m.at.x.x) + ", " + format_double(m.at.x.y) + ", " + format_double(m.at.x.z) +
               "); a layout node is a crossing of two)");
        }
    }
    for (int s = 0; s < S && !again; ++s) {
      if (bc.separatrices[s].kind == SeparatrixKind::boundary) continue;
      const auto& got = along[s];
      const auto& exp = expect[s];
      bool ok = exp.size() == got.size();
      for (size_t i = 0; ok && i < got.size(); ++i) ok = other(got[i]) == exp[i].second;
      if (ok) continue;
      // a corner split of this separatrix, else of one it meets more or less often than the layout has it
      std::vector<int> undo;
      if (split_moves[s] > 0) undo.push_back(s);
      for (size_t i = 0; undo.empty() && i < got.size(); ++i) {
        const int o = other(got[i]);
        const long n_got = std::count_if(got.begin(), got.end(), [&](const auto& x) { return other(x) == o; });
        const long n_exp = std::count_if(exp.begin(), exp.end(), [&](const auto& x) { return x.second == o; });
        if (split_moves[o] > 0 && n_got != n_exp) undo.push_back(o);
      }
      for (size_t i = 0; undo.empty() && i < got.size(); ++i)
        if (split_moves[other(got[i])] > 0) undo.push_back(other(got[i]));
      for (size_t i = 0; undo.empty() && i < exp.size(); ++i)
        if (split_moves[exp[i].second] > 0) undo.push_back(exp[i].second);
      if (!undo.empty()) {
        take_back_splits(undo);  // a corner wide again at their cones: bent there (cone_bends.cpp)
        again = true;
        continue;
      }
      auto list = [&](auto get, size_t count) {
        std::string r;
        size_t from = 0;
        while (from < got.size() && from < exp.size() && other(got[from]) == exp[from].second) ++from;
        from = from > 3 ? from - 3 : 0;
        if (from > 0) r = "... ";
        for (size_t i = from; i < count && i < from + 10; ++i) r += (i > from ? " " : "") + std::to_string(get(i));
        return r + (count > from + 10 ? " ..." : "");
      };
      const std::string what =
          sep_name(s) + " is not embedded like the layout: on the surface it meets the separatrices [" +
          list([&](size_t i) { return other(got[i]); }, got.size()) + "] in this order, the layout has it crossing [" +
          list([&](size_t i) { return exp[i].second; }, exp.size()) + "]";
      // a bent route (this one or one it meets) that crosses otherwise than the layout: no
      // embedding of that separatrix was found, as for one without a straight segment
      // (interior ones only: tmq-quantize separates the ends of separatrices between two singularities)
      auto bent_interior = [&](int u) { return bent[u] && bc.separatrices[u].kind == SeparatrixKind::interior; };
      int culprit = bent_interior(s) ? s : -1;
      for (size_t i = 0; culprit < 0 && i < got.size(); ++i)
        if (bent_interior(other(got[i]))) culprit = other(got[i]);
      for (size_t i = 0; culprit < 0 && i < exp.size(); ++i)
        if (bent_interior(exp[i].second)) culprit = exp[i].second;
      if (culprit >= 0)
        throw SeparatrixError(what + "; " + sep_name(culprit) +
                                  " has no straight segment in its homotopy class and its bent route does not cross "
                                  "like the layout" + kSeparateHint,
                              {culprit}, kNoEmbedding);
      fail(what);
    }
  }
}

// Every meeting named by the layout node of the crossing it is.
void Embedding::name_crossing_nodes() {
  for (int s = 0; s < S; ++s) {
    if (bc.separatrices[s].kind == SeparatrixKind::boundary) continue;
    const auto& got = along[s];
    for (size_t i = 0; i < got.size(); ++i) {
      Meeting& m = meetings[got[i].second.first];
      if (m.node >= 0 && m.node != expect[s][i].first)
        fail(sep_name(s) + ": its crossing with separatrix " + std::to_string(expect[s][i].second) +
             " lands on a different layout node than seen from the other one");
      m.node = expect[s][i].first;
    }
  }
}

}  // namespace tmq::embed
