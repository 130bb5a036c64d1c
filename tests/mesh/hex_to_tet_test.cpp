// The hex-induced field of the 24-tet split (thesis 4.3): charts and matchings from the hex
// combinatorics, frames aligned with hex edges and quads, so the field's edge types are the hex
// edge indices on distorted cells too (core/mesh/hex_to_tet.h).
#include "core/mesh/hex_to_tet.h"

#include <gtest/gtest.h>

#include "core/field/edge_type.h"
#include "core/field/oct_field.h"
#include "core/mesh/generate/distort.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/generate/pillow.h"
#include "core/mesh/hex_mesh.h"
#include "tests/support/error_of.h"

using namespace hexable;

namespace {

// A pillowed grid (thin, skewed pillow cells), twisted by 0.6 rad over its height and jittered.
HexMesh distorted_pillowed(std::uint64_t seed) {
  Rng rng(seed);
  return jittered(twisted(random_pillow(structured_grid(4, 4, 3), rng, 12), 0.6), rng, 0.05);
}

// Every hex edge gets its hex index, (4 - val)/4 inside and (2 - val)/4 on the boundary, every
// other tet edge is regular. Returns the number of singular hex edges.
int expect_hex_indices(const HexMesh& h, const HexSplit& s) {
  const HexTopology topo = build_topology(h);
  const std::vector<EdgeType> types = edge_types(s.mesh, {s.frames, s.matching});
  std::vector<int> hex_index(s.mesh.num_edges(), 0);
  int singular = 0;
  for (int e = 0; e < topo.num_edges(); ++e) {
    const int te = find_edge(s.mesh, topo.edge_vertices[e][0], topo.edge_vertices[e][1]);
    EXPECT_GE(te, 0);
    hex_index[te] = (topo.edge_boundary[e] ? 2 : 4) - topo.edge_valence[e];
    singular += hex_index[te] != 0;
  }
  for (int e = 0; e < s.mesh.num_edges(); ++e) {
    EXPECT_NE(types[e].kind, EdgeKind::compound) << edge_name(e);
    EXPECT_EQ(types[e].index4, hex_index[e]) << edge_name(e) << (s.mesh.edge_boundary[e] ? " boundary" : " interior");
  }
  return singular;
}

}  // namespace

TEST(HexToTet, Distorted_pillowed_meshes_give_the_hex_edge_indices) {
  int meshes = 0, distorted = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const HexMesh h = distorted_pillowed(seed);
    SCOPED_TRACE("seed " + std::to_string(seed));
    HexSplit s;
    if (!hexable::testing::error_of([&] { s = split_hexes(h.points, h.hexes); }).empty()) continue;  // inverted cells
    validate(s.mesh);
    validate(s.mesh, OctField{s.frames, s.matching});
    EXPECT_GT(expect_hex_indices(h, s), 0);
    ++meshes;
    distorted += field_from_frames(s.mesh, s.frames).matching != s.matching;
  }
  EXPECT_GE(meshes, 3);
  // The distortion is real: matchings derived from the frames by closest() are wrong somewhere.
  EXPECT_GE(distorted, 3);
}

TEST(HexToTet, Matchings_do_not_depend_on_the_geometry) {
  Rng rng(5);
  const HexMesh h = random_pillow(structured_grid(3, 3, 2), rng, 8);
  const HexMesh d = jittered(twisted(h, 0.3), rng, 0.05);
  EXPECT_EQ(split_hexes(h.points, h.hexes).matching, split_hexes(d.points, d.hexes).matching);
}

// C1, C2 (thesis 5.1.1) by construction: every tetrahedron's frame takes the parametric axis of
// its hex edge to that edge and its quad's parametric normal to its face triangle's normal.
TEST(HexToTet, Frames_align_hex_edges_and_quad_normals) {
  const HexMesh h = distorted_pillowed(1);
  const HexSplit s = split_hexes(h.points, h.hexes);
  for (int t = 0; t < s.mesh.num_tets(); ++t) {
    const Vec3 e = unit(sub(s.mesh.points[s.mesh.tets[t][1]], s.mesh.points[s.mesh.tets[t][0]]));
    const Vec3 n = rotate_inverse(s.frames[t], s.mesh.half_face_normal(half_face(t, 3)));
    EXPECT_NEAR(std::abs(dot(n, dir_vector(kHexFaceNormal[(t % 24) / 4]))), 1, 1e-9) << tet_name(t);
    const Vec3 pe = rotate_inverse(s.frames[t], e);
    EXPECT_NEAR(std::abs(pe[dir_axis(closest_dir(pe))]), 1, 1e-9) << tet_name(t);
  }
}

TEST(HexToTet, Inverted_cell_is_an_error_naming_the_hexahedron) {
  HexMesh h = structured_grid(2, 1, 1);
  std::swap(h.hexes[1][1], h.hexes[1][3]);  // h1 mirrored: the reflection of a valid order
  std::swap(h.hexes[1][5], h.hexes[1][7]);
  EXPECT_TRUE(hexable::testing::error_of([&] { split_hexes(h.points, h.hexes); }).starts_with("h1: inverted or degenerate hexahedron"));
  HexMesh flat = structured_grid(1, 1, 1);
  for (int i = 4; i < 8; ++i) flat.points[flat.hexes[0][i]][2] = 0;
  EXPECT_TRUE(hexable::testing::error_of([&] { split_hexes(flat.points, flat.hexes); }).starts_with("h0: inverted or degenerate hexahedron"));
}
