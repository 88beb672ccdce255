// How far a parametrization is from a conformal, uniformly scaled one: the
// input's share of a layout's quad quality (issue 14: a sheared input makes
// sheared layout arcs, whatever the later stages do).
//
// Per face with positive 3D and UV area the map's Jacobian J (UV per surface
// unit) with singular values s1 >= s2 > 0:
//  * orthogonality: the sine of the angle between the u and v iso-lines
//    (|grad u x grad v| / (|grad u| |grad v|); 1 = they cross at right angles),
//  * conformal distortion: s1 / s2 (1 = the map is a similarity on the face),
//  * log area scale: log(s1 s2).
// Reported as 3D-area-weighted means (the area scale as its standard
// deviation: 0 = one scale everywhere), plus the orthogonality's 5 % quantile
// by area. Faces with zero 3D or UV area are skipped (counted).
#pragma once
#include "formats/mesh.h"

namespace tmq {

struct MapDistortion {
  double orthogonality = 0;         // area-weighted mean sine
  double orthogonality_p05 = 0;     // the sine below which 5 % of the area lies
  double conformal = 0;             // area-weighted mean s1 / s2
  double log_area_scale_std = 0;    // area-weighted standard deviation of log(s1 s2)
  int faces = 0;                    // measured
  int skipped = 0;                  // zero 3D or UV area, or folded
};

// Input: a mesh with per-corner uvs (TriMesh::uvs, 3 per face). Returns zeros
// when no face can be measured.
MapDistortion measure_map_distortion(const TriMesh& mesh);

}  // namespace tmq
