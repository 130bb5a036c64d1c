// Why a node has no type (core/field/node_type_miss.h), on configurations posed directly: the
// count of hexahedra by Euler's formula against every type of two tables, the bounds, the
// configurations no hex-mesh vertex has, and the two boundary readings (sector angles, placement).
#include <gtest/gtest.h>

#include <memory>

#include "core/field/node_type_miss.h"
#include "core/util/error.h"
#include "enumerate/vertex_types.h"

using namespace hexable;

namespace {

const SignatureTable kStandard = load_signature_tables(HEXABLE_DATA_DIR "/vertex_types");

SignatureTable enumerated(int max_hexahedra) {
  enumerate::EnumerationBounds b{{3, 4, 5}, {1, 2, 3, 4}, max_hexahedra};
  return index_vertex_types(std::make_shared<const VertexTypeTable>(
      VertexTypeTable::from_lists(enumerate::interior_types(b), enumerate::boundary_types(b), "test")));
}

// The singular link vertices of type t as edges seen from a vertex (directions unused here).
std::vector<VisibleEdge> edges_of(const VertexTypeEntry& t) {
  std::vector<VisibleEdge> out;
  for (const SingularLinkVertex& s : singular_link_vertices(t)) out.push_back({s.x, s.boundary, s.index4, {0, 0, 1}});
  return out;
}

}  // namespace

// H = 8 - sum q inside, 4 - sum q on the boundary, for every type of the standard table and of
// the table with H = 12; with the ring unread a boundary type is never called beyond the bounds
// or no hex-mesh vertex, an interior one is typed.
TEST(NodeTypeMiss, EulerGivesTheHexahedraOfEveryTypeAndNoTypeIsCalledImpossible) {
  const SignatureTable wide = enumerated(12);
  int checked = 0;
  for (const SignatureTable* table : {&kStandard, &wide}) {
    for (const VertexTypeEntry& t : table->types->interior().types) {
      const NodeTypeMiss m = type_miss(*table, false, edges_of(t), nullptr);
      EXPECT_EQ(m.hexahedra, t.num_hexahedra) << t.id;
      EXPECT_EQ(m.miss, TypeMiss::typed) << t.id;
      ++checked;
    }
    for (const VertexTypeEntry& t : table->types->boundary().types) {
      const NodeTypeMiss m = type_miss(*table, true, edges_of(t), nullptr);
      EXPECT_EQ(m.hexahedra, t.num_hexahedra) << t.id;
      EXPECT_EQ(m.miss, TypeMiss::ring_unread) << t.id << " " << m.detail;
      ++checked;
    }
  }
  EXPECT_GE(checked, 11 + 237 + 11 + 4512);
}

TEST(NodeTypeMiss, ValencesAndHexahedraBeyondTheTablesBounds) {
  // A boundary edge of valence 5 (quarter index 2 - 5).
  NodeTypeMiss m = type_miss(kStandard, true, {{1, true, -3, {1, 0, 0}}}, nullptr);
  EXPECT_EQ(m.miss, TypeMiss::beyond_bounds);
  EXPECT_NE(m.detail.find("boundary edge of valence 5"), std::string::npos) << m.detail;
  // Five interior edges of valence 5 at a boundary vertex: valences inside D, 9 hexahedra > 8.
  std::vector<VisibleEdge> five;
  for (int k = 0; k < 5; ++k) five.push_back({k, false, -1, {0, 0, 1}});
  m = type_miss(kStandard, true, five, nullptr);
  EXPECT_EQ(m.miss, TypeMiss::beyond_bounds);
  EXPECT_EQ(m.hexahedra, 9);
  EXPECT_NE(m.detail.find("9 hexahedra"), std::string::npos) << m.detail;
  EXPECT_NE(type_miss(enumerated(12), true, five, nullptr).miss, TypeMiss::beyond_bounds);
  // An interior edge of valence 6 at an interior vertex.
  m = type_miss(kStandard, false, {{1, false, -2, {1, 0, 0}}, {2, false, -2, {-1, 0, 0}}}, nullptr);
  EXPECT_EQ(m.miss, TypeMiss::beyond_bounds);
  EXPECT_NE(m.detail.find("interior edge of valence 6"), std::string::npos) << m.detail;
}

// Within the bounds and shown by no type: no hex-mesh vertex has these singular edges.
TEST(NodeTypeMiss, ConfigurationsOfNoHexVertex) {
  // Inside: one edge of index 1/4 breaks eq. 2.2 (3i + 2j + k = 12 has no integer j).
  EXPECT_EQ(type_miss(kStandard, false, {{1, false, 1, {1, 0, 0}}}, nullptr).miss, TypeMiss::no_hex_vertex);
  // On the boundary: a single convex boundary edge (no disc type has one boundary vertex of
  // valence 1 and no other singular vertex), and more positive index than 4 quarters allow.
  EXPECT_EQ(type_miss(kStandard, true, {{1, true, 1, {1, 0, 0}}}, nullptr).miss, TypeMiss::no_hex_vertex);
  std::vector<VisibleEdge> convex;
  for (int k = 0; k < 4; ++k) convex.push_back({k, true, 1, {0, 0, 1}});
  const NodeTypeMiss m = type_miss(kStandard, true, convex, nullptr);
  EXPECT_EQ(m.miss, TypeMiss::no_hex_vertex);
  EXPECT_EQ(m.hexahedra, 0);
}

// One interior edge of valence 5 at a boundary vertex: the one type with it (a wheel of 5
// hexahedra) has a boundary of 5 quarter turns. Frames that read 1 (the same mod 4) fit all but
// the sector angle.
TEST(NodeTypeMiss, ABoundaryTurnOffByAFullTurnIsASectorMiss) {
  const std::vector<VisibleEdge> edges = {{7, false, -1, {0, 0, -1}}};
  VisibleRing ring;
  ring.full_turn = 5;
  EXPECT_EQ(type_miss(kStandard, true, edges, &ring).miss, TypeMiss::typed);
  ring.full_turn = 1;
  const NodeTypeMiss m = type_miss(kStandard, true, edges, &ring);
  EXPECT_EQ(m.miss, TypeMiss::sector_angles);
  ASSERT_GE(m.closest, 0);
  EXPECT_EQ(kStandard.types->boundary().types[m.closest].boundary.size(), 5u);
  EXPECT_NE(m.detail.find("read sectors 1"), std::string::npos) << m.detail;
  EXPECT_NE(m.detail.find("has 5"), std::string::npos) << m.detail;
}

// A convex corner (three boundary edges of valence 1, one hexahedron): the two cyclic orders of
// the same three directions are mirror images; one is the corner, the other fits no type.
TEST(NodeTypeMiss, TheMirroredCornerIsAPlacementMiss) {
  const std::vector<VisibleEdge> edges = {{1, true, 1, {1, 0, 0}}, {2, true, 1, {0, 1, 0}}, {3, true, 1, {0, 0, 1}}};
  int typed = 0, placement = 0;
  for (const std::vector<int>& order : {std::vector<int>{1, 2, 3}, std::vector<int>{1, 3, 2}}) {
    VisibleRing ring;
    ring.fars = order;
    ring.sectors = {1, 1, 1};
    const NodeTypeMiss m = type_miss(kStandard, true, edges, &ring);
    EXPECT_EQ(m.hexahedra, 1);
    typed += m.miss == TypeMiss::typed;
    placement += m.miss == TypeMiss::placement;
  }
  EXPECT_EQ(typed, 1);
  EXPECT_EQ(placement, 1);
}

TEST(NodeTypeMiss, AnEmptyTableIsAnError) {
  EXPECT_THROW(type_miss(SignatureTable{}, true, {}, nullptr), Error);
}
