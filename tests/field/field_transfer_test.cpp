// A field carried across a red refinement (core/field/field_transfer.h, core/mesh/tet_edit.h):
// the singularity graph is the same with its arcs subdivided. On hex-induced fields of pillowed
// grids: the two halves of every old edge have its kind, index and valence, every new edge is
// regular, and the nodes are the same vertices with the same classes, the arcs as many. On
// uniform random fields (most interior edges singular, compound ones too) the same for the
// interior edges: the type of a boundary edge of a field not aligned to the boundary depends on
// the direction in which its open fan is read (the edge axis is taken in its last chart,
// edge_type.h), and the half at the larger old end is read the other way round.
#include "core/field/field_transfer.h"

#include <gtest/gtest.h>

#include "core/field/random_field.h"
#include "core/field/singularity_graph.h"
#include "core/mesh/generate/distort.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/generate/pillow.h"
#include "core/mesh/hex_to_tet.h"
#include "core/util/random.h"

using namespace hexable;

namespace {

struct Counts {
  int singular = 0, compound = 0, nodes = 0;
};

void expect_same_graph(const TetMesh& m, const OctField& f, bool aligned, const std::string& what, Counts& c) {
  SCOPED_TRACE(what);
  const TetEdit r = refine_tets(m);
  const OctField g = transfer_field(f, r);
  validate(r.mesh);
  validate(r.mesh, g);
  const FieldGraph before = field_singularity_graph(m, f), after = field_singularity_graph(r.mesh, g);
  std::vector<char> half(r.mesh.num_edges(), 0);
  for (int e = 0; e < m.num_edges(); ++e) {
    const EdgeType& t = before.types[e];
    const int mid = m.num_vertices() + e;
    for (int end : m.edges[e]) {
      const int h = find_edge(r.mesh, end, mid);
      ASSERT_GE(h, 0);
      half[h] = 1;
      if (!aligned && t.boundary) continue;
      const EdgeType& u = after.types[h];
      EXPECT_EQ(u.kind, t.kind) << edge_name(e);
      EXPECT_EQ(u.boundary, t.boundary) << edge_name(e);
      EXPECT_EQ(u.index4, t.index4) << edge_name(e);
      EXPECT_EQ(u.valence, t.valence) << edge_name(e);
    }
    if (!aligned && t.boundary) continue;
    c.singular += t.kind != EdgeKind::regular;
    c.compound += t.kind == EdgeKind::compound;
  }
  for (int e = 0; e < r.mesh.num_edges(); ++e) {
    if (!half[e]) {
      EXPECT_EQ(after.types[e].kind, EdgeKind::regular) << edge_name(e);
    }
  }
  if (!aligned) return;
  ASSERT_EQ(after.nodes.size(), before.nodes.size());
  for (std::size_t k = 0; k < before.nodes.size(); ++k) {
    EXPECT_EQ(after.nodes[k].vertex, before.nodes[k].vertex);
    EXPECT_EQ(after.nodes[k].cls, before.nodes[k].cls) << vert_name(before.nodes[k].vertex);
  }
  EXPECT_EQ(after.arcs.size(), before.arcs.size());
  c.nodes += static_cast<int>(before.nodes.size());
}

}  // namespace

TEST(FieldTransfer, RefinementKeepsTheSingularityGraph) {
  Counts c;
  for (int seed = 1; seed <= 3; ++seed) {
    const HexMesh h = jittered_grid(3, 3, 2, 0.2, seed);
    const HexSplit s = split_hexes(h.points, h.hexes);
    expect_same_graph(s.mesh, field_from_frames(s.mesh, uniform_random_frames(s.mesh.num_tets(), seed)), false,
                      "random field " + std::to_string(seed), c);
    Rng rng(seed);
    const HexMesh p = jittered(random_pillow(structured_grid(2, 2, 2), rng, 3), rng, 0.1);
    const HexSplit q = split_hexes(p.points, p.hexes);
    expect_same_graph(q.mesh, OctField{q.frames, q.matching}, true, "pillowed grid " + std::to_string(seed), c);
  }
  EXPECT_GE(c.singular, 500);
  EXPECT_GE(c.compound, 100);
  EXPECT_GE(c.nodes, 20);
}
