// The feature-aligned smooth field (core/field/sh/aligned_field.h): constant on axis-aligned
// boxes, exact alignment on every feature triangle, refinement never raising the energy,
// rotation equivariance, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/field/edge_type.h"
#include "core/field/sh/aligned_field.h"
#include "core/field/sh/sh_frame.h"
#include "core/mesh/generate/tet_grid.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/util/random.h"
#include "core/util/rotation.h"
#include "tests/support/error_of.h"
#include "tests/support/hexme_data.h"

namespace sh = hexable::sh;
using hexable::TetMesh;

namespace {

TetMesh hexme(const std::string& name) { return hexable::read_tet_mesh(hexable::test::hexme_mesh(name)).mesh; }

std::vector<int> singular_edges(const TetMesh& m, const hexable::OctField& f) {
  return sh::singular_edges(m, hexable::edge_types(m, f));
}

void expect_constant(const sh::AlignedField& a) {
  EXPECT_TRUE(singular_edges(a.mesh, a.field).empty());
  EXPECT_EQ(sh::face_alignment(a.mesh, a.field.frames, a.constraints).count > 0, true);
  EXPECT_LT(sh::face_alignment(a.mesh, a.field.frames, a.constraints).max_deg, 1e-6);
  EXPECT_LT(sh::curve_alignment(a.mesh, a.field.frames, a.constraints).max_deg, 1e-6);
  // Constant: neighbouring frames agree mod Oct on every interior face.
  double jump = 0;
  for (int h = 0; h < a.mesh.num_half_faces(); ++h)
    if (a.mesh.opposite[h] >= 0) jump += sh::frame_distance2(a.field.frames[h / 4], a.field.frames[a.mesh.opposite[h] / 4]);
  EXPECT_LT(jump, 1e-9);
  EXPECT_LT(a.smooth.energy_refined, 1e-12);
}

}  // namespace

TEST(AlignedField, Untagged_grid_box_gets_the_constant_field) {
  const TetMesh m = hexable::tet_grid(4, 3, 5, 0.5);
  const sh::AlignedField a = sh::aligned_field(m);
  EXPECT_TRUE(a.constraints.untagged);
  EXPECT_EQ(a.constraints.count[static_cast<int>(sh::ConstraintKind::corner)], 8);
  EXPECT_EQ(a.constraints.contradictory_corners, 0);
  EXPECT_EQ(a.unresolved_tets, 0);
  EXPECT_GT(a.splits, 0);  // the Freudenthal cubes at box edges have two boundary faces
  for (int t = 0; t < a.mesh.num_tets(); ++t) ASSERT_LE(sh::feature_half_faces(a.mesh, t).size(), 1u) << "t" << t;
  expect_constant(a);
}

TEST(AlignedField, HexMe_cube_gets_the_constant_field) {
  const sh::AlignedField a = sh::aligned_field(hexme("s01c_cube.vtk"));
  EXPECT_FALSE(a.constraints.untagged);
  EXPECT_EQ(a.constraints.seam_edges, 0);
  EXPECT_GT(a.constraints.crease_edges, 0);
  expect_constant(a);
}

TEST(AlignedField, Alignment_is_exact_and_refinement_never_raises_the_energy) {
  int meshes = 0, singular = 0;
  for (const char* name : {"s02c_prism.vtk", "s04c_tetrahedron.vtk", "s10c_cyl_cutsphere.vtk", "n14c_octahedron.vtk"}) {
    const sh::AlignedField a = sh::aligned_field(hexme(name));
    const sh::AlignmentStats s = sh::face_alignment(a.mesh, a.field.frames, a.constraints);
    EXPECT_GT(s.count, 100) << name;
    EXPECT_LT(s.max_deg, 1e-6) << name;
    EXPECT_LE(a.smooth.energy_refined, a.smooth.energy_projected) << name;
    EXPECT_GT(a.smooth.energy_projected, 0) << name;
    hexable::validate(a.mesh, a.field);
    singular += !singular_edges(a.mesh, a.field).empty();
    ++meshes;
  }
  EXPECT_EQ(meshes, 4);
  EXPECT_GE(singular, 2);  // the check ran on fields with singularities, not only constant ones
}

// Rotating the input rotates the field: the same singular edges, the same energy to rounding.
TEST(AlignedField, Rotating_the_mesh_rotates_the_field) {
  const std::uint64_t seed = 20261217;
  std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
  hexable::Rng rng(seed);
  const TetMesh base = hexme("s02c_prism.vtk");
  const sh::AlignedField ref = sh::aligned_field(base);
  const std::vector<int> ref_singular = singular_edges(ref.mesh, ref.field);
  ASSERT_FALSE(ref_singular.empty());
  int cases = 0;
  for (int k = 0; k < 4; ++k) {
    const hexable::Quat r = hexable::random_unit_quaternion(rng);
    TetMesh m = base;
    for (auto& p : m.points) p = hexable::rotate(r, p);
    const sh::AlignedField a = sh::aligned_field(m);
    EXPECT_EQ(a.splits, ref.splits);
    EXPECT_EQ(singular_edges(a.mesh, a.field), ref_singular) << "rotation " << k;
    EXPECT_NEAR(a.smooth.energy_refined, ref.smooth.energy_refined, 1e-6 * ref.smooth.energy_refined) << "rotation " << k;
    EXPECT_NEAR(a.smooth.energy_projected, ref.smooth.energy_projected, 1e-6 * ref.smooth.energy_projected);
    ++cases;
  }
  EXPECT_EQ(cases, 4);
}

TEST(AlignedField, Contradictory_corners_are_resolved_and_counted) {
  // A tetrahedron cut into four at an inner point: four corners of three faces at about 70
  // degrees, each face in its own small tetrahedron (no splits needed).
  const std::vector<hexable::Vec3> p = {{0, 0, 0}, {1, 0, 0}, {0.5, 0.9, 0}, {0.5, 0.3, 0.8}, {0.5, 0.3, 0.2}};
  std::vector<std::array<int, 4>> tets;
  for (const auto& f : hexable::kTetFace) tets.push_back({f[0], f[1], f[2], 4});
  const TetMesh m = hexable::build_tet_mesh(p, tets);
  const sh::FeatureConstraints c = sh::feature_constraints(m);
  EXPECT_EQ(c.count[static_cast<int>(sh::ConstraintKind::corner)], 4);
  EXPECT_EQ(c.contradictory_corners, 4);
  const sh::AlignedField a = sh::aligned_field(m);
  EXPECT_EQ(a.splits, 0);
  EXPECT_EQ(a.unresolved_tets, 0);
  EXPECT_LT(sh::face_alignment(a.mesh, a.field.frames, a.constraints).max_deg, 1e-6);
  EXPECT_LE(a.smooth.energy_refined, a.smooth.energy_projected);
}

TEST(AlignedField, A_lone_tetrahedron_is_split_until_each_piece_has_one_feature_face) {
  const TetMesh m = hexable::build_tet_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{{0, 1, 2, 3}}});
  const sh::AlignedField a = sh::aligned_field(m);
  EXPECT_GT(a.splits, 1);
  EXPECT_EQ(a.unresolved_tets, 0);
  for (int t = 0; t < a.mesh.num_tets(); ++t) ASSERT_LE(sh::feature_half_faces(a.mesh, t).size(), 1u) << "t" << t;
  EXPECT_LT(sh::face_alignment(a.mesh, a.field.frames, a.constraints).max_deg, 1e-6);
}

TEST(AlignedField, Non_finite_points_are_errors_naming_the_vertex) {
  TetMesh m = hexable::tet_grid(1, 1, 1);
  m.points[3][1] = std::nan("");
  EXPECT_EQ(hexable::testing::error_of([&] { sh::feature_constraints(m); }), "v3: non-finite coordinates");
}
