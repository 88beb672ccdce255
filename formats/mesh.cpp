#include "formats/mesh.h"

#include <cstdint>
#include <cstring>
#include <unordered_map>

namespace tmq {

std::string TriMesh::describe_face(int f) const {
  std::string s = "face " + std::to_string(f);
  if (f >= 0 && f < static_cast<int>(face_line.size()) && face_line[f] > 0) {
    s += " (line " + std::to_string(face_line[f]) + ")";
  }
  return s;
}

namespace {
struct PosKey {
  uint64_t x, y, z;
  bool operator==(const PosKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct PosKeyHash {
  size_t operator()(const PosKey& k) const {
    uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
    h ^= k.y + 0x7F4A7C15ull + (h << 6) + (h >> 2);
    h ^= k.z + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
    return static_cast<size_t>(h ^ (h >> 31));
  }
};
uint64_t bits(double d) {
  if (d == 0) d = 0;  // -0 and +0 are the same position
  uint64_t b;
  std::memcpy(&b, &d, sizeof b);
  return b;
}
}  // namespace

int weld_equal_positions(TriMesh& mesh) {
  const int n = mesh.num_vertices();
  std::unordered_map<PosKey, int, PosKeyHash> first;
  first.reserve(static_cast<size_t>(n) * 2);
  std::vector<int> remap(n);
  std::vector<Vec3> kept;
  kept.reserve(n);
  for (int i = 0; i < n; ++i) {
    const Vec3& p = mesh.positions[i];
    PosKey key{bits(p.x), bits(p.y), bits(p.z)};
    auto [it, inserted] = first.emplace(key, static_cast<int>(kept.size()));
    if (inserted) kept.push_back(p);
    remap[i] = it->second;
  }
  const int merged = n - static_cast<int>(kept.size());
  if (merged == 0) return 0;
  mesh.positions = std::move(kept);
  for (auto& f : mesh.faces)
    for (int& v : f) v = remap[v];
  for (auto& e : mesh.feature_edges)
    for (int& v : e) v = remap[v];
  mesh.welded_vertices += merged;
  return merged;
}

int count_isolated_vertices(const TriMesh& mesh) {
  std::vector<char> used(mesh.num_vertices(), 0);
  for (const auto& f : mesh.faces)
    for (int v : f)
      if (v >= 0 && v < mesh.num_vertices()) used[v] = 1;
  int n = 0;
  for (char u : used) n += !u;
  return n;
}

}  // namespace tmq
