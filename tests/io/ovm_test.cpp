#include "core/io/ovm.h"

#include <gtest/gtest.h>

#include <sstream>

#include "core/util/error.h"
#include "tests/support/error_of.h"

namespace {

hexable::io::Ovm parse(const std::string& text) {
  std::istringstream in(text);
  return hexable::io::read_ovm(in, "t.ovm");
}

std::string error_of(const std::string& text) {
  return hexable::testing::error_of([&] { parse(text); });
}

// One tetrahedron 0123: faces are listed with outward half-faces 2f.
const char* kTet =
    "OVM ASCII\nVertices\n4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
    "Edges\n6\n0 1\n1 2\n2 0\n0 3\n1 3\n2 3\n"
    "Faces\n4\n3 5 3 1\n3 0 8 7\n3 2 10 9\n3 4 6 11\n"
    "Polyhedra\n1\n4 0 2 4 6\n";

TEST(Ovm, ReadsTopologyAndRawProperties) {
  const auto m = parse(std::string(kTet) + "EProp int \"edge_valance\"\n1\n2\n3\n4\n5\n6\n"
                                           "MProp vector_vh \"corner vertices\"\n3 0 1 2\n");
  ASSERT_EQ(m.vertices.size(), 4u);
  ASSERT_EQ(m.edges.size(), 6u);
  ASSERT_EQ(m.faces.size(), 4);
  ASSERT_EQ(m.polyhedra.size(), 1);
  EXPECT_EQ(m.polyhedra[0].size(), 4u);
  EXPECT_EQ(m.halfface_vertices(0), (std::vector<int>{0, 2, 1}));
  EXPECT_EQ(m.halfface_vertices(1), (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(m.faces.lines[1], 19);
  ASSERT_EQ(m.properties.size(), 2u);
  const auto* p = m.find_property("EProp", "edge_valance");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->type, "int");
  EXPECT_EQ(p->tokens.size(), 6u);
  EXPECT_EQ(p->line, 25);
  const auto* c = m.find_property("MProp", "corner vertices");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->tokens, (std::vector<std::string>{"3", "0", "1", "2"}));
}

TEST(Ovm, ErrorsNameFileAndLine) {
  EXPECT_EQ(error_of("OVM BINARY\n"), "t.ovm:1: only OVM ASCII is supported, found 'OVM BINARY'");
  EXPECT_EQ(error_of("OVM ASCII\nVertices\n1\n0 0 0\nEdges\n1\n0 1\n"), "t.ovm:7: vertex id 1 is outside 0..0");
  EXPECT_EQ(error_of("OVM ASCII\nVertices\n3\n0 0 0\n1 0 0\n0 1 0\nEdges\n3\n0 1\n1 2\n2 0\nFaces\n1\n3 0 4 2\n"),
            "t.ovm:14: face 0: its half-edges do not form a closed cycle");
  EXPECT_EQ(error_of(std::string(kTet) + "Bogus\n"), "t.ovm:25: expected a property block (VProp, EProp, ...), found 'Bogus'");
  std::string bad = kTet;
  bad.replace(bad.find("4 0 2 4 6"), 9, "4 0 2 4 8");
  EXPECT_EQ(error_of(bad), "t.ovm:24: half-face id 8 is outside 0..7");
}

TEST(Ovm, WriteThenReadGivesTheSameMesh) {
  const auto m = parse(std::string(kTet) + "CProp double \"q\"\n0.5\n");
  const std::string text = hexable::io::write_ovm(m);
  const auto r = parse(text);
  EXPECT_EQ(r.vertices, m.vertices);
  EXPECT_EQ(r.edges, m.edges);
  EXPECT_EQ(r.faces.items, m.faces.items);
  EXPECT_EQ(r.polyhedra.items, m.polyhedra.items);
  ASSERT_EQ(r.properties.size(), 1u);
  EXPECT_EQ(r.properties[0].tokens, m.properties[0].tokens);
  EXPECT_EQ(hexable::io::write_ovm(r), text);
}

}  // namespace
