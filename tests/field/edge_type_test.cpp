// Edge types by holonomy on hex-induced fields, whose answer is known from the hex mesh:
// index (4 - valence)/4 inside and (2 - valence)/4 on the boundary (thesis 2.1, 4.2, 5.1.1).
#include "core/field/edge_type.h"

#include <gtest/gtest.h>

#include <map>
#include <omp.h>

#include "core/field/random_field.h"

#include "core/field/oct_field.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"

using namespace hexable;

namespace {
// Hex valence of every hex edge (number of hexahedra around it), keyed by sorted vertex pair.
std::map<std::pair<int, int>, int> hex_edge_valence(const HexMesh& h) {
  constexpr int kHexEdge[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                   {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  std::map<std::pair<int, int>, int> val;
  for (const auto& hex : h.hexes)
    for (const auto& e : kHexEdge) {
      int a = hex[e[0]], b = hex[e[1]];
      if (a > b) std::swap(a, b);
      ++val[{a, b}];
    }
  return val;
}

// Checks every tet edge of the split: hex edges get the hex index, all others are regular.
void expect_hex_indices(const HexMesh& h) {
  const HexSplit s = split_hexes(h.points, h.hexes);
  validate(s.mesh);
  const OctField f = field_from_frames(s.mesh, s.frames);
  validate(s.mesh, f);
  const auto val = hex_edge_valence(h);
  const auto types = edge_types(s.mesh, f);
  for (int e = 0; e < s.mesh.num_edges(); ++e) {
    const auto it = val.find({s.mesh.edges[e][0], s.mesh.edges[e][1]});
    const bool bd = s.mesh.edge_boundary[e];
    const int expected = it == val.end() ? 0 : (bd ? 2 - it->second : 4 - it->second);
    EXPECT_NE(types[e].kind, EdgeKind::compound) << edge_name(e);
    EXPECT_EQ(types[e].index4, expected) << edge_name(e) << (bd ? " boundary" : " interior")
                                         << " hex valence " << (it == val.end() ? -1 : it->second);
    EXPECT_EQ(types[e].boundary, bd);
  }
}
}  // namespace

TEST(EdgeType, HexInducedGridIsRegularInsideConvexOnEdges) { expect_hex_indices(jittered_grid(3, 2, 2, 0.15, 3)); }

TEST(EdgeType, HexInducedEdgeFansGiveValenceIndex) {
  for (int v = 3; v <= 7; ++v) {
    SCOPED_TRACE("valence " + std::to_string(v));
    expect_hex_indices(hex_edge_fan(v, 2));
  }
}

TEST(EdgeType, AdmissibleAxisIsAlongTheEdge) {
  const HexMesh h = hex_edge_fan(5, 1);
  const HexSplit s = split_hexes(h.points, h.hexes);
  const OctField f = field_from_frames(s.mesh, s.frames);
  const int e = find_edge(s.mesh, 0, 11);  // centre of level 0 to centre of level 1
  ASSERT_GE(e, 0);
  const EdgeType t = edge_type(s.mesh, f, e);
  ASSERT_EQ(t.kind, EdgeKind::admissible);
  EXPECT_EQ(t.index4, -1);
  const Vec3 world = rotate(f.frames[t.axis_tet], dir_vector(t.axis));
  EXPECT_GT(world[2], 0.99);  // the edge runs along +z
}

TEST(EdgeType, CombinatorialMatchingsAgreeWithDerivedOnMildMeshes) {
  for (const HexMesh& h : {jittered_grid(2, 2, 2, 0.2, 8), hex_edge_fan(3, 2), hex_edge_fan(7, 1)}) {
    const HexSplit s = split_hexes(h.points, h.hexes);
    const OctField derived = field_from_frames(s.mesh, s.frames);
    OctField given{s.frames, s.matching};
    validate(s.mesh, given);
    EXPECT_EQ(given.matching, derived.matching);
  }
}

TEST(EdgeType, SameResultForAnyThreadCount) {
  const HexMesh h = jittered_grid(4, 3, 3, 0.2, 6);
  const HexSplit s = split_hexes(h.points, h.hexes);
  const OctField f = field_from_frames(s.mesh, uniform_random_frames(s.mesh.num_tets(), 17));
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto one = edge_types(s.mesh, f);
  omp_set_num_threads(3);
  const auto three = edge_types(s.mesh, f);
  omp_set_num_threads(before);
  ASSERT_EQ(one.size(), three.size());
  for (std::size_t e = 0; e < one.size(); ++e) {
    EXPECT_EQ(one[e].kind, three[e].kind);
    EXPECT_EQ(one[e].index4, three[e].index4);
    EXPECT_EQ(one[e].holonomy, three[e].holonomy);
    EXPECT_EQ(one[e].axis, three[e].axis);
  }
}
