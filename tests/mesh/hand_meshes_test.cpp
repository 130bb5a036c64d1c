// The hand-made meshes of data/meshes/ with their numbers worked out by hand (docs/hexmesh.md
// explains each count). They exercise the three readers, the edge index, the node and arc rules,
// eq. 2.3 and eq. 2.4.
#include <gtest/gtest.h>

#include "core/mesh/hex_analysis.h"
#include "core/mesh/hex_mesh_io.h"

namespace {

using hexable::Rational;

hexable::HexAnalysis analyze(const std::string& name, hexable::HexMeshInput* input = nullptr) {
  auto in = hexable::read_hex_mesh(std::string(HEXABLE_DATA_DIR) + "/meshes/" + name);
  hexable::validate(in.mesh);
  auto a = hexable::analyze_hex_mesh(in.mesh);
  if (input) *input = std::move(in);
  return a;
}

TEST(HandMeshes, SingleCube) {
  hexable::HexMeshInput in;
  const auto a = analyze("single_cube.mesh", &in);
  EXPECT_TRUE(in.warnings.empty());
  EXPECT_EQ(a.topo.num_used_vertices(), 8);
  EXPECT_EQ(a.topo.num_quads(), 6);
  EXPECT_EQ(a.topo.num_edges(), 12);
  EXPECT_EQ(a.topo.boundary_quads.size(), 6u);
  EXPECT_TRUE(a.interior_edge_valence.empty());
  EXPECT_EQ(a.boundary_edge_valence, (std::map<int, int>{{1, 12}}));
  // Every corner is a node of three convex edges (index 1/4): 8 * 3/8 - 12 * 1/4 = 0.
  EXPECT_EQ(a.graph.nodes.size(), 8u);
  EXPECT_EQ(a.graph.num_open_arcs(), 12);
  EXPECT_EQ(a.graph.num_closed_arcs(), 0);
  EXPECT_EQ(a.hopf_poincare.node_terms, Rational(3));
  EXPECT_EQ(a.hopf_poincare.arc_terms, Rational(-3));
  EXPECT_TRUE(a.hopf_poincare.total().is_zero());
  ASSERT_EQ(a.quad_hopf_poincare.size(), 1u);
  EXPECT_EQ(a.quad_hopf_poincare[0].sum, Rational(2));
  EXPECT_EQ(a.quad_hopf_poincare[0].euler_characteristic, 2);
  EXPECT_TRUE(a.nonmanifold_vertices.empty());
}

TEST(HandMeshes, Valence3Edge) {
  const auto a = analyze("valence3_edge.vtk");
  EXPECT_EQ(a.topo.num_used_vertices(), 14);
  EXPECT_EQ(a.topo.num_quads(), 15);
  EXPECT_EQ(a.topo.boundary_quads.size(), 12u);
  EXPECT_EQ(a.topo.num_edges(), 25);
  EXPECT_EQ(a.interior_edge_valence, (std::map<int, int>{{3, 1}}));
  EXPECT_EQ(a.boundary_edge_valence, (std::map<int, int>{{1, 15}, {2, 9}}));
  // Nodes: both ends of the valence-3 edge (val_h 3: 1/8 each) and the three rhombus tips in
  // each layer (val_h 1: 3/8 each); arcs: the inner edge, 3 vertical tip edges, 3 per hexagon.
  EXPECT_EQ(a.graph.nodes.size(), 8u);
  EXPECT_EQ(a.graph.num_open_arcs(), 10);
  EXPECT_EQ(a.hopf_poincare.node_terms, Rational(5, 2));
  EXPECT_EQ(a.hopf_poincare.arc_terms, Rational(-5, 2));
  ASSERT_EQ(a.quad_hopf_poincare.size(), 1u);
  EXPECT_EQ(a.quad_hopf_poincare[0].sum, Rational(2));
  EXPECT_EQ(a.quad_hopf_poincare[0].euler_characteristic, 2);
  int interior_arcs = 0;
  for (const auto& arc : a.graph.arcs)
    if (!arc.boundary) {
      ++interior_arcs;
      EXPECT_EQ(arc.index4, 1);
      EXPECT_EQ(arc.num_edges, 1);
    }
  EXPECT_EQ(interior_arcs, 1);
}

TEST(HandMeshes, Valence5Edge) {
  const auto a = analyze("valence5_edge.ovm");
  EXPECT_EQ(a.topo.num_used_vertices(), 22);
  EXPECT_EQ(a.topo.num_quads(), 25);
  EXPECT_EQ(a.topo.num_edges(), 41);
  EXPECT_EQ(a.interior_edge_valence, (std::map<int, int>{{5, 1}}));
  EXPECT_EQ(a.boundary_edge_valence, (std::map<int, int>{{1, 25}, {2, 15}}));
  // Ends of the valence-5 edge: (1 - 5/4)/2 = -1/8 each; ten tips at 3/8; the inner arc has
  // index -1/4 and the 15 boundary arcs 1/4: 7/2 - 7/2.
  EXPECT_EQ(a.graph.nodes.size(), 12u);
  EXPECT_EQ(a.graph.num_open_arcs(), 16);
  EXPECT_EQ(a.hopf_poincare.node_terms, Rational(7, 2));
  EXPECT_EQ(a.hopf_poincare.arc_terms, Rational(-7, 2));
  EXPECT_EQ(a.quad_hopf_poincare[0].sum, Rational(2));
}

TEST(HandMeshes, PinchedVertexBreaksEq23) {
  hexable::HexMeshInput in;
  const auto a = analyze("pinched_vertex.vtk", &in);
  EXPECT_TRUE(in.warnings.empty());
  EXPECT_EQ(a.topo.num_used_vertices(), 15);
  EXPECT_EQ(a.topo.num_edges(), 24);
  EXPECT_EQ(a.boundary_edge_valence, (std::map<int, int>{{1, 24}}));
  // The shared corner's link is two separate triangles: neither sphere nor disc.
  ASSERT_EQ(a.nonmanifold_vertices.size(), 1u);
  EXPECT_EQ(in.mesh.points[a.nonmanifold_vertices[0]], (std::array<double, 3>{1, 1, 1}));
  // 14 corners at 3/8 plus the pinch (val_h 2, 1/4), minus 24 arcs of 1/4: -1/2, not 0.
  EXPECT_EQ(a.graph.nodes.size(), 15u);
  EXPECT_EQ(a.hopf_poincare.node_terms, Rational(11, 2));
  EXPECT_EQ(a.hopf_poincare.arc_terms, Rational(-6));
  EXPECT_EQ(a.hopf_poincare.total(), Rational(-1, 2));
  // Each cube's surface is its own boundary component, each a sphere.
  ASSERT_EQ(a.quad_hopf_poincare.size(), 2u);
  for (const auto& c : a.quad_hopf_poincare) {
    EXPECT_EQ(c.sum, Rational(2));
    EXPECT_EQ(c.euler_characteristic, 2);
  }
}

}  // namespace
