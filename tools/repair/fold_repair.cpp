#include "tools/repair/fold_repair.h"

#include "tools/repair/eigen_config.h"  // before Eigen: keep first

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <array>

#include "formats/predicates.h"
#include "formats/timing.h"
#include "formats/union_find.h"
#include "tools/repair/untangle.h"

namespace tmq::repair {

namespace {

constexpr double kPi = 3.14159265358979323846;

double angle_between(Vec3 a, Vec3 b) { return std::atan2(norm(cross(a, b)), dot(a, b)); }
double angle_between(Vec2 a, Vec2 b) { return std::atan2(std::abs(cross(a, b)), dot(a, b)); }

// The faces around each vertex.
std::vector<std::vector<int>> vertex_faces(const TriMesh& m) {
  std::vector<std::vector<int>> vf(m.num_vertices());
  for (int f = 0; f < m.num_faces(); ++f)
    for (int v : m.faces[f]) vf[v].push_back(f);
  return vf;
}

// Mean |angle in UV - angle in 3D| over the corners of `faces`, in degrees.
double angle_distortion(const TriMesh& m, const std::vector<Vec2>& uv, const std::vector<int>& faces) {
  double sum = 0;
  for (int f : faces)
    for (int k = 0; k < 3; ++k) {
      const int a = 3 * f + k, b = 3 * f + (k + 1) % 3, c = 3 * f + (k + 2) % 3;
      const Vec3 p = m.positions[m.faces[f][k]];
      const double t3 = angle_between(m.positions[m.faces[f][(k + 1) % 3]] - p, m.positions[m.faces[f][(k + 2) % 3]] - p);
      const double t2 = angle_between(uv[b] - uv[a], uv[c] - uv[a]);
      sum += std::abs(t2 - t3);
    }
  return faces.empty() ? 0 : sum / (3.0 * faces.size()) * 180 / kPi;
}

// The region of one attempt and everything derived from it.
struct Region {
  std::vector<int> faces;
  std::vector<char> in;              // per face
  std::vector<int> free_vertices;    // re-placed
  std::vector<int> free_index;       // per vertex: index in free_vertices, or -1
  // per corner of a free vertex: its reference chart (the chart of the first
  // face around it) -> the chart of the corner's face, walked around its fan
  std::vector<Transition> from_ref;
  std::vector<Vec2> x;               // per free vertex: its position in its reference chart
};

// The 2 x 2 matrix of rotate(., r).
std::array<double, 4> rotation_matrix(int r) {
  switch (((r % 4) + 4) % 4) {
    case 0: return {1, 0, 0, 1};
    case 1: return {0, -1, 1, 0};
    case 2: return {-1, 0, 0, -1};
    default: return {0, 1, -1, 0};
  }
}

class Repairer {
 public:
  Repairer(const SeamlessMesh& M, const std::vector<Vec2>& input_uvs, const RepairOptions& opt)
      : M_(M), m_(M.mesh), opt_(opt), vf_(vertex_faces(M.mesh)) {
    cur_ = m_.uvs;
    out_.uvs = input_uvs;
    fold_in_fan_.assign(m_.num_vertices(), 0);
    for (int f : M_.folded_faces)
      for (int v : m_.faces[f]) fold_in_fan_[v] = 1;
  }

  RepairResult run() {
    const std::vector<int>& folded = M_.folded_faces;  // negative area, exact (make_seamless_mesh)
    out_.folded_before = static_cast<int>(folded.size());
    // groups: folded faces sharing a vertex
    UnionFind uf(m_.num_faces());
    std::vector<int> last_at(m_.num_vertices(), -1);
    for (int f : folded)
      for (int v : m_.faces[f]) {
        if (last_at[v] >= 0) uf.unite(last_at[v], f);
        last_at[v] = f;
      }
    std::vector<std::vector<int>> groups;
    std::vector<int> group_of(m_.num_faces(), -1);
    for (int f : folded) {
      const int r = uf.find(f);
      if (group_of[r] < 0) {
        group_of[r] = static_cast<int>(groups.size());
        groups.emplace_back();
      }
      groups[group_of[r]].push_back(f);
      group_of[f] = group_of[r];
    }
    std::vector<char> done(groups.size(), 0);
    for (size_t g = 0; g < groups.size(); ++g) {
      if (done[g]) continue;
      done[g] = 1;
      repair_group(groups[g], group_of, groups, done);
    }
    return std::move(out_);
  }

 private:

  // Faces within k vertex rings of `seed`.
  std::vector<int> rings(const std::vector<int>& seed, int k) const {
    std::vector<char> in(m_.num_faces(), 0), vseen(m_.num_vertices(), 0);
    std::vector<int> faces = seed;
    for (int f : seed) in[f] = 1;
    size_t begin = 0;
    for (int r = 0; r < k; ++r) {
      const size_t end = faces.size();
      for (size_t i = begin; i < end; ++i)
        for (int v : m_.faces[faces[i]]) {
          if (vseen[v]) continue;
          vseen[v] = 1;
          for (int g : vf_[v])
            if (!in[g]) in[g] = 1, faces.push_back(g);
        }
      begin = 0;  // every face's vertices again: new faces bring new vertices
    }
    std::sort(faces.begin(), faces.end());
    return faces;
  }

  // Builds the region of `faces`: its free vertices (whole fan inside, not on
  // the mesh boundary or a feature curve, no cone) and their charts; "" when
  // there is something to solve, else why not.
  std::string build(const std::vector<int>& faces, Region& R) const {
    R = Region{};
    R.faces = faces;
    R.in.assign(m_.num_faces(), 0);
    for (int f : faces) R.in[f] = 1;
    R.free_index.assign(m_.num_vertices(), -1);
    R.from_ref.assign(3 * static_cast<size_t>(m_.num_faces()), Transition{});
    std::vector<char> seen(m_.num_vertices(), 0);
    for (int f : faces)
      for (int v : m_.faces[f]) {
        if (seen[v]) continue;
        seen[v] = 1;
        if (M_.conn.vertex_on_boundary[v]) continue;
        bool inside = true;
        for (int g : vf_[v]) inside = inside && R.in[g];
        if (!inside) continue;
        // A fold makes its vertices' UV angle sums meaningless: a "cone" whose
        // transitions turn by 0 around it (valence 0, 8, ... from the fold) is
        // regular once the fold is gone. A cone stays where it is.
        if (M_.vertex_kind[v] == VertexKind::cone && !(fold_in_fan_[v] && M_.fan_rotation[v] % 4 == 0)) continue;
        bool on_feature = false;
        for (int g : vf_[v])
          for (int k = 0; k < 3; ++k)
            if (M_.edge_is_feature[M_.conn.edge_of[3 * g + k]] && (m_.faces[g][k] == v || m_.faces[g][(k + 1) % 3] == v))
              on_feature = true;
        if (on_feature) continue;  // stays on its feature curve
        // walk the fan counter-clockwise from the first face, carrying the chart
        const int f0 = vf_[v][0];
        int h = 3 * f0 + corner_of(m_, f0, v);  // outgoing halfedge of v in f0
        Transition T{};
        for (size_t step = 0; step < vf_[v].size(); ++step) {
          R.from_ref[h] = T;  // the corner of v in face(h) is corner h
          const int h_in = prev_halfedge(h), t = M_.conn.twin[h_in];
          T = T.then(M_.transition[h_in]);
          h = t;
        }
        if (h != 3 * f0 + corner_of(m_, f0, v) || !(T.r == 0 && norm(T.t) <= 1e-9 * (1 + norm(cur_[3 * f0 + corner_of(m_, f0, v)]))))
          continue;  // its charts do not close up: leave it where it is
        R.free_index[v] = static_cast<int>(R.free_vertices.size());
        R.free_vertices.push_back(v);
        R.x.push_back(cur_[3 * f0 + corner_of(m_, f0, v)]);
      }
    if (R.free_vertices.empty()) return "no vertex of the region can move";
    return {};
  }

  // The UV at corner c (of face f) in the current attempt.
  Vec2 corner_uv(const Region& R, int c) const {
    const int v = m_.faces[face_of(c)][c % 3];
    const int i = R.free_index[v];
    return i >= 0 ? R.from_ref[c].apply(R.x[i]) : cur_[c];
  }

  // Places the free vertices: each is the mean-value combination (weights of
  // the 3D triangles) of its neighbours, every neighbour taken in the vertex's
  // own chart through the input's transitions; the rest stays fixed. True
  // when every face of the region then has a positive signed UV area (exact).
  // `bad_cone`: a cone (kept fixed) of a triangle that is still folded, or -1.
  bool solve(Region& R, int& bad_cone) const {
    const int n = static_cast<int>(R.free_vertices.size());
    std::vector<Eigen::Triplet<double>> T;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(2 * n);
    for (int i = 0; i < n; ++i) {
      const int v = R.free_vertices[i];
      double diag = 0;
      for (int f : vf_[v]) {
        const int k = corner_of(m_, f, v);
        const Transition to_ref = R.from_ref[3 * f + k].inverse();  // chart of f -> v's chart
        const Vec3 p = m_.positions[v];
        const int a = m_.faces[f][(k + 1) % 3], b = m_.faces[f][(k + 2) % 3];
        const double theta = std::clamp(angle_between(m_.positions[a] - p, m_.positions[b] - p), 1e-9, kPi - 1e-9);
        const double half = std::tan(theta / 2);
        for (int kj : {(k + 1) % 3, (k + 2) % 3}) {
          const int c = 3 * f + kj, j = m_.faces[f][kj];
          const double w = half / std::max(norm(m_.positions[j] - p), 1e-300);
          diag += w;
          const int jf = R.free_index[j];
          if (jf >= 0) {
            // j in v's chart: rotate(x_j, r) + t
            const Transition Tj = R.from_ref[c].then(to_ref);
            const auto Rm = rotation_matrix(Tj.r);
            T.emplace_back(2 * i, 2 * jf, -w * Rm[0]);
            T.emplace_back(2 * i, 2 * jf + 1, -w * Rm[1]);
            T.emplace_back(2 * i + 1, 2 * jf, -w * Rm[2]);
            T.emplace_back(2 * i + 1, 2 * jf + 1, -w * Rm[3]);
            rhs(2 * i) += w * Tj.t.u;
            rhs(2 * i + 1) += w * Tj.t.v;
          } else {
            const Vec2 q = to_ref.apply(cur_[c]);
            rhs(2 * i) += w * q.u;
            rhs(2 * i + 1) += w * q.v;
          }
        }
      }
      T.emplace_back(2 * i, 2 * i, diag);
      T.emplace_back(2 * i + 1, 2 * i + 1, diag);
    }
    Eigen::SparseMatrix<double> A(2 * n, 2 * n);
    A.setFromTriplets(T.begin(), T.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(A);
    if (lu.info() != Eigen::Success) return false;
    const Eigen::VectorXd x = lu.solve(rhs);
    if (lu.info() != Eigen::Success || !x.allFinite()) return false;
    for (int i = 0; i < n; ++i) R.x[i] = {x(2 * i), x(2 * i + 1)};
    bad_cone = -1;
    bool ok = true;
    for (int f : R.faces)
      if (orient2d(corner_uv(R, 3 * f), corner_uv(R, 3 * f + 1), corner_uv(R, 3 * f + 2)) <= 0) {
        ok = false;
        for (int v : m_.faces[f])
          if (M_.vertex_kind[v] == VertexKind::cone && R.free_index[v] < 0) bad_cone = v;
      }
    return ok;
  }

  // The region's triangles for the untangler (untangle.h): free corners in
  // their vertex's reference chart carried by from_ref, the rest fixed.
  std::vector<UntangleTriangle> untangle_triangles(const Region& R) const {
    std::vector<UntangleTriangle> tris;
    tris.reserve(R.faces.size());
    for (int f : R.faces) {
      UntangleTriangle t;
      for (int k = 0; k < 3; ++k) {
        const int c = 3 * f + k, v = m_.faces[f][k];
        t.rest[k] = m_.positions[v];
        if (R.free_index[v] >= 0)
          t.corner[k] = {R.free_index[v], R.from_ref[c].r, R.from_ref[c].t};
        else
          t.corner[k] = {-1, 0, cur_[c]};
      }
      tris.push_back(t);
    }
    return tris;
  }

  // A free vertex whose charts close up (no holonomy) must span 2 pi once its
  // triangles are positive, not 4 pi or more (a branch point: a new cone).
  // The first such vertex, or -1.
  int branched_vertex(const Region& R) const {
    for (int v : R.free_vertices) {
      double sum = 0;
      for (int f : vf_[v]) {
        const int k = corner_of(m_, f, v);
        const Vec2 p = corner_uv(R, 3 * f + k);
        sum += angle_between(corner_uv(R, 3 * f + (k + 1) % 3) - p, corner_uv(R, 3 * f + (k + 2) % 3) - p);
      }
      if (sum > 3 * kPi) return v;
    }
    return -1;
  }

  // UV angle sum of v's fan now, in quarter turns (rounded; unsigned angles,
  // as the seamless reader counts them).
  int valence_now(int v) const {
    double sum = 0;
    for (int f : vf_[v]) {
      const int k = corner_of(m_, f, v);
      const Vec2 p = cur_[3 * f + k];
      sum += angle_between(cur_[3 * f + (k + 1) % 3] - p, cur_[3 * f + (k + 2) % 3] - p);
    }
    return static_cast<int>(std::lround(sum / (kPi / 2)));
  }

  // Fixed cones of the region (their UV stays, their holonomy stays).
  std::vector<int> cones_inside(const Region& R) const {
    std::vector<int> cones;
    std::vector<char> seen(m_.num_vertices(), 0);
    for (int f : R.faces)
      for (int v : m_.faces[f]) {
        if (seen[v]) continue;
        seen[v] = 1;
        if (M_.vertex_kind[v] == VertexKind::cone && R.free_index[v] < 0) cones.push_back(v);
      }
    std::sort(cones.begin(), cones.end());
    return cones;
  }

  void repair_group(std::vector<int> seed, const std::vector<int>& group_of, const std::vector<std::vector<int>>& groups,
                    std::vector<char>& done) {
    std::string why = "no region up to " + std::to_string(opt_.max_rings) + " rings removes it";
    for (int k = std::min(opt_.min_rings, opt_.max_rings); k <= opt_.max_rings; ++k) {
      std::vector<int> faces = rings(seed, k);
      // folds of other groups inside the region are repaired with this one
      bool grew = true;
      while (grew) {
        grew = false;
        for (int f : faces)
          if (group_of[f] >= 0 && !done[group_of[f]]) {
            done[group_of[f]] = 1;
            seed.insert(seed.end(), groups[group_of[f]].begin(), groups[group_of[f]].end());
            grew = true;
          }
        if (grew) faces = rings(seed, k);
      }
      if (static_cast<int>(faces.size()) > opt_.max_region_faces) {
        why = "the region grew to " + std::to_string(faces.size()) + " faces (at most " +
              std::to_string(opt_.max_region_faces) + ") without a fold-free solution";
        break;
      }
      Region R;
      const std::string problem = build(faces, R);
      if (!problem.empty()) {
        why = problem;
        continue;
      }
      const double before = angle_distortion(m_, cur_, faces);
      const auto t0 = Clock::now();
      const std::vector<Vec2> start = R.x;  // the input's positions (folded)
      int bad_cone = -1;
      bool untangled = false;
      UntangleResult U;
      if (!solve(R, bad_cone)) {
        // mean-value placement is a Tutte map: not bijective with cones inside
        // or a non-convex boundary; untangle from the folded start instead
        U = untangle(untangle_triangles(R), start, opt_.untangle);
        if (U.ok) R.x = U.x;
        const int branched = U.ok ? branched_vertex(R) : -1;
        if (!U.ok || branched >= 0) {
          why = "no region up to " + std::to_string(k) + " rings could be untangled (" +
                (U.ok ? "vertex " + std::to_string(branched) + " would span 4 pi: a new cone" : U.reason) + ")";
          const std::vector<int> cones = cones_inside(R);
          if (!cones.empty()) {
            why += "; cones kept fixed in the region of " + std::to_string(faces.size()) + " faces:";
            for (size_t i = 0; i < cones.size() && i < 8; ++i)
              why += " vertex " + std::to_string(cones[i]) + " (valence " + std::to_string(M_.vertex_valence[cones[i]]) +
                     " in the input, " + std::to_string(((4 - M_.fan_rotation[cones[i]]) % 4 + 4) % 4) +
                     " mod 4 by its transitions)";
            if (cones.size() > 8) why += " ...";
            why += ": their positions are fixed by the transitions around them, so where no fold-free placement "
                   "exists around them the input misplaced a cone";
          } else if (bad_cone >= 0) {
            why += "; the fold stays at the cone at vertex " + std::to_string(bad_cone);
          }
          continue;
        }
        untangled = true;
      }
      const double ms = ms_since(t0);
      RegionReport rep;
      std::sort(seed.begin(), seed.end());
      rep.folded_faces = seed;
      rep.rings = k;
      rep.faces_changed = static_cast<int>(faces.size());
      rep.vertices_moved = static_cast<int>(R.free_vertices.size());
      rep.untangled = untangled;
      rep.untangle_iterations = U.iterations;
      rep.smooth_iterations = U.smooth_iterations;
      rep.cones_inside = cones_inside(R);
      rep.ms = ms;
      for (int f : faces)
        for (int c = 3 * f; c < 3 * f + 3; ++c) {
          if (R.free_index[m_.faces[f][c % 3]] < 0) continue;
          const Vec2 p = corner_uv(R, c);
          rep.max_uv_change = std::max(rep.max_uv_change, norm(p - out_.uvs[c]));
          cur_[c] = p;
          out_.uvs[c] = p;
        }
      rep.angle_distortion_before = before;
      rep.angle_distortion_after = angle_distortion(m_, cur_, faces);
      for (int c : rep.cones_inside) {
        rep.cone_valence_before.push_back(M_.vertex_valence[c]);
        rep.cone_valence_after.push_back(valence_now(c));
      }
      out_.regions.push_back(std::move(rep));
      return;
    }
    std::sort(seed.begin(), seed.end());
    out_.failures.push_back({seed, why});
  }

  const SeamlessMesh& M_;
  const TriMesh& m_;
  RepairOptions opt_;
  std::vector<std::vector<int>> vf_;
  std::vector<Vec2> cur_;  // sanitized UVs, repaired so far
  std::vector<char> fold_in_fan_;  // per vertex: a folded face of the input around it
  RepairResult out_;
};

}  // namespace

RepairResult repair_folds(const SeamlessMesh& M, const std::vector<Vec2>& input_uvs, const RepairOptions& options) {
  return Repairer(M, input_uvs, options).run();
}

}  // namespace tmq::repair
