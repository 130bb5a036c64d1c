// Singularity graphs of hex-induced fields on small hex meshes whose graph is known by hand.
#include "core/field/singularity_graph.h"

#include <gtest/gtest.h>

#include "core/field/oct_field.h"
#include "core/mesh/hex_fixtures.h"
#include "core/mesh/hex_to_tet.h"

using namespace hexable;

namespace {
FieldGraph graph_of(const HexCells& h) {
  const HexSplit s = split_hexes(h.points, h.hexes);
  return field_singularity_graph(s.mesh, field_from_frames(s.mesh, s.frames));
}
}  // namespace

TEST(FieldGraph, EdgeFanHasOneInteriorArcAndCornerArcs) {
  for (int v : {3, 5, 6}) {
    SCOPED_TRACE("valence " + std::to_string(v));
    const FieldGraph g = graph_of(hex_edge_fan(v, 2));
    int interior = 0, boundary = 0;
    for (const FieldArc& a : g.arcs) {
      EXPECT_FALSE(a.closed);
      EXPECT_EQ(g.vertices(a).size(), g.edges(a).size() + 1);
      if (a.boundary) {
        ++boundary;
        EXPECT_EQ(a.index4, 1);  // convex edges, hex valence 1
      } else {
        ++interior;
        EXPECT_EQ(a.index4, 4 - v);
        EXPECT_EQ(g.edges(a).size(), 2u);  // through the middle centre vertex
      }
    }
    EXPECT_EQ(interior, 1);
    EXPECT_EQ(boundary, 3 * v);  // v vertical, v top ring, v bottom ring
    EXPECT_EQ(g.nodes.size(), 2u + 2u * v);
    for (const FieldNode& n : g.nodes) {
      EXPECT_TRUE(n.boundary);
      EXPECT_EQ(n.cls, NodeClass::valid);
    }
  }
}

TEST(FieldGraph, GridHasOnlyBoundaryArcs) {
  const FieldGraph g = graph_of(hex_grid(2, 3, 2, 0.2, 9));
  EXPECT_EQ(g.arcs.size(), 12u);  // the 12 edges of the box
  EXPECT_EQ(g.nodes.size(), 8u);  // its corners
  for (const FieldArc& a : g.arcs) EXPECT_TRUE(a.boundary && a.index4 == 1);
}

TEST(FieldGraph, QuarterStrings) {
  EXPECT_EQ(quarter_string(1), "1/4");
  EXPECT_EQ(quarter_string(-2), "-1/2");
  EXPECT_EQ(quarter_string(-4), "-1");
  EXPECT_EQ(quarter_string(-5), "-5/4");
  EXPECT_EQ(quarter_string(0), "0");
}
