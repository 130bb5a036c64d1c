// The one-ring test (core/param/one_ring.h) on hex-induced fields of tet splits of Delaunay
// meshes (cells far from cubes: boundary edges of 3 hexahedra at geometric angles near 80
// degrees, hex corners of 170 degrees), meshable by construction, so every vertex must pass.
// Boundary vertices: with the alignment rows hard (alignment_space.h) no aligned face swings onto
// its plane from the wrong side. Interior vertices: the midpoints of Delaunay edges with 3
// tetrahedra (two valence-3 singular edges through v) need the penalty strong from the first
// stage, else one fan opens toward 5 quarter turns and the continuation stalls
// (docs/meshability.md, "Tet splits"); the test counts them and floors them.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/cgal/random_hex_mesh.h"
#include "core/mesh/hex_to_tet.h"
#include "core/param/one_ring.h"

namespace hexable {
namespace {

TEST(OneRingTetSplit, Every_vertex_passes) {
  int boundary = 0, interior = 0, optimised_boundary = 0, singular_interior = 0, two_valence_3 = 0;
  for (std::uint64_t seed : {1, 2}) {
    Rng rng(seed);
    const HexMesh h = random_tet_split(rng, 7);
    const HexSplit s = split_hexes(h.points, h.hexes);
    const OctField f{s.frames, s.matching};
    const auto types = edge_types(s.mesh, f);
    std::vector<int> valence_3(s.mesh.num_vertices(), 0);  // singular edges of valence 3 at each vertex
    for (std::size_t e = 0; e < s.mesh.edges.size(); ++e)
      if (types[e].kind != EdgeKind::regular && types[e].valence == 3)
        for (int w : s.mesh.edges[e]) ++valence_3[w];
    std::vector<int> all;
    for (int v = 0; v < s.mesh.num_vertices(); ++v)
      if (s.mesh.vert_offset[v] < s.mesh.vert_offset[v + 1]) all.push_back(v);
    for (const OneRingResult& r : one_ring_tests(s.mesh, f, types, all)) {
      EXPECT_TRUE(r.passed) << "seed " << seed << " " << vert_name(r.vertex) << ": " << r.reason;
      if (r.boundary) {
        ++boundary;
        optimised_boundary += r.passed && r.newton_steps > 0;
      } else {
        ++interior;
        singular_interior += r.passed && !r.exact;
        two_valence_3 += r.passed && valence_3[r.vertex] >= 2;  // the class that stalled with mu from 1
      }
    }
  }
  std::printf("tet splits: %d boundary vertices (%d optimised), %d interior (%d optimised, %d with two valence-3 edges)\n",
              boundary, optimised_boundary, interior, singular_interior, two_valence_3);
  EXPECT_GE(boundary, 100);
  EXPECT_GE(optimised_boundary, 100);  // boundary vertices whose map had to be optimised
  EXPECT_GE(interior, 150);
  EXPECT_GE(singular_interior, 30);  // interior vertices the exact shortcut does not decide
  EXPECT_GE(two_valence_3, 25);
}

}  // namespace
}  // namespace hexable
