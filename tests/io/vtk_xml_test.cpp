// VTK XML .vtu as another tool writes it (meshio 5, data/gmsh/): ascii and inline base64 read
// to the same mesh, tags and field as the legacy VTK they were converted from; VTK's own
// two-stream base64 layout and malformed input (docs/formats.md, "VTK XML .vtu").
#include "core/io/vtk_xml.h"

#include <gtest/gtest.h>

#include "core/field/field_io.h"
#include "core/mesh/tet_mesh_io.h"
#include "tests/support/error_of.h"

using namespace hexable;

namespace {

const std::string kDir = HEXABLE_DATA_DIR "/gmsh/";

std::string error_of(const std::string& text) {
  return hexable::testing::error_of([&] { io::parse_vtu(text, "m.vtu"); });
}

// A one-tetrahedron grid whose arrays are given as the DataArray bodies.
std::string grid(const std::string& points, const std::string& attrs = "format=\"ascii\"") {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "<UnstructuredGrid>\n<Piece NumberOfPoints=\"4\" NumberOfCells=\"1\">\n<Points>\n"
         "<DataArray type=\"Float64\" NumberOfComponents=\"3\" " + attrs + ">\n" + points + "\n</DataArray>\n</Points>\n"
         "<Cells>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 3</DataArray>\n"
         "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">4</DataArray>\n"
         "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">10</DataArray>\n</Cells>\n</Piece>\n"
         "</UnstructuredGrid>\n</VTKFile>\n";
}

}  // namespace

TEST(VtkXml, Ascii_and_base64_read_as_the_legacy_file) {
  const TetMeshFile vtk = read_tet_mesh(kDir + "box.vtk");
  for (const char* name : {"box_ascii.vtu", "box_base64.vtu"}) {
    SCOPED_TRACE(name);
    const TetMeshFile f = read_tet_mesh(kDir + name);
    EXPECT_TRUE(f.warnings.empty());
    EXPECT_EQ(f.mesh.tets, vtk.mesh.tets);
    EXPECT_EQ(f.mesh.tags.half_face, vtk.mesh.tags.half_face);
    EXPECT_EQ(f.mesh.tags.edge, vtk.mesh.tags.edge);
    EXPECT_EQ(f.mesh.tags.vertex, vtk.mesh.tags.vertex);
    ASSERT_EQ(f.mesh.points.size(), vtk.mesh.points.size());
    for (std::size_t i = 0; i < f.mesh.points.size(); ++i)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(f.mesh.points[i][c], vtk.mesh.points[i][c], 1e-10);  // ascii: 12 digits
  }
  // A field: frames and matchings as cell data, base64.
  const FieldFile ff = read_field(kDir + "box_field.vtu");
  EXPECT_EQ(ff.mesh.num_tets(), 218);
  EXPECT_EQ(ff.frames.size(), 218u);
  EXPECT_EQ(ff.matching.size(), 4u * 218);
  EXPECT_EQ(ff.frame_disagreements, 0);
}

TEST(VtkXml, Header_and_data_as_two_base64_streams_as_vtk_writes_them) {
  // 96 bytes of 12 doubles: header "YAAAAA==" (96 as UInt32), then the data.
  const std::string b64 = std::string("YAAAAA==") +
                          "AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA8D8AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAADwPwAAAAAAAAAA"
                          "AAAAAAAAAAAAAAAAAAAAAAAAAAAAAPA/";
  const io::VtkLegacy v = io::parse_vtu(grid(b64, "format=\"binary\""), "m.vtu");
  ASSERT_EQ(v.points.size(), 4u);
  EXPECT_EQ(v.points[1], (std::array<double, 3>{1, 0, 0}));
  EXPECT_EQ(v.points[3], (std::array<double, 3>{0, 0, 1}));
  EXPECT_EQ(v.cell_types, std::vector<int>{10});
}

TEST(VtkXml, Malformed_input_names_file_and_line) {
  const std::string pts = "0 0 0 1 0 0 0 1 0 0 0 1";
  EXPECT_EQ(error_of(grid(pts)), "");
  EXPECT_EQ(error_of(grid("0 0 0 1 0 0 0 1 0 0 0")), "m.vtu:6: DataArray '?': 11 values, expected 12");
  EXPECT_EQ(error_of(grid("0 0 0 1 0 0 0 1 0 0 0 x")), "m.vtu:7: DataArray '?': 'x' is not a number");
  EXPECT_EQ(error_of(grid(pts, "format=\"appended\" offset=\"0\"")),
            "m.vtu:6: DataArray '?': format 'appended' is not read (ascii or binary)");
  EXPECT_EQ(error_of(grid("AAAA", "format=\"binary\"")), "m.vtu:6: DataArray '?': bad base64 header");
  std::string compressed = grid(pts);
  compressed.replace(compressed.find("byte_order"), 0, "compressor=\"vtkZLibDataCompressor\" ");
  EXPECT_EQ(error_of(compressed), "m.vtu:2: compressed data (vtkZLibDataCompressor) is not read");
  std::string far = grid(pts);
  far.replace(far.find("0 1 2 3"), 7, "0 1 2 4");
  EXPECT_EQ(error_of(far), "m.vtu:11: connectivity: point id 4.000000 is outside 0..3");
  // Found by fuzz_vtk_xml: a type outside int was converted to int (undefined behaviour).
  std::string huge = grid(pts);
  huge.replace(huge.find(">10<") + 1, 2, "1e10");
  EXPECT_EQ(error_of(huge), "m.vtu:13: cell type 10000000000.000000 is not a VTK cell type (0..255)");
  std::string half = grid(pts);
  half.replace(half.find(">4<") + 1, 1, "3.5");
  EXPECT_EQ(error_of(half), "m.vtu:12: offset 3.500000 is not an integer");
  EXPECT_EQ(error_of("<VTKFile type=\"PolyData\">\n</VTKFile>"), "m.vtu:1: not an unstructured grid (VTKFile type 'PolyData')");
  EXPECT_EQ(error_of("<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"1\"></Piece>"),
            "m.vtu:1: <Piece> without NumberOfPoints and NumberOfCells");
  EXPECT_EQ(error_of("hello"), "m.vtu: not a VTK XML file (no <VTKFile>)");
}
