// Tet mesh connectivity and validation: fans, opposites, boundary, and every rejected input
// named by element.
#include "core/mesh/tet_mesh.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/feature_tags.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/util/error.h"
#include "tests/support/error_of.h"

using namespace hexable;

namespace {
std::vector<Vec3> unit_tet_points() { return {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}; }

std::string error_of(std::vector<Vec3> p, std::vector<std::array<int, 4>> t) {
  return hexable::testing::error_of([&] { build_tet_mesh(std::move(p), std::move(t)); });
}
}  // namespace

TEST(TetMesh, SingleTetHasSixBoundaryEdges) {
  const TetMesh m = build_tet_mesh(unit_tet_points(), {{0, 1, 2, 3}});
  validate(m);
  EXPECT_EQ(m.num_edges(), 6);
  for (int e = 0; e < 6; ++e) {
    EXPECT_TRUE(m.edge_boundary[e]);
    EXPECT_EQ(m.fan_size(e), 1);
  }
  for (int h = 0; h < 4; ++h) EXPECT_EQ(m.opposite[h], -1);
}

TEST(TetMesh, NegativeTetIsReorderedWithWarning) {
  std::vector<std::string> w;
  const TetMesh m = build_tet_mesh(unit_tet_points(), {{0, 2, 1, 3}}, &w);
  validate(m);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("t0"), std::string::npos);
}

TEST(TetMesh, HalfFaceNormalsPointOutward) {
  const TetMesh m = build_tet_mesh(unit_tet_points(), {{0, 1, 2, 3}});
  // Face opposite vertex 0 has outward normal (1,1,1)/sqrt3; opposite vertex 3 has -z.
  EXPECT_GT(m.half_face_normal(0)[0], 0.5);
  EXPECT_NEAR(m.half_face_normal(3)[2], -1, 1e-12);
}

TEST(TetMesh, BadInputNamesElement) {
  EXPECT_NE(error_of(unit_tet_points(), {{0, 1, 2, 7}}).find("t0: vertex id 7 out of range"), std::string::npos);
  EXPECT_NE(error_of(unit_tet_points(), {{0, 1, 1, 3}}).find("t0: repeated vertex v1"), std::string::npos);
  EXPECT_NE(error_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, {{0, 1, 2, 3}}).find("t0: zero volume"),
            std::string::npos);
  EXPECT_NE(error_of(unit_tet_points(), {{0, 1, 2, 3}, {1, 0, 3, 2}}).find("t1: duplicate of t0"),
            std::string::npos);
  // Three tetrahedra on one face.
  auto p = unit_tet_points();
  p.push_back({0.3, 0.3, -1});
  p.push_back({0.2, 0.2, -2});
  const std::string nm = error_of(p, {{0, 1, 2, 3}, {0, 2, 1, 4}, {0, 2, 1, 5}});
  EXPECT_NE(nm.find("non-manifold face"), std::string::npos) << nm;
  EXPECT_NE(error_of(p, {}).find("empty"), std::string::npos);
}

TEST(TetMesh, TetsSharingOnlyAnEdgeAreANonManifoldEdge) {
  // Two tetrahedra on the edge v0 v1 that share no face: two fans around one edge.
  const std::string s = error_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0.1}, {0, 0.1, 1}, {0, -1, -0.1}, {0, -0.1, -1}},
                                 {{0, 1, 2, 3}, {0, 1, 4, 5}});
  EXPECT_NE(s.find("e0 (v0 v1)"), std::string::npos) << s;
  EXPECT_NE(s.find("non-manifold edge"), std::string::npos) << s;
}

TEST(TetMesh, OverlappingTetsOnOneSideRejected) {
  auto p = unit_tet_points();
  p.push_back({0.1, 0.1, 2});
  const std::string s = error_of(p, {{0, 1, 2, 3}, {0, 1, 2, 4}});
  EXPECT_NE(s.find("same side"), std::string::npos) << s;
}

TEST(TetMesh, FansAreCounterClockwiseAndClosedInside) {
  const HexMesh g = jittered_grid(2, 2, 2, 0.2, 5);
  const HexSplit s = split_hexes(g.points, g.hexes);
  const TetMesh& m = s.mesh;
  validate(m);
  EXPECT_EQ(m.num_tets(), 8 * 24);
  int interior = 0;
  for (int e = 0; e < m.num_edges(); ++e) {
    if (m.edge_boundary[e]) continue;
    ++interior;
    // The centroid directions about a -> b turn by a positive angle from each fan tetrahedron
    // to the next, one full turn in total.
    const Vec3 a = m.points[m.edges[e][0]], b = m.points[m.edges[e][1]];
    const Vec3 d = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const EdgeFan fan = edge_fan(m, e);
    const int n = fan.size();
    double total = 0;
    for (int k = 0; k < n; ++k) {
      const int t0 = fan.tets[k], t1 = fan.tets[(k + 1) % n];
      Vec3 c0 = {0, 0, 0}, c1 = {0, 0, 0};
      for (int v : m.tets[t0])
        for (int i = 0; i < 3; ++i) c0[i] += (m.points[v][i] - a[i]) / 4;
      for (int v : m.tets[t1])
        for (int i = 0; i < 3; ++i) c1[i] += (m.points[v][i] - a[i]) / 4;
      const Vec3 x = {c0[1] * c1[2] - c0[2] * c1[1], c0[2] * c1[0] - c0[0] * c1[2], c0[0] * c1[1] - c0[1] * c1[0]};
      const double dd = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      const double sin_part = (x[0] * d[0] + x[1] * d[1] + x[2] * d[2]) / dd;
      // Project onto the plane orthogonal to d for the cosine part.
      const double p0 = (c0[0] * d[0] + c0[1] * d[1] + c0[2] * d[2]) / (dd * dd);
      const double p1 = (c1[0] * d[0] + c1[1] * d[1] + c1[2] * d[2]) / (dd * dd);
      double cos_part = 0;
      for (int i = 0; i < 3; ++i) cos_part += (c0[i] - p0 * d[i]) * (c1[i] - p1 * d[i]);
      const double step = std::atan2(sin_part, cos_part);
      EXPECT_GT(step, 0) << edge_name(e) << " fan position " << k;
      total += step;
    }
    EXPECT_NEAR(total, 2 * M_PI, 1e-9) << edge_name(e);
  }
  EXPECT_GT(interior, 0);
}

TEST(TetMesh, FeatureTagsNameBadCells) {
  TetMesh m = build_tet_mesh(unit_tet_points(), {{0, 1, 2, 3}});
  apply_feature_tags(m, {{{0}, 4, "c0"}, {{0, 1}, 5, "c1"}, {{0, 1, 2}, 6, "c2"}});
  validate(m);
  EXPECT_EQ(m.tags.vertex[0], 4);
  EXPECT_EQ(m.tags.edge[find_edge(m, 1, 0)], 5);
  EXPECT_EQ(m.tags.half_face[find_boundary_face(m, 2, 1, 0)], 6);
  EXPECT_THROW(apply_feature_tags(m, {{{0, 9}, 1, "c3"}}), Error);
  const HexMesh g = structured_grid(1, 1, 2);
  HexSplit s = split_hexes(g.points, g.hexes);
  try {
    apply_feature_tags(s.mesh, {{{4, 5, 6}, 1, "f.vtk: cell 3"}});
    FAIL() << "interior triangle accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("f.vtk: cell 3"), std::string::npos);
  }
}
