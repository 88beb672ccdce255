#include "tools/metrics/quad_quality.h"

#include <cmath>
#include <limits>

#include "formats/errors.h"
#include "formats/text_io.h"

namespace tmq {

PolygonMesh read_polygon_obj(const std::string& text, const std::string& file_name) {
  PolygonMesh m;
  m.source = file_name;
  LineReader r(text, file_name);
  int group = -1;
  while (r.next()) {
    const auto& tok = r.tokens();
    if (tok[0] == "v") {
      r.expect_at_least(4);
      const Vec3 p{r.real(1), r.real(2), r.real(3)};
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) r.fail("non-finite vertex coordinate");
      m.positions.push_back(p);
    } else if (tok[0] == "g") {
      const std::string name = tok.size() > 1 ? std::string(tok[1]) : std::string();
      group = -1;
      for (size_t i = 0; i < m.groups.size(); ++i)
        if (m.groups[i] == name) group = static_cast<int>(i);
      if (group < 0) {
        group = static_cast<int>(m.groups.size());
        m.groups.push_back(name);
      }
    } else if (tok[0] == "f") {
      if (tok.size() < 4) r.fail("a face needs at least 3 corners");
      std::vector<int> f;
      for (size_t i = 1; i < tok.size(); ++i) {
        const std::string_view c = tok[i].substr(0, tok[i].find('/'));
        long long k;
        if (!parse_int(c, k) || k == 0) r.fail("bad vertex index '" + std::string(tok[i]) + "'");
        const long long n = static_cast<long long>(m.positions.size());
        const long long idx = k > 0 ? k - 1 : n + k;
        if (idx < 0 || idx >= n)
          r.fail("vertex index " + std::to_string(k) + " out of range (" + std::to_string(n) + " vertices so far)");
        f.push_back(static_cast<int>(idx));
      }
      m.faces.push_back(std::move(f));
      m.face_group.push_back(group);
      m.face_line.push_back(r.line_number());
    }
  }
  return m;
}

double quad_min_scaled_jacobian(const std::array<Vec3, 4>& q) {
  const Vec3 nrm = cross(q[2] - q[0], q[3] - q[1]);
  const double nn = norm(nrm);
  if (!(nn > 0)) return 0;
  const Vec3 n = (1.0 / nn) * nrm;
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    const Vec3 e1 = q[(i + 1) % 4] - q[i], e2 = q[(i + 3) % 4] - q[i];
    const double l = norm(e1) * norm(e2);
    const double sj = l > 0 ? dot(cross(e1, e2), n) / l : 0;
    m = std::min(m, sj);
  }
  return m;
}

QuadQuality measure_quads(const PolygonMesh& mesh) {
  QuadQuality r;
  double sum = 0;
  r.msj_min = std::numeric_limits<double>::infinity();
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    const auto& face = mesh.faces[f];
    if (face.size() != 4) {
      ++r.other_faces;
      continue;
    }
    const double sj = quad_min_scaled_jacobian(
        {mesh.positions[face[0]], mesh.positions[face[1]], mesh.positions[face[2]], mesh.positions[face[3]]});
    ++r.quads;
    sum += sj;
    if (sj < r.msj_min) r.msj_min = sj, r.worst_face = static_cast<int>(f);
    if (sj <= 0) {
      ++r.inverted;
      if (r.inverted_faces.size() < 10) r.inverted_faces.push_back(static_cast<int>(f));
    }
  }
  if (r.quads == 0) r.msj_min = 0;
  r.msj_avg = r.quads ? sum / static_cast<double>(r.quads) : 0;
  return r;
}

}  // namespace tmq
