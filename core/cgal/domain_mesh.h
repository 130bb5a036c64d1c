// Tetrahedral meshes of simple smooth domains (a ball, a torus), made with CGAL's 3D mesh
// generator. They are the test domains of the random-field stress test (thesis 7.6, Fig. 7.19).
// This header is CGAL-free; only core/cgal/*.cpp include CGAL.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace hexable {

enum class SimpleDomain { ball, torus };
SimpleDomain parse_simple_domain(const std::string& name);  // "ball", "torus"; hexable::Error else
const char* domain_name(SimpleDomain d);

struct DomainMeshOptions {
  double cell_size = 0.2;   // target edge length; the ball has radius 1, the torus radii 1 and 0.4
  std::uint64_t seed = 1;   // CGAL's refinement is randomised; the same seed gives the same mesh
  // Cell sizes whose estimated_tet_count() is above this are refused before meshing: a typo
  // such as 1e-4 would otherwise run for days and exhaust memory (docs/test_domains.md).
  double max_tets = 1e7;
};

// The number of tetrahedra mesh_simple_domain() makes, about 4.5 V / h^3 for a domain of volume
// V and cell size h (a constant fitted to the meshes of docs/test_domains.md, within a few
// percent there).
double estimated_tet_count(SimpleDomain domain, double cell_size);

// A tet mesh as plain arrays: positively oriented tets (det(p1-p0, p2-p0, p3-p0) > 0) and the
// boundary triangles, oriented outward (right-hand normal points out of the domain).
struct TetSoup {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<int, 4>> tets;
  std::vector<std::array<int, 3>> boundary_triangles;
};

// Throws hexable::Error for a cell size outside (0, 10] or a non-finite one, and for a cell size
// whose estimated tet count exceeds options.max_tets.
TetSoup mesh_simple_domain(SimpleDomain domain, const DomainMeshOptions& options);

// Validation used by tests: ids in range, positive orientation, every boundary triangle a face
// of exactly one tet and every interior face shared by two. Returns "" or the first problem.
std::string validate_tet_soup(const TetSoup& mesh);

}  // namespace hexable
