// Tet mesh files: HexMe VTK with tags, MEDIT, OVM, and the bad inputs each must name (frames
// and matchings: tests/field/field_io_test.cpp).
#include "core/mesh/tet_mesh_io.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/util/error.h"
#include "tests/support/error_of.h"
#include "tests/support/hexme_data.h"

using namespace hexable;

namespace {
TetMeshFile from_vtk_text(const std::string& text, const std::string& name = "t.vtk") {
  std::istringstream in(text);
  return tet_mesh_from_vtk(io::read_vtk_legacy(in, name), name);
}

std::string error_of(const std::string& text) {
  return hexable::testing::error_of([&] { from_vtk_text(text); });
}
}  // namespace

TEST(TetMeshIo, HexMeCubeHasFeatureTags) {
  const std::string path = hexable::test::hexme_mesh("s01c_cube.vtk");
  const TetMeshFile f = read_tet_mesh(path);
  validate(f.mesh);
  int points = 0, curves = 0, surfaces = 0;
  for (int t : f.mesh.tags.vertex) points += t >= 0;
  for (int t : f.mesh.tags.edge) curves += t >= 0;
  for (int t : f.mesh.tags.half_face) surfaces += t >= 0;
  EXPECT_EQ(points, 8);  // the cube's corners
  EXPECT_GT(curves, 12);
  int boundary = 0;
  for (int o : f.mesh.opposite) boundary += o < 0;
  EXPECT_EQ(surfaces, boundary);  // every boundary triangle lies on a CAD face
}

// An industrial part (HexMe i10, a CAD model of a mechanical part): every feature cell of the
// file becomes a tag, and the tags sit where the CAD puts them.
TEST(TetMeshIo, HexMeIndustrialPartKeepsEveryFeatureCell) {
  const std::string path = hexable::test::hexme_mesh("i10c_simp.vtk");
  const auto vtk = hexable::io::read_vtk_legacy(path);
  int file_points = 0, file_curves = 0, file_surfaces = 0;
  for (const int t : vtk.cell_types) {
    file_points += t == 1;
    file_curves += t == 3;
    file_surfaces += t == 5;
  }
  const TetMeshFile f = read_tet_mesh(path);
  validate(f.mesh);
  int points = 0, curves = 0, surfaces = 0, boundary = 0, curves_on_boundary = 0;
  for (int t : f.mesh.tags.vertex) points += t >= 0;
  for (int e = 0; e < f.mesh.num_edges(); ++e) {
    curves += f.mesh.tags.edge[e] >= 0;
    curves_on_boundary += f.mesh.tags.edge[e] >= 0 && f.mesh.edge_boundary[e];
  }
  for (int h = 0; h < f.mesh.num_half_faces(); ++h) {
    surfaces += f.mesh.tags.half_face[h] >= 0;
    boundary += f.mesh.opposite[h] < 0;
  }
  EXPECT_EQ(points, file_points);
  EXPECT_EQ(points, 19);
  EXPECT_EQ(curves, file_curves);
  EXPECT_EQ(curves_on_boundary, curves);  // a solid part: every CAD curve on its surface
  EXPECT_EQ(surfaces, file_surfaces);
  EXPECT_EQ(surfaces, boundary);
}

TEST(TetMeshIo, MeditAndOvmTets) {
  std::istringstream medit(
      "MeshVersionFormatted 2\nDimension 3\nVertices 5\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 -1 0\n"
      "Tetrahedra 2\n1 2 3 4 1\n1 3 2 5 1\nTriangles 2\n1 2 4 7\n1 2 3 8\nEnd\n");
  const TetMeshFile m = tet_mesh_from_medit(io::read_medit(medit, "t.mesh"), "t.mesh");
  validate(m.mesh);
  EXPECT_EQ(m.mesh.num_tets(), 2);
  EXPECT_EQ(m.mesh.tags.half_face[find_boundary_face(m.mesh, 0, 1, 3)], 7);
  const int inner = find_face(m.mesh, 0, 1, 2);  // an interior feature surface: both sides
  ASSERT_GE(m.mesh.opposite[inner], 0);
  EXPECT_EQ(m.mesh.tags.half_face[inner], 8);
  EXPECT_EQ(m.mesh.tags.half_face[m.mesh.opposite[inner]], 8);
  EXPECT_TRUE(m.warnings.empty());
  std::istringstream ovm(
      "OVM ASCII\nVertices\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\nEdges\n6\n0 1\n0 2\n0 3\n1 2\n1 3\n2 3\n"
      "Faces\n4\n3 0 6 3\n3 2 10 5\n3 4 9 1\n3 6 10 9\nPolyhedra\n1\n4 0 2 4 7\n");  // face 3 reversed: (1 3 2)
  const TetMeshFile o = tet_mesh_from_ovm(io::read_ovm(ovm, "t.ovm"), "t.ovm");
  validate(o.mesh);
  EXPECT_EQ(o.mesh.num_tets(), 1);
}

TEST(TetMeshIo, RepeatedPointsAreMergedWithWarning) {
  // Two tetrahedra on one face whose third vertex is given twice (ids 2 and 5).
  const TetMeshFile f = from_vtk_text(
      "# vtk DataFile Version 2.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 6 double\n"
      "0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 0 -1\n0 1 0\nCELLS 2 10\n4 0 1 2 3\n4 0 5 1 4\nCELL_TYPES 2\n10\n10\n");
  validate(f.mesh);
  EXPECT_GE(f.mesh.opposite[find_face(f.mesh, 0, 1, 2)], 0);
  ASSERT_EQ(f.warnings.size(), 1u);
  EXPECT_NE(f.warnings[0].find("v5 = v2"), std::string::npos) << f.warnings[0];
}

TEST(TetMeshIo, NonFinitePointsAreErrorsEvenWhenUnused) {
  const std::string head = "# vtk DataFile Version 2.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 5 double\n"
                           "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  const std::string tet = "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n";
  EXPECT_EQ(error_of(head + "nan 0 0\n" + tet), "t.vtk: point v4 (counting from 0) has a coordinate that is not finite");
  EXPECT_EQ(error_of(head + "0 -inf 0\n" + tet), "t.vtk: point v4 (counting from 0) has a coordinate that is not finite");
  EXPECT_EQ(error_of(head + "0 0 -1\n" + tet), "");  // the same file with a finite unused point
  std::istringstream medit("MeshVersionFormatted 2\nDimension 3\nVertices 4\n0 0 0 0\n1 0 0 0\n0 nan 0 0\n0 0 1 0\n"
                           "Tetrahedra 1\n1 2 3 4 1\nEnd\n");
  EXPECT_EQ(hexable::testing::error_of([&] { tet_mesh_from_medit(io::read_medit(medit, "t.mesh"), "t.mesh"); }),
            "t.mesh: point v2 (counting from 0) has a coordinate that is not finite");
  std::istringstream ovm("OVM ASCII\nVertices\n5\n0 0 0\n1 0 0\n0 1 0\n0 0 1\ninf 0 0\nEdges\n6\n0 1\n0 2\n0 3\n1 2\n1 3\n2 3\n"
                         "Faces\n4\n3 0 6 3\n3 2 10 5\n3 4 9 1\n3 6 10 9\nPolyhedra\n1\n4 0 2 4 7\n");  // face 3 reversed: (1 3 2)
  EXPECT_EQ(hexable::testing::error_of([&] { tet_mesh_from_ovm(io::read_ovm(ovm, "t.ovm"), "t.ovm"); }),
            "t.ovm: point v4 (counting from 0) has a coordinate that is not finite");
}

TEST(TetMeshIo, NoTetrahedraIsAnError) {
  const std::string s = error_of(
      "# vtk DataFile Version 2.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 3 double\n0 0 0\n1 0 0\n0 1 0\n"
      "CELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n5\n");
  EXPECT_NE(s.find("no tetrahedra"), std::string::npos) << s;
}
