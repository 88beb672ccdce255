#include "formats/obj_io.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <ostream>
#include <tuple>

#include "formats/errors.h"
#include "formats/off_io.h"
#include "formats/ply_io.h"
#include "formats/text_io.h"

namespace tmq {

namespace {

// Resolves an OBJ index (1-based, or negative = relative to the count so far).
int resolve_index(const LineReader& in, std::string_view tok, long long count,
                  const char* what, const char* plural) {
  long long i;
  if (!parse_int(tok, i)) in.fail("'" + std::string(tok) + "' is not a valid " + what + " index");
  if (i == 0) in.fail(std::string(what) + " index 0 is invalid (OBJ indices start at 1)");
  long long r = i > 0 ? i - 1 : count + i;
  if (r < 0 || r >= count)
    in.fail(std::string(what) + " index " + std::to_string(i) + " out of range (" +
            std::to_string(count) + " " + (count == 1 ? what : plural) + " defined so far)");
  return static_cast<int>(r);
}

std::string list_faces(const TriMesh& m, const std::vector<int>& faces, size_t max_n) {
  std::string s;
  for (size_t i = 0; i < faces.size() && i < max_n; ++i) {
    if (i) s += ", ";
    s += m.describe_face(faces[i]);
  }
  if (faces.size() > max_n) s += ", ... (" + std::to_string(faces.size() - max_n) + " more)";
  return s;
}

}  // namespace

TriMesh read_obj(const std::string& text, const std::string& file_name,
                 const ObjReadOptions& options) {
  TriMesh m;
  m.source = file_name;
  LineReader in(text, file_name);
  std::vector<Vec2> vts;
  std::vector<std::array<int, 3>> face_vt;  // -1: no vt
  std::vector<int> faces_with_mixed;
  while (in.next()) {
    const auto& t = in.tokens();
    const std::string_view kw = t[0];
    if (kw == "v") {
      in.expect_at_least(4);
      m.positions.push_back({in.real(1), in.real(2), in.real(3)});
      // w / colour fields: must still be numbers (a NaN anywhere is refused)
      for (size_t i = 4; i < t.size(); ++i) in.real(i);
    } else if (kw == "vt") {
      in.expect_at_least(3);
      vts.push_back({in.real(1), in.real(2)});
      for (size_t i = 3; i < t.size(); ++i) in.real(i);
    } else if (kw == "vn") {
      for (size_t i = 1; i < t.size(); ++i) in.real(i);
    } else if (kw == "f") {
      if (t.size() != 4)
        throw TopologyError("not a triangle mesh: face " + std::to_string(m.faces.size()) +
                                " has " + std::to_string(t.size() - 1) +
                                " corners (only triangles are accepted; triangulate "
                                "the mesh first)",
                            file_name, in.line_number());
      std::array<int, 3> f{}, ft{};
      int with_vt = 0;
      for (int k = 0; k < 3; ++k) {
        std::string_view c = t[1 + k];
        size_t s1 = c.find('/');
        std::string_view vtok = c.substr(0, s1);
        f[k] = resolve_index(in, vtok, static_cast<long long>(m.positions.size()), "vertex", "vertices");
        ft[k] = -1;
        if (s1 != std::string_view::npos) {
          std::string_view rest = c.substr(s1 + 1);
          size_t s2 = rest.find('/');
          std::string_view ttok = rest.substr(0, s2);
          if (!ttok.empty()) {
            ft[k] = resolve_index(in, ttok, static_cast<long long>(vts.size()), "texture vertex", "texture vertices");
            ++with_vt;
          }
          if (s2 != std::string_view::npos) {
            std::string_view ntok = rest.substr(s2 + 1);
            long long dummy;
            if (ntok.empty() || !parse_int(ntok, dummy) || ntok.find('/') != std::string_view::npos)
              in.fail("'" + std::string(c) + "' is not a valid face corner (v, v/vt, v/vt/vn or v//vn)");
          }
        }
      }
      if (with_vt != 0 && with_vt != 3) faces_with_mixed.push_back(static_cast<int>(m.faces.size()));
      m.faces.push_back(f);
      face_vt.push_back(ft);
      m.face_line.push_back(in.line_number());
    } else if (kw == "l") {
      in.expect_at_least(3);
      int prev = -1;
      for (size_t i = 1; i < t.size(); ++i) {
        std::string_view c = t[i];
        int v = resolve_index(in, c.substr(0, c.find('/')),
                              static_cast<long long>(m.positions.size()), "vertex", "vertices");
        if (prev >= 0 && prev != v) {
          m.feature_edges.push_back({prev, v});
          m.feature_line.push_back(in.line_number());
        }
        prev = v;
      }
    } else {
      // vp, g, o, s, usemtl, mtllib, and anything else: ignored.
    }
  }
  // UVs: all faces or none.
  std::vector<int> without;
  int with = 0;
  for (size_t f = 0; f < face_vt.size(); ++f) {
    if (face_vt[f][0] >= 0 && face_vt[f][1] >= 0 && face_vt[f][2] >= 0) ++with;
    else without.push_back(static_cast<int>(f));
  }
  if (!faces_with_mixed.empty())
    throw ParametrizationError(
        "missing UVs: " + std::to_string(faces_with_mixed.size()) +
            " face(s) give a texture vertex (vt) for some corners only: " +
            list_faces(m, faces_with_mixed, 10) + "; every corner needs v/vt",
        file_name);
  if (with > 0 && !without.empty())
    throw ParametrizationError(
        "missing UVs: " + std::to_string(without.size()) + " of " +
            std::to_string(face_vt.size()) + " faces have no texture vertices (vt): " +
            list_faces(m, without, 10) + "; every face needs f v/vt corners",
        file_name);
  if (with > 0) {
    m.uvs.resize(3 * face_vt.size());
    for (size_t f = 0; f < face_vt.size(); ++f)
      for (int k = 0; k < 3; ++k) m.uvs[3 * f + k] = vts[face_vt[f][k]];
  }
  if (options.weld) weld_equal_positions(m);
  return m;
}

namespace {
std::string lower_extension(const std::string& path) {
  size_t slash = path.find_last_of('/');
  size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string e = path.substr(dot + 1);
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}
}  // namespace

TriMesh read_mesh_file(const std::string& path, const MeshReadOptions& options) {
  std::string text = read_text_file(path);
  std::string ext = path == "-" ? std::string("obj") : lower_extension(path);
  if (ext != "obj" && ext != "off" && ext != "ply") {
    if (text.rfind("ply", 0) == 0) ext = "ply";
    else if (looks_like_off(text)) ext = "off";
    else ext = "obj";
  }
  TriMesh m;
  if (ext == "ply") m = read_ply(text, path);
  else if (ext == "off") m = read_off(text, path);
  else m = read_obj(text, path, ObjReadOptions{false});
  if (options.weld) weld_equal_positions(m);
  return m;
}

void write_obj(std::ostream& out, const TriMesh& m, const ObjWriteOptions& options) {
  if (!options.comment.empty()) {
    size_t pos = 0;
    while (pos <= options.comment.size()) {
      size_t e = options.comment.find('\n', pos);
      if (e == std::string::npos) e = options.comment.size();
      out << "# " << options.comment.substr(pos, e - pos) << "\n";
      pos = e + 1;
    }
  }
  for (const Vec3& p : m.positions)
    out << "v " << format_double(p.x) << ' ' << format_double(p.y) << ' ' << format_double(p.z)
        << '\n';
  const bool uv = options.write_uvs && m.has_uvs();
  std::vector<int> vt_of;  // per corner: 0-based vt index
  if (uv) {
    vt_of.resize(m.uvs.size());
    if (options.share_identical_uvs) {
      std::map<std::pair<double, double>, int> index;
      int next = 0;
      for (size_t c = 0; c < m.uvs.size(); ++c) {
        // +0.0 folds -0 onto 0 (format_double prints both as "0")
        auto key = std::make_pair(m.uvs[c].u + 0.0, m.uvs[c].v + 0.0);
        auto [it, inserted] = index.emplace(key, next);
        if (inserted) {
          out << "vt " << format_double(m.uvs[c].u) << ' ' << format_double(m.uvs[c].v) << '\n';
          ++next;
        }
        vt_of[c] = it->second;
      }
    } else {
      for (size_t c = 0; c < m.uvs.size(); ++c) {
        out << "vt " << format_double(m.uvs[c].u) << ' ' << format_double(m.uvs[c].v) << '\n';
        vt_of[c] = static_cast<int>(c);
      }
    }
  }
  for (size_t f = 0; f < m.faces.size(); ++f) {
    out << 'f';
    for (int k = 0; k < 3; ++k) {
      out << ' ' << m.faces[f][k] + 1;
      if (uv) out << '/' << vt_of[3 * f + k] + 1;
    }
    out << '\n';
  }
  if (options.write_feature_edges)
    for (const auto& e : m.feature_edges) out << "l " << e[0] + 1 << ' ' << e[1] + 1 << '\n';
}

}  // namespace tmq
