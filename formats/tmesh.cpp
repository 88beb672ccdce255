#include "formats/tmesh.h"

#include <limits>

#include <cmath>
#include <map>
#include <ostream>
#include <sstream>

#include "formats/errors.h"
#include "formats/text_io.h"
#include "formats/union_find.h"

namespace tmq {

const char* to_string(NodeKind k) {
  switch (k) {
    case NodeKind::cone: return "cone";
    case NodeKind::corner: return "corner";
    case NodeKind::crossing: return "crossing";
    case NodeKind::tjunction: return "tjunction";
  }
  return "?";
}
const char* to_string(TraceKind k) {
  switch (k) {
    case TraceKind::motorcycle: return "motorcycle";
    case TraceKind::boundary: return "boundary";
    case TraceKind::feature: return "feature";
  }
  return "?";
}
const char* to_string(StopReason k) {
  switch (k) {
    case StopReason::criterion: return "criterion";
    case StopReason::boundary: return "boundary";
    case StopReason::singularity: return "singularity";
    case StopReason::cap: return "cap";
    case StopReason::extent: return "extent";
  }
  return "?";
}

bool TMesh::quantized() const {
  if (arcs.empty()) return false;
  for (const TArc& a : arcs)
    if (a.q < 0) return false;
  return true;
}

double tan_degrees(double alpha) {
  if (alpha == 45) return 1.0;
  return std::tan(alpha * M_PI / 180.0);
}

bool within_alpha(double l_short, double l_long, double tan_alpha) {
  // sign(tan_alpha * l_long - l_short) is exact: fma rounds once.
  return std::fma(tan_alpha, l_long, -l_short) >= 0;
}

int half_arc_from(const TMesh& t, HalfArc h) {
  const TArc& a = t.arcs[h.arc];
  return h.forward ? a.from : a.to;
}
int half_arc_to(const TMesh& t, HalfArc h) {
  const TArc& a = t.arcs[h.arc];
  return h.forward ? a.to : a.from;
}

std::vector<int> arc_classes(const TMesh& t) {
  const int A = static_cast<int>(t.arcs.size());
  UnionFind<int> uf(A);
  for (const TPatch& p : t.patches)
    for (int k = 0; k < 2; ++k)
      if (p.sides[k].size() == 1 && p.sides[k + 2].size() == 1) uf.unite(p.sides[k][0].arc, p.sides[k + 2][0].arc);
  std::vector<int> root(A);
  for (int a = 0; a < A; ++a) root[a] = uf.find(a);
  return root;
}

std::vector<int> side_nodes(const TMesh& t, const TPatch& p, int s) {
  std::vector<int> out;
  for (const HalfArc& h : p.sides[s]) {
    if (out.empty()) out.push_back(half_arc_from(t, h));
    out.push_back(half_arc_to(t, h));
  }
  return out;
}

namespace {


double side_length(const TMesh& t, const std::vector<HalfArc>& side) {
  double s = 0;
  for (const HalfArc& h : side) s += t.arcs[h.arc].length;
  return s;
}

}  // namespace

void check_tmesh(const TMesh& t) { check_tmesh(t, nullptr, {}); }

void check_tmesh(const TMesh& t, const TMeshLines* lines, const std::string& file_name) {
  enum class W { none, node, trace, arc, patch };
  auto fail = [&](W w, long i, const std::string& m) {
    long line = 0;
    if (lines && i >= 0) {
      const std::vector<long>* v = w == W::node ? &lines->node : w == W::trace ? &lines->trace
                                 : w == W::arc ? &lines->arc : w == W::patch ? &lines->patch : nullptr;
      if (v && static_cast<size_t>(i) < v->size()) line = (*v)[i];
    }
    if (lines) throw ParseError("T-mesh invariant broken: " + m, file_name, line);
    throw AlgorithmError("T-mesh invariant broken: " + m);
  };
  const int N = static_cast<int>(t.nodes.size());
  const int A = static_cast<int>(t.arcs.size());
  const int T = static_cast<int>(t.traces.size());
  for (int i = 0; i < N; ++i) {
    const TNode& n = t.nodes[i];
    if ((n.kind == NodeKind::cone || n.kind == NodeKind::corner) && n.vertex < 0)
      fail(W::node, i, "node " + std::to_string(i) + " is a " + to_string(n.kind) + " without a mesh vertex");
    if (n.face < 0 || (t.mesh_faces > 0 && n.face >= t.mesh_faces))
      fail(W::node, i, "node " + std::to_string(i) + " has face " + std::to_string(n.face) + " out of range");
  }
  std::vector<int> arc_owner(A, -1);
  for (int i = 0; i < T; ++i) {
    const TTrace& tr = t.traces[i];
    const std::string ti = "trace " + std::to_string(i);
    if (tr.origin < 0 || tr.origin >= N || tr.end < 0 || tr.end >= N)
      fail(W::trace, i, ti + ": origin/end node out of range");
    if (tr.arcs.empty()) fail(W::trace, i, ti + " has no arcs");
    double len = 0;
    int at = tr.origin;
    for (int a : tr.arcs) {
      if (a < 0 || a >= A) fail(W::trace, i, ti + ": arc " + std::to_string(a) + " out of range");
      if (arc_owner[a] >= 0) fail(W::trace, i, "arc " + std::to_string(a) + " listed by two traces");
      arc_owner[a] = i;
      const TArc& arc = t.arcs[a];
      if (arc.trace != i) fail(W::arc, a, "arc " + std::to_string(a) + " says trace " + std::to_string(arc.trace) + " but " + ti + " lists it");
      if (arc.from != at)
        fail(W::arc, a, ti + ": arc " + std::to_string(a) + " starts at node " + std::to_string(arc.from) +
             " but the previous arc ends at node " + std::to_string(at));
      if (!(arc.length >= 0)) fail(W::arc, a, "arc " + std::to_string(a) + " has negative length");
      len += arc.length;
      at = arc.to;
    }
    if (at != tr.end) fail(W::trace, i, ti + ": its arcs end at node " + std::to_string(at) + ", not at its end node " + std::to_string(tr.end));
    if (len != tr.length)
      fail(W::trace, i, ti + ": length " + format_double(tr.length) + " is not the sum of its arcs' lengths " + format_double(len));
    // crossings: the nodes along the trace after its origin, in order.
    size_t k = 0;
    for (size_t j = 0; j < tr.arcs.size(); ++j) {
      int node = t.arcs[tr.arcs[j]].to;
      bool last = j + 1 == tr.arcs.size();
      NodeKind nk = t.nodes[node].kind;
      if (last && (nk == NodeKind::cone || nk == NodeKind::corner || t.nodes[node].vertex >= 0 || tr.end == tr.origin))
        continue;
      if (k >= tr.crossings.size() || tr.crossings[k].node != node)
        fail(W::trace, i, ti + ": crossing record " + std::to_string(k) + " should be at node " + std::to_string(node));
      const TCrossing& c = tr.crossings[k];
      if (c.other < 0 || c.other >= T) fail(W::trace, i, ti + ": crossing with trace " + std::to_string(c.other) + " out of range");
      if (c.side != 1 && c.side != -1) fail(W::trace, i, ti + ": crossing side must be L or R");
      ++k;
    }
    if (k != tr.crossings.size()) fail(W::trace, i, ti + ": " + std::to_string(tr.crossings.size() - k) + " crossing records beyond its last node");
  }
  for (int a = 0; a < A; ++a)
    if (arc_owner[a] < 0) fail(W::arc, a, "arc " + std::to_string(a) + " belongs to no trace");
  // patches
  std::vector<char> used_fwd(A, 0), used_bwd(A, 0);
  for (size_t p = 0; p < t.patches.size(); ++p) {
    const TPatch& P = t.patches[p];
    const std::string pi = "patch " + std::to_string(p);
    int first = -1, at = -1;
    for (int s = 0; s < 4; ++s) {
      if (P.sides[s].empty()) fail(W::patch, static_cast<long>(p), pi + ": side " + std::to_string(s) + " is empty");
      for (const HalfArc& h : P.sides[s]) {
        if (h.arc < 0 || h.arc >= A) fail(W::patch, static_cast<long>(p), pi + ": arc " + std::to_string(h.arc) + " out of range");
        char& used = h.forward ? used_fwd[h.arc] : used_bwd[h.arc];
        if (used) fail(W::patch, static_cast<long>(p), pi + ": half-arc " + std::string(h.forward ? "+" : "-") + std::to_string(h.arc) + " is used by two patches");
        used = 1;
        int from = half_arc_from(t, h);
        if (first < 0) first = from;
        else if (from != at)
          fail(W::patch, static_cast<long>(p), pi + ": its boundary is not connected at arc " + std::to_string(h.arc));
        at = half_arc_to(t, h);
      }
    }
    if (at != first) fail(W::patch, static_cast<long>(p), pi + ": its boundary does not close");
    double w0 = side_length(t, P.sides[0]), w2 = side_length(t, P.sides[2]);
    double h1 = side_length(t, P.sides[1]), h3 = side_length(t, P.sides[3]);
    if (w0 != w2) fail(W::patch, static_cast<long>(p), pi + ": opposite sides 0 and 2 differ in length (" + format_double(w0) + " vs " + format_double(w2) + ")");
    if (h1 != h3) fail(W::patch, static_cast<long>(p), pi + ": opposite sides 1 and 3 differ in length (" + format_double(h1) + " vs " + format_double(h3) + ")");
    if (P.width != w0 || P.height != h1)
      fail(W::patch, static_cast<long>(p), pi + ": W x H " + format_double(P.width) + " x " + format_double(P.height) + " does not match its sides (" +
           format_double(w0) + " x " + format_double(h1) + ")");
  }
  bool any_q = false, all_q = true;
  for (const TArc& a : t.arcs) {
    if (a.q >= 0) any_q = true; else all_q = false;
  }
  if (any_q && !all_q) fail(W::none, -1, "some arcs are quantized and others not");
}

void write_tmesh(std::ostream& o, const TMesh& t) {
  auto D = format_double;
  o << "tmesh 1\n";
  o << "# tmq T-mesh (motorcycle graph). Format: formats/FORMATS.md, section T-mesh.\n";
  o << "input " << (t.input.empty() ? "-" : t.input) << "\n";
  o << "mesh " << t.mesh_vertices << " " << t.mesh_faces << "\n";
  o << "alpha " << D(t.alpha) << "\n";
  o << "nodes " << t.nodes.size() << "\n";
  o << "# id kind valence vertex face u v b0 b1 b2\n";
  for (size_t i = 0; i < t.nodes.size(); ++i) {
    const TNode& n = t.nodes[i];
    o << i << " " << to_string(n.kind) << " " << n.valence << " " << n.vertex << " " << n.face << " "
      << D(n.uv.u) << " " << D(n.uv.v) << " " << D(n.bary[0]) << " " << D(n.bary[1]) << " " << D(n.bary[2]) << "\n";
  }
  o << "traces " << t.traces.size() << "\n";
  o << "# id kind origin end stop length n_arcs arcs...\n";
  size_t ncross = 0;
  for (size_t i = 0; i < t.traces.size(); ++i) {
    const TTrace& tr = t.traces[i];
    o << i << " " << to_string(tr.kind) << " " << tr.origin << " " << tr.end << " " << to_string(tr.stop) << " "
      << D(tr.length) << " " << tr.arcs.size();
    for (int a : tr.arcs) o << " " << a;
    o << "\n";
    ncross += tr.crossings.size();
  }
  o << "crossings " << ncross << "\n";
  o << "# id trace node other l_self l_other first(self|other) side(L|R) end(-|self|other)\n";
  size_t ci = 0;
  for (size_t i = 0; i < t.traces.size(); ++i)
    for (const TCrossing& c : t.traces[i].crossings) {
      o << ci++ << " " << i << " " << c.node << " " << c.other << " " << D(c.l_self) << " " << D(c.l_other) << " "
        << (c.other_first ? "other" : "self") << " " << (c.side > 0 ? "L" : "R") << " "
        << (c.ends_here ? "self" : c.other_ends_here ? "other" : "-") << "\n";
    }
  o << "arcs " << t.arcs.size() << "\n";
  o << "# id trace from to length lperp q face u v dir n_path halfedges...\n";
  for (size_t i = 0; i < t.arcs.size(); ++i) {
    const TArc& a = t.arcs[i];
    o << i << " " << a.trace << " " << a.from << " " << a.to << " " << D(a.length) << " " << D(a.lperp) << " ";
    if (a.q >= 0) o << a.q; else o << "-";
    o << " " << a.face << " " << D(a.uv.u) << " " << D(a.uv.v) << " " << a.dir << " " << a.path.size();
    for (int h : a.path) o << " " << h;
    o << "\n";
  }
  o << "patches " << t.patches.size() << "\n";
  o << "# id W H then per side 0..3: n half-arcs (+arc forward, -arc backward)\n";
  for (size_t i = 0; i < t.patches.size(); ++i) {
    const TPatch& p = t.patches[i];
    o << i << " " << D(p.width) << " " << D(p.height);
    for (int s = 0; s < 4; ++s) {
      o << "  " << p.sides[s].size();
      for (const HalfArc& h : p.sides[s]) o << " " << (h.forward ? '+' : '-') << h.arc;
    }
    o << "\n";
  }
  o << "end\n";
}

TMesh read_tmesh(const std::string& text, const std::string& file_name) {
  LineReader r(text, file_name);
  TMesh t;
  read_magic_line(r, "tmesh", "T-mesh");
  // header lines
  const char* eof = "unexpected end of file";
  next_keyword_line(r, "input", 2, eof);
  t.input = std::string(r.tokens()[1]);
  next_keyword_line(r, "mesh", 3, eof);
  for (int k = 1; k <= 2; ++k)
    if (r.integer(k) < 0 || r.integer(k) > std::numeric_limits<int>::max())
      r.fail("mesh counts must be in [0, " + std::to_string(std::numeric_limits<int>::max()) + "]");
  t.mesh_vertices = static_cast<int>(r.integer(1));
  t.mesh_faces = static_cast<int>(r.integer(2));
  next_keyword_line(r, "alpha", 2, eof);
  t.alpha = r.real(1);
  if (!alpha_in_range(t.alpha)) r.fail(std::string("alpha ") + alpha_range_text() + ", got " + format_double(t.alpha));

  TMeshLines lines;
  long nn = read_section_count(r, "nodes");
  t.nodes.resize(nn);
  for (long i = 0; i < nn; ++i) {
    next_record(r, i, "nodes");
    lines.node.push_back(r.line_number());
    r.expect_count(10);
    TNode& n = t.nodes[i];
    n.kind = read_kind(r, 1, {NodeKind::cone, NodeKind::corner, NodeKind::crossing, NodeKind::tjunction}, "node kind");
    const long long valence = r.integer(2);
    if (valence < 1 || valence > kMaxValence)
      r.fail("valence " + std::to_string(valence) + " out of range [1, " + std::to_string(kMaxValence) + "]");
    if (n.kind == NodeKind::cone && valence == 4) r.fail("a cone has valence != 4 (4 is a regular vertex)");
    if (n.kind == NodeKind::corner && valence == 2) r.fail("a boundary corner has valence != 2 (2 is a regular boundary vertex)");
    n.valence = static_cast<int>(valence);
    n.vertex = static_cast<int>(r.integer(3));
    if (t.mesh_vertices > 0 && (n.vertex < -1 || n.vertex >= t.mesh_vertices)) r.fail("vertex out of range");
    n.face = static_cast<int>(r.index(4, t.mesh_faces > 0 ? t.mesh_faces : (1LL << 40), "face"));
    n.uv = {r.real(5), r.real(6)};
    n.bary = {r.real(7), r.real(8), r.real(9)};
  }
  long nt = read_section_count(r, "traces");
  t.traces.resize(nt);
  for (long i = 0; i < nt; ++i) {
    next_record(r, i, "traces");
    lines.trace.push_back(r.line_number());
    r.expect_at_least(7);
    TTrace& tr = t.traces[i];
    tr.kind = read_kind(r, 1, {TraceKind::motorcycle, TraceKind::boundary, TraceKind::feature}, "trace kind");
    tr.origin = static_cast<int>(r.index(2, nn, "node"));
    tr.end = static_cast<int>(r.index(3, nn, "node"));
    tr.stop = read_kind(r, 4, {StopReason::criterion, StopReason::boundary, StopReason::singularity, StopReason::cap,
                               StopReason::extent},
                        "stop reason");
    tr.length = r.real(5);
    long long na = r.integer(6);
    if (na < 1) r.fail("a trace has at least one arc");
    if (na > static_cast<long long>(r.tokens().size()) - 7)
      r.fail("the trace says " + std::to_string(na) + " arcs but lists " + std::to_string(r.tokens().size() - 7));
    r.expect_count(7 + na);
    for (long long j = 0; j < na; ++j) tr.arcs.push_back(static_cast<int>(r.integer(7 + j)));
  }
  long nc = read_section_count(r, "crossings");
  for (long i = 0; i < nc; ++i) {
    next_record(r, i, "crossings");
    r.expect_count(9);
    int tr = static_cast<int>(r.index(1, nt, "trace"));
    TCrossing c;
    c.node = static_cast<int>(r.index(2, nn, "node"));
    c.other = static_cast<int>(r.index(3, nt, "trace"));
    c.l_self = r.real(4);
    c.l_other = r.real(5);
    if (r.tokens()[6] == "other") c.other_first = true;
    else if (r.tokens()[6] != "self") r.fail("field 7 must be 'self' or 'other' (who got there first)");
    if (r.tokens()[7] == "L") c.side = 1;
    else if (r.tokens()[7] == "R") c.side = -1;
    else r.fail("field 8 must be L or R");
    if (r.tokens()[8] == "self") c.ends_here = true;
    else if (r.tokens()[8] == "other") c.other_ends_here = true;
    else if (r.tokens()[8] != "-") r.fail("field 9 must be -, self or other");
    t.traces[tr].crossings.push_back(c);
  }
  long na = read_section_count(r, "arcs");
  t.arcs.resize(na);
  for (long i = 0; i < na; ++i) {
    next_record(r, i, "arcs");
    lines.arc.push_back(r.line_number());
    r.expect_at_least(12);
    TArc& a = t.arcs[i];
    a.trace = static_cast<int>(r.index(1, nt, "trace"));
    a.from = static_cast<int>(r.index(2, nn, "node"));
    a.to = static_cast<int>(r.index(3, nn, "node"));
    a.length = r.real(4);
    if (a.length < 0) r.fail("negative arc length");
    a.lperp = r.real(5);
    if (r.tokens()[6] == "-") a.q = -1;
    else {
      a.q = static_cast<long>(r.integer(6));
      if (a.q < 0) r.fail("quantization q must be >= 0 (or '-' for none)");
      if (a.q > (1L << 40)) r.fail("quantization q " + std::to_string(a.q) + " is larger than 2^40");
    }
    a.face = static_cast<int>(r.index(7, t.mesh_faces > 0 ? t.mesh_faces : (1LL << 40), "face"));
    a.uv = {r.real(8), r.real(9)};
    a.dir = static_cast<int>(r.index(10, 4, "direction"));
    long long np = r.integer(11);
    if (np < 0) r.fail("negative path length");
    if (np > static_cast<long long>(r.tokens().size()) - 12)
      r.fail("the arc says " + std::to_string(np) + " halfedges but lists " + std::to_string(r.tokens().size() - 12));
    r.expect_count(12 + np);
    for (long long j = 0; j < np; ++j)
      a.path.push_back(static_cast<int>(r.index(12 + j, t.mesh_faces > 0 ? 3LL * t.mesh_faces : (1LL << 40), "halfedge")));
  }
  long np = read_section_count(r, "patches");
  t.patches.resize(np);
  for (long i = 0; i < np; ++i) {
    next_record(r, i, "patches");
    lines.patch.push_back(r.line_number());
    TPatch& p = t.patches[i];
    r.expect_at_least(3);
    p.width = r.real(1);
    p.height = r.real(2);
    size_t k = 3;
    for (int s = 0; s < 4; ++s) {
      long long n = r.integer(k++);
      if (n < 1) r.fail("patch side " + std::to_string(s) + " needs at least one half-arc");
      for (long long j = 0; j < n; ++j, ++k) {
        if (k >= r.tokens().size()) r.fail("patch record ends early");
        std::string_view tok = r.tokens()[k];
        if (tok.size() < 2 || (tok[0] != '+' && tok[0] != '-')) r.fail("half-arc '" + std::string(tok) + "' must be +ARC or -ARC");
        long long a;
        if (!parse_int(tok.substr(1), a) || a < 0 || a >= na) r.fail("half-arc '" + std::string(tok) + "': arc out of range");
        p.sides[s].push_back({static_cast<int>(a), tok[0] == '+'});
      }
    }
    if (k != r.tokens().size()) r.fail("extra fields after the fourth side");
  }
  read_end_line(r);
  check_tmesh(t, &lines, file_name);
  return t;
}

}  // namespace tmq
