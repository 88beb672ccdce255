#include "tools/metrics/picture.h"

#include <algorithm>
#include <map>
#include <set>

#include "formats/text_io.h"
#include "tools/metrics/tmesh_curves.h"

namespace tmq {

namespace {

const Rgb kDark{0.08, 0.08, 0.10};
const Rgb kTraceBlue{0.10, 0.20, 0.55};
const Rgb kZeroRed{0.85, 0.10, 0.10};
const Rgb kGrey{0.82, 0.82, 0.82};

void add_valence_legend(Scene& sc, const std::map<std::pair<bool, int>, int>& present) {
  for (const auto& [key, count] : present) {
    const bool boundary = key.first;
    const int val = key.second;
    sc.legend.push_back({valence_colour(val, boundary),
                         std::string(boundary ? "corner" : "cone") + " valence " + std::to_string(val) + " (" +
                             std::to_string(count) + ")",
                         false});
  }
}

long parse_patch_group(const std::string& g) {
  long long id;
  if (g.rfind("patch_", 0) == 0 && parse_int(g.substr(6), id) && id >= 0) return static_cast<long>(id);
  return -1;
}

}  // namespace

Scene layout_scene(const Layout& L, const PolygonMesh* quads, const TriMesh* surface, const PictureOptions& opt) {
  Scene sc;
  // Patch colours: adjacent patches (sharing an arc) differ.
  const int P = static_cast<int>(L.patches.size());
  std::vector<std::vector<int>> arc_patches(L.arcs.size());
  for (int p = 0; p < P; ++p)
    for (const auto& side : L.patches[p].sides)
      for (const LayoutHalfArc& h : side) arc_patches[h.arc].push_back(p);
  std::vector<std::set<int>> adj_set(P);
  for (const auto& ps : arc_patches)
    for (int a : ps)
      for (int b : ps)
        if (a != b) adj_set[a].insert(b);
  std::vector<std::vector<int>> adj(P);
  for (int p = 0; p < P; ++p) adj[p].assign(adj_set[p].begin(), adj_set[p].end());
  const std::vector<int> colour = colour_graph(adj);

  if (quads && !quads->faces.empty()) {
    sc.positions = quads->positions;
    std::vector<long> group_patch(quads->groups.size());
    for (size_t g = 0; g < quads->groups.size(); ++g) group_patch[g] = parse_patch_group(quads->groups[g]);
    for (size_t f = 0; f < quads->faces.size(); ++f) {
      const auto& face = quads->faces[f];
      const int g = quads->face_group[f];
      const long patch = g >= 0 ? group_patch[g] : -1;
      const Rgb c = patch >= 0 && patch < P ? palette_colour(colour[patch]) : kGrey;
      for (size_t k = 1; k + 1 < face.size(); ++k) {
        sc.triangles.push_back({face[0], face[k], face[k + 1]});
        sc.triangle_colour.push_back(c);
      }
      if (opt.quad_edges) {
        ScenePolyline pl;
        for (int v : face) pl.points.push_back(quads->positions[v]);
        pl.points.push_back(quads->positions[face[0]]);
        pl.colour = Rgb{0.45, 0.45, 0.45};
        pl.width = 0.8;
        sc.polylines.push_back(std::move(pl));
      }
    }
  } else if (surface) {
    sc.positions = surface->positions;
    sc.triangles = surface->faces;
    sc.colour_regions = true;  // patches may be smaller than triangles: cut per pixel
  }
  for (const LayoutArc& a : L.arcs) {
    ScenePolyline pl;
    for (const SurfacePoint& p : a.polyline) pl.points.push_back(p.x);
    pl.colour = kDark;
    pl.width = opt.curve_width;
    sc.polylines.push_back(std::move(pl));
  }
  std::map<std::pair<bool, int>, int> present;
  for (const LayoutNode& n : L.nodes) {
    if (n.kind != LayoutNodeKind::cone && n.kind != LayoutNodeKind::corner) continue;
    const bool boundary = n.kind == LayoutNodeKind::corner;
    if (boundary && n.valence == 1) continue;  // convex corners: the curves show them
    sc.markers.push_back({n.at.x, valence_colour(n.valence, boundary), opt.marker_radius});
    ++present[{boundary, n.valence}];
  }
  if (!opt.title.empty()) sc.caption.push_back(opt.title);
  sc.caption.push_back("alpha " + format_double(L.alpha) + "\xC2\xB0  #P " + std::to_string(P) + "  d_max " +
                       [&] {
                         char b[32];
                         std::snprintf(b, sizeof b, "%.1f", L.d_max());
                         return std::string(b);
                       }() +
                       "\xC2\xB0");
  add_valence_legend(sc, present);
  sc.legend.push_back({kDark, "separatrices", true});
  return sc;
}

Scene tmesh_scene(const TMesh& t, const SeamlessMesh& mesh, const PictureOptions& opt) {
  Scene sc;
  sc.positions = mesh.mesh.positions;
  sc.triangles = mesh.mesh.faces;
  sc.triangle_colour.assign(sc.triangles.size(), Rgb{0.86, 0.86, 0.84});
  const std::vector<std::vector<Vec3>> curves = tmesh_arc_polylines(mesh, t);
  const bool q = t.quantized();
  long zero = 0;
  for (size_t a = 0; a < t.arcs.size(); ++a) {
    ScenePolyline pl;
    pl.points = curves[a];
    const TraceKind kind = t.traces[t.arcs[a].trace].kind;
    pl.colour = kind == TraceKind::motorcycle ? kTraceBlue : kDark;
    pl.width = kind == TraceKind::motorcycle ? 0.75 * opt.curve_width : opt.curve_width;
    if (q && t.arcs[a].q == 0) pl.colour = kZeroRed, ++zero;
    sc.polylines.push_back(std::move(pl));
  }
  std::map<std::pair<bool, int>, int> present;
  long tj = 0;
  std::vector<SceneMarker> singular;  // drawn last, over the T-junction dots
  for (const TNode& n : t.nodes) {
    if (n.face < 0 || n.face >= mesh.num_faces()) continue;
    const Vec3 x = surface_position(mesh, n.face, n.bary);
    if (n.kind == NodeKind::cone || (n.kind == NodeKind::corner && n.valence != 1)) {
      const bool boundary = n.kind == NodeKind::corner;
      singular.push_back({x, valence_colour(n.valence, boundary), opt.marker_radius});
      ++present[{boundary, n.valence}];
    } else if (n.kind == NodeKind::tjunction && opt.tjunctions) {
      sc.markers.push_back({x, Rgb{0.95, 0.85, 0.10}, 0.45 * opt.marker_radius});
      ++tj;
    }
  }
  sc.markers.insert(sc.markers.end(), singular.begin(), singular.end());
  if (!opt.title.empty()) sc.caption.push_back(opt.title);
  sc.caption.push_back("T-mesh alpha " + format_double(t.alpha) + "\xC2\xB0  " + std::to_string(t.traces.size()) +
                       " traces  " + std::to_string(t.arcs.size()) + " arcs  " + std::to_string(t.patches.size()) +
                       " patches");
  add_valence_legend(sc, present);
  sc.legend.push_back({kTraceBlue, "motorcycle arcs", true});
  if (q) sc.legend.push_back({kZeroRed, "arcs with q = 0 (" + std::to_string(zero) + ")", true});
  if (tj) sc.legend.push_back({Rgb{0.95, 0.85, 0.10}, "T-junctions (" + std::to_string(tj) + ")", false});
  return sc;
}

}  // namespace tmq
