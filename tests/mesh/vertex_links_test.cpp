#include "core/mesh/vertex_links.h"

#include <gtest/gtest.h>

#include "core/mesh/generate/grid.h"

namespace {

using hexable::LinkKind;
using hexable::VertexLink;

// The bipyramid over an n-gon: apexes n and n+1, oriented counter-clockwise seen from outside.
VertexLink bipyramid(int n) {
  VertexLink l{n + 2, {}};
  for (int i = 0; i < n; ++i) {
    l.triangles.push_back({n, i, (i + 1) % n});
    l.triangles.push_back({n + 1, (i + 1) % n, i});
  }
  return l;
}

TEST(VertexLinks, SpheresDiscsAndTheRest) {
  EXPECT_EQ(hexable::link_kind(bipyramid(4)), LinkKind::sphere);   // the regular octahedron
  EXPECT_EQ(hexable::link_kind(bipyramid(40)), LinkKind::sphere);  // beyond the small table
  VertexLink cone{36, {}};  // the cone over a path of 35 vertices: a disc beyond the small table
  for (int i = 0; i + 1 < 35; ++i) cone.triangles.push_back({35, i, i + 1});
  EXPECT_EQ(hexable::link_kind(cone), LinkKind::disc);
  cone.triangles.push_back({35, 34, 0});  // closed up: the wheel, still a disc
  EXPECT_EQ(hexable::link_kind(cone), LinkKind::disc);
  VertexLink annulus{6, {}};  // inner cycle 0 1 2, outer 3 4 5: Euler characteristic 0
  for (int i = 0; i < 3; ++i) {
    annulus.triangles.push_back({i, 3 + i, 3 + (i + 1) % 3});
    annulus.triangles.push_back({i, 3 + (i + 1) % 3, (i + 1) % 3});
  }
  EXPECT_EQ(hexable::link_kind(annulus), LinkKind::other);
  VertexLink fan{5, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}}};
  EXPECT_EQ(hexable::link_kind(fan), LinkKind::disc);
  EXPECT_EQ(hexable::link_kind(VertexLink{6, {{0, 1, 2}, {3, 4, 5}}}), LinkKind::other);  // two pieces
  // Two discs sharing one link vertex (a non-manifold hex edge): its fan is two paths.
  EXPECT_EQ(hexable::link_kind(VertexLink{5, {{0, 1, 2}, {0, 3, 4}}}), LinkKind::other);
  VertexLink flipped = bipyramid(4);
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_EQ(hexable::link_kind(flipped), LinkKind::other);  // inconsistently oriented
  EXPECT_EQ(hexable::link_kind(VertexLink{3, {}}), LinkKind::other);
  EXPECT_EQ(hexable::link_kind(VertexLink{3, {{0, 1, 7}}}), LinkKind::other);  // id out of range
}

TEST(VertexLinks, GridVerticesAreOctahedraAndCornerTriangles) {
  const auto m = hexable::structured_grid(2, 2, 2);
  const auto t = hexable::build_topology(m);
  VertexLink link;
  hexable::vertex_link(m, t, 13, link);  // the centre vertex (1, 1, 1)
  EXPECT_EQ(link.num_vertices, 6);
  EXPECT_EQ(link.triangles.size(), 8u);
  EXPECT_EQ(hexable::link_kind(link), LinkKind::sphere);
  hexable::vertex_link(m, t, 0, link);  // a corner of the box
  EXPECT_EQ(link.num_vertices, 3);
  EXPECT_EQ(link.triangles.size(), 1u);
  EXPECT_EQ(hexable::link_kind(link), LinkKind::disc);
}

}  // namespace
