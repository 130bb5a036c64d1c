// Bounds checking, nauty certificates and the Theorem 1 moves of enumerate/.
#include <gtest/gtest.h>

#include <set>

#include "core/topology/link_rotation.h"
#include "core/topology/vertex_type_table.h"
#include "core/util/error.h"
#include "enumerate/growing_link.h"
#include "enumerate/nauty_certificate.h"
#include "enumerate/sphere_moves.h"
#include "enumerate/triangulations.h"
#include "enumerate/vertex_types.h"

namespace en = hexable::enumerate;
using hexable::VertexLink;

namespace {
const VertexLink kOctahedron{6, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}, {5, 2, 1}, {5, 3, 2}, {5, 4, 3}, {5, 1, 4}}};

std::vector<int> sorted_valences(const VertexLink& s) {
  std::vector<int> v(s.num_vertices, 0);
  for (const auto& t : s.triangles)
    for (int x : t) ++v[x];
  std::sort(v.begin(), v.end());
  return v;
}

void expect_error(const en::EnumerationBounds& b, const std::string& fragment) {
  try {
    en::checked_bounds(b);
    ADD_FAILURE() << "accepted bounds that should fail with: " << fragment;
  } catch (const hexable::Error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

const hexable::VertexTypeTable& table() {
  static const auto t = hexable::VertexTypeTable::load(HEXABLE_DATA_DIR "/vertex_types");
  return t;
}
}  // namespace

TEST(EnumerationBounds, Rejects_empty_zero_and_oversized_bounds) {
  en::EnumerationBounds b;
  b.interior_valences = {};
  expect_error(b, "interior valences: the set is empty");
  b = {};
  b.boundary_valences = {};
  expect_error(b, "boundary valences: the set is empty");
  b = {};
  b.boundary_valences = {0, 1};
  expect_error(b, "boundary valence 0");
  b = {};
  b.interior_valences = {1, 3};
  expect_error(b, "interior valence 1");
  b = {};
  b.max_hexahedra = en::kMaxHexahedra + 1;
  expect_error(b, "above the supported");
  b = {};
  b.max_hexahedra = -3;
  expect_error(b, "max hexahedra -3");
}

TEST(EnumerationBounds, Sorts_and_deduplicates_valences) {
  en::EnumerationBounds b;
  b.interior_valences = {5, 3, 5, 4};
  EXPECT_EQ(en::checked_bounds(b).interior_valences, (std::vector<int>{3, 4, 5}));
  EXPECT_EQ(en::interior_types(b).types.size(), 11u);
}

TEST(Enumeration, Small_bounds_match_hand_counts) {
  // Spheres with all degrees 4: only the octahedron. All degrees 3: only the tetrahedron.
  EXPECT_EQ(en::sphere_triangulations(en::ValenceSet({4}), 20).size(), 1u);
  EXPECT_EQ(en::sphere_triangulations(en::ValenceSet({3}), 20).size(), 1u);
  // Discs of at most 2 triangles: the triangle, and the pair sharing an edge.
  EXPECT_EQ(en::disc_triangulations(en::ValenceSet({3, 4, 5}), en::ValenceSet({1, 2}), 2).size(), 2u);
  // Boundary counts {2} only, interior {4}: the 4-wheel (regular boundary vertex), any H >= 4.
  EXPECT_EQ(en::disc_triangulations(en::ValenceSet({4}), en::ValenceSet({2}), 8).size(), 1u);
}

TEST(NautyCertificate, Identifies_mirror_images_and_detects_chirality) {
  int chiral_pairs = 0;
  for (const auto& e : table().boundary().types) {
    if (e.achiral()) continue;
    const auto* m = table().find(e.mirror_of);
    ASSERT_NE(m, nullptr);
    const auto a = en::nauty_certificate(e.link()), b = en::nauty_certificate(m->link());
    EXPECT_TRUE(a == b) << e.id << " vs " << m->id;
    EXPECT_FALSE(a.has_reflection) << e.id;
    ++chiral_pairs;
  }
  EXPECT_EQ(chiral_pairs, 2 * (237 - 151));
  EXPECT_TRUE(en::nauty_certificate(kOctahedron).has_reflection);
  // The triangle and the coned-apex colouring: a disc and a sphere never share a certificate.
  const VertexLink tetra{4, {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}}};
  const VertexLink triangle{3, {{0, 1, 2}}};
  EXPECT_FALSE(en::nauty_certificate(tetra) == en::nauty_certificate(triangle));
  EXPECT_THROW(en::nauty_certificate(VertexLink{5, {{0, 1, 2}, {0, 3, 4}}}), hexable::Error);
}

TEST(SphereMoves, Collapse_and_split_of_the_octahedron) {
  const auto c = en::collapse_edge(kOctahedron, 0, 1);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(sorted_valences(*c), (std::vector<int>{3, 3, 4, 4, 4}));  // signature (2,3,0)
  const auto s = en::split_edge(kOctahedron, 0, 1);
  EXPECT_EQ(sorted_valences(s), (std::vector<int>{4, 4, 4, 4, 4, 5, 5}));  // (0,5,2)
  hexable::LinkRotation rot;
  EXPECT_TRUE(build_link_rotation(*c, rot));
  EXPECT_TRUE(build_link_rotation(s, rot));
  // Collapsing the new vertex into an endpoint undoes the split.
  const auto back = en::collapse_edge(s, 0, 6);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(sorted_valences(*back), sorted_valences(kOctahedron));
  // The tetrahedron cannot collapse (it would leave 3 vertices).
  const VertexLink tetra{4, {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}}};
  EXPECT_FALSE(en::collapse_edge(tetra, 0, 1).has_value());
}

// The Euler budget prune (boundary counts <= 3) loses nothing: the unpruned vertex-addition
// generator finds the same discs.
TEST(Enumeration, Euler_pruned_shelling_matches_vertex_addition) {
  for (int h = 4; h <= 9; ++h) {
    std::set<hexable::LinkCode> a, b;
    for (const auto& d : en::disc_triangulations(en::ValenceSet({3, 4, 5}), en::ValenceSet({1, 2, 3}), h))
      a.insert(en::oriented_code(d));
    for (const auto& d : en::disc_triangulations_by_vertices(en::ValenceSet({3, 4, 5}), en::ValenceSet({1, 2, 3}), h))
      b.insert(en::oriented_code(d));
    EXPECT_EQ(a, b) << "H = " << h;
    EXPECT_FALSE(a.empty());
  }
}
