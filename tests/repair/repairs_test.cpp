// The meshability check, compound edge splitting, zipper node zipping (S1) and the correction
// driver on hand-made cut fields: identity frames on split hex grids with the matchings of
// chosen faces replaced (a cut), so that the singular edges are exactly the cut's boundary.
#include <gtest/gtest.h>

#include <cmath>

#include "core/field/edge_type.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/repair/edits/compound_split.h"
#include "core/repair/check/edge_sectors.h"
#include "core/repair/correction_driver.h"
#include "core/field/frame_smoothing.h"
#include "core/repair/defects/zipper_zip.h"

namespace {

using namespace hexable;

int vertex_at(const TetMesh& m, Vec3 p) {
  for (int v = 0; v < m.num_vertices(); ++v)
    if (std::abs(m.points[v][0] - p[0]) + std::abs(m.points[v][1] - p[1]) + std::abs(m.points[v][2] - p[2]) < 1e-12)
      return v;
  return -1;
}

struct Cut {
  HexSplit split;
  OctField field;
  int face = -1;
};

Cut cut(int n, const std::array<Vec3, 3>& tri, Oct r) {
  const HexMesh h = structured_grid(n, n, n);
  Cut c{split_hexes(h.points, h.hexes), {}};
  const TetMesh& m = c.split.mesh;
  c.field = field_from_frames(m, c.split.frames);
  c.face = find_face(m, vertex_at(m, tri[0]), vertex_at(m, tri[1]), vertex_at(m, tri[2]));
  EXPECT_GE(c.face, 0);
  c.field.matching[c.face] = r;
  c.field.matching[m.opposite[c.face]] = r.inverse();
  validate(m, c.field);
  return c;
}

const SignatureTable kTable = load_signature_tables(HEXABLE_DATA_DIR "/vertex_types/interior.json");

}  // namespace

TEST(Meshability, HexInducedFieldIsMeshable) {
  const HexMesh h = structured_grid(3, 3, 3);
  const HexSplit s = split_hexes(h.points, h.hexes);
  const Meshability r = check_meshability(s.mesh, field_from_frames(s.mesh, s.frames), kTable);
  EXPECT_EQ(r.counts, MeshabilityCounts{});
}

TEST(Meshability, ZipperNodeAndCompoundEdgesAreFlagged) {
  // A cut between the edge centre->top and centre->corner: two +-1/4 arcs leave together (7.2.3).
  const Cut z = cut(1, {Vec3{0.5, 0.5, 0.5}, Vec3{0.5, 0.5, 1}, Vec3{1, 1, 1}}, Oct::rot(2, 1));
  const Meshability r = check_meshability(z.split.mesh, z.field, kTable);
  EXPECT_EQ(r.counts.zipper_nodes, 1);
  EXPECT_FALSE(r.vertex_ok[vertex_at(z.split.mesh, {0.5, 0.5, 0.5})]);
  const Cut c = cut(1, {Vec3{0.5, 0.5, 0.5}, Vec3{0.5, 0.5, 1}, Vec3{1, 1, 1}}, Oct::from_id(12));
  const Meshability rc = check_meshability(c.split.mesh, c.field, kTable);
  // Both interior edges, and the boundary edge top->corner whose normal axis the cut tilts.
  EXPECT_EQ(rc.counts.compound_edges, 3);
  EXPECT_EQ(rc.edge[find_edge(c.split.mesh, vertex_at(c.split.mesh, {0.5, 0.5, 0.5}), vertex_at(c.split.mesh, {0.5, 0.5, 1}))],
            EdgeDefect::compound);
}

TEST(Meshability, FlatFeatureSurfaceSplitsItsEdgesIntoTwoFlatSectors) {
  // An interior feature surface z == 1 through a hex-induced field: each of its edges has two
  // sectors of valence 2, aligned, and nothing is flagged.
  const HexMesh h = structured_grid(2, 2, 2);
  HexSplit s = split_hexes(h.points, h.hexes);
  TetMesh& m = s.mesh;
  m.tags.half_face.assign(m.num_half_faces(), -1);
  for (int f = 0; f < m.num_half_faces(); ++f) {
    bool in = m.opposite[f] >= 0;
    for (int v : m.half_face_vertices(f)) in = in && m.points[v][2] == 1;
    if (in) m.tags.half_face[f] = 7;
  }
  const OctField f = field_from_frames(m, s.frames);
  const int e = find_edge(m, vertex_at(m, {1, 1, 1}), vertex_at(m, {2, 1, 1}));
  ASSERT_GE(e, 0);
  const auto sectors = edge_sectors(m, f, e);
  ASSERT_EQ(sectors.size(), 2u);
  for (const EdgeSector& sec : sectors) {
    EXPECT_TRUE(sec.aligned);
    EXPECT_EQ(sec.valence, 2);
  }
  EXPECT_EQ(check_meshability(m, f, kTable).counts, MeshabilityCounts{});
}

TEST(CompoundSplit, SplitsAnInteriorCompoundEdgeIntoAdmissibleOnes) {
  const Cut c = cut(4, {Vec3{1.5, 1.5, 1.5}, Vec3{1.5, 1.5, 2}, Vec3{2, 2, 2}}, Oct::from_id(12));
  const TetMesh& m = c.split.mesh;
  OctField f = c.field;
  const int e1 = find_edge(m, vertex_at(m, {1.5, 1.5, 1.5}), vertex_at(m, {1.5, 1.5, 2}));
  ASSERT_EQ(edge_type(m, f, e1).kind, EdgeKind::compound);
  const int before = check_meshability(m, f, kTable).counts.compound_edges;
  const RepairOutcome o = split_edge(m, f, e1);
  ASSERT_TRUE(o.repaired) << o.reason;
  validate(m, f);
  EXPECT_EQ(edge_type(m, f, e1).kind, EdgeKind::admissible);
  EXPECT_EQ(check_meshability(m, f, kTable).counts.compound_edges, before - 1);
  const RepairOutcome again = split_edge(m, f, e1);
  EXPECT_FALSE(again.repaired);
  EXPECT_NE(again.reason.find("is meshable"), std::string::npos) << again.reason;
}

TEST(ZipperZip, ZipsTheArcsOfAFundamentalZipperNodeToTheBoundary) {
  const Cut z = cut(1, {Vec3{0.5, 0.5, 0.5}, Vec3{0.5, 0.5, 1}, Vec3{1, 1, 1}}, Oct::rot(2, 1));
  const TetMesh& m = z.split.mesh;
  OctField f = z.field;
  const Meshability r = check_meshability(m, f, kTable);
  const RepairOutcome o = zip_zipper_node(m, f, r.graph, vertex_at(m, {0.5, 0.5, 0.5}));
  ASSERT_TRUE(o.repaired) << o.reason;
  validate(m, f);
  EXPECT_EQ(check_meshability(m, f, kTable).counts, MeshabilityCounts{});
}

TEST(ZipperZip, ReportsWhyANodeWithoutAStripCannotBeZipped) {
  const Cut z = cut(1, {Vec3{0.5, 0.5, 0.5}, Vec3{0.5, 0.5, 1}, Vec3{1, 1, 1}}, Oct::rot(2, 1));
  OctField f = z.field;
  const Meshability r = check_meshability(z.split.mesh, f, kTable);
  const RepairOutcome o = zip_zipper_node(z.split.mesh, f, r.graph, vertex_at(z.split.mesh, {0, 0, 0}));
  EXPECT_FALSE(o.repaired);
  EXPECT_NE(o.reason.find("interior arcs end here"), std::string::npos) << o.reason;
}

TEST(CorrectionDriver, RemovesTheCompoundEdgesOfACompoundCutAndCountsOperations) {
  Cut z = cut(4, {Vec3{1.5, 1.5, 1.5}, Vec3{1.5, 1.5, 2}, Vec3{2, 2, 2}}, Oct::from_id(12));
  TetMesh& m = z.split.mesh;
  CorrectionOptions o;
  o.tighten = false;  // the thesis's steps alone
  const CorrectionReport r = correct_field(m, z.field, kTable, o);
  validate(m, z.field);
  EXPECT_EQ(r.before.compound_edges, 3);
  // A split may also turn a compound neighbour on its triangle admissible: fewer splits than
  // compound edges removed.
  EXPECT_EQ(r.after.compound_edges, 0);
  EXPECT_GE(r.operations[RepairOp::split], 1);
  EXPECT_LE(r.operations[RepairOp::split], r.before.compound_edges);
  EXPECT_LE(r.after.non_meshable_edges, r.before.non_meshable_edges);
  ASSERT_FALSE(r.steps.empty());
  EXPECT_EQ(r.steps.front().step, RepairStep::edges);
  EXPECT_EQ(r.steps.front().after.compound_edges, 0);  // step (1) removed them
  EXPECT_EQ(r.after, check_meshability(m, z.field, kTable).counts);
}

TEST(FrameSmoothing, KeepsMatchingsAndAlignsBoundaryFrames) {
  const HexMesh h = structured_grid(2, 2, 2);
  const HexSplit s = split_hexes(h.points, h.hexes);
  OctField f = field_from_frames(s.mesh, s.frames);
  const std::vector<Oct> matching = f.matching;
  for (Quat& q : f.frames) q = quat_mul(q, Quat{std::cos(0.1), std::sin(0.1), 0, 0});
  smooth_frames_fixed_matchings(s.mesh, f, 3);
  EXPECT_EQ(f.matching, matching);
  for (int t = 0; t < s.mesh.num_tets(); ++t)
    for (int l = 0; l < 4; ++l) {
      if (s.mesh.opposite[half_face(t, l)] >= 0) continue;
      const Vec3 n = s.mesh.half_face_normal(half_face(t, l));
      const Vec3 a = rotate(f.frames[t], dir_vector(closest_dir(rotate_inverse(f.frames[t], n))));
      EXPECT_NEAR(a[0] * n[0] + a[1] * n[1] + a[2] * n[2], 1.0, 1e-3) << tet_name(t);
    }
}
