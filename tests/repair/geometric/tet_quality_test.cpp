// The tetrahedron qualities of 7.4.2 (core/repair/geometric/tet_quality.h): known values on the
// regular and the corner tetrahedron, invariance under rigid motions and scaling (rapidcheck),
// the barrier on flat and inverted tetrahedra, and the mesh summary.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/repair/geometric/tet_quality.h"
#include "core/util/rotation.h"

namespace {

using namespace hexable;

const Vec3 kA{0, 0, 0}, kB{1, 0, 0}, kC{0.5, std::sqrt(3.0) / 2, 0}, kD{0.5, std::sqrt(3.0) / 6, std::sqrt(2.0 / 3)};

TEST(TetQuality, RegularTetrahedronHasScaledJacobianOneAndDistortionThree) {
  EXPECT_NEAR(scaled_jacobian(kA, kB, kC, kD), 1.0, 1e-12);
  EXPECT_NEAR(shape_distortion(kA, kB, kC, kD), 3.0, 1e-12);
}

TEST(TetQuality, CornerTetrahedronHasScaledJacobianOneOverRootTwo) {
  // The largest corner product of edge lengths is 1 * sqrt2 * sqrt2 = 2 (at (1, 0, 0)); 6V = 1.
  EXPECT_NEAR(scaled_jacobian({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}), 1 / std::sqrt(2.0), 1e-12);
  EXPECT_GT(shape_distortion({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}), 3.0);
}

TEST(TetQuality, FlatAndInvertedTetrahedraAreBarred) {
  EXPECT_LT(scaled_jacobian(kA, kC, kB, kD), 0);  // two vertices swapped
  EXPECT_TRUE(std::isinf(shape_distortion(kA, kC, kB, kD)));
  EXPECT_TRUE(std::isinf(shape_distortion(kA, kB, kC, {0.3, 0.3, 0})));
  double previous = 3;
  for (double h : {0.5, 0.1, 0.01, 0.001}) {  // the apex lowered towards the base: distortion grows
    const double q = shape_distortion(kA, kB, kC, {0.5, std::sqrt(3.0) / 6, h});
    EXPECT_GT(q, previous);
    previous = q;
  }
}

RC_GTEST_PROP(TetQuality, Both_measures_are_invariant_under_rotation_translation_and_scale, ()) {
  const auto coord = [] { return *rc::gen::inRange(-1000, 1000) / 500.0; };
  std::array<Vec3, 4> p;
  for (Vec3& x : p) x = {coord(), coord(), coord()};
  RC_PRE(std::abs(orient3d(p[0], p[1], p[2], p[3])) > 1e-3);
  if (orient3d(p[0], p[1], p[2], p[3]) < 0) std::swap(p[1], p[2]);
  const Quat q = quat_normalised({coord(), coord(), coord(), coord() + 0.01});
  const double scale = 0.1 + *rc::gen::inRange(0, 100) / 10.0;
  const Vec3 shift = {coord(), coord(), coord()};
  std::array<Vec3, 4> moved;
  for (int i = 0; i < 4; ++i) {
    const Vec3 r = rotate(q, p[i]);
    for (int a = 0; a < 3; ++a) moved[i][a] = scale * r[a] + shift[a];
  }
  const double sj = scaled_jacobian(p[0], p[1], p[2], p[3]), q0 = shape_distortion(p[0], p[1], p[2], p[3]);
  RC_ASSERT(sj > 0);
  RC_ASSERT(sj <= 1 + 1e-9);
  RC_ASSERT(q0 >= 3 - 1e-9);
  RC_ASSERT(std::abs(scaled_jacobian(moved[0], moved[1], moved[2], moved[3]) - sj) < 1e-8);
  RC_ASSERT(std::abs(shape_distortion(moved[0], moved[1], moved[2], moved[3]) - q0) < 1e-7 * q0);
}

TEST(TetQuality, MeshSummaryOfASplitCube) {
  const HexMesh h = structured_grid(1, 1, 1);
  const HexSplit s = split_hexes(h.points, h.hexes);
  const TetQuality q = tet_quality(s.mesh);
  EXPECT_EQ(q.tets, 24);
  EXPECT_EQ(q.inverted, 0);
  EXPECT_GT(q.min_scaled_jacobian, 0);
  EXPECT_LE(q.min_scaled_jacobian, q.mean_scaled_jacobian);
  EXPECT_NEAR(q.min_scaled_jacobian, 1 / std::sqrt(3.0), 1e-12);  // every tetrahedron (a, b, face centre, cell centre)
  EXPECT_NEAR(q.mean_scaled_jacobian, 1 / std::sqrt(3.0), 1e-12);
}

}  // namespace
