// The one-ring test (core/param/one_ring.h) on hex-induced fields of tet splits of Delaunay
// meshes (cells far from cubes: boundary edges of 3 hexahedra at geometric angles near 80
// degrees, hex corners of 170 degrees). Boundary vertices: with the alignment rows hard
// (alignment_space.h) no aligned face swings onto its plane from the wrong side, so every one
// passes. Interior vertices: a few midpoints of Delaunay edges with 3 tetrahedra (two valence-3
// singular edges through v) still stall in the penalty continuation from every start
// (docs/meshability.md, "Limits"); the test bounds how many and checks each stall is reported as
// unmet integrability, never as a pass of a wrong map.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/cgal/random_hex_mesh.h"
#include "core/mesh/hex_to_tet.h"
#include "core/param/one_ring.h"

namespace hexable {
namespace {

TEST(OneRingTetSplit, Boundary_vertices_pass_and_interior_stalls_are_rare) {
  int boundary = 0, interior = 0, stalled = 0, hard_boundary_passes = 0;
  for (std::uint64_t seed : {1, 2}) {
    Rng rng(seed);
    const HexMesh h = random_tet_split(rng, 7);
    const HexSplit s = split_hexes(h.points, h.hexes);
    const OctField f{s.frames, s.matching};
    const auto types = edge_types(s.mesh, f);
    std::vector<int> all;
    for (int v = 0; v < s.mesh.num_vertices(); ++v)
      if (s.mesh.vert_offset[v] < s.mesh.vert_offset[v + 1]) all.push_back(v);
    for (const OneRingResult& r : one_ring_tests(s.mesh, f, types, all)) {
      if (r.boundary) {
        ++boundary;
        EXPECT_TRUE(r.passed) << "seed " << seed << " " << vert_name(r.vertex) << ": " << r.reason;
        hard_boundary_passes += r.passed && r.newton_steps > 0;
        continue;
      }
      ++interior;
      if (!r.passed) {
        ++stalled;
        EXPECT_EQ(r.failure, OneRingFailure::integrability) << vert_name(r.vertex) << ": " << r.reason;
      }
    }
  }
  std::printf("tet splits: %d boundary vertices, %d interior, %d interior stalled\n", boundary, interior, stalled);
  EXPECT_GE(boundary, 100);
  EXPECT_GE(hard_boundary_passes, 80);  // boundary vertices whose map had to be optimised
  EXPECT_GE(interior, 150);
  EXPECT_LE(stalled * 50, interior);  // at most 2%
}

}  // namespace
}  // namespace hexable
