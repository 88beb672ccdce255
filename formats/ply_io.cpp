#include "formats/ply_io.h"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "formats/errors.h"
#include "formats/text_io.h"

namespace tmq {

namespace {

enum class PlyType { i8, u8, i16, u16, i32, u32, f32, f64 };

bool parse_type(std::string_view s, PlyType& t) {
  if (s == "char" || s == "int8") t = PlyType::i8;
  else if (s == "uchar" || s == "uint8") t = PlyType::u8;
  else if (s == "short" || s == "int16") t = PlyType::i16;
  else if (s == "ushort" || s == "uint16") t = PlyType::u16;
  else if (s == "int" || s == "int32") t = PlyType::i32;
  else if (s == "uint" || s == "uint32") t = PlyType::u32;
  else if (s == "float" || s == "float32") t = PlyType::f32;
  else if (s == "double" || s == "float64") t = PlyType::f64;
  else return false;
  return true;
}

size_t type_size(PlyType t) {
  switch (t) {
    case PlyType::i8: case PlyType::u8: return 1;
    case PlyType::i16: case PlyType::u16: return 2;
    case PlyType::i32: case PlyType::u32: case PlyType::f32: return 4;
    default: return 8;
  }
}

struct Property {
  std::string name;
  bool is_list = false;
  PlyType count_type = PlyType::u8;
  PlyType type = PlyType::f32;
};

struct Element {
  std::string name;
  long long count = 0;
  std::vector<Property> props;
};

class BinaryCursor {
 public:
  BinaryCursor(const std::string& b, size_t pos, bool big, const std::string& file)
      : b_(b), pos_(pos), big_(big), file_(file) {}
  size_t pos() const { return pos_; }
  double read(PlyType t) {
    size_t n = type_size(t);
    if (pos_ + n > b_.size()) throw ParseError("unexpected end of binary PLY data", file_);
    unsigned char buf[8];
    std::memcpy(buf, b_.data() + pos_, n);
    pos_ += n;
    if (big_)
      for (size_t i = 0; i < n / 2; ++i) std::swap(buf[i], buf[n - 1 - i]);
    switch (t) {
      case PlyType::i8: { int8_t v; std::memcpy(&v, buf, 1); return v; }
      case PlyType::u8: { uint8_t v; std::memcpy(&v, buf, 1); return v; }
      case PlyType::i16: { int16_t v; std::memcpy(&v, buf, 2); return v; }
      case PlyType::u16: { uint16_t v; std::memcpy(&v, buf, 2); return v; }
      case PlyType::i32: { int32_t v; std::memcpy(&v, buf, 4); return v; }
      case PlyType::u32: { uint32_t v; std::memcpy(&v, buf, 4); return v; }
      case PlyType::f32: { float v; std::memcpy(&v, buf, 4); return v; }
      default: { double v; std::memcpy(&v, buf, 8); return v; }
    }
  }
 private:
  const std::string& b_;
  size_t pos_;
  bool big_;
  const std::string& file_;
};

}  // namespace

TriMesh read_ply(const std::string& bytes, const std::string& file_name) {
  TriMesh m;
  m.source = file_name;
  // --- header
  size_t hdr_end = bytes.find("end_header");
  if (bytes.rfind("ply", 0) != 0 || hdr_end == std::string::npos)
    throw ParseError("not a PLY file (expected 'ply' on the first line and an 'end_header' line)",
                     file_name, 1);
  size_t data_start = bytes.find('\n', hdr_end);
  data_start = data_start == std::string::npos ? bytes.size() : data_start + 1;
  LineReader hdr(bytes.substr(0, data_start), file_name);
  std::string format;
  std::vector<Element> elements;
  long header_lines = 0;
  while (hdr.next()) {
    const auto& t = hdr.tokens();
    header_lines = hdr.line_number();
    if (t[0] == "ply" || t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "end_header") break;
    if (t[0] == "format") {
      hdr.expect_at_least(3);
      format = std::string(t[1]);
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        hdr.fail("unknown PLY format '" + format + "'");
    } else if (t[0] == "element") {
      hdr.expect_count(3);
      Element e;
      e.name = std::string(t[1]);
      e.count = hdr.integer(2);
      if (e.count < 0) hdr.fail("negative element count");
      elements.push_back(e);
    } else if (t[0] == "property") {
      if (elements.empty()) hdr.fail("property before any element");
      Property p;
      if (t.size() >= 2 && t[1] == "list") {
        hdr.expect_count(5);
        p.is_list = true;
        if (!parse_type(t[2], p.count_type) || !parse_type(t[3], p.type))
          hdr.fail("unknown PLY property type");
        p.name = std::string(t[4]);
      } else {
        hdr.expect_count(3);
        if (!parse_type(t[1], p.type)) hdr.fail("unknown PLY property type '" + std::string(t[1]) + "'");
        p.name = std::string(t[2]);
      }
      elements.back().props.push_back(p);
    } else {
      hdr.fail("unknown PLY header line '" + std::string(t[0]) + "'");
    }
  }
  if (format.empty()) throw ParseError("PLY header has no 'format' line", file_name);
  const Element* ve = nullptr;
  const Element* fe = nullptr;
  for (const auto& e : elements) {
    if (e.name == "vertex") ve = &e;
    if (e.name == "face") fe = &e;
  }
  if (!ve) throw ParseError("PLY file has no 'vertex' element", file_name);
  int ix = -1, iy = -1, iz = -1, ifl = -1;
  for (size_t i = 0; i < ve->props.size(); ++i) {
    const auto& p = ve->props[i];
    if (p.is_list) continue;
    if (p.name == "x") ix = static_cast<int>(i);
    if (p.name == "y") iy = static_cast<int>(i);
    if (p.name == "z") iz = static_cast<int>(i);
  }
  if (ix < 0 || iy < 0 || iz < 0) throw ParseError("PLY vertex element lacks x, y or z", file_name);
  if (fe)
    for (size_t i = 0; i < fe->props.size(); ++i)
      if (fe->props[i].is_list && (fe->props[i].name == "vertex_indices" || fe->props[i].name == "vertex_index"))
        ifl = static_cast<int>(i);
  if (fe && ifl < 0) throw ParseError("PLY face element lacks a vertex_indices list", file_name);

  auto store_face = [&](const std::vector<double>& idx, long long f, long line) {
    if (idx.size() != 3)
      throw TopologyError("not a triangle mesh: face " + std::to_string(f) + " has " +
                              std::to_string(idx.size()) +
                              " corners (only triangles are accepted; triangulate the mesh first)",
                          file_name, line);
    std::array<int, 3> face{};
    for (int k = 0; k < 3; ++k) {
      double v = idx[k];
      if (!(v >= 0 && v < static_cast<double>(ve->count)) || v != std::floor(v))
        throw ParseError("face " + std::to_string(f) + ": vertex index " + format_double(v) +
                             " out of range [0, " + std::to_string(ve->count) + ")",
                         file_name, line);
      face[k] = static_cast<int>(v);
    }
    m.faces.push_back(face);
    m.face_line.push_back(line);
  };
  auto store_vertex = [&](const std::vector<double>& vals, long long i, long line) {
    Vec3 p{vals[ix], vals[iy], vals[iz]};
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw ParseError("vertex " + std::to_string(i) + " has a non-finite coordinate", file_name, line);
    m.positions.push_back(p);
  };

  if (format == "ascii") {
    LineReader in(bytes, file_name);
    while (in.line_number() < header_lines && in.next()) {
    }
    for (const auto& e : elements) {
      for (long long i = 0; i < e.count; ++i) {
        if (!in.next())
          throw ParseError("file ends inside element '" + e.name + "' (" + std::to_string(i) +
                               " of " + std::to_string(e.count) + " read)",
                           file_name);
        size_t pos = 0;
        std::vector<double> vals;
        std::vector<double> list;
        for (size_t pi = 0; pi < e.props.size(); ++pi) {
          const auto& p = e.props[pi];
          if (p.is_list) {
            long long n = in.integer(pos++);
            if (n < 0) in.fail("negative list length");
            std::vector<double> l;
            for (long long k = 0; k < n; ++k) {
              if (pos >= in.tokens().size()) in.fail("line too short for its list");
              double v;
              if (!parse_double(in.tokens()[pos], v)) in.fail("'" + std::string(in.tokens()[pos]) + "' is not a number");
              l.push_back(v);
              ++pos;
            }
            if (static_cast<int>(pi) == ifl && &e == fe) list = l;
            vals.push_back(0);
          } else {
            if (pos >= in.tokens().size()) in.fail("line too short: expected property '" + p.name + "'");
            double v;
            if (!parse_double(in.tokens()[pos], v)) in.fail("'" + std::string(in.tokens()[pos]) + "' is not a number");
            vals.push_back(v);
            ++pos;
          }
        }
        if (&e == ve) store_vertex(vals, i, in.line_number());
        else if (&e == fe) store_face(list, i, in.line_number());
      }
    }
    if (in.next()) in.fail("a record after the elements the header announces (is a count in the header right?)");
  } else {
    BinaryCursor cur(bytes, data_start, format == "binary_big_endian", file_name);
    for (const auto& e : elements) {
      for (long long i = 0; i < e.count; ++i) {
        std::vector<double> vals, list;
        for (size_t pi = 0; pi < e.props.size(); ++pi) {
          const auto& p = e.props[pi];
          if (p.is_list) {
            double n = cur.read(p.count_type);
            if (n < 0) throw ParseError("negative list length in element '" + e.name + "'", file_name);
            std::vector<double> l;
            for (long long k = 0; k < static_cast<long long>(n); ++k) l.push_back(cur.read(p.type));
            if (static_cast<int>(pi) == ifl && &e == fe) list = l;
            vals.push_back(0);
          } else {
            vals.push_back(cur.read(p.type));
          }
        }
        if (&e == ve) store_vertex(vals, i, 0);
        else if (&e == fe) store_face(list, i, 0);
      }
    }
    if (bytes.find_first_not_of(" \t\r\n", cur.pos()) != std::string::npos)
      throw ParseError(std::to_string(bytes.size() - cur.pos()) +
                           " bytes after the elements the header announces (is a count in the header right?)",
                       file_name);
  }
  return m;
}

}  // namespace tmq
