#include "tools/metrics/raster.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace tmq {

Canvas::Canvas(int w, int h, Rgb background)
    : image_(w, h, background),
      depth_(static_cast<size_t>(w) * h, -std::numeric_limits<float>::infinity()),
      id_(static_cast<size_t>(w) * h, -1) {}

long Canvas::triangle(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c, int id) {
  const double area = (b.p.x - a.p.x) * (c.p.y - a.p.y) - (b.p.y - a.p.y) * (c.p.x - a.p.x);
  if (!(std::abs(area) > 0) || !std::isfinite(area)) return 0;
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min({a.p.x, b.p.x, c.p.x}))));
  const int x1 = std::min(width() - 1, static_cast<int>(std::ceil(std::max({a.p.x, b.p.x, c.p.x}))));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min({a.p.y, b.p.y, c.p.y}))));
  const int y1 = std::min(height() - 1, static_cast<int>(std::ceil(std::max({a.p.y, b.p.y, c.p.y}))));
  long written = 0;
  const double inv = 1.0 / area;
  for (int y = y0; y <= y1; ++y) {
    const double py = y + 0.5;
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5;
      // Barycentric coordinates (the sign of area makes both orientations work).
      const double wa = ((b.p.x - px) * (c.p.y - py) - (b.p.y - py) * (c.p.x - px)) * inv;
      const double wb = ((c.p.x - px) * (a.p.y - py) - (c.p.y - py) * (a.p.x - px)) * inv;
      const double wc = 1 - wa - wb;
      if (wa < 0 || wb < 0 || wc < 0) continue;
      const double z = wa * a.p.z + wb * b.p.z + wc * c.p.z;
      float& d = depth_at(x, y);
      if (z <= d) continue;
      d = static_cast<float>(z);
      id_[static_cast<size_t>(y) * image_.width + x] = id;
      image_.set(x, y, wa * a.colour + wb * b.colour + wc * c.colour);
      ++written;
    }
  }
  return written;
}

namespace {
// Calls paint(x, y) for the pixels of a thick depth-tested segment.
template <class DepthAt, class Paint>
void thick_segment(int width, int height, Vec3 a, Vec3 b, double radius, double bias, DepthAt depth_at, Paint paint) {
  if (!std::isfinite(a.x + a.y + b.x + b.y)) return;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  const int x0 = std::max(0, static_cast<int>(std::floor(std::min(a.x, b.x) - radius)));
  const int x1 = std::min(width - 1, static_cast<int>(std::ceil(std::max(a.x, b.x) + radius)));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::min(a.y, b.y) - radius)));
  const int y1 = std::min(height - 1, static_cast<int>(std::ceil(std::max(a.y, b.y) + radius)));
  const double r2 = radius * radius;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double px = x + 0.5 - a.x, py = y + 0.5 - a.y;
      double t = len2 > 0 ? (px * dx + py * dy) / len2 : 0;
      t = std::clamp(t, 0.0, 1.0);
      const double ex = px - t * dx, ey = py - t * dy;
      if (ex * ex + ey * ey > r2) continue;
      const double z = a.z + t * (b.z - a.z);
      if (z + bias < depth_at(x, y)) continue;
      paint(x, y);
    }
}
}  // namespace

void Canvas::mark_line(Vec3 a, Vec3 b, double radius, double bias, std::vector<char>& mask) const {
  thick_segment(width(), height(), a, b, radius, bias, [&](int x, int y) { return depth_at(x, y); },
                [&](int x, int y) { mask[static_cast<size_t>(y) * width() + x] = 1; });
}

void Canvas::line(Vec3 a, Vec3 b, Rgb colour, double radius, double bias) {
  thick_segment(width(), height(), a, b, radius, bias, [&](int x, int y) { return depth_at(x, y); },
                [&](int x, int y) { image_.set(x, y, colour); });
}

void Canvas::disc(Vec3 c, double radius, Rgb fill, Rgb outline_colour, double outline, double bias, bool on_top) {
  if (!std::isfinite(c.x + c.y)) return;
  if (!on_top) {
    const int cx = static_cast<int>(std::floor(c.x)), cy = static_cast<int>(std::floor(c.y));
    if (cx >= 0 && cy >= 0 && cx < width() && cy < height() && c.z + bias < depth_at(cx, cy)) return;
  }
  const double R = radius + outline;
  const int x0 = std::max(0, static_cast<int>(std::floor(c.x - R))), x1 = std::min(width() - 1, static_cast<int>(std::ceil(c.x + R)));
  const int y0 = std::max(0, static_cast<int>(std::floor(c.y - R))), y1 = std::min(height() - 1, static_cast<int>(std::ceil(c.y + R)));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double ex = x + 0.5 - c.x, ey = y + 0.5 - c.y;
      const double r = std::sqrt(ex * ex + ey * ey);
      if (r > R) continue;
      image_.set(x, y, r <= radius ? fill : outline_colour);
    }
}

void Canvas::rect(int x0, int y0, int x1, int y1, Rgb colour) {
  for (int y = std::max(0, y0); y <= std::min(height() - 1, y1); ++y)
    for (int x = std::max(0, x0); x <= std::min(width() - 1, x1); ++x) image_.set(x, y, colour);
}

namespace {

// 5x7 glyphs, one byte per row (bit 4 = leftmost pixel).
using Glyph = std::array<unsigned char, 7>;

const Glyph* glyph_for(unsigned code) {
  static const Glyph digits[10] = {
      {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}, {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E},
      {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}, {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E},
      {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}, {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E},
      {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}, {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08},
      {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}, {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}};
  static const Glyph letters[26] = {
      {0x0E, 0x11, 0x11, 0x11, 0x1F, 0x11, 0x11}, {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E},
      {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E}, {0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C},
      {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}, {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10},
      {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F}, {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11},
      {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}, {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C},
      {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}, {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F},
      {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11}, {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11},
      {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}, {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10},
      {0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D}, {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11},
      {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}, {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04},
      {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}, {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04},
      {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A}, {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11},
      {0x11, 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04}, {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F}};
  static const Glyph blank{0, 0, 0, 0, 0, 0, 0}, dot{0, 0, 0, 0, 0, 0x0C, 0x0C}, comma{0, 0, 0, 0, 0x0C, 0x04, 0x08},
      colon{0, 0x0C, 0x0C, 0, 0x0C, 0x0C, 0}, semicolon{0, 0x0C, 0x0C, 0, 0x0C, 0x04, 0x08},
      equals{0, 0, 0x1F, 0, 0x1F, 0, 0}, minus{0, 0, 0, 0x1F, 0, 0, 0}, plus{0, 0x04, 0x04, 0x1F, 0x04, 0x04, 0},
      lpar{0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02}, rpar{0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08},
      slash{0, 0x01, 0x02, 0x04, 0x08, 0x10, 0}, hash{0x0A, 0x0A, 0x1F, 0x0A, 0x1F, 0x0A, 0x0A},
      percent{0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03}, underscore{0, 0, 0, 0, 0, 0, 0x1F},
      less{0x02, 0x04, 0x08, 0x10, 0x08, 0x04, 0x02}, greater{0x08, 0x04, 0x02, 0x01, 0x02, 0x04, 0x08},
      quote{0x04, 0x04, 0x08, 0, 0, 0, 0}, degree{0x0C, 0x12, 0x12, 0x0C, 0, 0, 0},
      alpha{0, 0, 0x0D, 0x12, 0x12, 0x12, 0x0D}, question{0x0E, 0x11, 0x01, 0x02, 0x04, 0, 0x04};
  if (code >= '0' && code <= '9') return &digits[code - '0'];
  if (code >= 'A' && code <= 'Z') return &letters[code - 'A'];
  if (code >= 'a' && code <= 'z') return &letters[code - 'a'];
  switch (code) {
    case ' ': return &blank;
    case '.': return &dot;
    case ',': return &comma;
    case ':': return &colon;
    case ';': return &semicolon;
    case '=': return &equals;
    case '-': return &minus;
    case '+': return &plus;
    case '(': return &lpar;
    case ')': return &rpar;
    case '/': return &slash;
    case '#': return &hash;
    case '%': return &percent;
    case '_': return &underscore;
    case '<': return &less;
    case '>': return &greater;
    case '\'': return &quote;
    case 0xB0: return &degree;  // U+00B0
    case 0x3B1: return &alpha;  // U+03B1
    default: return &question;
  }
}

// Decodes UTF-8 (only what glyph_for knows needs more than one byte).
std::vector<unsigned> code_points(const std::string& s) {
  std::vector<unsigned> out;
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      out.push_back(c);
      ++i;
    } else if ((c & 0xE0) == 0xC0 && i + 1 < s.size()) {
      out.push_back((c & 0x1Fu) << 6 | (static_cast<unsigned char>(s[i + 1]) & 0x3Fu));
      i += 2;
    } else {
      out.push_back('?');
      ++i;
      while (i < s.size() && (static_cast<unsigned char>(s[i]) & 0xC0) == 0x80) ++i;
    }
  }
  return out;
}

}  // namespace

int Canvas::text_width(const std::string& s, int scale) {
  const size_t n = code_points(s).size();
  return n == 0 ? 0 : static_cast<int>(n) * 6 * scale - scale;
}

void Canvas::text(int x, int y, const std::string& s, int scale, Rgb colour) {
  int pen = x;
  for (unsigned cp : code_points(s)) {
    const Glyph& g = *glyph_for(cp);
    for (int row = 0; row < 7; ++row)
      for (int col = 0; col < 5; ++col)
        if (g[row] & (0x10 >> col)) rect(pen + col * scale, y + row * scale, pen + col * scale + scale - 1, y + row * scale + scale - 1, colour);
    pen += 6 * scale;
  }
}

}  // namespace tmq
