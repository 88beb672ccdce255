// Off-screen rendering of a scene (a shaded triangle surface with a colour per
// triangle, polylines lying on it, disc markers, a caption and a legend) into an
// RGB image, with the framing camera of camera.h and the rasteriser of raster.h.
// No display, no GPU: the same scene and options give the same pixels.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "formats/geometry.h"
#include "tools/metrics/camera.h"
#include "tools/metrics/image.h"

namespace tmq {

struct ScenePolyline {
  std::vector<Vec3> points;
  Rgb colour;
  double width = 2;  // pixels of the final image
};

struct SceneMarker {
  Vec3 at;
  Rgb fill;
  double radius = 6;  // pixels of the final image
};

struct LegendEntry {
  Rgb colour;
  std::string text;
  bool line = false;  // a line swatch instead of a disc
};

struct Scene {
  std::vector<Vec3> positions;
  std::vector<std::array<int, 3>> triangles;
  std::vector<Rgb> triangle_colour;     // per triangle; empty: all light grey
  std::vector<ScenePolyline> polylines;
  std::vector<SceneMarker> markers;
  std::vector<std::string> caption;     // lines of text, top left
  std::vector<LegendEntry> legend;      // bottom left
  // Colour the visible surface by the regions the polylines cut it into (per
  // pixel: connected pixels not covered by a curve, on the same or adjacent
  // triangles), adjacent regions in different palette colours; triangle_colour
  // is then ignored. For patches smaller than the mesh's triangles.
  bool colour_regions = false;
};

struct RenderOptions {
  ViewOptions view;
  int supersample = 3;           // anti-aliasing: render at this factor, then box-filter
  Rgb background{1, 1, 1};
  double crease_angle = 35;      // degrees: normals are smoothed across edges flatter than this
  double line_scale = 1;         // multiplies every polyline width and marker radius
  bool show_text = true;         // caption and legend
};

// What the renderer did (for tests and --verbose).
struct RenderStats {
  long surface_pixels = 0;  // supersampled pixels written by triangles
  int triangles = 0, polylines = 0, markers = 0;
  int regions = 0;          // with colour_regions
};

// Throws UsageError for a size below 16 x 16 or above 16384 x 16384, or a
// supersampling factor outside 1..8.
Image render_scene(const Scene& scene, const RenderOptions& options, RenderStats* stats = nullptr);

// A palette colour for index i that differs from its neighbours (patch colouring).
Rgb palette_colour(int i);
// Greedy colouring of a graph given as adjacency lists: adjacent items get
// different palette indices whenever the palette allows (deterministic).
std::vector<int> colour_graph(const std::vector<std::vector<int>>& adjacency);

// Colour of a cone / boundary-corner marker by valence.
Rgb valence_colour(int valence, bool boundary);

}  // namespace tmq
