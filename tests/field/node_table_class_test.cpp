// Nodes typed against the standard tables and a larger one (core/field/node_table_class.h) on
// hex-induced fields, whose nodes are hex-mesh vertices: each is typed by a table exactly when
// the table's bounds contain its vertex, so the classes are known in advance.
#include <gtest/gtest.h>

#include <memory>

#include "core/field/node_table_class.h"
#include "core/field/oct_field.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/hex_to_tet.h"
#include "core/util/error.h"
#include "enumerate/vertex_types.h"

using namespace hexable;

namespace {

const SignatureTable kStandard = load_signature_tables(HEXABLE_DATA_DIR "/vertex_types");

SignatureTable enumerated(std::vector<int> interior, std::vector<int> boundary, int max_hexahedra) {
  enumerate::EnumerationBounds b{std::move(interior), std::move(boundary), max_hexahedra};
  return index_vertex_types(std::make_shared<const VertexTypeTable>(
      VertexTypeTable::from_lists(enumerate::interior_types(b), enumerate::boundary_types(b), "test")));
}

std::vector<NodeTableVerdict> classes_of_fan(int valence, const SignatureTable& wider) {
  const HexMesh h = hex_edge_fan(valence);
  const HexSplit s = split_hexes(h.points, h.hexes);
  const OctField f = field_from_frames(s.mesh, s.frames);
  return node_table_classes(s.mesh, f, field_singularity_graph(s.mesh, f, kStandard), kStandard, wider);
}

int count(const std::vector<NodeTableVerdict>& v, NodeTableClass c) {
  int n = 0;
  for (const NodeTableVerdict& x : v) n += x.cls == c;
  return n;
}

}  // namespace

// The two ends of the valence-6 edge are boundary vertices with an interior edge of index -1/2:
// outside the standard bounds (D = 3, 4, 5), inside D = 3..6. Every other node of the fan (the
// corners of its boundary) is a standard type.
TEST(NodeTableClass, TheEndsOfAValence6EdgeAreTypedOnlyByTheTableWithValence6) {
  const auto v = classes_of_fan(6, enumerated({3, 4, 5, 6}, {1, 2, 3, 4}, 8));
  EXPECT_GE(v.size(), 10u);
  EXPECT_EQ(count(v, NodeTableClass::wider_only), 2);
  EXPECT_EQ(count(v, NodeTableClass::standard), static_cast<int>(v.size()) - 2);
  for (const NodeTableVerdict& x : v) {
    if (x.cls != NodeTableClass::wider_only) continue;
    EXPECT_TRUE(x.boundary);
    EXPECT_EQ(x.type, -1);
    EXPECT_GE(x.wider_type, 0);
    // The standard table says why: the valence, read off the edges alone.
    EXPECT_EQ(x.miss.miss, TypeMiss::beyond_bounds);
    EXPECT_NE(x.miss.detail.find("interior edge of valence 6"), std::string::npos) << x.miss.detail;
    EXPECT_EQ(x.miss.hexahedra, 6);  // 4 - (-2), Euler on the link
    EXPECT_EQ(x.wider_miss.miss, TypeMiss::typed);
  }
  // A larger H alone does not help: the valence is what is out of bounds.
  const auto h12 = classes_of_fan(6, enumerated({3, 4, 5}, {1, 2, 3, 4}, 12));
  EXPECT_EQ(count(h12, NodeTableClass::none), 2);
  EXPECT_EQ(count(h12, NodeTableClass::wider_only), 0);
  for (const NodeTableVerdict& x : h12)
    if (x.cls == NodeTableClass::none) {
      EXPECT_EQ(x.wider_miss.miss, TypeMiss::beyond_bounds);
    }
}

// Bounds containing the standard ones type every node the standard tables type (the larger
// table lists every type within its bounds), and a table with smaller bounds can lose them.
TEST(NodeTableClass, LargerBoundsKeepEveryStandardNodeAndSmallerOnesMayNot) {
  const SignatureTable wider = enumerated({3, 4, 5}, {1, 2, 3, 4}, 10);
  int standard = 0;
  for (int valence : {3, 5}) {
    for (const NodeTableVerdict& x : classes_of_fan(valence, wider)) {
      EXPECT_EQ(x.cls, NodeTableClass::standard) << x.vertex;
      EXPECT_GE(x.type, 0);
      EXPECT_GE(x.wider_type, 0) << x.vertex;
      ++standard;
    }
  }
  EXPECT_GE(standard, 20);
  // At most 2 hexahedra at a boundary vertex: the two ends of a 3-fan's axis (3 hexahedra) are
  // not typed there, the corners (1 or 2 hexahedra) are.
  const auto small = classes_of_fan(3, enumerated({3, 4, 5}, {1, 2, 3, 4}, 2));
  int lost = 0;
  for (const NodeTableVerdict& x : small) {
    EXPECT_EQ(x.cls, NodeTableClass::standard);
    EXPECT_EQ(x.miss.miss, TypeMiss::typed);
    lost += x.wider_type < 0;
    if (x.wider_type < 0) {
      EXPECT_EQ(x.wider_miss.miss, TypeMiss::beyond_bounds);
      EXPECT_EQ(x.wider_miss.hexahedra, 3);
      EXPECT_NE(x.wider_miss.detail.find("3 hexahedra"), std::string::npos) << x.wider_miss.detail;
    }
  }
  EXPECT_EQ(lost, 2);
}

TEST(NodeTableClass, AnEmptyLargerTableIsAnError) {
  EXPECT_THROW(classes_of_fan(3, SignatureTable{}), Error);
}
