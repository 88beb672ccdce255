// The quad-mesh families of tmq-gen. Each family is a pure quad mesh whose
// integer-grid map (every quad a unit square) has a known set of cones:
//
//   family   --n means                          cones (valence: count)
//   cube     cells per cube edge                interior 3:8
//   torus    cells around the ring (tube n/2)   none
//   icosa    split of each of the 60 quads      interior 3:20, 5:12
//   genus2   split of each of the 50 quads      interior 3:8, 5:16
//   box      cells per cube edge (no top)       interior 3:4 (rim has no corners)
//   disk     cells per block of an L of 3       boundary 1:5, 3:1
//   feature  cube, its 12 edges marked          interior 3:8; features 12n edges
//   sphere   geodesic frequency f               interior 3:20f^2, 5:12, 6:10f^2-10
//   pillow   split of each of the 12 quads      interior 2:6, 6:2
//   fold     2n cells per block side (no --sub) interior 1:2, 2:1 (triangles, tools/gen/fold.h)
//   slit     2n x 2n cells, slit n deep          boundary 1:6, 4:1
//   cones    7x7-quad blocks around a torus     interior 3:2b, 5:2b (b = n max(1,n/2) blocks)
//   crease   n x n cells of a square, folded    boundary 1:4
//
// icosa is the Catmull-Clark split of an icosahedron (sphere with f = 1);
// sphere splits a geodesic sphere (icosahedron, each triangle into f^2) the
// same way, giving many cones (30 f^2 + 2); cones scatters 3-5 cone pairs over a
// torus grid, one per block (tools/gen/cone_scatter.h), for benches at scale. genus2 is the surface of a 3 x 5
// block of unit cubes with two cubes removed (two holes). Every family can in
// addition split each quad sub x sub (spheres are re-projected). pillow is the
// Catmull-Clark split of two hexagons glued along their rim (a lens): the rim
// vertices lie in 2 quads (valence-2 cones), the two centres in 6. slit is a
// square with a cut from the middle of one side to the centre: the tip is a
// boundary corner of valence 4 (angle 2 pi), the cut's mouth two of valence 1.
// crease is a flat square folded in 3D by kCreaseDegrees along the line of
// triangle diagonals x - y = floor(n/3) (in cells; after the --sub split, so
// the crease is sharp): a sharp fold oblique to the parametrization's iso-lines
// under its one layout patch (the class of inverted quads tools/embed/quad_mend.h mends).
#pragma once
#include <map>
#include <string>
#include <vector>

#include "tools/gen/quad_mesh.h"

namespace tmq {

enum class Family { cube, torus, icosa, genus2, box, disk, feature, sphere, pillow, fold, slit, cones, belt, crease };

// crease's fold: the angle between the normals of its two halves (a 20 degree wedge).
constexpr double kCreaseDegrees = 160;

// All families in a stable order, and their names.
const std::vector<Family>& all_families();
const char* family_name(Family f);
// Throws UsageError listing the known names.
Family parse_family(const std::string& name);

enum class Size { small, medium, large };
Size parse_size(const std::string& name);  // throws UsageError

struct FamilyParams {
  int n = 1;    // the family's resolution (see the table above)
  int sub = 1;  // additional split of every quad, sub x sub
};

// The parameters of a size: small ~100-1000 triangles, medium ~10k, large ~200k.
FamilyParams size_params(Family family, Size size);

// Number of triangles (2 per quad) the family gives, without building it.
long long predicted_triangles(Family family, const FamilyParams& params);

// Builds the quad mesh. Throws UsageError if n or sub is out of range, or for
// fold, which is not a quad mesh (build_fold in tools/gen/fold.h).
QuadMesh build_family(Family family, const FamilyParams& params);

// The cone histograms the integer-grid map of the family must show.
struct ExpectedCones {
  std::map<int, int> interior;  // valence -> count, valence != 4
  std::map<int, int> boundary;  // valence -> count, valence != 2
};
ExpectedCones expected_cones(Family family, const FamilyParams& params);

// Euler characteristic of the family's surface.
int family_euler_characteristic(Family family);

}  // namespace tmq
