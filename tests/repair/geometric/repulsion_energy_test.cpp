// E_r of thesis 7.4.2 (core/repair/geometric/repulsion_energy.h) on a split 4x4x4 grid with two
// hand-made interior arcs along x, the second moved to half a unit from the first (within
// tl_min, the mean edge length at an arc vertex, about 0.8 here): each inner vertex of each arc gets one
// term, pushed away from the other arc to tl_min beyond the midpoint, weighted 0.1 / (2 s d);
// arcs that share a vertex are not pushed apart, and w_r = 0 builds nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/repair/geometric/repulsion_energy.h"

namespace {

using namespace hexable;

int vertex_at(const TetMesh& m, const Vec3& p) {
  for (int v = 0; v < m.num_vertices(); ++v)
    if (m.points[v] == p) return v;
  return -1;
}

// An arc along x at (y, z) from x = 0 to x = 4, appended to g.
void add_arc(const TetMesh& m, SingularArcs& g, double y, double z) {
  SingularArc a;
  a.first_edge = static_cast<int>(g.arc_edges.size());
  a.first_vertex = static_cast<int>(g.arc_vertices.size());
  a.num_edges = 4;
  a.index4 = 1;
  for (int x = 0; x <= 4; ++x) {
    g.arc_vertices.push_back(vertex_at(m, {double(x), y, z}));
    if (x > 0) g.arc_edges.push_back(find_edge(m, g.arc_vertices[g.arc_vertices.size() - 2], g.arc_vertices.back()));
  }
  g.arcs.push_back(a);
}

// The grid, the two arcs on its lines y = 1 and y = 2 (at z = 2), and the grid with the second
// arc moved to y = 1.5.
struct TwoArcs {
  TetMesh m, moved;
  SingularArcs g;
};

TwoArcs two_arcs() {
  const HexMesh h = structured_grid(4, 4, 4);
  TwoArcs a{split_hexes(h.points, h.hexes).mesh, {}, {}};
  add_arc(a.m, a.g, 1, 2);
  add_arc(a.m, a.g, 2, 2);
  a.moved = a.m;
  for (int k = 0; k <= 4; ++k) a.moved.points[a.g.arc_vertices[a.g.arcs[1].first_vertex + k]][1] = 1.5;
  return a;
}

TEST(RepulsionEnergy, PushesInnerVerticesOfCloseArcsApart) {
  const TwoArcs a = two_arcs();
  const TetMesh &m = a.m, &moved = a.moved;
  const SingularArcs& g = a.g;
  for (int e : g.arc_edges) ASSERT_GE(e, 0);
  const double s = 0.4;
  const std::vector<RepulsionTerm> terms = repulsion_terms(moved, g, s, 1);
  ASSERT_EQ(terms.size(), 6u);  // three inner vertices per arc
  for (const RepulsionTerm& t : terms) {
    const Vec3& p = moved.points[t.v];
    const Vec3 other = {p[0], p[1] == 1 ? 1.5 : 1.0, 2};
    EXPECT_GT(p[0], 0);
    EXPECT_LT(p[0], 4);
    EXPECT_NEAR(t.weight, 0.1 / (2 * s * 0.5), 1e-12);
    EXPECT_GT(norm(sub(t.target, other)), norm(sub(p, other)));  // pushed away from the other arc
    EXPECT_NEAR(t.target[0], p[0], 1e-12);
    EXPECT_NEAR(t.target[2], 2, 1e-12);
  }
  EXPECT_TRUE(repulsion_terms(moved, g, s, 0).empty());
  EXPECT_TRUE(repulsion_terms(m, g, s, 1).empty());  // at unit distance, beyond tl_min
}

TEST(RepulsionEnergy, ArcsSharingAVertexAreNotPushedApart) {
  TwoArcs a = two_arcs();
  const TetMesh& moved = a.moved;
  SingularArcs& g = a.g;
  EXPECT_EQ(repulsion_terms(moved, g, 0.4, 1).size(), 6u);
  // Make the second arc end at the first arc's last vertex.
  g.arc_vertices[g.arcs[1].first_vertex + 4] = g.arc_vertices[g.arcs[0].first_vertex + 4];
  EXPECT_TRUE(repulsion_terms(moved, g, 0.4, 1).empty());
}

TEST(RepulsionEnergy, ClosestPointOnASegment) {
  EXPECT_EQ(closest_on_segment({0.5, 1, 0}, {0, 0, 0}, {1, 0, 0}), (Vec3{0.5, 0, 0}));
  EXPECT_EQ(closest_on_segment({-3, 1, 0}, {0, 0, 0}, {1, 0, 0}), (Vec3{0, 0, 0}));
  EXPECT_EQ(closest_on_segment({3, 1, 0}, {0, 0, 0}, {1, 0, 0}), (Vec3{1, 0, 0}));
  EXPECT_EQ(closest_on_segment({3, 1, 0}, {1, 1, 1}, {1, 1, 1}), (Vec3{1, 1, 1}));
}

}  // namespace
