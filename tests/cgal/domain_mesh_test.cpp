// The CGAL-made test domains: valid, closed, on the right surface, reproducible from the seed.
#include "core/cgal/domain_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/util/error.h"

namespace {
// Euler characteristic of the boundary surface: V - E + F over the boundary triangles.
int boundary_euler_characteristic(const hexable::TetSoup& m) {
  std::set<int> vertices;
  std::set<std::pair<int, int>> edges;
  for (const auto& t : m.boundary_triangles)
    for (int i = 0; i < 3; ++i) {
      vertices.insert(t[i]);
      edges.insert(std::minmax(t[i], t[(i + 1) % 3]));
    }
  return static_cast<int>(vertices.size()) - static_cast<int>(edges.size()) +
         static_cast<int>(m.boundary_triangles.size());
}
}  // namespace

TEST(DomainMesh, BallIsAValidClosedSphereBoundedMesh) {
  const auto m = hexable::mesh_simple_domain(hexable::SimpleDomain::ball, {0.3, 1});
  EXPECT_EQ(hexable::validate_tet_soup(m), "");
  EXPECT_GT(m.tets.size(), 100u);
  EXPECT_EQ(boundary_euler_characteristic(m), 2);
  for (const auto& t : m.boundary_triangles)
    for (int v : t) {
      const auto& p = m.points[v];
      EXPECT_NEAR(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]), 1.0, 1e-3);
    }
}

TEST(DomainMesh, TorusBoundaryHasEulerCharacteristicZero) {
  const auto m = hexable::mesh_simple_domain(hexable::SimpleDomain::torus, {0.2, 3});
  EXPECT_EQ(hexable::validate_tet_soup(m), "");
  EXPECT_EQ(boundary_euler_characteristic(m), 0);
}

TEST(DomainMesh, SameSeedSameMesh) {
  const auto a = hexable::mesh_simple_domain(hexable::SimpleDomain::ball, {0.4, 5});
  const auto b = hexable::mesh_simple_domain(hexable::SimpleDomain::ball, {0.4, 5});
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.tets, b.tets);
}

TEST(DomainMesh, RejectsBadCellSizesAndDomains) {
  EXPECT_THROW(hexable::mesh_simple_domain(hexable::SimpleDomain::ball, {0.0, 1}), hexable::Error);
  EXPECT_THROW(hexable::mesh_simple_domain(hexable::SimpleDomain::ball, {NAN, 1}), hexable::Error);
  EXPECT_THROW(hexable::mesh_simple_domain(hexable::SimpleDomain::ball, {-1, 1}), hexable::Error);
  EXPECT_THROW(hexable::parse_simple_domain("cube"), hexable::Error);
}
