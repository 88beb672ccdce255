// A small software rasteriser with a depth buffer: Gouraud-shaded triangles,
// thick depth-tested lines (with a depth bias so that curves lying on a surface
// stay visible), filled discs with an outline, and 5x7 bitmap text drawn on top.
// Coordinates are pixels (x right, y down), depth z larger = closer to the eye.
#pragma once
#include <string>
#include <vector>

#include "formats/geometry.h"
#include "tools/metrics/image.h"

namespace tmq {

struct ScreenVertex {
  Vec3 p;     // x, y in pixels; z depth (larger = closer)
  Rgb colour;
};

class Canvas {
 public:
  Canvas(int width, int height, Rgb background);

  int width() const { return image_.width; }
  int height() const { return image_.height; }

  // Fills the triangle (either orientation) where it is closer than what is
  // there; colour and depth interpolated linearly. Returns the pixels written.
  long triangle(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c, int id = -1);

  // The id of the triangle that won the depth test at each pixel (-1: none).
  int id_at(int x, int y) const { return id_[static_cast<size_t>(y) * image_.width + x]; }
  // Sets mask[y * width + x] = 1 for the pixels line() would paint.
  void mark_line(Vec3 a, Vec3 b, double radius, double bias, std::vector<char>& mask) const;
  Image& mutable_image() { return image_; }

  // A line of the given radius (pixels): pixels within `radius` of the segment
  // whose depth plus `bias` is at least the stored depth are painted (and the
  // depth buffer is not changed, so lines never hide the surface behind them).
  void line(Vec3 a, Vec3 b, Rgb colour, double radius, double bias);

  // A disc of `radius` pixels with an outline of `outline` pixels, depth-tested
  // at its centre (plus bias); drawn over everything when `always_on_top`.
  void disc(Vec3 centre, double radius, Rgb fill, Rgb outline_colour, double outline, double bias,
            bool always_on_top = false);

  // Bitmap text (5x7 glyphs, `scale` pixels per glyph pixel), top-left at x, y,
  // no depth test. Letters are drawn upper-case; digits, blanks, . , : ; = - + ( )
  // / # % _ < > ' and the UTF-8 degree sign and alpha are known; others print '?'.
  void text(int x, int y, const std::string& s, int scale, Rgb colour);
  static int text_width(const std::string& s, int scale);  // pixels
  static int text_height(int scale) { return 7 * scale; }

  // A filled axis-aligned rectangle without depth test (legend swatches, frames).
  void rect(int x0, int y0, int x1, int y1, Rgb colour);

  const Image& image() const { return image_; }

 private:
  Image image_;
  std::vector<float> depth_;
  std::vector<int> id_;
  float depth_at(int x, int y) const { return depth_[static_cast<size_t>(y) * image_.width + x]; }
  float& depth_at(int x, int y) { return depth_[static_cast<size_t>(y) * image_.width + x]; }
};

}  // namespace tmq
