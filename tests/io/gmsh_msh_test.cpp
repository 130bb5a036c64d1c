// gmsh's .msh as gmsh 4.8.4 writes it (data/gmsh/, made by make_box.py with gmsh itself): 4.1
// and 2.2 ASCII read to the same tet mesh as gmsh's own VTK of it, physical tags as feature
// tags; malformed input names file and line (docs/formats.md, "gmsh .msh").
#include "core/io/gmsh_msh.h"

#include <gtest/gtest.h>

#include <sstream>

#include "core/mesh/tet_mesh_io.h"
#include "tests/support/error_of.h"

using namespace hexable;

namespace {

const std::string kDir = HEXABLE_DATA_DIR "/gmsh/";

std::string error_of(const std::string& text) {
  return hexable::testing::error_of([&] {
    std::istringstream in(text);
    io::read_msh(in, "m.msh");
  });
}

// The feature tags read from the .msh are those of gmsh's own VTK (CellEntityIds, which gmsh
// writes as the physical tag), in make_box.py's convention: 100 * dim + entity tag.
void expect_physical_tags(const TetMesh& msh, const TetMesh& vtk) {
  EXPECT_EQ(msh.tags.half_face, vtk.tags.half_face);
  EXPECT_EQ(msh.tags.edge, vtk.tags.edge);
  EXPECT_EQ(msh.tags.vertex, vtk.tags.vertex);
  int faces = 0, edges = 0, points = 0;
  for (int t : msh.tags.half_face) faces += t > 200 && t <= 206;
  for (int t : msh.tags.edge) edges += t > 100 && t <= 112;
  for (int t : msh.tags.vertex) points += t > 0 && t <= 8;
  EXPECT_EQ(faces, 84);  // boundary triangles, one tagged half-face each
  EXPECT_EQ(edges, 24);
  EXPECT_EQ(points, 8);
}

}  // namespace

TEST(GmshMsh, Versions_4_1_and_2_2_read_as_gmsh_s_own_vtk) {
  const TetMeshFile vtk = read_tet_mesh(kDir + "box.vtk");
  for (const char* name : {"box41.msh", "box22.msh"}) {
    SCOPED_TRACE(name);
    const io::Msh raw = io::read_msh(kDir + name);
    ASSERT_NE(raw.find(4), nullptr);
    EXPECT_EQ(raw.find(4)->size(), 100);
    EXPECT_EQ(raw.find(2)->size(), 84);
    EXPECT_EQ(raw.find(1)->size(), 24);
    EXPECT_EQ(raw.find(15)->size(), 8);
    const TetMeshFile f = read_tet_mesh(kDir + name);
    EXPECT_TRUE(f.warnings.empty()) << f.warnings[0];
    validate(f.mesh);
    EXPECT_EQ(f.mesh.points, vtk.mesh.points);
    EXPECT_EQ(f.mesh.tets, vtk.mesh.tets);
    expect_physical_tags(f.mesh, vtk.mesh);
  }
}

TEST(GmshMsh, Without_physical_groups_the_entity_tags_are_the_feature_tags) {
  const std::string text =
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n$EndNodes\n"
      "$Elements\n2\n1 2 2 0 7 1 2 3\n2 4 2 0 1 1 2 3 4\n$EndElements\n";
  std::istringstream in(text);
  const TetMeshFile f = tet_mesh_from_msh(io::read_msh(in, "m.msh"), "m.msh");
  int tagged = 0;
  for (int t : f.mesh.tags.half_face) tagged += t == 7;
  EXPECT_EQ(tagged, 1);
}

TEST(GmshMsh, Malformed_input_names_file_and_line) {
  const std::string head = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  EXPECT_EQ(error_of("$MeshFormat\n3.0 0 8\n$EndMeshFormat\n"), "m.msh:2: gmsh format version 3.0 (this reader knows 4.1 and 2.2)");
  EXPECT_EQ(error_of("$MeshFormat\n4.1 1 8\n$EndMeshFormat\n"),
            "m.msh:2: a binary .msh file (only ASCII is read: gmsh -format msh41 or msh22 without -bin)");
  EXPECT_EQ(error_of("solid\n"), "m.msh:1: not a gmsh file (expected $MeshFormat, found 'solid')");
  EXPECT_EQ(error_of(head + "$Nodes\n1\n1 0 0 0\n$Elements\n"), "m.msh:7: expected $EndNodes, found '$Elements'");
  EXPECT_EQ(error_of(head + "$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n1\n1 4 2 0 1 1 1 1 9\n$EndElements\n"),
            "m.msh:10: element 1: node 9 is not in $Nodes");
  EXPECT_EQ(error_of(head + "$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n1\n1 99 0 1\n$EndElements\n"),
            "m.msh:10: element type 99 is not known to this reader");
  EXPECT_EQ(error_of(head + "$Nodes\n2\n1 0 0 0\n1 1 0 0\n$EndNodes\n"), "m.msh:7: node 1 is listed twice");
  EXPECT_EQ(error_of(head + "$Nodes\n1\n1 0 x 0\n$EndNodes\n"), "m.msh:6: expected a node coordinate (a number), found 'x'");
  EXPECT_EQ(error_of(head + "$Comments\nhello\n"), "m.msh:6: no $EndComments before the end of the file");
  EXPECT_EQ(error_of(head), "m.msh:4: no $Nodes section");
  const std::string e = hexable::testing::error_of([&] {
    std::istringstream in(head + "$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n1\n1 15 2 0 1 1\n$EndElements\n");
    tet_mesh_from_msh(io::read_msh(in, "m.msh"), "m.msh");
  });
  EXPECT_EQ(e, "m.msh: no tetrahedra (gmsh element type 4)");
}
