// The 3D Delaunay tetrahedralisation of a point set (CGAL), for the random hex-mesh generators:
// the tetrahedra come back as ids into the given points, positively oriented.
#pragma once
#include <array>
#include <vector>

namespace hexable {

// Throws hexable::Error if the points span no volume (fewer than 4 or all coplanar).
std::vector<std::array<int, 4>> delaunay_tetrahedra(const std::vector<std::array<double, 3>>& points);

}  // namespace hexable
