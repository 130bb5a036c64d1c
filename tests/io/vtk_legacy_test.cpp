#include "core/io/vtk_legacy.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "core/util/error.h"
#include "tests/support/error_of.h"
#include "tests/support/hexme_data.h"

namespace {

using hexable::io::read_vtk_legacy;

hexable::io::VtkLegacy parse(const std::string& text) {
  std::istringstream in(text);
  return read_vtk_legacy(in, "t.vtk");
}

std::string error_of(const std::string& text) {
  return hexable::testing::error_of([&] { parse(text); });
}

const char* kHeader = "# vtk DataFile Version 2.0\ntitle\nASCII\nDATASET UNSTRUCTURED_GRID\n";

TEST(VtkLegacy, ReadsCellsScalarsAndFieldArrays) {
  const auto v = parse(std::string(kHeader) +
                       "POINTS 4 float\n0 0 0 1 0 0 0 1 0\n0 0 1\n"
                       "CELLS 2 8\n4 0 1 2 3\n2 0 1\nCELL_TYPES 2\n10\n3\n"
                       "CELL_DATA 2\nSCALARS CellEntityIds int 1\nLOOKUP_TABLE default\n7 8\n"
                       "FIELD FieldData 1\nw 2 2 double\n1 2 3 4\n"
                       "POINT_DATA 4\nSCALARS s double\nLOOKUP_TABLE default\n0.5 1 2 3\n");
  EXPECT_EQ(v.title, "title");
  ASSERT_EQ(v.points.size(), 4u);
  EXPECT_EQ(v.points[3][2], 1.0);
  ASSERT_EQ(v.num_cells(), 2);
  EXPECT_EQ(v.cell(0).size(), 4u);
  EXPECT_EQ(v.cell(1)[1], 1);
  EXPECT_EQ(v.cell_types[0], 10);
  EXPECT_EQ(v.cell_lines[0], 9);
  EXPECT_EQ(v.cell_lines[1], 10);
  const auto* ids = v.find_cell_data("CellEntityIds");
  ASSERT_NE(ids, nullptr);
  EXPECT_EQ(ids->values, (std::vector<double>{7, 8}));
  const auto* w = v.find_cell_data("w");
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(w->components, 2);
  EXPECT_EQ(w->values[3], 4.0);
  ASSERT_NE(v.find_point_data("s"), nullptr);
  EXPECT_EQ(v.find_point_data("s")->values[0], 0.5);
}

TEST(VtkLegacy, ReadsTheOffsetsConnectivityLayout) {
  const auto v = parse(std::string(kHeader) +
                       "POINTS 3 double\n0 0 0 1 0 0 0 1 0\nCELLS 3 5\nOFFSETS vtktypeint64\n0 3 5\n"
                       "CONNECTIVITY vtktypeint64\n0 1 2 1 2\nCELL_TYPES 2\n5 3\n");
  ASSERT_EQ(v.num_cells(), 2);
  EXPECT_EQ(v.cell(1)[0], 1);
  EXPECT_EQ(v.cell_types[1], 3);
}

TEST(VtkLegacy, ErrorsNameFileAndLine) {
  EXPECT_EQ(error_of("# vtk DataFile Version 2.0\nx\nBINARY\n"), "t.vtk:3: only ASCII legacy VTK is supported, found 'BINARY'");
  EXPECT_EQ(error_of(std::string(kHeader) + "POINTS 2 float\n0 0 0 1 0 0\nCELLS 1 3\n2 0 5\nCELL_TYPES 1\n3\n"),
            "t.vtk:8: cell 0 has vertex id 5 but there are 2 points");
  EXPECT_EQ(error_of(std::string(kHeader) + "POINTS 2 float\n0 0 0 1 0\n"), "t.vtk:7: unexpected end of file, expected a point coordinate");
  EXPECT_EQ(error_of(std::string(kHeader) + "POINTS 1 float\n0 0 0\nCELLS 1 2\n1 0\nCELL_TYPES 2\n"),
            "t.vtk:9: CELL_TYPES 2 does not match CELLS 1");
  EXPECT_EQ(error_of(std::string(kHeader) + "POINTS 1 float\n0 0 0\nPOINT_DATA 1\nSCALARS a int 1\n3\n"),
            "t.vtk:9: expected LOOKUP_TABLE after SCALARS, found '3'");
  EXPECT_NE(error_of(std::string(kHeader) + "POINTS 1 float\n0 0 x\n").find("t.vtk:6: expected a point coordinate"), std::string::npos);
  EXPECT_EQ(error_of(""), "t.vtk:1: not a legacy VTK file (expected '# vtk DataFile Version')");
}

TEST(VtkLegacy, WriteThenReadGivesTheSameData) {
  hexable::io::VtkLegacy v;
  v.points = {{0, 0, 0}, {1, 0.1, 0}, {0, 1, 1e-300}};
  const int tri[] = {0, 1, 2}, line[] = {2, 0};
  v.add_cell(5, tri);
  v.add_cell(3, line);
  v.cell_data.push_back({"index", 1, {0.25, -0.5}});
  v.cell_data.push_back({"wide", 5, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10}});
  v.point_data.push_back({"p", 3, {1, 2, 3, 4, 5, 6, 7, 8, 9}});
  const std::string text = hexable::io::write_vtk_legacy(v);
  const auto r = parse(text);
  EXPECT_EQ(r.points, v.points);
  EXPECT_EQ(r.cell_offsets, v.cell_offsets);
  EXPECT_EQ(r.cell_vertices, v.cell_vertices);
  EXPECT_EQ(r.cell_types, v.cell_types);
  ASSERT_EQ(r.cell_data.size(), 2u);
  EXPECT_EQ(r.cell_data[1].values, v.cell_data[1].values);
  EXPECT_EQ(r.find_cell_data("index")->values, v.cell_data[0].values);
  EXPECT_EQ(r.point_data[0].components, 3);
  EXPECT_EQ(hexable::io::write_vtk_legacy(r), text);
}

TEST(VtkLegacy, ReadsAHexMeTetMesh) {
  const std::string path = hexable::test::hexme_mesh("n01c_cross_cyls_sr.vtk");
  const auto v = read_vtk_legacy(path);
  EXPECT_EQ(v.points.size(), 667u);
  EXPECT_EQ(v.num_cells(), 3411);
  int tets = 0;
  for (int c = 0; c < v.num_cells(); ++c) {
    const int t = v.cell_types[c];
    EXPECT_TRUE(t == 1 || t == 3 || t == 5 || t == 10) << "cell " << c << " type " << t;
    if (t == 10) {
      ++tets;
      EXPECT_EQ(v.cell(c).size(), 4u);
    }
  }
  EXPECT_GT(tets, 0);
  ASSERT_NE(v.find_cell_data("CellEntityIds"), nullptr);
  EXPECT_EQ(v.find_cell_data("CellEntityIds")->values.size(), 3411u);
}

}  // namespace
