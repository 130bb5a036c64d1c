#include "core/mesh/vertex_links.h"

#include <gtest/gtest.h>

#include "core/mesh/generate/grid.h"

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

}  // namespace
