// Test lines across a strip of width 0: from cone v, whose zero-UV cluster is
// {v, w}, straight lines through w into each face of w with an area, to the
// vertex across that face's far edge (the lines that two separatrices of v
// along the strip would run as), as the strip-separation and strip-rejoin
// tests trace them.
#pragma once
#include <cstddef>
#include <vector>

#include "formats/errors.h"
#include "formats/seamless.h"
#include "tools/embed/line_tracer.h"

namespace tmq::test {

// Up to two such lines, round w's fan from its first halfedge (at most 20
// steps), each kept when it has more than min_points points and its second
// point is w; lines the tracer refuses are skipped.
inline std::vector<embed::TracedLine> lines_through_strip(const SeamlessMesh& m, int v, int w,
                                                          std::size_t min_points) {
  std::vector<embed::TracedLine> lines;
  const int h0 = m.conn.vertex_halfedge[w];
  for (int h = h0, steps = 0; steps < 20 && lines.size() < 2; ++steps) {
    const int f = h / 3, c = h % 3;
    const Vec2 e1 = m.uv(3 * f + (c + 1) % 3) - m.uv(h), e2 = m.uv(3 * f + (c + 2) % 3) - m.uv(h);
    const int across = m.conn.twin[3 * f + (c + 1) % 3];
    if (cross(e1, e2) > 0 && across >= 0) {
      // through the face's interior to the vertex across its far edge
      const int fa = across / 3, ka = (across % 3 + 2) % 3;
      const Vec2 far = m.transition[3 * f + (c + 1) % 3].inverse().apply(m.uv(3 * fa + ka));
      embed::LineStart st;
      st.vertex = v;
      st.halfedge = h;
      st.direction = far - m.uv(h);
      st.rotate = 1;
      st.target = m.mesh.faces[fa][ka];
      try {
        embed::TracedLine l = embed::trace_line(m, st, "test line");
        if (l.points.size() > min_points && l.points[1].kind == embed::CurvePoint::Kind::vertex &&
            l.points[1].vertex == w)
          lines.push_back(std::move(l));
      } catch (const AlgorithmError&) {
      }
    }
    h = m.conn.twin[prev_halfedge(h)];
    if (h < 0 || h == h0) break;
  }
  return lines;
}

}  // namespace tmq::test
