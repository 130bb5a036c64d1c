#include "core/mesh/vertex_links.h"

#include <gtest/gtest.h>

#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_analysis.h"

namespace {

using hexable::LinkShape;
using hexable::VertexLink;

TEST(VertexLinks, GridVerticesAreOctahedraAndCornerTriangles) {
  const auto m = hexable::structured_grid(2, 2, 2);
  const auto t = hexable::build_topology(m);
  VertexLink link;
  hexable::vertex_link(m, t, 13, link);  // the centre vertex (1, 1, 1)
  EXPECT_EQ(link.num_vertices, 6);
  EXPECT_EQ(link.triangles.size(), 8u);
  EXPECT_EQ(hexable::link_shape(link), LinkShape::sphere);
  hexable::vertex_link(m, t, 0, link);  // a corner of the box
  EXPECT_EQ(link.num_vertices, 3);
  EXPECT_EQ(link.triangles.size(), 1u);
  EXPECT_EQ(hexable::link_shape(link), LinkShape::disc);
}

// Two hexahedra that share three vertices of a face but not the face (found by fuzzing: the
// corner rule glued their link triangles at v0 into a disc, and eq. 2.4 then "failed" with a
// boundary of Euler characteristic 4): the analysis marks the shared vertices non-manifold.
TEST(VertexLinks, HexahedraSharingThreeVerticesOfAFaceButNotTheFaceAreMisglued) {
  hexable::HexMesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0.65, 1.1, 0}, {-0.5, 0.9, 0}, {-1.3, 0, 0}, {-0.5, -0.9, 0}, {0.65, -1.1, 0},
              {0, 0, 1}, {1, 0, 1}, {0.65, 1.1, 1}, {-0.5, 0.9, 1}, {-1.3, 0, 1}, {-0.5, -0.9, 1}, {0.65, -1.1, 1}};
  m.hexes = {{0, 1, 4, 5, 7, 10, 11, 12}, {0, 2, 4, 1, 7, 12, 11, 8}};
  const auto t = hexable::build_topology(m);
  EXPECT_EQ(hexable::misglued_link_vertices(t), (std::vector<int>{0, 1, 4, 7, 11, 12}));
  const hexable::HexAnalysis a = hexable::analyze_hex_mesh(m);
  EXPECT_EQ(a.nonmanifold_vertices, (std::vector<int>{0, 1, 4, 7, 11, 12}));
  // A conforming mesh has none.
  EXPECT_TRUE(hexable::misglued_link_vertices(hexable::build_topology(hexable::structured_grid(2, 2, 2))).empty());
}

}  // namespace
