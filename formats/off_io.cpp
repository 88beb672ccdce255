#include "formats/off_io.h"

#include <limits>
#include <ostream>

#include "formats/errors.h"
#include "formats/text_io.h"

namespace tmq {

namespace {
// OFF header keywords: [ST][C][N][4][n]OFF; we accept ST, C, N prefixes
// (3D only: 4OFF / nOFF are refused as not 3-dimensional).
bool is_off_keyword(std::string_view k, bool& st, bool& c, bool& n) {
  st = c = n = false;
  if (k.size() < 3 || k.substr(k.size() - 3) != "OFF") return false;
  std::string_view p = k.substr(0, k.size() - 3);
  if (p.rfind("ST", 0) == 0) { st = true; p.remove_prefix(2); }
  if (!p.empty() && p[0] == 'C') { c = true; p.remove_prefix(1); }
  if (!p.empty() && p[0] == 'N') { n = true; p.remove_prefix(1); }
  return p.empty();
}
}  // namespace

bool looks_like_off(const std::string& text) {
  LineReader in(text.substr(0, std::min<size_t>(text.size(), 4096)), "");
  if (!in.next()) return false;
  bool a, b, c;
  return is_off_keyword(in.tokens()[0], a, b, c);
}

TriMesh read_off(const std::string& text, const std::string& file_name) {
  TriMesh m;
  m.source = file_name;
  LineReader in(text, file_name);
  if (!in.next()) throw ParseError("empty file: expected an OFF header", file_name);
  bool st, col, nor;
  if (!is_off_keyword(in.tokens()[0], st, col, nor))
    in.fail("expected the OFF header keyword (OFF, COFF, NOFF, STOFF, ...), found '" +
            std::string(in.tokens()[0]) + "'");
  size_t first = 1;
  if (in.tokens().size() == 1) {
    if (!in.next()) throw ParseError("missing the counts line \"#V #F #E\"", file_name);
    first = 0;
  }
  if (in.tokens().size() < first + 2) in.fail("expected the counts \"#V #F #E\"");
  long long nv = in.integer(first), nf = in.integer(first + 1);
  if (nv < 0 || nf < 0) in.fail("negative element count");
  if (nv > std::numeric_limits<int>::max() || nf > std::numeric_limits<int>::max()) in.fail("element count too large");
  in.expect_room_for(nv + nf, 6, "vertices and faces");  // "0 0 0\n", "3 0 1 2\n"
  // Advances to the record of element i of n; the file must not end before.
  auto next_element = [&](long long i, long long n, const char* what) {
    if (!in.next())
      throw ParseError("file ends after " + std::to_string(i) + " of " + std::to_string(n) + " " + what, file_name);
  };
  m.positions.reserve(nv);
  for (long long i = 0; i < nv; ++i) {
    next_element(i, nv, "vertices");
    in.expect_at_least(3);
    m.positions.push_back({in.real(0), in.real(1), in.real(2)});
    for (size_t k = 3; k < in.tokens().size(); ++k) in.real(k);
  }
  m.faces.reserve(nf);
  m.face_line.reserve(nf);
  for (long long f = 0; f < nf; ++f) {
    next_element(f, nf, "faces");
    long long n = in.integer(0);
    if (n != 3)
      throw TopologyError("not a triangle mesh: face " + std::to_string(f) + " has " +
                              std::to_string(n) +
                              " corners (only triangles are accepted; triangulate the mesh first)",
                          file_name, in.line_number());
    in.expect_at_least(4);
    std::array<int, 3> face{};
    for (int k = 0; k < 3; ++k) face[k] = static_cast<int>(in.index(1 + k, nv, "vertex"));
    m.faces.push_back(face);
    m.face_line.push_back(in.line_number());
  }
  if (in.next())
    in.fail("a record after the " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
            " faces the header announces (is the face count in the header right?)");
  return m;
}

void write_off(std::ostream& out, const TriMesh& m) {
  out << "OFF\n" << m.num_vertices() << ' ' << m.num_faces() << " 0\n";
  for (const Vec3& p : m.positions)
    out << format_double(p.x) << ' ' << format_double(p.y) << ' ' << format_double(p.z) << '\n';
  for (const auto& f : m.faces) out << "3 " << f[0] << ' ' << f[1] << ' ' << f[2] << '\n';
}

}  // namespace tmq
