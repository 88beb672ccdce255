#include "tools/metrics/image.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstring>
#include <ostream>
#include <set>

#include "formats/errors.h"
#include "formats/text_io.h"

namespace tmq {

Rgb parse_colour(const std::string& text) {
  std::string s = text;
  if (!s.empty() && s[0] == '#') s = s.substr(1);
  auto hex = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  if (s.size() != 6) throw UsageError("colour '" + text + "' must be #RRGGBB (six hex digits)");
  int v[6];
  for (int i = 0; i < 6; ++i) {
    v[i] = hex(s[i]);
    if (v[i] < 0) throw UsageError("colour '" + text + "' must be #RRGGBB (six hex digits)");
  }
  return {(v[0] * 16 + v[1]) / 255.0, (v[2] * 16 + v[3]) / 255.0, (v[4] * 16 + v[5]) / 255.0};
}

namespace {
std::uint8_t to_byte(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return static_cast<std::uint8_t>(std::lround(c * 255.0));
}
}  // namespace

Image::Image(int w, int h, Rgb fill) : width(w), height(h), rgb(static_cast<size_t>(w) * h * 3) {
  const std::uint8_t r = to_byte(fill.r), g = to_byte(fill.g), b = to_byte(fill.b);
  for (size_t i = 0; i < rgb.size(); i += 3) rgb[i] = r, rgb[i + 1] = g, rgb[i + 2] = b;
}

void Image::set(int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= width || y >= height) return;
  const size_t i = (static_cast<size_t>(y) * width + x) * 3;
  rgb[i] = to_byte(c.r), rgb[i + 1] = to_byte(c.g), rgb[i + 2] = to_byte(c.b);
}

Rgb Image::get(int x, int y) const {
  const size_t i = (static_cast<size_t>(y) * width + x) * 3;
  return {rgb[i] / 255.0, rgb[i + 1] / 255.0, rgb[i + 2] / 255.0};
}

Image downsample(const Image& big, int f) {
  if (f <= 1) return big;
  Image small;
  small.width = big.width / f;
  small.height = big.height / f;
  small.rgb.assign(static_cast<size_t>(small.width) * small.height * 3, 0);
  for (int y = 0; y < small.height; ++y)
    for (int x = 0; x < small.width; ++x)
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int j = 0; j < f; ++j)
          for (int i = 0; i < f; ++i) sum += big.rgb[((static_cast<size_t>(y) * f + j) * big.width + x * f + i) * 3 + c];
        small.rgb[(static_cast<size_t>(y) * small.width + x) * 3 + c] =
            static_cast<std::uint8_t>((sum + f * f / 2) / (f * f));
      }
  return small;
}

// --- libpng, with setjmp error handling kept in functions without C++ objects
// whose destructors a longjmp would skip.
namespace {

struct PngBuffer {
  std::vector<std::uint8_t>* out = nullptr;  // writing
  const std::uint8_t* in = nullptr;          // reading
  size_t in_size = 0, in_pos = 0;
  char error[256] = {0};
};

void png_error_fn(png_structp png, png_const_charp msg) {
  auto* b = static_cast<PngBuffer*>(png_get_error_ptr(png));
  std::snprintf(b->error, sizeof b->error, "%s", msg);
  png_longjmp(png, 1);
}
void png_warning_fn(png_structp, png_const_charp) {}

void png_write_fn(png_structp png, png_bytep data, png_size_t n) {
  auto* b = static_cast<PngBuffer*>(png_get_io_ptr(png));
  b->out->insert(b->out->end(), data, data + n);
}
void png_flush_fn(png_structp) {}

void png_read_fn(png_structp png, png_bytep data, png_size_t n) {
  auto* b = static_cast<PngBuffer*>(png_get_io_ptr(png));
  if (b->in_pos + n > b->in_size) png_error(png, "file ends early (truncated PNG)");
  std::memcpy(data, b->in + b->in_pos, n);
  b->in_pos += n;
}

// Returns false with buf.error set on failure.
bool encode_png(const Image& img, PngBuffer& buf, png_bytep* rows) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &buf, png_error_fn, png_warning_fn);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &buf, png_write_fn, png_flush_fn);
  png_set_IHDR(png, info, img.width, img.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

struct DecodedHeader {
  png_uint_32 width = 0, height = 0;
};

// The largest image read_png_file decodes (a header can claim 4G x 4G).
constexpr double kMaxPngPixels = 100e6;

// libpng reports errors by longjmp back into this function, so its frame holds
// no C++ object: the pixels and row pointers belong to the caller.
bool decode_png_rows(PngBuffer& buf, std::vector<std::uint8_t>& pixels, std::vector<png_bytep>& rows,
                DecodedHeader& hdr) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &buf, png_error_fn, png_warning_fn);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, &buf, png_read_fn);
  png_read_info(png, info);
  if (static_cast<double>(png_get_image_width(png, info)) * png_get_image_height(png, info) > kMaxPngPixels)
    png_error(png, "the image is larger than 100 megapixels");
  png_set_strip_16(png);
  png_set_palette_to_rgb(png);
  png_set_expand_gray_1_2_4_to_8(png);
  png_set_gray_to_rgb(png);
  png_color_16 white{0, 255, 255, 255, 255};
  png_set_background(png, &white, PNG_BACKGROUND_GAMMA_SCREEN, 0, 1.0);
  png_read_update_info(png, info);
  hdr.width = png_get_image_width(png, info);
  hdr.height = png_get_image_height(png, info);
  const size_t rowbytes = png_get_rowbytes(png, info);
  if (rowbytes != hdr.width * 3) png_error(png, "unsupported PNG colour layout");
  pixels.resize(rowbytes * hdr.height);
  rows.resize(hdr.height);
  for (png_uint_32 y = 0; y < hdr.height; ++y) rows[y] = pixels.data() + y * rowbytes;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

}  // namespace

void write_png(std::ostream& out, const Image& img) {
  if (img.width <= 0 || img.height <= 0) throw UsageError("cannot write an empty image");
  std::vector<std::uint8_t> bytes;
  PngBuffer buf;
  buf.out = &bytes;
  std::vector<png_bytep> rows(img.height);
  std::vector<std::uint8_t> copy = img.rgb;
  for (int y = 0; y < img.height; ++y) rows[y] = copy.data() + static_cast<size_t>(y) * img.width * 3;
  if (!encode_png(img, buf, rows.data())) throw Error(ExitCode::internal, std::string("libpng: ") + buf.error);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

void write_png_file(const std::string& path, const Image& image) {
  write_text_atomically(path, [&](std::ostream& o) { write_png(o, image); });
}

Image read_png_file(const std::string& path) { return decode_png(read_text_file(path), path); }

Image decode_png(const std::string& data, const std::string& path) {
  if (data.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(data.data()), 0, 8) != 0)
    throw ParseError("not a PNG file (bad signature)", path);
  PngBuffer buf;
  buf.in = reinterpret_cast<const std::uint8_t*>(data.data());
  buf.in_size = data.size();
  std::vector<std::uint8_t> pixels;
  std::vector<png_bytep> rows;
  DecodedHeader hdr;
  if (!decode_png_rows(buf, pixels, rows, hdr)) throw ParseError(std::string("broken PNG: ") + buf.error, path);
  Image img;
  img.width = static_cast<int>(hdr.width);
  img.height = static_cast<int>(hdr.height);
  img.rgb = std::move(pixels);
  return img;
}

ImageStats image_stats(const Image& img) {
  ImageStats s;
  s.width = img.width;
  s.height = img.height;
  if (img.width <= 0 || img.height <= 0) return s;
  const int r0 = img.rgb[0], g0 = img.rgb[1], b0 = img.rgb[2];
  s.background = img.get(0, 0);
  std::set<std::uint32_t> colours;
  double sum = 0, sum2 = 0;
  const size_t n = static_cast<size_t>(img.width) * img.height;
  for (size_t i = 0; i < n; ++i) {
    const int r = img.rgb[3 * i], g = img.rgb[3 * i + 1], b = img.rgb[3 * i + 2];
    if (std::abs(r - r0) > 8 || std::abs(g - g0) > 8 || std::abs(b - b0) > 8) ++s.non_background;
    colours.insert(static_cast<std::uint32_t>(r) << 16 | static_cast<std::uint32_t>(g) << 8 | static_cast<std::uint32_t>(b));
    const double y = (0.2126 * r + 0.7152 * g + 0.0722 * b) / 255.0;
    sum += y;
    sum2 += y * y;
  }
  s.distinct_colours = static_cast<long>(colours.size());
  s.non_background_fraction = static_cast<double>(s.non_background) / static_cast<double>(n);
  s.luminance_mean = sum / static_cast<double>(n);
  s.luminance_stddev = std::sqrt(std::max(0.0, sum2 / static_cast<double>(n) - s.luminance_mean * s.luminance_mean));
  return s;
}

void write_image_stats_text(std::ostream& o, const std::string& file, const ImageStats& s) {
  auto hex = [](double c) {
    char b[4];
    std::snprintf(b, sizeof b, "%02x", static_cast<int>(std::lround(c * 255)));
    return std::string(b);
  };
  char frac[32], mean[32], sd[32];
  std::snprintf(frac, sizeof frac, "%.4f", s.non_background_fraction);
  std::snprintf(mean, sizeof mean, "%.4f", s.luminance_mean);
  std::snprintf(sd, sizeof sd, "%.4f", s.luminance_stddev);
  o << "file                  " << file << "\n";
  o << "size                  " << s.width << " x " << s.height << "\n";
  o << "background            #" << hex(s.background.r) << hex(s.background.g) << hex(s.background.b)
    << " (top-left pixel)\n";
  o << "non-background        " << s.non_background << " pixels (" << frac << ")\n";
  o << "distinct colours      " << s.distinct_colours << "\n";
  o << "luminance             mean " << mean << ", stddev " << sd << "\n";
}

}  // namespace tmq
