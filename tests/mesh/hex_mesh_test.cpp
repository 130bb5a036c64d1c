#include "core/mesh/hex_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "core/mesh/hex_mesh_io.h"
#include "core/util/error.h"
#include "tests/support/error_of.h"

namespace {

hexable::HexMesh cube() {
  hexable::HexMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  m.hexes = {{0, 1, 2, 3, 4, 5, 6, 7}};
  return m;
}

std::string error_of(const hexable::HexMesh& m) {
  return hexable::testing::error_of([&] { hexable::validate(m); });
}

TEST(HexMesh, CornerFramesOfTheUnitCubeArePositive) {
  // Each of the 8 corner frames of the unit cube is the identity up to a rotation: det 1.
  EXPECT_EQ(hexable::corner_volume(cube(), 0), 8.0);
  auto flipped = cube();
  flipped.hexes[0] = {1, 0, 3, 2, 5, 4, 7, 6};
  EXPECT_EQ(hexable::corner_volume(flipped, 0), -8.0);
}

TEST(HexMesh, ValidationErrorsNameTheElement) {
  auto m = cube();
  EXPECT_EQ(error_of(hexable::HexMesh{m.points, {}}), "the mesh has no hexahedra");
  m.hexes[0][5] = 8;
  EXPECT_EQ(error_of(m), "h0: vertex id 8 is out of range 0..7");
  m.hexes[0][5] = 1;
  EXPECT_EQ(error_of(m), "h0: vertex v1 repeats (degenerate hexahedron)");
  // Three cubes on one quad: the cube, its mirror below, and a copy of the mirror.
  m = cube();
  for (int i = 0; i < 4; ++i) m.points.push_back({m.points[i][0], m.points[i][1], -1});
  m.hexes.push_back({8, 9, 10, 11, 0, 1, 2, 3});
  EXPECT_EQ(error_of(m), "");
  m.hexes.push_back({8, 9, 10, 11, 0, 1, 2, 3});
  EXPECT_NE(error_of(m).find("is in more than two hexahedra: h0, h1, h2"), std::string::npos) << error_of(m);
  // The same neighbour inverted uses the shared quad with the same orientation.
  m.hexes.pop_back();
  m.hexes.back() = {0, 1, 2, 3, 8, 9, 10, 11};
  EXPECT_NE(error_of(m).find("use it with the same orientation"), std::string::npos) << error_of(m);
}

TEST(HexMesh, UnusedVerticesAreReportedNotFatal) {
  auto m = cube();
  m.points.push_back({5, 5, 5});
  const auto t = hexable::validate(m);
  EXPECT_EQ(t.unused_vertices, std::vector<int>{8});
  EXPECT_EQ(t.num_used_vertices(), 8);
}

TEST(HexMeshIo, EightVertexCellsLabelledTetraAreReadWithOneWarning) {
  hexable::io::VtkLegacy vtk = hexable::hex_mesh_to_vtk(cube());
  const int tri[] = {0, 1, 2}, hex[] = {0, 1, 2, 3, 4, 5, 6, 7};
  vtk.add_cell(5, tri);
  vtk.add_cell(10, hex);
  vtk.add_cell(10, hex);
  std::istringstream in(hexable::io::write_vtk_legacy(vtk));
  const auto r = hexable::hex_mesh_from_vtk(hexable::io::read_vtk_legacy(in, "m.vtk"), "m.vtk");
  EXPECT_EQ(r.mesh.hexes.size(), 3u);
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_EQ(r.warnings[0], "m.vtk:17: cell 2 has 8 vertices but VTK type 10 (tetrahedron); read as a hexahedron, as are all 2 such cells");
  EXPECT_EQ(r.warnings[1], "m.vtk:16: skipped 1 cells that are not hexahedra (1 of type 5), the first is cell 1");
}

TEST(HexMeshIo, VoxelsAreReordered) {
  hexable::io::VtkLegacy vtk;
  vtk.points = cube().points;
  const int voxel[] = {0, 1, 3, 2, 4, 5, 7, 6};
  vtk.add_cell(11, voxel);
  const auto r = hexable::hex_mesh_from_vtk(vtk, "v.vtk");
  EXPECT_EQ(r.mesh.hexes, cube().hexes);
}

TEST(HexMeshIo, OvmCellsWithInwardHalfFacesAreReadPositively) {
  const auto path = std::string(HEXABLE_DATA_DIR) + "/meshes/valence5_edge.ovm";
  const auto out = hexable::hex_mesh_from_ovm(hexable::io::read_ovm(path), path);
  auto inward = hexable::io::read_ovm(path);
  for (auto& hf : inward.polyhedra.items) hf ^= 1;
  const auto in = hexable::hex_mesh_from_ovm(inward, path);
  ASSERT_EQ(in.mesh.hexes.size(), out.mesh.hexes.size());
  for (std::size_t h = 0; h < in.mesh.hexes.size(); ++h) {
    auto a = in.mesh.hexes[h], b = out.mesh.hexes[h];
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b) << "h" << h;
  }
  // Both read positively oriented.
  EXPECT_GT(hexable::corner_volume(in.mesh, 0), 0);
  EXPECT_GT(hexable::corner_volume(out.mesh, 0), 0);
  hexable::validate(in.mesh);
}

TEST(HexMeshIo, BadCellsAreErrorsNamingTheLine) {
  hexable::io::VtkLegacy vtk;
  vtk.points = cube().points;
  const int seven[] = {0, 1, 2, 3, 4, 5, 6};
  vtk.add_cell(12, seven);
  vtk.cell_lines[0] = 9;
  EXPECT_EQ(hexable::testing::error_of([&] { hexable::hex_mesh_from_vtk(vtk, "b.vtk"); }),
            "b.vtk:9: cell 0 of VTK type 12 has 7 vertices, not 8");
  std::istringstream tet(
      "OVM ASCII\nVertices\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\nEdges\n6\n0 1\n1 2\n2 0\n0 3\n1 3\n2 3\n"
      "Faces\n4\n3 5 3 1\n3 0 8 7\n3 2 10 9\n3 4 6 11\nPolyhedra\n1\n4 0 2 4 6\n");
  EXPECT_EQ(hexable::testing::error_of([&] { hexable::hex_mesh_from_ovm(hexable::io::read_ovm(tet, "t.ovm"), "t.ovm"); }),
            "t.ovm:24: polyhedron 0 has 4 faces, not the 6 of a hexahedron");
}

}  // namespace
