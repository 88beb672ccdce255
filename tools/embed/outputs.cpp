#include "tools/embed/outputs.h"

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

}  // namespace tmq::embed
