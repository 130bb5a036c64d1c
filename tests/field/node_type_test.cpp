// Node types from the vertex-type tables (core/field/node_type.h), eq. 2.3 on fields
// (field_hopf_poincare.h) and interior edges of valence 8 (edge_type.h).
#include "core/field/node_type.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "core/field/field_hopf_poincare.h"
#include "core/field/random_field.h"
#include "core/field/singularity_graph.h"
#include "core/mesh/hex_analysis.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/repair/check/meshability.h"

using namespace hexable;

namespace {

const SignatureTable kTable = load_signature_tables(HEXABLE_DATA_DIR "/vertex_types");

struct Induced {
  HexMesh hex;
  HexSplit split;
  OctField field;
};

Induced induced(const HexMesh& h) {
  Induced x{{h.points, h.hexes}, split_hexes(h.points, h.hexes), {}};
  x.field = {x.split.frames, x.split.matching};
  return x;
}

std::vector<HexMesh> fixtures() {
  std::vector<HexMesh> out;
  for (int val = 3; val <= 5; ++val)  // 6 and 7 give boundary vertices outside the tables
    for (int layers = 1; layers <= 2; ++layers) out.push_back(hex_edge_fan(val, layers));
  out.push_back(jittered_grid(2, 3, 2, 0.2, 9));
  out.push_back(jittered_grid(3, 3, 3, 0.25, 4));
  return out;
}

// The table without boundary type `id`.
SignatureTable without(const std::string& id) {
  VertexTypeList boundary = kTable.types->boundary();
  std::erase_if(boundary.types, [&](const VertexTypeEntry& e) { return e.id == id; });
  return index_vertex_types(std::make_shared<const VertexTypeTable>(
      VertexTypeTable::from_lists(kTable.types->interior(), boundary, "test")));
}

}  // namespace

TEST(NodeType, Every_node_of_a_hex_induced_field_has_the_hex_vertex_type_among_its_candidates) {
  ASSERT_FALSE(kTable.empty());
  int compared = 0, boundary = 0;
  for (const HexMesh& h : fixtures()) {
    const Induced x = induced(h);
    const HexAnalysis a = analyze_hex_mesh(x.hex, kTable.types.get());
    const FieldGraph g = field_singularity_graph(x.split.mesh, x.field, kTable);
    for (const FieldNode& n : g.nodes) {
      SCOPED_TRACE(vert_name(n.vertex));
      ASSERT_EQ(n.cls, NodeClass::valid);
      ASSERT_GE(n.type, 0);
      const VertexTypeEntry* hex_type = a.vertex_type[n.vertex];
      ASSERT_NE(hex_type, nullptr);
      const std::vector<int> c = node_type_candidates(x.split.mesh, x.field, kTable, g, n);
      ASSERT_EQ(static_cast<int>(c.size()), n.candidates);
      bool found = false;
      for (int t : c) found = found || node_type_id(kTable, n.boundary, t) == hex_type->id;
      EXPECT_TRUE(found) << "hex type " << hex_type->id << ", field type " << node_type_id(kTable, n.boundary, n.type);
      ++compared;
      boundary += n.boundary;
    }
  }
  EXPECT_GE(compared, 72);  // every node of the fixtures
  EXPECT_EQ(boundary, compared);
}

TEST(NodeType, Box_corners_are_the_one_hexahedron_corner_and_nothing_else) {
  const Induced x = induced(jittered_grid(2, 3, 2, 0.2, 9));
  const FieldGraph g = field_singularity_graph(x.split.mesh, x.field, kTable);
  ASSERT_EQ(g.nodes.size(), 8u);
  for (const FieldNode& n : g.nodes) {
    EXPECT_EQ(node_type_id(kTable, true, n.type), "B001");
    EXPECT_EQ(n.candidates, 1);
  }
}

TEST(NodeType, A_node_whose_type_is_not_in_the_table_is_unmatched_and_not_meshable) {
  const Induced x = induced(jittered_grid(2, 3, 2, 0.2, 9));
  const SignatureTable reduced = without("B001");
  const Meshability full = check_meshability(x.split.mesh, x.field, kTable);
  const Meshability r = check_meshability(x.split.mesh, x.field, reduced);
  EXPECT_EQ(full.counts.non_meshable_vertices, 0);
  EXPECT_EQ(r.counts.non_meshable_vertices, 8);
  for (const FieldNode& n : r.graph.nodes) {
    EXPECT_EQ(n.cls, NodeClass::unmatched);
    EXPECT_EQ(n.type, -1);
  }
  EXPECT_FALSE(r.hopf_poincare.has_value());
  ASSERT_TRUE(full.hopf_poincare.has_value());
  EXPECT_TRUE(full.hopf_poincare->total().is_zero());
}

TEST(NodeType, Same_nodes_for_any_thread_count) {
  const HexMesh h = jittered_grid(4, 3, 3, 0.2, 6);
  const HexSplit s = split_hexes(h.points, h.hexes);
  const OctField f = field_from_frames(s.mesh, smooth_random_frames(s.mesh, 5));
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const FieldGraph one = field_singularity_graph(s.mesh, f, kTable);
  omp_set_num_threads(3);
  const FieldGraph three = field_singularity_graph(s.mesh, f, kTable);
  omp_set_num_threads(before);
  ASSERT_EQ(one.nodes.size(), three.nodes.size());
  ASSERT_GT(one.nodes.size(), 10u);
  int typed = 0;
  for (std::size_t i = 0; i < one.nodes.size(); ++i) {
    EXPECT_EQ(one.nodes[i].vertex, three.nodes[i].vertex);
    EXPECT_EQ(one.nodes[i].cls, three.nodes[i].cls);
    EXPECT_EQ(one.nodes[i].type, three.nodes[i].type);
    EXPECT_EQ(one.nodes[i].candidates, three.nodes[i].candidates);
    typed += one.nodes[i].type >= 0;
  }
  EXPECT_EQ(one.arc_edges, three.arc_edges);
  EXPECT_GT(typed, 0);
}

TEST(FieldHopfPoincare, Hex_induced_fields_sum_to_zero_with_the_hex_node_terms) {
  int checked = 0;
  for (const HexMesh& h : fixtures()) {
    const Induced x = induced(h);
    const HexAnalysis a = analyze_hex_mesh(x.hex);
    const std::optional<HexHopfPoincare> hp = field_hopf_poincare(field_singularity_graph(x.split.mesh, x.field, kTable));
    ASSERT_TRUE(hp.has_value());
    EXPECT_EQ(hp->node_terms, a.hopf_poincare.node_terms);
    EXPECT_EQ(hp->arc_terms, a.hopf_poincare.arc_terms);
    EXPECT_TRUE(hp->total().is_zero()) << hp->total().str();
    ++checked;
  }
  EXPECT_EQ(checked, 8);
}

TEST(EdgeType, Identity_holonomy_with_a_full_turn_defect_is_valence_8) {
  const HexMesh h = hex_edge_fan(4, 1);
  const HexSplit s = split_hexes(h.points, h.hexes);
  const int centre = find_edge(s.mesh, 0, 9);  // the fan's axis: the centres of both levels
  ASSERT_GE(centre, 0);
  OctField f{s.frames, s.matching};
  EXPECT_EQ(edge_type(s.mesh, f, centre).kind, EdgeKind::regular);
  // Frames turning once backwards about the axis as one goes around it, matchings unchanged:
  // the holonomy stays the identity, the parametric angle becomes 4 pi.
  for (int t = 0; t < s.mesh.num_tets(); ++t) {
    Vec3 c{0, 0, 0};
    for (int v : s.mesh.tets[t])
      for (int k = 0; k < 3; ++k) c[k] += s.mesh.points[v][k] / 4;
    const double phi = std::atan2(c[1], c[0]);
    f.frames[t] = quat_mul({std::cos(-phi / 2), 0, 0, std::sin(-phi / 2)}, s.frames[t]);
  }
  const EdgeType t = edge_type(s.mesh, f, centre);
  EXPECT_TRUE(t.holonomy.is_identity());
  EXPECT_EQ(t.kind, EdgeKind::admissible);
  EXPECT_EQ(t.valence, 8);
  EXPECT_EQ(t.index4, -4);
  EXPECT_EQ(dir_axis(t.axis), 2);
}
