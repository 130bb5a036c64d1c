// Tetrahedra of zero or slightly negative volume in a combinatorially valid mesh (a flat and a
// slightly inverted tetrahedron, data/degenerate/make_slivers.py): every reader keeps them,
// oriented by their faces, with one warning; an orientation the faces contradict is an error
// naming the element (docs/formats.md, "Degenerate tetrahedra").
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/mesh/tet_mesh_io.h"
#include "core/mesh/tet_orientation.h"
#include "tests/support/error_of.h"

using namespace hexable;

namespace {

const std::string kDir = HEXABLE_DATA_DIR "/degenerate/";

int count_containing(const std::vector<std::string>& w, const std::string& part) {
  int n = 0;
  for (const auto& s : w) n += s.find(part) != std::string::npos;
  return n;
}

}  // namespace

TEST(DegenerateTets, Every_format_reads_the_flat_and_the_inverted_tetrahedron_with_one_warning) {
  std::vector<std::vector<std::array<int, 4>>> read;
  for (const char* ext : {"vtk", "mesh", "ovm"}) {
    SCOPED_TRACE(ext);
    const TetMeshFile f = read_tet_mesh(kDir + "slivers." + ext);
    ASSERT_EQ(f.mesh.num_tets(), 10);
    validate(f.mesh);
    EXPECT_EQ(degenerate_tets(f.mesh.points, f.mesh.tets), (std::vector<int>{0, 1}));
    ASSERT_EQ(f.warnings.size(), 1u) << f.warnings[0];
    EXPECT_EQ(count_containing(f.warnings, "2 tetrahedra of zero or negative volume kept, oriented by their faces "
                                           "(first: t0 (volume 0), t1 (volume -1.67e-08))"),
              1)
        << f.warnings[0];
    // Both flat tetrahedra are interior: their four faces have neighbours.
    for (int h = 0; h < 8; ++h) EXPECT_GE(f.mesh.opposite[h], 0) << h;
    read.push_back(f.mesh.tets);
  }
  EXPECT_EQ(read[0], read[1]);
  EXPECT_EQ(read[0], read[2]);
}

TEST(DegenerateTets, A_flat_tetrahedron_listed_mirrored_takes_its_neighbours_orientation) {
  const TetMeshFile f = read_tet_mesh(kDir + "slivers.vtk");
  std::vector<std::array<int, 4>> tets = f.mesh.tets;
  std::swap(tets[0][2], tets[0][3]);  // flat: its volume cannot tell
  std::swap(tets[1][0], tets[1][1]);  // slightly inverted the other way: positive by volume
  std::swap(tets[5][2], tets[5][3]);  // a clear one listed negative: reordered by its volume
  std::vector<std::string> w;
  const TetMesh m = build_tet_mesh_oriented(f.mesh.points, tets, &w, TetOrientation::kFaces);
  EXPECT_EQ(m.tets[0], f.mesh.tets[0]);
  EXPECT_EQ(degenerate_tets(m.points, m.tets), (std::vector<int>{0, 1}));
  EXPECT_EQ(count_containing(w, "3 negatively oriented tetrahedra reordered (first: t0)"), 1) << w[0];
  // Generated meshes keep the strict rule.
  EXPECT_EQ(hexable::testing::error_of([&] { build_tet_mesh(f.mesh.points, f.mesh.tets); }),
            "t0: zero volume (vertices v0 v1 v3 v4)");
}

TEST(DegenerateTets, Orientations_the_faces_contradict_are_errors_naming_the_element) {
  EXPECT_EQ(hexable::testing::error_of([] { read_tet_mesh(kDir + "slivers_inconsistent.ovm"); }),
            kDir + "slivers_inconsistent.ovm:71: polyhedron 4: half-face 29 is oriented against half-face 26 of the "
                   "same polyhedron (inconsistent orientation)");
  // Two clear tetrahedra on the same side of a face overlap, whatever their listing.
  const std::vector<Vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.2, 0.2, 2}};
  const std::string e = hexable::testing::error_of(
      [&] { build_tet_mesh_oriented(p, {{0, 1, 2, 3}, {0, 1, 2, 4}}, nullptr, TetOrientation::kFaces); });
  EXPECT_EQ(e, "face (v0 v1 v2): t0 and t1 lie on the same side of it (overlapping tetrahedra)");
}
