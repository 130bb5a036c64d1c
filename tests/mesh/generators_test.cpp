// The generators of core/mesh/generate/ and core/cgal/, validated after every step.
#include <gtest/gtest.h>

#include <cmath>

#include "core/cgal/delaunay.h"
#include "core/cgal/random_hex_mesh.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/generate/pillow.h"
#include "core/mesh/generate/tet_split.h"
#include "core/mesh/hex_analysis.h"
#include "core/util/error.h"

namespace {

TEST(Generators, GridHasOnlyBoundarySingularities) {
  const auto m = hexable::structured_grid(3, 2, 4);
  const auto t = hexable::validate(m);
  EXPECT_EQ(m.hexes.size(), 24u);
  EXPECT_EQ(t.num_used_vertices(), 4 * 3 * 5);
  const auto a = hexable::analyze_hex_mesh(m);
  // Interior edges all valence 4; singular: the 12 box edges (valence 1), 8 corner nodes.
  for (const auto& [val, n] : a.interior_edge_valence) EXPECT_EQ(val, 4) << n;
  EXPECT_EQ(a.graph.nodes.size(), 8u);
  EXPECT_EQ(a.graph.arcs.size(), 12u);
  EXPECT_TRUE(a.hopf_poincare.total().is_zero());
}

TEST(Generators, JitterMovesOnlyInteriorVerticesWithinTheBound) {
  const auto grid = hexable::structured_grid(3, 3, 2);
  const auto m = hexable::jittered_grid(3, 3, 2, 0.25, 7);
  const auto t = hexable::validate(m);
  ASSERT_EQ(m.hexes, grid.hexes);
  int moved = 0;
  for (std::size_t x = 0; x < m.points.size(); ++x)
    for (int c = 0; c < 3; ++c) {
      const double d = m.points[x][c] - grid.points[x][c];
      if (t.vertex_boundary[x]) {
        EXPECT_EQ(d, 0) << "v" << x;
      }
      EXPECT_LE(std::abs(d), 0.25) << "v" << x;
      moved += d != 0;
    }
  EXPECT_EQ(moved, 2 * 2 * 1 * 3);  // the 4 interior vertices, every coordinate
  EXPECT_EQ(hexable::jittered_grid(3, 3, 2, 0.25, 7).points, m.points);  // seeded
  EXPECT_EQ(hexable::jittered_grid(3, 3, 2, 0, 7).points, grid.points);
  for (int h = 0; h < static_cast<int>(m.hexes.size()); ++h) EXPECT_GT(hexable::corner_volume(m, h), 0) << "h" << h;
}

TEST(Generators, EdgeFanHasOneInteriorEdgeOfItsValence) {
  for (int valence = 3; valence <= 7; ++valence) {
    const auto m = hexable::hex_edge_fan(valence, 1);
    hexable::validate(m);
    const auto a = hexable::analyze_hex_mesh(m);
    ASSERT_EQ(a.interior_edge_valence.size(), 1u) << valence;
    EXPECT_EQ(a.interior_edge_valence.begin()->first, valence);
    EXPECT_EQ(a.interior_edge_valence.begin()->second, 1);  // the central edge; the rest is boundary
    for (int h = 0; h < static_cast<int>(m.hexes.size()); ++h) EXPECT_GT(hexable::corner_volume(m, h), 0);
  }
  EXPECT_THROW(hexable::hex_edge_fan(8, 1), hexable::Error);
  EXPECT_THROW(hexable::hex_edge_fan(5, 0), hexable::Error);
}

TEST(Generators, PillowingOneCellMakesValence3And5Edges) {
  const auto grid = hexable::structured_grid(3, 3, 3);
  const auto m = hexable::pillow(grid, {13});  // the centre cell
  hexable::validate(m);
  EXPECT_EQ(m.hexes.size(), 27u + 6u);
  EXPECT_EQ(m.points.size(), 64u + 8u);
  const auto a = hexable::analyze_hex_mesh(m);
  // The 12 edges of the old centre cube now have valence 5, the 12 of the inner copy 3.
  EXPECT_EQ(a.interior_edge_valence.at(3), 12 + 8);  // and the 8 corner-to-copy edges
  EXPECT_EQ(a.interior_edge_valence.at(5), 12);
  EXPECT_TRUE(a.nonmanifold_vertices.empty());
  EXPECT_TRUE(a.hopf_poincare.total().is_zero()) << a.hopf_poincare.total().str();
}

TEST(Generators, PillowingTheWholeGridAlongItsBoundary) {
  const auto grid = hexable::structured_grid(2, 2, 2);
  std::vector<int> all(8);
  for (int i = 0; i < 8; ++i) all[i] = i;
  const auto m = hexable::pillow(grid, all);
  const auto t = hexable::validate(m);
  EXPECT_EQ(m.hexes.size(), 8u + 24u);
  const auto a = hexable::analyze_hex_mesh(m);
  EXPECT_TRUE(a.nonmanifold_vertices.empty());
  // The boundary becomes regular (the box edges now have two cells); the singularities move
  // inside: the inner box edges (24 segments) and the 8 corner-to-copy edges, valence 3.
  EXPECT_EQ(a.boundary_edge_valence, (std::map<int, int>{{2, a.topo.num_edges() - a.interior_edge_valence.at(3) - a.interior_edge_valence.at(4)}}));
  EXPECT_EQ(a.interior_edge_valence.at(3), 24 + 8);
  EXPECT_EQ(a.interior_edge_valence.size(), 2u);
  EXPECT_TRUE(a.hopf_poincare.total().is_zero());
  EXPECT_EQ(t.boundary_quads.size(), 24u);
}

TEST(Generators, PillowableClosureFillsCellsMeetingAlongAnEdge) {
  const auto grid = hexable::structured_grid(2, 2, 1);  // cells 0 1 / 2 3; 0 and 3 share an edge
  const auto t = hexable::build_topology(grid);
  EXPECT_EQ(hexable::pillowable_closure(grid, t, {0, 3}), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(hexable::pillowable_closure(grid, t, {0, 1}), (std::vector<int>{0, 1}));  // already fine
  const auto m = hexable::pillow(grid, hexable::pillowable_closure(grid, t, {0, 3}));
  const auto a = hexable::analyze_hex_mesh(m);
  EXPECT_TRUE(a.nonmanifold_vertices.empty());
  EXPECT_TRUE(a.hopf_poincare.total().is_zero());
}

TEST(Generators, RandomPillowsOfLargerGridsSucceed) {
  const std::uint64_t seed = 17;
  hexable::Rng rng(seed);
  const auto grid = hexable::structured_grid(12, 12, 12);
  for (int i = 0; i < 5; ++i) {
    const auto m = hexable::random_pillow(grid, rng, 400);
    EXPECT_GT(m.hexes.size(), grid.hexes.size()) << "seed " << seed << " try " << i << " found no pillowable set";
    EXPECT_NO_THROW(hexable::validate(m)) << "seed " << seed << " try " << i;
  }
}

TEST(Generators, TetSplitOfADelaunayMesh) {
  hexable::Rng rng(7);
  std::vector<std::array<double, 3>> pts(30);
  for (auto& p : pts) p = {rng.uniform(), rng.uniform(), rng.uniform()};
  const auto tets = hexable::delaunay_tetrahedra(pts);
  ASSERT_FALSE(tets.empty());
  const auto m = hexable::split_tets_into_hexes(pts, tets);
  EXPECT_EQ(m.hexes.size(), 4 * tets.size());
  hexable::validate(m);
  const auto a = hexable::analyze_hex_mesh(m);
  EXPECT_TRUE(a.nonmanifold_vertices.empty());
  EXPECT_TRUE(a.hopf_poincare.total().is_zero());
  int high = 0;
  for (const auto& [val, n] : a.interior_edge_valence) high += val > 5 ? n : 0;
  EXPECT_GT(high, 0) << "a random Delaunay mesh has edges in more than 5 tets";
}

TEST(Generators, DelaunayRejectsFlatInput) {
  EXPECT_THROW(hexable::delaunay_tetrahedra({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}), hexable::Error);
}

TEST(Generators, RandomMeshesAreValidAfterEachStep) {
  const std::uint64_t seed = 2026;
  hexable::Rng rng(seed);
  for (int i = 0; i < 20; ++i) {
    const auto r = hexable::random_hex_mesh(rng);
    EXPECT_NO_THROW(hexable::validate(r.mesh)) << "seed " << seed << " mesh " << i << ": " << r.recipe;
  }
}

}  // namespace
