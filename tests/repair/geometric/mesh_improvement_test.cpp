// The mesh improvement of 7.4.2 (core/repair/geometric/mesh_improvement.h) on the repaired
// HexMe prism of data/fields (a gmsh tet mesh with feature tags; the split cubes of
// geometric_cases.h have no 3-tetrahedron edges) with seeded smooth and uniform random fields:
// after the edge splits and after the 3-2 swaps the mesh and field are valid
// (validate_mesh_and_field), no tetrahedron is inverted, the volume and the boundary area are
// kept, old vertices stay where they were with their feature and boundary flags, the singularity graph
// keeps its arcs, nodes and verdicts; a swap also keeps every edge that stays (by its ends) with
// its kind, index and valence and the check's counts exactly, and never raises the mesh's worst distortion.
// Floors on the cases where each operation applied.
#include <gtest/gtest.h>

#include <map>

#include "core/mesh/feature_tags.h"
#include "core/mesh/tet_edit.h"
#include "core/repair/edits/edge_collapse.h"
#include "core/repair/geometric/edge_flip.h"
#include "core/repair/geometric/mesh_improvement.h"
#include "core/repair/geometric/tet_quality.h"
#include "core/field/field_io.h"
#include "core/field/random_field.h"
#include "core/util/random.h"
#include "tests/repair/geometric/geometric_cases.h"

namespace {

using namespace hexable;

constexpr int kCases = 12;

test::GeometricCase draw_case(Rng& rng) {
  static const FieldFile prism = read_field(HEXABLE_DATA_DIR "/fields/s02c_prism_repaired.vtk");
  test::GeometricCase c;
  c.s.mesh = prism.mesh;
  const std::uint64_t seed = 1 + rng.below(1 << 30);
  c.f = rng.below(2) ? field_from_frames(c.s.mesh, smooth_random_frames(c.s.mesh, seed))
                     : field_from_frames(c.s.mesh, uniform_random_frames(c.s.mesh.num_tets(), seed));
  return c;
}

double boundary_area(const TetMesh& m) {
  double a = 0;
  for (int h = 0; h < m.num_half_faces(); ++h) {
    if (m.opposite[h] >= 0) continue;
    const auto v = m.half_face_vertices(h);
    a += 0.5 * norm(cross(sub(m.points[v[1]], m.points[v[0]]), sub(m.points[v[2]], m.points[v[0]])));
  }
  return a;
}

double volume(const TetMesh& m) {
  double v = 0;
  for (int t = 0; t < m.num_tets(); ++t) {
    const auto p = tet_points(m, t);
    v += tet_signed_volume(p[0], p[1], p[2], p[3]);
  }
  return v;
}

// The worst shape distortion over the mesh (each swap replaces three tetrahedra by two of lower
// worst distortion, so this cannot rise).
double worst_distortion(const TetMesh& m) {
  double w = 0;
  for (int t = 0; t < m.num_tets(); ++t) {
    const auto p = tet_points(m, t);
    w = std::max(w, shape_distortion(p[0], p[1], p[2], p[3]));
  }
  return w;
}

std::map<std::pair<int, int>, EdgeType> types_by_ends(const TetMesh& m, const OctField& f) {
  std::map<std::pair<int, int>, EdgeType> out;
  const std::vector<EdgeType> t = edge_types(m, f);
  for (int e = 0; e < m.num_edges(); ++e) out[{m.edges[e][0], m.edges[e][1]}] = t[e];
  return out;
}

// What any edit of the improvement keeps.
void assert_kept(const TetMesh& before, const Meshability& check_before, const TetMesh& m, const OctField& f) {
  validate_mesh_and_field(m, f);
  ASSERT_EQ(tet_quality(m).inverted, 0);
  ASSERT_NEAR(volume(m), volume(before), 1e-9 * volume(before));
  ASSERT_NEAR(boundary_area(m), boundary_area(before), 1e-9 * boundary_area(before));
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (v < before.num_vertices()) {
      ASSERT_TRUE(m.points[v] == before.points[v]);
      ASSERT_EQ(is_feature_point(m, v), is_feature_point(before, v));
      ASSERT_EQ(m.vertex_boundary[v], before.vertex_boundary[v]);
    }
  }
  const Meshability now = check_meshability(m, f, SignatureTable{});
  ASSERT_EQ(now.graph.arcs.size(), check_before.graph.arcs.size());
  ASSERT_EQ(now.graph.nodes.size(), check_before.graph.nodes.size());
  for (std::size_t k = 0; k < now.graph.nodes.size(); ++k) {
    ASSERT_EQ(now.graph.nodes[k].vertex, check_before.graph.nodes[k].vertex);
    ASSERT_EQ(now.graph.nodes[k].cls, check_before.graph.nodes[k].cls);
  }
  // (The count of non-meshable vertices is not kept by a split: the midpoint of a non-meshable
  // edge is one more vertex on it. The swap test compares the counts exactly.)
}

TEST(MeshImprovement, SwapsKeepFieldGraphFeaturesAndImproveTheWorstTet) {
  Rng rng(20261227);
  int flipped = 0, total = 0;
  for (int i = 0; i < kCases; ++i) {
    test::GeometricCase c = draw_case(rng);
    TetMesh& m = c.s.mesh;
    const TetMesh before = m;
    const Meshability check = check_meshability(m, c.f, SignatureTable{});
    const auto types = types_by_ends(m, c.f);
    const std::vector<char> region(m.num_vertices(), 1);
    const double worst_before = worst_distortion(m);
    const int n = flip_edges_3_2_improving(m, c.f, region);
    assert_kept(before, check, m, c.f);
    ASSERT_LE(worst_distortion(m), worst_before);
    ASSERT_EQ(m.num_tets(), before.num_tets() - n);
    ASSERT_TRUE(check_meshability(m, c.f, SignatureTable{}).counts == check.counts);
    int kept = 0;
    for (const auto& [ends, t] : types_by_ends(m, c.f)) {
      const auto it = types.find(ends);
      ASSERT_TRUE(it != types.end());  // a swap adds no edge
      // The holonomy is read in the chart of the first fan tetrahedron, which a swap may change.
      ASSERT_TRUE(it->second.kind == t.kind && it->second.index4 == t.index4 && it->second.valence == t.valence &&
                  it->second.boundary == t.boundary);
      ++kept;
    }
    ASSERT_EQ(kept + n, static_cast<int>(types.size()));
    flipped += n > 0;
    total += n;
  }
  EXPECT_GE(flipped, kCases / 2);
  EXPECT_GE(total, kCases / 2);
}

// On feature cubes stretched fourfold along x (geometric_cases.h; sides stay planes), whose x
// edges are long against the mean edge length.
TEST(MeshImprovement, SplitsKeepFieldGraphFeaturesAndTheBoundary) {
  Rng rng(20261228);
  int split = 0;
  for (int i = 0; i < kCases; ++i) {
    test::GeometricCase c = test::draw_geometric_case(rng);
    TetMesh& m = c.s.mesh;
    for (Vec3& p : m.points) p[0] *= 4;
    const TetMesh before = m;
    const Meshability check = check_meshability(m, c.f, SignatureTable{});
    std::vector<char> region(m.num_vertices(), 1);
    const int n = split_long_edges(m, c.f, region, 5);
    assert_kept(before, check, m, c.f);
    ASSERT_EQ(m.num_vertices(), before.num_vertices() + n);
    ASSERT_LE(n, 5);
    split += n > 0;
  }
  EXPECT_GE(split, kCases);
}

TEST(MeshImprovement, RefusesToSwapSingularAndTaggedEdges) {
  int singular = 0, tagged = 0;
  Rng rng(20261229);
  for (int i = 0; i < 4; ++i) {
    test::GeometricCase c = draw_case(rng);
    const TetMesh& m = c.s.mesh;
    for (int e = 0; e < m.num_edges(); ++e) {
      if (m.edge_boundary[e] || m.fan_size(e) != 3 || !flip_refusal(m, e).empty()) continue;
      const bool is_singular = edge_type(m, c.f, e).kind != EdgeKind::regular;
      EXPECT_EQ(field_flip_refusal(m, c.f, e).empty(), !is_singular);
      singular += is_singular;
    }
    for (int e = 0; e < m.num_edges(); ++e) {
      if (m.tags.edge[e] < 0) continue;
      EXPECT_FALSE(flip_refusal(m, e).empty());
      ++tagged;
    }
  }
  EXPECT_GE(singular, 1);
  EXPECT_GE(tagged, 100);
}

}  // namespace
