#include "formats/layout.h"

#include <cmath>
#include <ostream>

#include "formats/errors.h"
#include "formats/text_io.h"

namespace tmq {

const char* to_string(LayoutNodeKind k) {
  switch (k) {
    case LayoutNodeKind::cone: return "cone";
    case LayoutNodeKind::corner: return "corner";
    case LayoutNodeKind::crossing: return "crossing";
    case LayoutNodeKind::boundary: return "boundary";
  }
  return "?";
}

const char* to_string(SeparatrixKind k) {
  switch (k) {
    case SeparatrixKind::interior: return "interior";
    case SeparatrixKind::to_boundary: return "to_boundary";
    case SeparatrixKind::boundary: return "boundary";
  }
  return "?";
}

double Layout::d_max() const {
  double m = 0;
  for (const LayoutSeparatrix& s : separatrices) m = std::max(m, s.d);
  return m;
}

double Layout::d_mean() const {
  double sum = 0;
  int n = 0;
  for (const LayoutSeparatrix& s : separatrices)
    if (s.kind == SeparatrixKind::interior) sum += s.d, ++n;
  return n ? sum / n : 0;
}

namespace {

int half_from(const Layout& l, LayoutHalfArc h) { return h.forward ? l.arcs[h.arc].from : l.arcs[h.arc].to; }
int half_to(const Layout& l, LayoutHalfArc h) { return h.forward ? l.arcs[h.arc].to : l.arcs[h.arc].from; }

void write_point(std::ostream& o, const SurfacePoint& p) {
  auto D = format_double;
  o << p.face << " " << D(p.bary[0]) << " " << D(p.bary[1]) << " " << D(p.bary[2]) << " " << D(p.x.x) << " "
    << D(p.x.y) << " " << D(p.x.z);
}

SurfacePoint read_point(const LineReader& r, size_t k, int faces) {
  SurfacePoint p;
  p.face = static_cast<int>(r.index(k, faces > 0 ? faces : (1LL << 40), "face"));
  p.bary = {r.real(k + 1), r.real(k + 2), r.real(k + 3)};
  p.x = {r.real(k + 4), r.real(k + 5), r.real(k + 6)};
  return p;
}

}  // namespace

void check_layout(const Layout& l) {
  auto fail = [](const std::string& m) { throw AlgorithmError("layout invariant broken: " + m); };
  const int N = static_cast<int>(l.nodes.size());
  const int A = static_cast<int>(l.arcs.size());
  const int S = static_cast<int>(l.separatrices.size());
  for (int i = 0; i < N; ++i) {
    const LayoutNode& n = l.nodes[i];
    if ((n.kind == LayoutNodeKind::cone || n.kind == LayoutNodeKind::corner) && n.vertex < 0)
      fail("node " + std::to_string(i) + " is a " + to_string(n.kind) + " without a mesh vertex");
  }
  std::vector<int> owner(A, -1);
  for (int s = 0; s < S; ++s) {
    const LayoutSeparatrix& sp = l.separatrices[s];
    const std::string si = "separatrix " + std::to_string(s);
    if (sp.from < 0 || sp.from >= N || sp.to < 0 || sp.to >= N) fail(si + ": end node out of range");
    if (sp.arcs.empty()) fail(si + " has no arcs");
    int at = sp.from;
    for (int a : sp.arcs) {
      if (a < 0 || a >= A) fail(si + ": arc " + std::to_string(a) + " out of range");
      if (owner[a] >= 0) fail("arc " + std::to_string(a) + " listed by two separatrices");
      owner[a] = s;
      if (l.arcs[a].separatrix != s) fail("arc " + std::to_string(a) + " does not name " + si);
      if (l.arcs[a].from != at) fail(si + ": arc " + std::to_string(a) + " does not start where the previous ends");
      at = l.arcs[a].to;
    }
    if (at != sp.to) fail(si + ": its arcs do not end at its end node");
    if (!(sp.d >= 0 && sp.d <= 90)) fail(si + ": deviation d out of [0, 90] degrees");
  }
  for (int a = 0; a < A; ++a) {
    const LayoutArc& arc = l.arcs[a];
    if (owner[a] < 0) fail("arc " + std::to_string(a) + " belongs to no separatrix");
    if (arc.from < 0 || arc.from >= N || arc.to < 0 || arc.to >= N) fail("arc " + std::to_string(a) + ": node out of range");
    if (arc.length < 1) fail("arc " + std::to_string(a) + " has quantized length < 1");
  }
  std::vector<char> fwd(A, 0), bwd(A, 0);
  for (size_t p = 0; p < l.patches.size(); ++p) {
    const LayoutPatch& P = l.patches[p];
    const std::string pi = "patch " + std::to_string(p);
    if (P.width < 1 || P.height < 1) fail(pi + ": W x H must be at least 1 x 1");
    for (int s = 0; s < 4; ++s) {
      if (P.sides[s].empty()) fail(pi + ": side " + std::to_string(s) + " is empty");
      if (P.corners[s] < 0 || P.corners[s] >= N) fail(pi + ": corner node out of range");
      int at = P.corners[s];
      long len = 0;
      for (const LayoutHalfArc& h : P.sides[s]) {
        if (h.arc < 0 || h.arc >= A) fail(pi + ": arc out of range");
        char& used = h.forward ? fwd[h.arc] : bwd[h.arc];
        if (used) fail(pi + ": half-arc " + std::string(h.forward ? "+" : "-") + std::to_string(h.arc) + " used twice");
        used = 1;
        if (half_from(l, h) != at) fail(pi + ": side " + std::to_string(s) + " is not connected at arc " + std::to_string(h.arc));
        at = half_to(l, h);
        len += l.arcs[h.arc].length;
      }
      if (at != P.corners[(s + 1) % 4]) fail(pi + ": side " + std::to_string(s) + " does not end at the next corner");
      if (len != (s % 2 == 0 ? P.width : P.height))
        fail(pi + ": side " + std::to_string(s) + " has quantized length " + std::to_string(len) + ", not " +
             std::to_string(s % 2 == 0 ? P.width : P.height));
    }
  }
}

void write_layout(std::ostream& o, const Layout& l) {
  auto D = format_double;
  o << "layout 1\n";
  o << "# tmq conforming quad layout. Format: formats/FORMATS.md, section Layout.\n";
  o << "tmesh " << (l.tmesh.empty() ? "-" : l.tmesh) << "\n";
  o << "input " << (l.input.empty() ? "-" : l.input) << "\n";
  o << "mesh " << l.mesh_vertices << " " << l.mesh_faces << "\n";
  o << "alpha " << D(l.alpha) << "\n";
  o << "# d_max " << D(l.d_max()) << " d_mean " << D(l.d_mean()) << "\n";
  o << "nodes " << l.nodes.size() << "\n";
  o << "# id kind valence vertex face b0 b1 b2 x y z\n";
  for (size_t i = 0; i < l.nodes.size(); ++i) {
    const LayoutNode& n = l.nodes[i];
    o << i << " " << to_string(n.kind) << " " << n.valence << " " << n.vertex << " ";
    write_point(o, n.at);
    o << "\n";
  }
  o << "separatrices " << l.separatrices.size() << "\n";
  o << "# id kind from to d du dv n_arcs arcs...\n";
  for (size_t i = 0; i < l.separatrices.size(); ++i) {
    const LayoutSeparatrix& s = l.separatrices[i];
    o << i << " " << to_string(s.kind) << " " << s.from << " " << s.to << " " << D(s.d) << " " << D(s.displacement.u)
      << " " << D(s.displacement.v) << " " << s.arcs.size();
    for (int a : s.arcs) o << " " << a;
    o << "\n";
  }
  o << "arcs " << l.arcs.size() << "\n";
  o << "# id from to separatrix length n_points then per point: face b0 b1 b2 x y z\n";
  for (size_t i = 0; i < l.arcs.size(); ++i) {
    const LayoutArc& a = l.arcs[i];
    o << i << " " << a.from << " " << a.to << " " << a.separatrix << " " << a.length << " " << a.polyline.size();
    for (const SurfacePoint& p : a.polyline) {
      o << "  ";
      write_point(o, p);
    }
    o << "\n";
  }
  o << "patches " << l.patches.size() << "\n";
  o << "# id W H c0 c1 c2 c3 then per side 0..3: n half-arcs (+arc forward, -arc backward)\n";
  for (size_t i = 0; i < l.patches.size(); ++i) {
    const LayoutPatch& p = l.patches[i];
    o << i << " " << p.width << " " << p.height;
    for (int c : p.corners) o << " " << c;
    for (int s = 0; s < 4; ++s) {
      o << "  " << p.sides[s].size();
      for (const LayoutHalfArc& h : p.sides[s]) o << " " << (h.forward ? '+' : '-') << h.arc;
    }
    o << "\n";
  }
  o << "end\n";
}

Layout read_layout(const std::string& text, const std::string& file_name) {
  LineReader r(text, file_name);
  Layout l;
  read_magic_line(r, "layout", "layout");
  next_keyword_line(r, "tmesh", 2);
  l.tmesh = std::string(r.tokens()[1]);
  next_keyword_line(r, "input", 2);
  l.input = std::string(r.tokens()[1]);
  next_keyword_line(r, "mesh", 3);
  l.mesh_vertices = static_cast<int>(r.integer(1));
  l.mesh_faces = static_cast<int>(r.integer(2));
  next_keyword_line(r, "alpha", 2);
  l.alpha = r.real(1);
  if (!(l.alpha > 0 && l.alpha <= 45)) r.fail("alpha must be in (0, 45] degrees");
  const int F = l.mesh_faces;

  long nn = read_section_count(r, "nodes");
  l.nodes.resize(nn);
  for (long i = 0; i < nn; ++i) {
    next_record(r, i, "nodes");
    r.expect_count(11);
    LayoutNode& n = l.nodes[i];
    n.kind = read_kind(r, 1, {LayoutNodeKind::cone, LayoutNodeKind::corner, LayoutNodeKind::crossing, LayoutNodeKind::boundary},
                       "node kind");
    n.valence = static_cast<int>(r.integer(2));
    n.vertex = static_cast<int>(r.integer(3));
    if (n.vertex < -1 || (l.mesh_vertices > 0 && n.vertex >= l.mesh_vertices)) r.fail("vertex out of range");
    n.at = read_point(r, 4, F);
  }
  long ns = read_section_count(r, "separatrices");
  l.separatrices.resize(ns);
  for (long i = 0; i < ns; ++i) {
    next_record(r, i, "separatrices");
    r.expect_at_least(8);
    LayoutSeparatrix& s = l.separatrices[i];
    s.kind = read_kind(r, 1, {SeparatrixKind::interior, SeparatrixKind::to_boundary, SeparatrixKind::boundary},
                       "separatrix kind");
    s.from = static_cast<int>(r.index(2, nn, "node"));
    s.to = static_cast<int>(r.index(3, nn, "node"));
    s.d = r.real(4);
    s.displacement = {r.real(5), r.real(6)};
    long long na = r.integer(7);
    if (na < 1) r.fail("a separatrix has at least one arc");
    r.expect_count(8 + na);
    for (long long j = 0; j < na; ++j) s.arcs.push_back(static_cast<int>(r.integer(8 + j)));
  }
  long na = read_section_count(r, "arcs");
  l.arcs.resize(na);
  for (long i = 0; i < na; ++i) {
    next_record(r, i, "arcs");
    r.expect_at_least(6);
    LayoutArc& a = l.arcs[i];
    a.from = static_cast<int>(r.index(1, nn, "node"));
    a.to = static_cast<int>(r.index(2, nn, "node"));
    a.separatrix = static_cast<int>(r.index(3, ns, "separatrix"));
    a.length = static_cast<long>(r.integer(4));
    long long np = r.integer(5);
    if (np < 0) r.fail("negative point count");
    r.expect_count(6 + 7 * np);
    for (long long j = 0; j < np; ++j) a.polyline.push_back(read_point(r, 6 + 7 * j, F));
  }
  long np = read_section_count(r, "patches");
  l.patches.resize(np);
  for (long i = 0; i < np; ++i) {
    next_record(r, i, "patches");
    r.expect_at_least(7);
    LayoutPatch& p = l.patches[i];
    p.width = static_cast<long>(r.integer(1));
    p.height = static_cast<long>(r.integer(2));
    for (int c = 0; c < 4; ++c) p.corners[c] = static_cast<int>(r.index(3 + c, nn, "node"));
    size_t k = 7;
    for (int s = 0; s < 4; ++s) {
      if (k >= r.tokens().size()) r.fail("patch record ends early");
      long long n = r.integer(k++);
      if (n < 1) r.fail("patch side " + std::to_string(s) + " needs at least one half-arc");
      for (long long j = 0; j < n; ++j, ++k) {
        if (k >= r.tokens().size()) r.fail("patch record ends early");
        std::string_view tok = r.tokens()[k];
        long long a;
        if (tok.size() < 2 || (tok[0] != '+' && tok[0] != '-') || !parse_int(tok.substr(1), a) || a < 0 || a >= na)
          r.fail("half-arc '" + std::string(tok) + "' must be +ARC or -ARC with an arc in range");
        p.sides[s].push_back({static_cast<int>(a), tok[0] == '+'});
      }
    }
    if (k != r.tokens().size()) r.fail("extra fields after the fourth side");
  }
  read_end_line(r);
  try {
    check_layout(l);
  } catch (const AlgorithmError& e) {
    throw ParseError(e.what(), file_name);
  }
  return l;
}

}  // namespace tmq
