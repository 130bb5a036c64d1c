// Step (1) repairs that change the mesh (thesis 7.3.2, 7.4.1 step 1): collapsing a compound edge
// shortens its arc and removes an end vertex, a collapse that would fuse two singular edges is
// refused with the reason, the driver collapses interior compound edges and splits a polar
// sector wedge of a single tetrahedron before opening it.
#include <gtest/gtest.h>

#include <cmath>

#include "core/field/edge_type.h"
#include "core/repair/correction_driver.h"
#include "core/repair/edits/disk_twist.h"
#include "core/repair/edits/edge_collapse.h"
#include "core/repair/check/edge_sectors.h"
#include "tests/repair/fixtures/feature_cube.h"
#include "tests/repair/fixtures/single_step_options.h"
#include "tests/repair/fixtures/compound_disk.h"
#include "tests/repair/fixtures/strip_fixture.h"

namespace {

using namespace hexable;
using hexable::test::CompoundDisk;
using hexable::test::StripGrid;
using hexable::test::vertex_at;

const SignatureTable kTable = load_signature_tables(HEXABLE_DATA_DIR "/vertex_types/interior.json");

int compound_edges(const TetMesh& m, const OctField& f) {
  int n = 0;
  for (const EdgeType& t : edge_types(m, f)) n += t.kind == EdgeKind::compound;
  return n;
}

}  // namespace

TEST(MeshRepairs, CollapsingACompoundEdgeShortensItsArc) {
  CompoundDisk z;
  const int e = find_edge(z.m, z.c, z.fz);
  ASSERT_EQ(edge_type(z.m, z.f, e).kind, EdgeKind::compound);
  ASSERT_EQ(compound_edges(z.m, z.f), 4);
  const RepairOutcome o = collapse_mesh_edge(z.m, z.f, {e, z.c});
  ASSERT_TRUE(o.repaired) << o.reason;
  validate_mesh_and_field(z.m, z.f);
  // {c, f} is gone, {c, p} (regular) and {f, p} (compound) merged into a compound {f, p}, and
  // {c, g} became {f, g}: the closed compound arc f - p - g - f is one edge shorter.
  EXPECT_EQ(compound_edges(z.m, z.f), 3);
  EXPECT_EQ(edge_type(z.m, z.f, find_edge(z.m, z.fz, z.p)).kind, EdgeKind::compound);
  EXPECT_EQ(edge_type(z.m, z.f, find_edge(z.m, z.fz, z.gx)).kind, EdgeKind::compound);
  EXPECT_EQ(find_edge(z.m, z.c, z.fz), -1);
}

TEST(MeshRepairs, CollapseRefusesToFuseTwoSingularEdges) {
  // A triangle twisted by a compound element: its three edges are compound, and collapsing one
  // of them would merge the other two.
  StripGrid g(1, 0, 2);
  TetMesh m = g.mesh();
  OctField f = field_from_frames(m, g.split.frames);
  const int h = find_face(m, vertex_at(m, {2, 2, 2}), vertex_at(m, {2, 2, 3}), vertex_at(m, {1.5, 2, 2.5}));
  ASSERT_GE(h, 0);
  set_matching(m, f, h, f.matching[h] * Oct::from_id(12));
  const int e = find_edge(m, vertex_at(m, {2, 2, 2}), vertex_at(m, {2, 2, 3}));
  ASSERT_EQ(edge_type(m, f, e).kind, EdgeKind::compound);
  const TetMesh m0 = m;
  const RepairOutcome o = collapse_mesh_edge(m, f, {e, vertex_at(m, {2, 2, 2})});
  EXPECT_FALSE(o.repaired);
  EXPECT_NE(o.reason.find("both singular"), std::string::npos) << o.reason;
  EXPECT_EQ(m.tets, m0.tets);
}

TEST(MeshRepairs, DriverCollapsesInteriorCompoundEdgesAndSplitsTheRest) {
  CompoundDisk z;
  const CorrectionOptions o = test::single_step_options();  // step (1) itself
  const CorrectionReport r = correct_field(z.m, z.f, kTable, o);
  validate_mesh_and_field(z.m, z.f);
  EXPECT_GE(r.operations[RepairOp::collapse], 1);
  EXPECT_EQ(r.before.compound_edges, 4);
  EXPECT_LT(r.after.compound_edges, r.before.compound_edges);
  EXPECT_EQ(r.after, check_meshability(z.m, z.f, kTable).counts);
  // A collapsed vertex is left unused: vertex ids stay valid.
  EXPECT_EQ(z.m.num_vertices(), z.s.mesh.num_vertices());
}

TEST(MeshRepairs, SingleTetrahedronWedgeIsSplitAndOpened) {
  const HexMesh h = jittered_grid(2, 2, 2, 0.3, 3);
  TetMesh m = split_hexes(h.points, h.hexes).mesh;
  // A thin tetrahedron at an interior edge: both its faces at the edge become feature faces, a
  // wedge of one tetrahedron; under a constant field the first one found that reads as a polar
  // wedge is taken.
  OctField f = field_from_frames(m, std::vector<Quat>(m.num_tets(), Quat{1, 0, 0, 0}));
  int a = -1, b = -1;
  for (int t = 0; t < m.num_tets() && a < 0; ++t)
    for (int k = 0; k < 6 && a < 0; ++k) {
      const int e = m.tet_edges[t][k], x = m.tets[t][kTetEdge[k][0]], y = m.tets[t][kTetEdge[k][1]];
      if (m.edge_boundary[e] || dihedral(m, t, x, y) > M_PI / 4) continue;
      std::vector<int> faces;
      for (int i = 0; i < 4; ++i)
        if (m.tets[t][i] != x && m.tets[t][i] != y) faces.push_back(half_face(t, i));
      if (m.opposite[faces[0]] < 0 || m.opposite[faces[1]] < 0) continue;
      for (int h : faces) m.tags.half_face[h] = m.tags.half_face[m.opposite[h]] = 7;
      if (edge_defect(m, f, e, edge_type(m, f, e)) == EdgeDefect::polar_wedge) {
        a = x, b = y;
      } else {
        for (int h : faces) m.tags.half_face[h] = m.tags.half_face[m.opposite[h]] = -1;
      }
    }
  ASSERT_GE(a, 0) << "no thin tetrahedron makes a polar wedge";
  const CorrectionOptions o = test::single_step_options();  // step (1) itself
  const int tets = m.num_tets();
  const CorrectionReport r = correct_field(m, f, kTable, o);
  validate_mesh_and_field(m, f);
  EXPECT_GE(r.operations[RepairOp::wedge_split], 1);
  EXPECT_GT(m.num_tets(), tets);
  const int e2 = find_edge(m, a, b);
  ASSERT_GE(e2, 0);
  EXPECT_EQ(edge_defect(m, f, e2, edge_type(m, f, e2)), EdgeDefect::none)
      << (r.first_reasons.empty() ? "" : r.first_reasons.front());
  EXPECT_GE(r.operations[RepairOp::polar_wedge], 1);
}
