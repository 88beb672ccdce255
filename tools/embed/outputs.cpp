#include "tools/embed/outputs.h"

#include <cmath>
#include <ostream>

#include "formats/text_io.h"

namespace tmq::embed {

void write_curves_obj(std::ostream& o, const Layout& l) {
  auto D = format_double;
  o << "# tmq-embed layout curves: " << l.arcs.size() << " arcs, " << l.nodes.size() << " nodes\n";
  for (const LayoutNode& n : l.nodes) o << "v " << D(n.at.x.x) << " " << D(n.at.x.y) << " " << D(n.at.x.z) << "\n";
  long next = static_cast<long>(l.nodes.size()) + 1;
  std::vector<long> first(l.arcs.size());
  for (size_t a = 0; a < l.arcs.size(); ++a) {
    first[a] = next;
    const auto& pl = l.arcs[a].polyline;
    for (size_t i = 1; i + 1 < pl.size(); ++i, ++next) o << "v " << D(pl[i].x.x) << " " << D(pl[i].x.y) << " " << D(pl[i].x.z) << "\n";
  }
  for (size_t a = 0; a < l.arcs.size(); ++a) {
    const LayoutArc& arc = l.arcs[a];
    o << "g arc_" << a << "\nl " << arc.from + 1;
    for (size_t i = 1; i + 1 < arc.polyline.size(); ++i) o << " " << first[a] + static_cast<long>(i) - 1;
    o << " " << arc.to + 1 << "\n";
  }
}

std::array<int, 3> patch_colour(int p) {
  // golden-ratio hue steps, fixed saturation/value: neighbours differ
  const double h = std::fmod(0.13 + 0.6180339887498949 * p, 1.0) * 6;
  const int i = static_cast<int>(h);
  const double f = h - i, v = 0.92, s = 0.55;
  const double a = v * (1 - s), b = v * (1 - s * f), c = v * (1 - s * (1 - f));
  double r, g, bl;
  switch (i % 6) {
    case 0: r = v, g = c, bl = a; break;
    case 1: r = b, g = v, bl = a; break;
    case 2: r = a, g = v, bl = c; break;
    case 3: r = a, g = b, bl = v; break;
    case 4: r = c, g = a, bl = v; break;
    default: r = v, g = a, bl = b; break;
  }
  return {static_cast<int>(std::lround(255 * r)), static_cast<int>(std::lround(255 * g)), static_cast<int>(std::lround(255 * bl))};
}

void write_quads_obj(std::ostream& o, const QuadMesh& q) {
  auto D = format_double;
  o << "# tmq-embed layout-aligned quad mesh: " << q.positions.size() << " vertices, " << q.quads.size() << " quads\n";
  for (const Vec3& x : q.positions) o << "v " << D(x.x) << " " << D(x.y) << " " << D(x.z) << "\n";
  int cur = -1;
  for (size_t i = 0; i < q.quads.size(); ++i) {
    if (q.quad_patch[i] != cur) cur = q.quad_patch[i], o << "g patch_" << cur << "\n";
    const auto& f = q.quads[i];
    o << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << " " << f[3] + 1 << "\n";
  }
}

void write_split_ply(std::ostream& o, const SplitMesh& s) {
  auto D = format_double;
  o << "ply\nformat ascii 1.0\ncomment tmq-embed: the input mesh split along the layout, one colour per patch\n"
    << "element vertex " << s.mesh.positions.size() << "\nproperty double x\nproperty double y\nproperty double z\n"
    << "element face " << s.mesh.faces.size() << "\nproperty list uchar int vertex_indices\n"
    << "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty int patch\nend_header\n";
  for (const Vec3& x : s.mesh.positions) o << D(x.x) << " " << D(x.y) << " " << D(x.z) << "\n";
  for (size_t f = 0; f < s.mesh.faces.size(); ++f) {
    const auto& v = s.mesh.faces[f];
    const auto c = patch_colour(s.face_patch[f]);
    o << "3 " << v[0] << " " << v[1] << " " << v[2] << " " << c[0] << " " << c[1] << " " << c[2] << " " << s.face_patch[f] << "\n";
  }
}

}  // namespace tmq::embed
