// How vertices may move (core/repair/geometric/vertex_freedom.h), against a classification from
// coordinates alone: on the feature cube [0, n]^3 a vertex with three coordinates on {0, n} is a
// corner (fixed), two a cube-edge vertex (along that axis), one a side vertex (in that plane),
// none an interior one (free); on an interior feature plane x == 1 vertices move within it, and
// where that plane meets a side (two surfaces: no curve, or a curve that leaves the plane) they
// are fixed.
#include <gtest/gtest.h>

#include <cmath>

#include "core/repair/geometric/vertex_freedom.h"
#include "tests/repair/fixtures/feature_cube.h"

namespace {

using namespace hexable;

// The axes along which p lies on a side of [0, n]^3.
std::vector<int> sides_of(const Vec3& p, int n) {
  std::vector<int> out;
  for (int a = 0; a < 3; ++a)
    if (std::abs(p[a]) < 1e-12 || std::abs(p[a] - n) < 1e-12) out.push_back(a);
  return out;
}

TEST(VertexFreedom, FeatureCubeVerticesMoveAlongTheirCurveOrSideOrFreely) {
  const int n = 3;
  const TetMesh& m = test::feature_cube(n, 0.2).mesh;
  const std::vector<VertexFreedom> f = vertex_freedoms(m);
  int seen[4] = {0, 0, 0, 0};
  for (int v = 0; v < m.num_vertices(); ++v) {
    const std::vector<int> s = sides_of(m.points[v], n);
    ++seen[s.size()];
    const Vec3& d = f[v].direction;
    switch (s.size()) {
      case 3: EXPECT_EQ(f[v].kind, Freedom::fixed) << vert_name(v); break;
      case 2: {
        ASSERT_EQ(f[v].kind, Freedom::line) << vert_name(v);
        const int along = 3 - s[0] - s[1];
        EXPECT_NEAR(std::abs(d[along]), 1, 1e-12);
        break;
      }
      case 1:
        ASSERT_EQ(f[v].kind, Freedom::plane) << vert_name(v);
        EXPECT_EQ(std::abs(d[s[0]]), 1.0);  // exactly: moves keep the coordinate
        break;
      default: EXPECT_EQ(f[v].kind, Freedom::free) << vert_name(v);
    }
  }
  EXPECT_EQ(seen[3], 8);
  EXPECT_GT(seen[2], 0);
  EXPECT_GT(seen[1], 0);
  EXPECT_GT(seen[0], 0);
}

TEST(VertexFreedom, InteriorFeaturePlaneVerticesMoveWithinItAndAreFixedWhereItMeetsASide) {
  const int n = 2;
  const TetMesh& m = test::feature_cube(n, 0, 1).mesh;
  const std::vector<VertexFreedom> f = vertex_freedoms(m);
  int inside = 0, meeting = 0;
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (std::abs(m.points[v][0] - 1) > 1e-12) continue;
    const std::size_t sides = sides_of(m.points[v], n).size();
    if (sides == 0) {
      ++inside;
      ASSERT_EQ(f[v].kind, Freedom::plane) << vert_name(v);
      EXPECT_EQ(std::abs(f[v].direction[0]), 1.0);
    } else {
      ++meeting;
      EXPECT_EQ(f[v].kind, Freedom::fixed) << vert_name(v);
    }
  }
  EXPECT_GT(inside, 0);
  EXPECT_GT(meeting, 0);
}

TEST(VertexFreedom, DisplacementsKeepToTheFreedom) {
  VertexFreedom line{Freedom::line, {0, 0, 1}};
  VertexFreedom plane{Freedom::plane, {0, 1, 0}};
  const Vec3 d = {0.3, -0.2, 0.7};
  EXPECT_EQ(allowed_displacement(line, d), (Vec3{0, 0, 0.7}));
  EXPECT_EQ(allowed_displacement(plane, d), (Vec3{0.3, 0, 0.7}));
  EXPECT_EQ(allowed_displacement(VertexFreedom{Freedom::fixed}, d), (Vec3{0, 0, 0}));
  EXPECT_EQ(allowed_displacement(VertexFreedom{}, d), d);
}

}  // namespace
