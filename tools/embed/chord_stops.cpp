#include "tools/embed/chord_stops.h"

#include "formats/predicates.h"
#include "tools/embed/node_points.h"

namespace tmq::embed {

std::vector<size_t> chord_waypoints(Vec2 start, const std::optional<Vec2>& end, const std::vector<Vec2>& dev,
                                    Vec2 start_dir, Vec2 end_dir) {
  std::vector<size_t> kept;
  auto between = [](Vec2 a, Vec2 b, Vec2 c) { return orient2d(a, b, c) == 0 && dot(b - a, c - b) > 0; };
  for (size_t i = 0; i <= dev.size(); ++i) {
    Vec2 next;
    if (i < dev.size()) next = dev[i];
    else if (end) next = *end;
    else break;  // to the boundary: its last piece starts at its last grid point
    while (!kept.empty() && between(kept.size() > 1 ? dev[kept[kept.size() - 2]] : start, dev[kept.back()], next))
      kept.pop_back();
    if (i < dev.size()) kept.push_back(i);
  }
  size_t first = 0;
  while (first + 1 < kept.size() && is_steep(start_dir, dev[kept[first]] - start)) ++first;
  kept.erase(kept.begin(), kept.begin() + static_cast<long>(first));
  if (end)
    while (kept.size() > 1 && is_steep(end_dir, *end - dev[kept.back()])) kept.pop_back();
  return kept;
}

}  // namespace tmq::embed
