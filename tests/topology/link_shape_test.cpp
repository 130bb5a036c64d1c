// link_shape tells spheres and discs from everything else, at any size (thesis 2.1.3).
#include "core/topology/link_shape.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <utility>

namespace {

using hexable::LinkShape;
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

TEST(LinkShape, SpheresDiscsAndTheRest) {
  EXPECT_EQ(hexable::link_shape(bipyramid(4)), LinkShape::sphere);   // the regular octahedron
  EXPECT_EQ(hexable::link_shape(bipyramid(40)), LinkShape::sphere);  // beyond the small table
  VertexLink cone{36, {}};  // the cone over a path of 35 vertices: a disc beyond the small table
  for (int i = 0; i + 1 < 35; ++i) cone.triangles.push_back({35, i, i + 1});
  EXPECT_EQ(hexable::link_shape(cone), LinkShape::disc);
  cone.triangles.push_back({35, 34, 0});  // closed up: the wheel, still a disc
  EXPECT_EQ(hexable::link_shape(cone), LinkShape::disc);
  VertexLink annulus{6, {}};  // inner cycle 0 1 2, outer 3 4 5: Euler characteristic 0
  for (int i = 0; i < 3; ++i) {
    annulus.triangles.push_back({i, 3 + i, 3 + (i + 1) % 3});
    annulus.triangles.push_back({i, 3 + (i + 1) % 3, (i + 1) % 3});
  }
  EXPECT_EQ(hexable::link_shape(annulus), LinkShape::other);
  VertexLink fan{5, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}}};
  EXPECT_EQ(hexable::link_shape(fan), LinkShape::disc);
  EXPECT_EQ(hexable::link_shape(VertexLink{6, {{0, 1, 2}, {3, 4, 5}}}), LinkShape::other);  // two pieces
  // Two discs sharing one link vertex (a non-manifold hex edge): its fan is two paths.
  EXPECT_EQ(hexable::link_shape(VertexLink{5, {{0, 1, 2}, {0, 3, 4}}}), LinkShape::other);
  VertexLink flipped = bipyramid(4);
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_EQ(hexable::link_shape(flipped), LinkShape::other);  // inconsistently oriented
  EXPECT_EQ(hexable::link_shape(VertexLink{3, {}}), LinkShape::other);
  EXPECT_EQ(hexable::link_shape(VertexLink{3, {{0, 1, 7}}}), LinkShape::other);  // id out of range
}

RC_GTEST_PROP(LinkShapeProperty, Bipyramids_are_spheres_and_lose_a_triangle_to_a_disc, ()) {
  const int n = *rc::gen::inRange(3, 60);
  VertexLink l = bipyramid(n);
  RC_ASSERT(hexable::link_shape(l) == LinkShape::sphere);
  const std::size_t k = *rc::gen::inRange<std::size_t>(0, l.triangles.size());
  l.triangles.erase(l.triangles.begin() + static_cast<std::ptrdiff_t>(k));
  RC_ASSERT(hexable::link_shape(l) == LinkShape::disc);
  l.triangles.push_back(l.triangles.front());  // a directed edge used twice
  RC_ASSERT(hexable::link_shape(l) == LinkShape::other);
}

}  // namespace
