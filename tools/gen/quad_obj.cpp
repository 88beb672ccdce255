#include "tools/gen/quad_obj.h"

#include <string>

#include "formats/errors.h"
#include "formats/text_io.h"

namespace tmq {

QuadMesh read_quad_obj(const std::string& path) {
  LineReader r(read_text_file(path), path);
  QuadMesh m;
  while (r.next()) {
    const auto& t = r.tokens();
    if (t[0] == "v") {
      r.expect_at_least(4);
      m.positions.push_back({r.real(1), r.real(2), r.real(3)});
    } else if (t[0] == "f") {
      if (t.size() != 5)
        throw TopologyError("not a quad mesh: a face with " + std::to_string(t.size() - 1) +
                                " corners (--from-quads takes only quads)",
                            path, r.line_number());
      std::array<int, 4> q{};
      for (int k = 0; k < 4; ++k) {
        const std::string_view c = t[k + 1];
        long long i = 0;
        if (!parse_int(c.substr(0, c.find('/')), i) || i == 0)
          r.fail("bad vertex index '" + std::string(c) + "'");
        const long long n = static_cast<long long>(m.positions.size());
        if (i < 0) i += n + 1;
        if (i < 1 || i > n) r.fail("vertex index " + std::string(c) + " is out of range (" + std::to_string(n) + " so far)");
        q[k] = static_cast<int>(i - 1);
      }
      for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b)
          if (q[a] == q[b]) throw TopologyError("degenerate quad (a repeated vertex)", path, r.line_number());
      m.quads.push_back(q);
    }
  }
  if (m.quads.empty()) throw TopologyError("no quads", path);
  try {
    (void)build_quad_topology(m);
  } catch (const AlgorithmError& e) {  // generator-internal there, the user's input here
    throw TopologyError(e.what(), path);
  }
  return m;
}

}  // namespace tmq
