// Edge split, red refinement and collapse on tet meshes with feature tags (core/mesh/tet_edit.h):
// each collapse condition refuses the case it is for, with a reason naming it; allowed edits
// rebuild a valid mesh; the raw split is the one chart merging uses
// (core/merge/inputs/mesh_split.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "core/field/oct_field.h"
#include "core/mesh/tet_edit.h"
#include "core/repair/edits/edge_collapse.h"
#include "tests/repair/fixtures/feature_cube.h"

namespace {

using namespace hexable;
using hexable::test::feature_cube;
using hexable::test::vertex_at;

OctField regular_field(const HexSplit& s) { return field_from_frames(s.mesh, s.frames); }

std::string refusal(const TetMesh& m, const Vec3& a, const Vec3& b) {
  const int va = vertex_at(m, a), vb = vertex_at(m, b);
  const int e = find_edge(m, va, vb);
  EXPECT_GE(e, 0) << "no edge between the points";
  return collapse_refusal(m, {e, va});
}

}  // namespace

TEST(TetEdit, RawSplitCutsEveryFanTetrahedronInTwoKeepingOrientation) {
  std::vector<std::array<int, 4>> tets = {{0, 1, 2, 3}, {0, 1, 3, 4}, {2, 3, 4, 5}};
  std::vector<int> twin_of;
  split_tets_at_edge(tets, 0, 1, 9, &twin_of);
  ASSERT_EQ(tets.size(), 5u);
  EXPECT_EQ(twin_of, (std::vector<int>{0, 1}));
  EXPECT_EQ(tets[0], (std::array<int, 4>{0, 9, 2, 3}));
  EXPECT_EQ(tets[3], (std::array<int, 4>{9, 1, 2, 3}));
  EXPECT_EQ(tets[2], (std::array<int, 4>{2, 3, 4, 5}));
}

TEST(TetEdit, SplitKeepsTagsOnHalvesAndLeavesInnerFacesUntagged) {
  const HexSplit s = feature_cube(1);
  const TetMesh& m = s.mesh;
  const int a = vertex_at(m, {0, 0, 0}), b = vertex_at(m, {1, 0, 0});
  const int e = find_edge(m, a, b);
  ASSERT_GE(m.tags.edge[e], 0);
  const TetEdit edit = split_edges(m, {e});
  const TetMesh& n = edit.mesh;
  validate(n);
  const int mid = edit.new_vertices[0];
  EXPECT_EQ(n.num_tets(), m.num_tets() + m.fan_size(e));
  EXPECT_EQ(n.tags.edge[find_edge(n, a, mid)], m.tags.edge[e]);
  EXPECT_EQ(n.tags.edge[find_edge(n, mid, b)], m.tags.edge[e]);
  EXPECT_EQ(n.tags.vertex[mid], -1);
  int inner = 0;
  for (int h = 0; h < n.num_half_faces(); ++h)
    if (edit.face_source[h].half_face < 0) {
      ++inner;
      EXPECT_EQ(n.tags.half_face[h], -1);
      EXPECT_GE(n.opposite[h], 0);
    }
  EXPECT_EQ(inner, 2 * m.fan_size(e));
  for (int h = 0; h < n.num_half_faces(); ++h) {
    if (n.opposite[h] < 0) {
      EXPECT_GT(n.tags.half_face[h], 0) << half_face_name(h);
    }
  }
}

// Red refinement: eight positive children per tetrahedron, inside it (barycentric coordinates of
// their corners in [0, 1]) and filling it (volumes summing to its own); the midpoint of edge e is
// vertex num_vertices() + e; tags on the halves of curve edges and the quarters of tagged faces
// only; every boundary or tagged half-face comes from one of its parent with the same tag.
TEST(TetEdit, RefinementCutsEachTetrahedronIntoEightInsideItAndKeepsTags) {
  for (double jitter : {0.0, 0.25}) {
    const HexSplit s = feature_cube(2, jitter);
    const TetMesh& m = s.mesh;
    const TetEdit r = refine_tets(m);
    const TetMesh& n = r.mesh;
    validate(n);
    ASSERT_EQ(n.num_tets(), 8 * m.num_tets());
    ASSERT_EQ(n.num_vertices(), m.num_vertices() + m.num_edges());
    for (int e = 0; e < m.num_edges(); ++e) {
      const Vec3& x = n.points[m.num_vertices() + e];
      const Vec3 &a = m.points[m.edges[e][0]], &b = m.points[m.edges[e][1]];
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(x[c], (a[c] + b[c]) / 2, 1e-15);
    }
    std::vector<double> filled(m.num_tets(), 0);
    for (int t = 0; t < n.num_tets(); ++t) {
      const auto& c = n.tets[t];
      const auto& p = m.tets[r.tet_source[t]];
      const double v = tet_signed_volume(n.points[c[0]], n.points[c[1]], n.points[c[2]], n.points[c[3]]);
      EXPECT_GT(v, 0) << tet_name(t);
      filled[r.tet_source[t]] += v;
      const double whole = tet_signed_volume(m.points[p[0]], m.points[p[1]], m.points[p[2]], m.points[p[3]]);
      for (int x : c)
        for (int i = 0; i < 4; ++i) {
          std::array<Vec3, 4> q = {m.points[p[0]], m.points[p[1]], m.points[p[2]], m.points[p[3]]};
          q[i] = n.points[x];
          EXPECT_GE(tet_signed_volume(q[0], q[1], q[2], q[3]) / whole, -1e-12) << tet_name(t);
        }
    }
    for (int t = 0; t < m.num_tets(); ++t) {
      const auto& p = m.tets[t];
      const double whole = tet_signed_volume(m.points[p[0]], m.points[p[1]], m.points[p[2]], m.points[p[3]]);
      EXPECT_NEAR(filled[t], whole, 1e-12 * whole);
    }
    auto tagged = [](const std::vector<int>& tags) { return std::count_if(tags.begin(), tags.end(), [](int x) { return x >= 0; }); };
    EXPECT_EQ(tagged(n.tags.edge), 2 * tagged(m.tags.edge));
    EXPECT_EQ(tagged(n.tags.half_face), 4 * tagged(m.tags.half_face));
    EXPECT_EQ(tagged(n.tags.vertex), tagged(m.tags.vertex));
    for (int v = 0; v < m.num_vertices(); ++v) EXPECT_EQ(n.tags.vertex[v], m.tags.vertex[v]);
    int boundary = 0;
    for (int h = 0; h < n.num_half_faces(); ++h) {
      const int from = r.face_source[h].half_face;
      if (n.opposite[h] < 0) {
        ++boundary;
        ASSERT_GE(from, 0) << half_face_name(h);
        EXPECT_LT(m.opposite[from], 0);
        EXPECT_EQ(from / 4, r.tet_source[h / 4]);
      }
      const int expected = from >= 0 ? m.tags.half_face[from] : -1;
      EXPECT_EQ(n.tags.half_face[h], expected) << half_face_name(h);
    }
    int old_boundary = 0;
    for (int h = 0; h < m.num_half_faces(); ++h) old_boundary += m.opposite[h] < 0;
    EXPECT_EQ(boundary, 4 * old_boundary);
  }
}

TEST(TetEdit, CollapseRefusesTheOnlyTetrahedronByTheLinkCondition) {
  const TetMesh m = build_tet_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 1, 2, 3}});
  const std::string why = collapse_refusal(m, {find_edge(m, 0, 1), 0});
  EXPECT_NE(why.find("link condition"), std::string::npos) << why;
}

TEST(TetEdit, CollapseRefusesFeaturePointsBoundaryToInteriorAndCrossingCurves) {
  const HexSplit s = feature_cube(2);
  const TetMesh& m = s.mesh;
  EXPECT_NE(refusal(m, {0, 0, 0}, {1, 0, 0}).find("feature point"), std::string::npos);
  // A face centre of the boundary into the centre of its hexahedron.
  EXPECT_NE(refusal(m, {0.5, 0.5, 0}, {0.5, 0.5, 0.5}).find("into the interior"), std::string::npos);
  // A vertex on a cube edge (a feature curve) into a face centre, across the curve.
  EXPECT_NE(refusal(m, {1, 0, 0}, {0.5, 0.5, 0}).find("feature curve"), std::string::npos);
  // A vertex inside a cube side into the centre of an adjacent hexahedron.
  EXPECT_NE(refusal(m, {1, 1, 0}, {0.5, 0.5, 0.5}).find("into the interior"), std::string::npos);
}

TEST(TetEdit, CollapseRefusesLeavingAnInteriorFeatureSurface) {
  const HexSplit s = feature_cube(2, 0, 1);
  const TetMesh& m = s.mesh;
  // (1, 1, 1) lies on the interior plane x == 1; the centre (0.5, 0.5, 0.5) does not.
  const std::string why = refusal(m, {1, 1, 1}, {0.5, 0.5, 0.5});
  EXPECT_NE(why.find("feature surface 7"), std::string::npos) << why;
  // Within the plane: the face centre (1, 0.5, 0.5) is on it too.
  const std::string within = refusal(m, {1, 1, 1}, {1, 0.5, 0.5});
  EXPECT_EQ(within.find("feature surface"), std::string::npos) << within;
}

TEST(TetEdit, InteriorCollapseRebuildsAValidMeshAndLeavesTheVertexUnused) {
  const HexSplit s = feature_cube(2);
  TetMesh m = s.mesh;
  OctField f = regular_field(s);
  const int a = vertex_at(m, {0.5, 0.5, 0.5}), b = vertex_at(m, {1, 0.5, 0.5});
  const int e = find_edge(m, a, b);
  const int fan = m.fan_size(e);
  const RepairOutcome o = collapse_mesh_edge(m, f, {e, a});
  ASSERT_TRUE(o.repaired) << o.reason;
  validate_mesh_and_field(m, f);
  EXPECT_EQ(m.num_tets(), s.mesh.num_tets() - fan);
  EXPECT_TRUE(vertex_tets(m, a).empty());
  const int before = m.num_vertices();
  const std::vector<int> map = compact_unused_vertices(m);
  EXPECT_EQ(map[a], -1);
  EXPECT_EQ(m.num_vertices(), before - 1);
  validate(m);
  EXPECT_EQ(m.tags.vertex[map[vertex_at(s.mesh, {0, 0, 0})]], s.mesh.tags.vertex[vertex_at(s.mesh, {0, 0, 0})]);
}

// Collapses along the feature curves of the cube. On the split grid itself each one is refused:
// by the geometry (the 24-split's tetrahedra at a curve vertex flatten) or at a corner of the
// cube (a feature point), never by the curve. So each curve edge {a, b} is first split at its
// midpoint m, and m is collapsed into a along the curve: the collapse the conditions allow, after
// which {a, b} is a curve edge again. A floor: every curve edge.
TEST(TetEdit, CollapseAlongAFeatureCurveKeepsTheCurve) {
  const HexSplit s = feature_cube(2);
  int curve_edges = 0, collapsed = 0;
  for (int e = 0; e < s.mesh.num_edges(); ++e) {
    const int curve = s.mesh.tags.edge[e];
    if (curve < 0) continue;
    ++curve_edges;
    const int a = s.mesh.edges[e][0], b = s.mesh.edges[e][1];
    for (int x : {a, b}) {
      TetMesh m = s.mesh;
      OctField f = regular_field(s);
      const RepairOutcome o = collapse_mesh_edge(m, f, {e, x});
      ASSERT_FALSE(o.repaired) << edge_name(e);
      if (s.mesh.tags.vertex[x] < 0) {
        EXPECT_EQ(o.reason.find("feature"), std::string::npos) << o.reason;
      }
    }
    TetMesh m = s.mesh;
    OctField f = regular_field(s);
    ASSERT_TRUE(split_mesh_edge(m, f, e).repaired) << edge_name(e);
    const int mid = m.num_vertices() - 1, half = find_edge(m, mid, a);
    ASSERT_EQ(m.tags.edge[half], curve) << edge_name(e);
    const RepairOutcome o = collapse_mesh_edge(m, f, {half, mid});
    EXPECT_TRUE(o.repaired) << edge_name(e) << ": " << o.reason;
    if (!o.repaired) continue;
    ++collapsed;
    validate_mesh_and_field(m, f);
    EXPECT_EQ(m.tags.edge[find_edge(m, a, b)], curve) << edge_name(e);
  }
  std::printf("collapses along feature curves: %d of %d curve edges\n", collapsed, curve_edges);
  EXPECT_GE(collapsed, curve_edges);
  EXPECT_GE(curve_edges, 24);  // the cube's 12 edges, of 2 grid edges each
}

TEST(TetEdit, CollapseOfAFlatteningEdgeIsRefused) {
  const HexSplit s = feature_cube(2);
  const TetMesh& m = s.mesh;
  // An interior hex vertex into a cell centre: tetrahedra on the far faces flip or flatten.
  const std::string why = refusal(m, {1, 1, 1}, {0.5, 0.5, 0.5});
  EXPECT_NE(why.find("inverted or flat"), std::string::npos) << why;
}
