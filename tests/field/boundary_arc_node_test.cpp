// An interior arc through a boundary vertex touches the boundary there: the vertex is a node of
// the field's singularity graph (as in the hex graph, thesis 2.1.2), typed by the boundary tables
// -- no boundary type has two interior singular link vertices and nothing else singular, so it is
// never valid -- and not a pass-through vertex of the arc.
#include <gtest/gtest.h>

#include "core/field/random_field.h"
#include "core/field/singularity_graph.h"
#include "core/mesh/generate/tet_grid.h"

namespace {

using namespace hexable;

TEST(FieldGraph, Interior_arcs_through_boundary_vertices_are_invalid_nodes) {
  const SignatureTable table = load_signature_tables(std::string(HEXABLE_DATA_DIR) + "/vertex_types/interior.json");
  const TetMesh m = tet_grid(4, 4, 4);
  int touching = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const OctField f = field_from_frames(m, uniform_random_frames(m.num_tets(), seed));
    const FieldGraph g = field_singularity_graph(m, f, table);
    std::vector<int> node_at(m.num_vertices(), -1);
    for (std::size_t i = 0; i < g.nodes.size(); ++i) node_at[g.nodes[i].vertex] = static_cast<int>(i);
    for (int v = 0; v < m.num_vertices(); ++v) {
      if (!m.vertex_boundary[v]) continue;
      std::vector<int> at;
      for (int e = 0; e < m.num_edges(); ++e)
        if ((m.edges[e][0] == v || m.edges[e][1] == v) && g.types[e].kind != EdgeKind::regular) at.push_back(e);
      if (at.size() != 2 || g.types[at[0]].boundary || g.types[at[1]].boundary) continue;
      if (g.types[at[0]].kind != EdgeKind::admissible || g.types[at[1]].kind != EdgeKind::admissible ||
          g.types[at[0]].index4 != g.types[at[1]].index4)
        continue;
      ++touching;
      ASSERT_GE(node_at[v], 0) << vert_name(v) << " (seed " << seed << ") is not a node";
      const FieldNode& n = g.nodes[node_at[v]];
      EXPECT_TRUE(n.boundary);
      EXPECT_NE(n.cls, NodeClass::valid) << vert_name(v) << " (seed " << seed << ")";
    }
  }
  EXPECT_GE(touching, 6);  // the cases really seen (9 in 200 fields)
}

}  // namespace
