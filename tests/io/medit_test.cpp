#include "core/io/medit.h"

#include <gtest/gtest.h>

#include <sstream>

#include "core/util/error.h"
#include "tests/support/error_of.h"

namespace {

hexable::io::Medit parse(const std::string& text) {
  std::istringstream in(text);
  return hexable::io::read_medit(in, "t.mesh");
}

std::string error_of(const std::string& text) {
  return hexable::testing::error_of([&] { parse(text); });
}

TEST(Medit, KeepsEveryElementSectionAndSkipsUnknownOnes) {
  const auto m = parse(
      "MeshVersionFormatted 2\n# a comment\nDimension 3\nVertices\n4\n0 0 0 1\n1 0 0 1\n0 1 0 2\n0 0 1 2\n"
      "Corners\n2\n1 2\nTetrahedra\n1\n1 2 3 4 9\nTriangles\n2\n1 2 3 5\n2 3 4 6\nEdges\n1\n1 4 0\nEnd\n");
  ASSERT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.vertex_refs[2], 2);
  ASSERT_EQ(m.sections.size(), 3u);
  const auto* tets = m.find("Tetrahedra");
  ASSERT_NE(tets, nullptr);
  EXPECT_EQ(tets->nodes, 4);
  EXPECT_EQ(tets->element(0)[3], 3);
  EXPECT_EQ(tets->refs[0], 9);
  EXPECT_EQ(tets->lines[0], 15);
  EXPECT_EQ(m.find("Triangles")->element(1)[0], 1);
  EXPECT_EQ(m.find("Edges")->element(0)[1], 3);
  EXPECT_EQ(m.find("Hexahedra"), nullptr);
}

TEST(Medit, ErrorsNameFileAndLine) {
  EXPECT_EQ(error_of("MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 0 0 0\nEdges\n1\n1 2 0\n"),
            "t.mesh:8: Edges element 1: vertex id 2 is outside 1..1");
  EXPECT_EQ(error_of("MeshVersionFormatted 2\nVertices\n1\n0 0 0 0\nEdges\n1\n0 1 0\n"),
            "t.mesh:7: Edges element 1: vertex id 0 is outside 1..1");
  EXPECT_EQ(error_of("MeshVersionFormatted 2\nDimension 4\n"), "t.mesh:2: Dimension 4 is neither 2 nor 3");
  EXPECT_EQ(error_of("Vertices\n"), "t.mesh:1: not a MEDIT file (expected MeshVersionFormatted, found 'Vertices')");
  EXPECT_EQ(error_of("MeshVersionFormatted 2\nVertices\n2\n0 0 0 0\n"), "t.mesh:5: unexpected end of file, expected a vertex coordinate");
  EXPECT_EQ(error_of("MeshVersionFormatted 2\nDimension 3\n"), "t.mesh:3: no Vertices section");
}

TEST(Medit, ReferencesBeyond32BitsAreErrors) {
  EXPECT_EQ(error_of("MeshVersionFormatted 2\nVertices\n1\n0 0 0 4294967296\n"),
            "t.mesh:4: a vertex reference 4294967296 does not fit in 32 bits");
  EXPECT_EQ(error_of("MeshVersionFormatted 2\nVertices\n1\n0 0 0 0\nEdges\n1\n1 1 -2147483649\n"),
            "t.mesh:7: an element reference -2147483649 does not fit in 32 bits");
  EXPECT_EQ(error_of("MeshVersionFormatted 2\nVertices\n1\n0 0 0 0\nEdges\n1\n1 99999999999999999999 0\n"),
            "t.mesh:7: expected a vertex id (an integer), found '99999999999999999999'");
  const auto m = parse("MeshVersionFormatted 2\nVertices\n1\n0 0 0 -2147483648\nEdges\n1\n1 1 2147483647\nEnd\n");
  EXPECT_EQ(m.vertex_refs[0], -2147483648);
  EXPECT_EQ(m.sections[0].refs[0], 2147483647);
}

TEST(Medit, WriteThenReadGivesTheSameMesh) {
  hexable::io::Medit m;
  m.vertices = {{0, 0, 0}, {1, 2, 3}, {0.1, 0.2, 0.3}};
  m.vertex_refs = {0, 1, 2};
  m.sections.push_back({"Triangles", 3, {0, 1, 2, 2, 1, 0}, {4, 5}, {}});
  const auto r = parse(hexable::io::write_medit(m));
  EXPECT_EQ(r.vertices, m.vertices);
  EXPECT_EQ(r.vertex_refs, m.vertex_refs);
  ASSERT_EQ(r.sections.size(), 1u);
  EXPECT_EQ(r.sections[0].ids, m.sections[0].ids);
  EXPECT_EQ(r.sections[0].refs, m.sections[0].refs);
}

}  // namespace
