// The CGAL-made test domains: valid, closed, on the right surface, reproducible from the seed.
#include "core/cgal/domain_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "core/util/error.h"
#include "tests/support/cli_run.h"
#include "tests/support/error_of.h"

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

TEST(DomainMesh, EstimatedTetCountIsCloseAndBoundsTheSize) {
  using hexable::SimpleDomain;
  for (const auto& [domain, h] : {std::pair{SimpleDomain::ball, 0.2}, std::pair{SimpleDomain::torus, 0.15}}) {
    const double n = static_cast<double>(hexable::mesh_simple_domain(domain, {h, 1}).tets.size());
    EXPECT_NEAR(hexable::estimated_tet_count(domain, h) / n, 1.0, 0.15) << hexable::domain_name(domain) << " " << n;
  }
  EXPECT_EQ(hexable::testing::error_of([] { hexable::mesh_simple_domain(SimpleDomain::ball, {1e-4, 1}); }),
            "cell size 0.0001 gives about 1.9e+13 tetrahedra for the ball, above the limit 1e+07 (raise it with --max-tets)");
  EXPECT_THROW(hexable::mesh_simple_domain(SimpleDomain::ball, {0.2, 1, 1000}), hexable::Error);
  EXPECT_EQ(hexable::mesh_simple_domain(SimpleDomain::ball, {0.2, 1, 3000}).tets,
            hexable::mesh_simple_domain(SimpleDomain::ball, {0.2, 1}).tets);
}

TEST(DomainMesh, CliRefusesATetCountAboveTheLimit) {
  const auto out = hexable::test::scratch_dir() / "ball.vtk";
  const auto r = hexable::test::run_hexable("mesh ball --cell-size 1e-4 -o " + out.string());
  EXPECT_EQ(r.status, 1) << r.text();
  EXPECT_NE(r.err.find("above the limit 1e+07 (raise it with --max-tets)"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(hexable::test::run_hexable("mesh ball --cell-size 0.3 --max-tets 100 -o " + out.string()).status, 1);
  EXPECT_EQ(hexable::test::run_hexable("mesh ball --cell-size 0.3 --max-tets 1000 -o " + out.string()).status, 0);
}
