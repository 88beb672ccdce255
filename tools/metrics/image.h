// An 8-bit RGB image, its PNG encoding (libpng) and the pixel statistics the
// tests and `tmq-metrics image` use to tell a picture from a blank one.
#pragma once
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace tmq {

struct Rgb {
  double r = 0, g = 0, b = 0;  // each in [0, 1]
  friend Rgb operator*(double s, Rgb c) { return {s * c.r, s * c.g, s * c.b}; }
  friend Rgb operator+(Rgb a, Rgb b) { return {a.r + b.r, a.g + b.g, a.b + b.b}; }
};

// #RRGGBB (or RRGGBB); throws UsageError for anything else.
Rgb parse_colour(const std::string& text);

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3, row-major from the top row

  Image() = default;
  Image(int w, int h, Rgb fill);
  void set(int x, int y, Rgb c);  // clamps c to [0, 1]; ignores pixels outside
  Rgb get(int x, int y) const;
};

// Box-filter downsampling by an integer factor (supersampling anti-aliasing).
Image downsample(const Image& big, int factor);

// PNG (8-bit RGB, no interlace, no time chunk: the same image gives the same
// bytes). Writing to a path is atomic (write_text_atomically); "-" = stdout.
void write_png(std::ostream& out, const Image& image);
void write_png_file(const std::string& path, const Image& image);
// Reads any PNG libpng understands, converted to 8-bit RGB (alpha dropped onto
// white). Throws IoError / ParseError naming the file.
Image read_png_file(const std::string& path);
// The same for the bytes of a PNG file; `name` is the file named in errors.
Image decode_png(const std::string& data, const std::string& name);

// Pixel statistics: how much of the picture differs from its background.
struct ImageStats {
  int width = 0, height = 0;
  Rgb background;              // the colour of the top-left pixel
  long non_background = 0;     // pixels differing from it (any channel by > 8/255)
  double non_background_fraction = 0;
  long distinct_colours = 0;   // exact distinct RGB triples
  double luminance_mean = 0, luminance_stddev = 0;  // in [0, 1]
};
ImageStats image_stats(const Image& image);
void write_image_stats_text(std::ostream& out, const std::string& file, const ImageStats& s);

}  // namespace tmq
