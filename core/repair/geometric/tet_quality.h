// The quality of tetrahedra the geometric improvement of thesis 7.4.2 reads and reports:
//  - the scaled Jacobian (the thesis's Table 7.1 reports its minimum and mean over the final tet
//    mesh): six times the signed volume over the largest product of the three edge lengths at a
//    corner, times sqrt(2) so that the regular tetrahedron has 1; negative when inverted;
//  - the shape distortion tr(J^T J) / det(J)^(2/3) of the Jacobian J that deforms the regular
//    tetrahedron onto t (7.4.2, "Edge collapsing" and the deformation energy E_d): 3 for a
//    regular tetrahedron, growing without bound as t flattens, +infinity when det(J) <= 0. It is
//    scale invariant and smooth where finite, so the descents minimise it.
#pragma once
#include <array>

#include "core/mesh/tet_mesh.h"
#include "core/util/vec3.h"

namespace hexable {

double scaled_jacobian(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);
double shape_distortion(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

// The points of tetrahedron t, with vertex v (if one of them) at x instead.
std::array<Vec3, 4> tet_points(const TetMesh& m, int t, int v = -1, const Vec3& x = {});

struct TetQuality {
  double min_scaled_jacobian = 0, mean_scaled_jacobian = 0;
  int inverted = 0;  // tetrahedra with scaled Jacobian <= 0
  int tets = 0;
};
// Over every tetrahedron of m (zeros for an empty mesh).
TetQuality tet_quality(const TetMesh& m);

}  // namespace hexable
