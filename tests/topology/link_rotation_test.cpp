// build_link_rotation accepts exactly the oriented spheres and discs (thesis 2.1.3).
#include "core/topology/link_rotation.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "tests/support/random_link.h"

using hexable::LinkRotation;
using hexable::LinkShape;
using hexable::VertexLink;
using hexable::test::LinkKind;
using hexable::test::scrambled;

namespace {
bool accepted(const VertexLink& l) {
  LinkRotation r;
  return build_link_rotation(l, r);
}
const VertexLink kTetrahedron{4, {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}}};
}  // namespace

TEST(LinkRotation, Tetrahedron_is_a_sphere_with_valence_3) {
  LinkRotation r;
  ASSERT_TRUE(build_link_rotation(kTetrahedron, r));
  EXPECT_EQ(r.shape, LinkShape::sphere);
  for (int x = 0; x < 4; ++x) EXPECT_EQ(r.valence[x], 3);
  EXPECT_TRUE(r.boundary_cycle().empty());
}

TEST(LinkRotation, Triangle_pair_is_a_disc_with_oriented_boundary) {
  LinkRotation r;
  ASSERT_TRUE(build_link_rotation(VertexLink{4, {{0, 1, 2}, {1, 3, 2}}}, r));
  EXPECT_EQ(r.shape, LinkShape::disc);
  EXPECT_EQ(r.boundary_cycle(), (std::vector<int>{0, 1, 3, 2}));
  EXPECT_EQ(r.valence[1], 2);
  EXPECT_EQ(r.valence[0], 1);
}

TEST(LinkRotation, Rejects_non_manifold_and_non_disc_links) {
  // Two triangles sharing only a vertex (a bowtie).
  EXPECT_FALSE(accepted(VertexLink{5, {{0, 1, 2}, {0, 3, 4}}}));
  // Two components.
  EXPECT_FALSE(accepted(VertexLink{6, {{0, 1, 2}, {3, 4, 5}}}));
  // Inconsistent orientation of two neighbours.
  EXPECT_FALSE(accepted(VertexLink{4, {{0, 1, 2}, {1, 2, 3}}}));
  // Three triangles on one edge.
  EXPECT_FALSE(accepted(VertexLink{5, {{0, 1, 2}, {1, 0, 3}, {1, 0, 4}}}));
  // Unused vertex, vertex out of range, degenerate triangle, empty link.
  EXPECT_FALSE(accepted(VertexLink{4, {{0, 1, 2}}}));
  EXPECT_FALSE(accepted(VertexLink{3, {{0, 1, 5}}}));
  EXPECT_FALSE(accepted(VertexLink{3, {{0, 1, -1}}}));
  EXPECT_FALSE(accepted(VertexLink{3, {{0, 1, 1}}}));
  EXPECT_FALSE(accepted(VertexLink{3, {}}));
  // An annulus: a strip of 6 triangles closed into a ring (Euler characteristic 0).
  EXPECT_FALSE(accepted(VertexLink{6, {{0, 1, 3}, {0, 3, 2}, {2, 3, 5}, {2, 5, 4}, {4, 5, 1}, {4, 1, 0}}}));
  // A torus-like double cover is caught by the triangle bound: more than 2n - 4 triangles.
  EXPECT_FALSE(accepted(VertexLink{40, {{0, 1, 2}}}));
}

TEST(LinkRotation, Disc_with_a_hole_is_rejected) {
  // An octahedron minus two opposite triangles: an annulus with 6 triangles on 6 vertices.
  const VertexLink l{6, {{0, 2, 3}, {0, 3, 4}, {0, 4, 1}, {1, 4, 5}, {1, 5, 2}, {2, 5, 3}}};
  EXPECT_FALSE(accepted(l));
}

RC_GTEST_PROP(LinkRotationProperty, Arbitrary_triangle_soup_never_crashes, ()) {
  const int n = *rc::gen::inRange(0, 40);
  const auto raw = *rc::gen::container<std::vector<int>>(rc::gen::inRange(-2, 42));
  VertexLink l{n, {}};
  for (std::size_t i = 0; i + 2 < raw.size(); i += 3) l.triangles.push_back({raw[i], raw[i + 1], raw[i + 2]});
  LinkRotation r;
  if (build_link_rotation(l, r)) {
    // Whatever is accepted satisfies Euler's formula for its shape.
    const int edges = (3 * r.num_triangles + r.boundary_length) / 2;
    RC_ASSERT(n - edges + r.num_triangles == (r.shape == LinkShape::sphere ? 2 : 1));
  }
}

// Spheres and discs built to be valid (random soups almost never are), scrambled, and the same
// with one triangle reversed: exactly the first two are accepted, with their shape, valences,
// boundary length and Euler's formula. Kinds and sizes unsized (gen::element, gen::resize), with
// floors per kind.
TEST(LinkRotationProperty, Accepts_exactly_the_constructed_spheres_and_discs) {
  int per_kind[3] = {0, 0, 0};
  const bool ok = rc::check("link rotations of constructed links", [&] {
    const auto kind = *rc::gen::element(LinkKind::sphere, LinkKind::disc, LinkKind::flipped);
    const int n = *rc::gen::resize(100, rc::gen::inRange(3, 31));
    hexable::Rng rng(*rc::gen::resize(100, rc::gen::arbitrary<std::uint32_t>()));
    if (kind == LinkKind::sphere && n < 4) RC_DISCARD("a sphere has at least 4 vertices");
    const VertexLink l = scrambled(random_link(rng, kind, n), rng);
    RC_TAG(static_cast<int>(kind));
    LinkRotation r;
    const bool accepted = build_link_rotation(l, r);
    if (kind == LinkKind::flipped) {
      RC_ASSERT(!accepted);
    } else {
      RC_ASSERT(accepted);
      RC_ASSERT(r.shape == (kind == LinkKind::sphere ? LinkShape::sphere : LinkShape::disc));
      RC_ASSERT(r.num_triangles == static_cast<int>(l.triangles.size()));
      int valences = 0;
      for (int x = 0; x < n; ++x) valences += r.valence[x];
      RC_ASSERT(valences == 3 * r.num_triangles);
      const int edges = (3 * r.num_triangles + r.boundary_length) / 2;
      RC_ASSERT(n - edges + r.num_triangles == (kind == LinkKind::sphere ? 2 : 1));
      RC_ASSERT((r.boundary_length == 0) == (kind == LinkKind::sphere));
      RC_ASSERT(static_cast<int>(r.boundary_cycle().size()) == r.boundary_length);
    }
    ++per_kind[static_cast<int>(kind)];
  });
  EXPECT_TRUE(ok);
  for (int k = 0; k < 3; ++k) EXPECT_GE(per_kind[k], 20) << "kind " << k;
}
