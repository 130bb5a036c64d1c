// Step (1) repairs that change the mesh (thesis 7.3.2, 7.4.1 step 1): collapsing a compound edge
// shortens its arc and removes an end vertex, a collapse that would fuse two singular edges is
// refused with the reason, the driver collapses interior compound edges and splits a polar
// sector wedge of a single tetrahedron before opening it.
#include <gtest/gtest.h>

#include "core/field/edge_type.h"
#include "core/operations/correction_driver.h"
#include "core/operations/disk_twist.h"
#include "core/operations/edge_collapse.h"
#include "core/operations/edge_sectors.h"
#include "tests/operations/feature_cube.h"
#include "tests/operations/strip_fixture.h"

namespace {

using namespace hexable;
using hexable::test::StripGrid;
using hexable::test::vertex_at;

const SignatureTable kTable = load_interior_signatures(HEXABLE_DATA_DIR "/vertex_types/interior.json");

// The strip between the boundary y == 0 and the line x == 2 in the plane y == 2, twisted by a
// compound element: the line becomes a compound arc.
struct CompoundArc {
  StripGrid g{1, 0, 2};
  TetMesh m = g.mesh();
  OctField f = field_from_frames(m, g.split.frames);
  CompoundArc() {
    const std::vector<int> disk = g.strip(0, 2);
    const DiskSection s = disk_section(m, f, disk, 0, Oct::from_id(12));
    EXPECT_TRUE(s.failure.empty()) << s.failure;
    apply_disk_section(m, f, s);
  }
};

int compound_edges(const TetMesh& m, const OctField& f) {
  int n = 0;
  for (const EdgeType& t : edge_types(m, f)) n += t.kind == EdgeKind::compound;
  return n;
}

}  // namespace

TEST(MeshRepairs, CollapsingACompoundEdgeShortensItsArc) {
  CompoundArc c;
  const int a = vertex_at(c.m, {2, 2, 1}), b = vertex_at(c.m, {2, 2, 2});
  const int e = find_edge(c.m, a, b);
  ASSERT_EQ(edge_type(c.m, c.f, e).kind, EdgeKind::compound);
  const int before = compound_edges(c.m, c.f);
  const RepairOutcome o = collapse_mesh_edge(c.m, c.f, {e, a});
  ASSERT_TRUE(o.repaired) << o.reason;
  validate_mesh_and_field(c.m, c.f);
  EXPECT_EQ(compound_edges(c.m, c.f), before - 1);
  // The arc now runs (2, 2, 0) - b - (2, 2, 3): the edge from the lower end was merged into b.
  EXPECT_EQ(edge_type(c.m, c.f, find_edge(c.m, vertex_at(c.m, {2, 2, 0}), b)).kind, EdgeKind::compound);
  EXPECT_EQ(find_edge(c.m, a, b), -1);
}

TEST(MeshRepairs, CollapseRefusesToFuseTwoSingularEdges) {
  // A triangle twisted by a compound element: its three edges are compound, and collapsing one
  // of them would merge the other two.
  StripGrid g(1, 0, 2);
  TetMesh m = g.mesh();
  OctField f = field_from_frames(m, g.split.frames);
  const int h = find_face(m, vertex_at(m, {2, 2, 2}), vertex_at(m, {2, 2, 3}), vertex_at(m, {1.5, 2, 2.5}));
  ASSERT_GE(h, 0);
  f.matching[h] = f.matching[h] * Oct::from_id(12);
  f.matching[m.opposite[h]] = f.matching[h].inverse();
  const int e = find_edge(m, vertex_at(m, {2, 2, 2}), vertex_at(m, {2, 2, 3}));
  ASSERT_EQ(edge_type(m, f, e).kind, EdgeKind::compound);
  const TetMesh m0 = m;
  const RepairOutcome o = collapse_mesh_edge(m, f, {e, vertex_at(m, {2, 2, 2})});
  EXPECT_FALSE(o.repaired);
  EXPECT_NE(o.reason.find("both singular"), std::string::npos) << o.reason;
  EXPECT_EQ(m.tets, m0.tets);
}

TEST(MeshRepairs, DriverCollapsesInteriorCompoundEdgesAndSplitsTheRest) {
  CompoundArc c;
  CorrectionOptions o;
  o.decompose_candidates = 0;
  const CorrectionReport r = correct_field(c.m, c.f, kTable, o);
  validate_mesh_and_field(c.m, c.f);
  EXPECT_GE(r.operations.at("collapse"), 1);
  EXPECT_LT(r.after.compound_edges, r.before.compound_edges);
  EXPECT_EQ(r.after, check_meshability(c.m, c.f, kTable).counts);
  // A collapsed vertex is left unused: vertex ids stay valid.
  EXPECT_EQ(c.m.num_vertices(), c.g.mesh().num_vertices());
}

TEST(MeshRepairs, SingleTetrahedronWedgeIsSplitAndOpened) {
  const HexCells h = hex_grid(2, 2, 2, 0.3, 3);
  TetMesh m = split_hexes(h.points, h.hexes).mesh;
  // The thinnest interior dihedral angle at an interior edge: both faces of that tetrahedron at
  // the edge become feature faces, a wedge of one tetrahedron; a constant field makes it polar.
  int best_t = -1, best_k = -1;
  double best = 1e9;
  for (int t = 0; t < m.num_tets(); ++t)
    for (int k = 0; k < 6; ++k) {
      const int e = m.tet_edges[t][k];
      if (m.edge_boundary[e]) continue;
      const int a = m.tets[t][kTetEdge[k][0]], b = m.tets[t][kTetEdge[k][1]];
      bool interior_faces = true;
      for (int i = 0; i < 4; ++i)
        if (m.tets[t][i] != a && m.tets[t][i] != b) interior_faces = interior_faces && m.opposite[4 * t + i] >= 0;
      const double d = dihedral(m, t, a, b);
      if (interior_faces && d < best) best = d, best_t = t, best_k = k;
    }
  ASSERT_LT(best, 0.7);  // well below pi/4
  const int a = m.tets[best_t][kTetEdge[best_k][0]], b = m.tets[best_t][kTetEdge[best_k][1]];
  for (int i = 0; i < 4; ++i)
    if (m.tets[best_t][i] != a && m.tets[best_t][i] != b) {
      m.tags.half_face[4 * best_t + i] = 7;
      m.tags.half_face[m.opposite[4 * best_t + i]] = 7;
    }
  OctField f = field_from_frames(m, std::vector<Quat>(m.num_tets(), Quat{1, 0, 0, 0}));
  const int e = find_edge(m, a, b);
  ASSERT_EQ(edge_defect(m, f, e, edge_type(m, f, e)), EdgeDefect::polar_wedge);
  CorrectionOptions o;
  o.decompose_candidates = 0;
  o.max_rounds = 1;
  const int tets = m.num_tets();
  const CorrectionReport r = correct_field(m, f, kTable, o);
  validate_mesh_and_field(m, f);
  EXPECT_GE(r.operations.at("wedge_split"), 1);
  EXPECT_GT(m.num_tets(), tets);
  const int e2 = find_edge(m, a, b);
  ASSERT_GE(e2, 0);
  EXPECT_EQ(edge_defect(m, f, e2, edge_type(m, f, e2)), EdgeDefect::none)
      << (r.first_reasons.empty() ? "" : r.first_reasons.front());
  EXPECT_GE(r.operations.at("polar_wedge"), 1);
}
