// Singularity graphs of hex-induced fields on small hex meshes whose graph is known by hand.
#include "core/field/singularity_graph.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "core/field/oct_field.h"
#include "core/field/random_field.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"

using namespace hexable;

namespace {
FieldGraph graph_of(const HexMesh& h) {
  const HexSplit s = split_hexes(h.points, h.hexes);
  return field_singularity_graph(s.mesh, field_from_frames(s.mesh, s.frames));
}
}  // namespace

TEST(FieldGraph, EdgeFanHasOneInteriorArcAndCornerArcs) {
  for (int v : {3, 5, 6}) {
    SCOPED_TRACE("valence " + std::to_string(v));
    const FieldGraph g = graph_of(hex_edge_fan(v, 2));
    int interior = 0, boundary = 0;
    for (const SingularArc& a : g.arcs) {
      EXPECT_FALSE(a.closed);
      EXPECT_EQ(g.vertices(a).size(), g.edges(a).size() + 1);
      if (a.boundary) {
        ++boundary;
        EXPECT_EQ(a.index4, 1);  // convex edges, hex valence 1
      } else {
        ++interior;
        EXPECT_EQ(a.index4, 4 - v);
        EXPECT_EQ(g.edges(a).size(), 2u);  // through the middle centre vertex
      }
    }
    EXPECT_EQ(interior, 1);
    EXPECT_EQ(boundary, 3 * v);  // v vertical, v top ring, v bottom ring
    EXPECT_EQ(g.nodes.size(), 2u + 2u * v);
    for (const FieldNode& n : g.nodes) {
      EXPECT_TRUE(n.boundary);
      EXPECT_EQ(n.cls, NodeClass::valid);
    }
  }
}

TEST(FieldGraph, GridHasOnlyBoundaryArcs) {
  const FieldGraph g = graph_of(jittered_grid(2, 3, 2, 0.2, 9));
  EXPECT_EQ(g.arcs.size(), 12u);  // the 12 edges of the box
  EXPECT_EQ(g.nodes.size(), 8u);  // its corners
  for (const SingularArc& a : g.arcs) EXPECT_TRUE(a.boundary && a.index4 == 1);
}

namespace {
// A single cube split into 24 tets with identity frames and a cut: the half-faces of the given
// faces (all in the plane x = y) whose outward normal points to +x-y carry `r`, their opposites
// r^-1. Singular edges appear exactly on the boundary of the cut.
struct CutField {
  HexSplit split;
  OctField field;
  int centre = -1, top = -1, bottom = -1;
};

int vertex_at(const TetMesh& m, Vec3 p) {
  for (int v = 0; v < m.num_vertices(); ++v)
    if (std::abs(m.points[v][0] - p[0]) + std::abs(m.points[v][1] - p[1]) + std::abs(m.points[v][2] - p[2]) < 1e-12)
      return v;
  return -1;
}

CutField cut_field(const std::vector<std::array<Vec3, 3>>& faces, Oct r) {
  const HexMesh h = structured_grid(1, 1, 1);
  CutField c{split_hexes(h.points, h.hexes), {}};
  const TetMesh& m = c.split.mesh;
  c.field = field_from_frames(m, std::vector<Quat>(m.num_tets(), Quat{1, 0, 0, 0}));
  for (const auto& f : faces) {
    int h0 = find_face(m, vertex_at(m, f[0]), vertex_at(m, f[1]), vertex_at(m, f[2]));
    EXPECT_GE(h0, 0);
    const Vec3 n = m.half_face_normal(h0);
    if (n[0] - n[1] < 0) h0 = m.opposite[h0];
    c.field.matching[h0] = r;
    c.field.matching[m.opposite[h0]] = r.inverse();
  }
  validate(m, c.field);
  c.centre = vertex_at(m, {0.5, 0.5, 0.5});
  c.top = vertex_at(m, {0.5, 0.5, 1});
  c.bottom = vertex_at(m, {0.5, 0.5, 0});
  return c;
}
}  // namespace

TEST(FieldGraph, OppositeArcsLeavingTogetherMakeAZipperNode) {
  // One cut face between the edge centre->top and the edge centre->corner (1,1,1): two arcs of
  // opposite index leave the centre, both upwards along the frame's z axis (thesis 7.2.3).
  const CutField c = cut_field({{Vec3{0.5, 0.5, 0.5}, Vec3{0.5, 0.5, 1}, Vec3{1, 1, 1}}}, Oct::rot(2, 1));
  const FieldGraph g = field_singularity_graph(c.split.mesh, c.field);
  const TetMesh& m = c.split.mesh;
  const EdgeType& up = g.types[find_edge(m, c.centre, c.top)];
  const EdgeType& diagonal = g.types[find_edge(m, c.centre, vertex_at(m, {1, 1, 1}))];
  ASSERT_EQ(up.kind, EdgeKind::admissible);
  ASSERT_EQ(diagonal.kind, EdgeKind::admissible);
  EXPECT_EQ(up.index4, -diagonal.index4);
  EXPECT_EQ(std::abs(up.index4), 1);
  const auto node = std::find_if(g.nodes.begin(), g.nodes.end(), [&](const FieldNode& n) { return n.vertex == c.centre; });
  ASSERT_NE(node, g.nodes.end());
  EXPECT_EQ(node->cls, NodeClass::zipper);
  EXPECT_EQ(node->plus, 1);
  EXPECT_EQ(node->minus, 1);
}

TEST(FieldGraph, StraightArcPassesThroughTheCentre) {
  // A strip of cut faces from the top face centre down to the bottom one: one arc through the
  // cell centre, whose two edges have the same index and a continuing axis.
  const Vec3 centre{0.5, 0.5, 0.5};
  const CutField c = cut_field({{centre, Vec3{0.5, 0.5, 1}, Vec3{1, 1, 1}},
                                {centre, Vec3{1, 1, 1}, Vec3{1, 1, 0}},
                                {centre, Vec3{1, 1, 0}, Vec3{0.5, 0.5, 0}}},
                               Oct::rot(2, 1));
  const FieldGraph g = field_singularity_graph(c.split.mesh, c.field);
  const TetMesh& m = c.split.mesh;
  const int up = find_edge(m, c.centre, c.top), down = find_edge(m, c.centre, c.bottom);
  EXPECT_EQ(g.types[up].kind, EdgeKind::admissible);
  EXPECT_EQ(g.types[up].index4, g.types[down].index4);
  EXPECT_GE(g.edge_arc[up], 0);
  EXPECT_EQ(g.edge_arc[up], g.edge_arc[down]);
  for (const FieldNode& n : g.nodes) EXPECT_NE(n.vertex, c.centre);
  // The edges inside the strip cross it twice in opposite directions: regular.
  EXPECT_EQ(g.types[find_edge(m, c.centre, vertex_at(m, {1, 1, 1}))].kind, EdgeKind::regular);
}

TEST(FieldGraph, CompoundCutGivesCompoundArcAndNodes) {
  // Exactly two compound edges at the centre chain into one compound arc (compound monodromy
  // has no frame axis to test continuity with); its ends on the boundary are compound nodes.
  const CutField c = cut_field({{Vec3{0.5, 0.5, 0.5}, Vec3{0.5, 0.5, 1}, Vec3{1, 1, 1}}}, Oct::from_id(12));
  ASSERT_FALSE(Oct::from_id(12).admissible());
  const FieldGraph g = field_singularity_graph(c.split.mesh, c.field);
  const TetMesh& m = c.split.mesh;
  const int up = find_edge(m, c.centre, c.top), diagonal = find_edge(m, c.centre, vertex_at(m, {1, 1, 1}));
  EXPECT_EQ(g.types[up].kind, EdgeKind::compound);
  EXPECT_EQ(g.types[diagonal].kind, EdgeKind::compound);
  EXPECT_EQ(g.edge_arc[up], g.edge_arc[diagonal]);
  EXPECT_EQ(g.kind(g.arcs[g.edge_arc[up]]), EdgeKind::compound);
  const auto node = std::find_if(g.nodes.begin(), g.nodes.end(), [&](const FieldNode& n) { return n.vertex == c.top; });
  ASSERT_NE(node, g.nodes.end());
  EXPECT_EQ(node->cls, NodeClass::compound);
}

// A FieldGraph reused for another mesh and field, after a call on more threads (whose node
// lists and arrays the buffers keep), holds exactly the graph a fresh call gives.
TEST(FieldGraph, A_reused_graph_equals_a_fresh_one) {
  const HexMesh hb = jittered_grid(5, 4, 4, 0.2, 1), hs = jittered_grid(3, 2, 2, 0.2, 2);
  const HexSplit big = split_hexes(hb.points, hb.hexes), small = split_hexes(hs.points, hs.hexes);
  const OctField fb = field_from_frames(big.mesh, uniform_random_frames(big.mesh.num_tets(), 4));
  const OctField fs = field_from_frames(small.mesh, uniform_random_frames(small.mesh.num_tets(), 5));
  const int before = omp_get_max_threads();
  FieldGraph g;
  omp_set_num_threads(3);
  field_singularity_graph(big.mesh, fb, {}, g);
  omp_set_num_threads(1);
  const std::size_t big_nodes = g.nodes.size(), big_arcs = g.arcs.size();
  field_singularity_graph(small.mesh, fs, {}, g);
  const FieldGraph fresh = field_singularity_graph(small.mesh, fs);
  omp_set_num_threads(before);
  ASSERT_GT(big_nodes, fresh.nodes.size());
  ASSERT_GT(big_arcs, fresh.arcs.size());
  ASSERT_GT(fresh.arcs.size(), 10u);
  ASSERT_EQ(g.types.size(), fresh.types.size());
  for (std::size_t e = 0; e < g.types.size(); ++e) {
    const EdgeType &a = g.types[e], &b = fresh.types[e];
    EXPECT_TRUE(a.kind == b.kind && a.boundary == b.boundary && a.axis == b.axis && a.holonomy == b.holonomy &&
                a.index4 == b.index4 && a.valence == b.valence && a.axis_tet == b.axis_tet)
        << edge_name(static_cast<int>(e));
  }
  ASSERT_EQ(g.nodes.size(), fresh.nodes.size());
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    EXPECT_EQ(g.nodes[i].vertex, fresh.nodes[i].vertex);
    EXPECT_EQ(g.nodes[i].cls, fresh.nodes[i].cls);
  }
  ASSERT_EQ(g.arcs.size(), fresh.arcs.size());
  for (std::size_t i = 0; i < g.arcs.size(); ++i) {
    EXPECT_EQ(g.arcs[i].first_edge, fresh.arcs[i].first_edge);
    EXPECT_EQ(g.arcs[i].num_edges, fresh.arcs[i].num_edges);
    EXPECT_EQ(g.arcs[i].closed, fresh.arcs[i].closed);
  }
  EXPECT_EQ(g.arc_edges, fresh.arc_edges);
  EXPECT_EQ(g.arc_vertices, fresh.arc_vertices);
  EXPECT_EQ(g.edge_arc, fresh.edge_arc);
}
