#include "tools/metrics/render.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "formats/errors.h"
#include "tools/metrics/raster.h"

namespace tmq {

Rgb palette_colour(int i) {
  // Twelve light, well separated colours (patches), then variations of them.
  static const Rgb base[12] = {
      {0.99, 0.75, 0.44}, {0.55, 0.78, 0.93}, {0.70, 0.87, 0.54}, {0.98, 0.60, 0.60},
      {0.80, 0.70, 0.93}, {0.99, 0.90, 0.50}, {0.55, 0.85, 0.80}, {0.93, 0.68, 0.85},
      {0.75, 0.80, 0.55}, {0.98, 0.80, 0.70}, {0.65, 0.70, 0.95}, {0.85, 0.85, 0.85}};
  const int k = ((i % 12) + 12) % 12;
  const int round = (i / 12) % 3;
  const double f = round == 0 ? 1.0 : round == 1 ? 0.88 : 0.94;
  return f * base[k];
}

std::vector<int> colour_graph(const std::vector<std::vector<int>>& adj) {
  const int n = static_cast<int>(adj.size());
  std::vector<int> colour(n, -1);
  for (int v = 0; v < n; ++v) {
    std::set<int> used;
    for (int w : adj[v])
      if (w >= 0 && w < n && colour[w] >= 0) used.insert(colour[w]);
    // Start the search at a rotating offset so that the palette is used evenly.
    int c = -1;
    for (int k = 0; k < 12 && c < 0; ++k)
      if (!used.count((v + k) % 12)) c = (v + k) % 12;
    for (int k = 12; c < 0; ++k)
      if (!used.count(k)) c = k;
    colour[v] = c;
  }
  return colour;
}

Rgb valence_colour(int valence, bool boundary) {
  if (boundary) return valence <= 1 ? Rgb{0.10, 0.65, 0.20} : valence == 3 ? Rgb{0.95, 0.55, 0.05} : Rgb{0.55, 0.35, 0.10};
  switch (valence) {
    case 1: return {0.0, 0.75, 0.85};
    case 2: return {0.20, 0.80, 0.30};
    case 3: return {0.10, 0.30, 0.95};
    case 5: return {0.90, 0.10, 0.10};
    case 6: return {0.85, 0.10, 0.80};
    default: return valence < 3 ? Rgb{0.0, 0.6, 0.6} : Rgb{0.45, 0.0, 0.45};
  }
}

namespace {

// Per-pixel regions of the surface cut by the scene's polylines; recolours the
// canvas (which holds the shading of a white surface). Returns the count.
int colour_regions(Canvas& canvas, const Scene& sc, const Camera& cam, double bias, double width_scale) {
  const int W = canvas.width(), H = canvas.height();
  std::vector<char> curve(static_cast<size_t>(W) * H, 0);
  for (const ScenePolyline& pl : sc.polylines) {
    const double r = 0.5 * pl.width * width_scale;
    for (size_t i = 0; i + 1 < pl.points.size(); ++i)
      canvas.mark_line(cam.project(pl.points[i]), cam.project(pl.points[i + 1]), r, bias, curve);
  }
  auto adjacent_faces = [&](int f, int g) {
    if (f == g) return true;
    for (int a : sc.triangles[f])
      for (int b : sc.triangles[g])
        if (a == b) return true;
    return false;
  };
  std::vector<int> label(static_cast<size_t>(W) * H, -1);
  std::vector<int> stack;
  int n = 0;
  for (int start = 0; start < W * H; ++start) {
    if (label[start] >= 0 || curve[start] || canvas.id_at(start % W, start / W) < 0) continue;
    label[start] = n;
    stack.push_back(start);
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      const int x = p % W, y = p / W, f = canvas.id_at(x, y);
      const int nb[4][2] = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
      for (const auto& q : nb) {
        if (q[0] < 0 || q[1] < 0 || q[0] >= W || q[1] >= H) continue;
        const int i = q[1] * W + q[0];
        if (label[i] >= 0 || curve[i]) continue;
        const int g = canvas.id_at(q[0], q[1]);
        if (g < 0 || !adjacent_faces(f, g)) continue;
        label[i] = n;
        stack.push_back(i);
      }
    }
    ++n;
  }
  // Regions facing each other across a curve (scan rows and columns).
  std::vector<std::set<int>> adj(n);
  const int max_gap = static_cast<int>(std::ceil(4 * width_scale)) + 4;
  auto scan = [&](int count, int length, auto index) {
    for (int c = 0; c < count; ++c) {
      int last = -1, gap = 0;
      for (int k = 0; k < length; ++k) {
        const int i = index(c, k);
        if (curve[i]) {
          ++gap;
          continue;
        }
        const int l = label[i];
        if (l >= 0) {
          if (last >= 0 && l != last && gap > 0 && gap <= max_gap) adj[l].insert(last), adj[last].insert(l);
          last = l;
        } else last = -1;
        gap = 0;
      }
    }
  };
  scan(H, W, [&](int y, int x) { return y * W + x; });
  scan(W, H, [&](int x, int y) { return y * W + x; });
  std::vector<std::vector<int>> graph(n);
  for (int r = 0; r < n; ++r) graph[r].assign(adj[r].begin(), adj[r].end());
  const std::vector<int> colour = colour_graph(graph);
  Image& img = canvas.mutable_image();
  for (int i = 0; i < W * H; ++i) {
    if (label[i] < 0) continue;
    const Rgb c = palette_colour(colour[label[i]]);
    const Rgb shade = img.get(i % W, i / W);
    img.set(i % W, i / W, {c.r * shade.r, c.g * shade.g, c.b * shade.b});
  }
  return n;
}

}  // namespace

Image render_scene(const Scene& sc, const RenderOptions& opt, RenderStats* stats) {
  const ViewOptions& vo = opt.view;
  if (vo.width < 16 || vo.height < 16 || vo.width > 16384 || vo.height > 16384)
    throw UsageError("image size " + std::to_string(vo.width) + "x" + std::to_string(vo.height) +
                     " out of range (16 .. 16384 per side)");
  if (opt.supersample < 1 || opt.supersample > 8) throw UsageError("supersampling factor must be in 1..8");
  const int ss = opt.supersample;
  // Frame the surface (or, without one, the curves and markers).
  std::vector<Vec3> frame;
  if (!sc.triangles.empty()) {
    std::vector<char> used(sc.positions.size(), 0);
    for (const auto& t : sc.triangles)
      for (int v : t) used[v] = 1;
    for (size_t i = 0; i < sc.positions.size(); ++i)
      if (used[i]) frame.push_back(sc.positions[i]);
  } else {
    for (const auto& pl : sc.polylines) frame.insert(frame.end(), pl.points.begin(), pl.points.end());
    for (const auto& m : sc.markers) frame.push_back(m.at);
  }
  const Camera cam = frame_points(frame, vo, ss);
  Canvas canvas(vo.width * ss, vo.height * ss, opt.background);
  RenderStats st;

  // Per-corner normals: face normals averaged over the faces around the vertex
  // whose normal is within the crease angle of this face's.
  const size_t nt = sc.triangles.size();
  std::vector<Vec3> fn(nt);
  for (size_t f = 0; f < nt; ++f) {
    const auto& t = sc.triangles[f];
    fn[f] = normalized(cross(sc.positions[t[1]] - sc.positions[t[0]], sc.positions[t[2]] - sc.positions[t[0]]));
  }
  std::vector<std::vector<int>> vf(sc.positions.size());
  for (size_t f = 0; f < nt; ++f)
    for (int v : sc.triangles[f]) vf[v].push_back(static_cast<int>(f));
  const double cos_crease = std::cos(opt.crease_angle * M_PI / 180);
  const Vec3 light = normalized(cam.back + 0.35 * cam.up + 0.25 * cam.right);
  const Vec3 half_way = normalized(light + cam.back);  // of the specular highlight
  for (size_t f = 0; f < nt; ++f) {
    const auto& t = sc.triangles[f];
    const Rgb base = sc.colour_regions           ? Rgb{1, 1, 1}
                     : sc.triangle_colour.empty() ? Rgb{0.80, 0.80, 0.80}
                                                  : sc.triangle_colour[f];
    ScreenVertex sv[3];
    for (int k = 0; k < 3; ++k) {
      Vec3 n{};
      for (int g : vf[t[k]]) {
        // Consistent orientation is not assumed: a neighbour facing the other way counts flipped.
        const double c = dot(fn[g], fn[f]);
        if (std::abs(c) >= cos_crease) n = n + (c >= 0 ? 1.0 : -1.0) * fn[g];
      }
      n = normalized(n);
      if (norm(n) == 0) n = fn[f];
      const double diffuse = std::abs(dot(n, light));
      // Two-sided Lambert with a little ambient light; a faint specular highlight.
      const double spec = std::pow(std::abs(dot(n, half_way)), 40.0);
      const double s = 0.32 + 0.68 * diffuse;
      sv[k].p = cam.project(sc.positions[t[k]]);
      sv[k].colour = s * base + (0.12 * spec) * Rgb{1, 1, 1};
    }
    st.surface_pixels += canvas.triangle(sv[0], sv[1], sv[2], static_cast<int>(f));
  }
  st.triangles = static_cast<int>(nt);

  // Curves and markers lie on the surface: depth-test them with a bias.
  const double bias = 0.006 * cam.diagonal;
  if (sc.colour_regions) st.regions = colour_regions(canvas, sc, cam, bias, opt.line_scale * ss);
  for (const ScenePolyline& pl : sc.polylines) {
    const double r = 0.5 * pl.width * opt.line_scale * ss;
    for (size_t i = 0; i + 1 < pl.points.size(); ++i)
      canvas.line(cam.project(pl.points[i]), cam.project(pl.points[i + 1]), pl.colour, r, bias);
    if (pl.points.size() == 1) canvas.line(cam.project(pl.points[0]), cam.project(pl.points[0]), pl.colour, r, bias);
  }
  st.polylines = static_cast<int>(sc.polylines.size());
  for (const SceneMarker& m : sc.markers) {
    const double r = m.radius * opt.line_scale * ss;
    canvas.disc(cam.project(m.at), r, m.fill, Rgb{0.05, 0.05, 0.05}, std::max(1.0, 0.22 * r), 2 * bias);
  }
  st.markers = static_cast<int>(sc.markers.size());

  if (opt.show_text) {
    const int scale = std::max(1, static_cast<int>(std::lround(std::min(vo.width, vo.height) / 420.0))) * ss;
    const int pad = 4 * scale;
    int y = pad;
    // Caption lines wrap at blanks to fit the image width.
    const int room = canvas.width() - 2 * pad;
    std::vector<std::string> lines;
    for (const std::string& line : sc.caption) {
      std::string cur;
      size_t i = 0;
      while (i <= line.size()) {
        size_t j = line.find(' ', i);
        if (j == std::string::npos) j = line.size();
        const std::string word = line.substr(i, j - i);
        const std::string trial = cur.empty() ? word : cur + " " + word;
        if (!cur.empty() && Canvas::text_width(trial, scale) > room) {
          lines.push_back(cur);
          cur = word;
        } else cur = trial;
        i = j + 1;
      }
      if (!cur.empty()) lines.push_back(cur);
    }
    for (const std::string& line : lines) {
      canvas.text(pad, y, line, scale, Rgb{0.1, 0.1, 0.1});
      y += Canvas::text_height(scale) + 3 * scale;
    }
    int ly = canvas.height() - pad - static_cast<int>(sc.legend.size()) * (Canvas::text_height(scale) + 4 * scale);
    for (const LegendEntry& e : sc.legend) {
      const int cy = ly + Canvas::text_height(scale) / 2;
      if (e.line) {
        canvas.rect(pad, cy - scale, pad + 8 * scale, cy + scale, e.colour);
      } else {
        canvas.disc(Vec3{pad + 4.0 * scale, static_cast<double>(cy), 0}, 3.2 * scale, e.colour, Rgb{0.05, 0.05, 0.05},
                    0.8 * scale, 0, true);
      }
      canvas.text(pad + 12 * scale, ly, e.text, scale, Rgb{0.1, 0.1, 0.1});
      ly += Canvas::text_height(scale) + 4 * scale;
    }
  }
  if (stats) *stats = st;
  return downsample(canvas.image(), ss);
}

}  // namespace tmq
