// Properties of fields that hold for every field (thesis 4.2): matchings derived from frames
// are consistent, the edge type does not depend on the charts (gauge invariance) and changing
// an edge's start tetrahedron conjugates its holonomy.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>

#include "core/field/oct_field.h"
#include "core/field/random_field.h"
#include "core/field/singularity_graph.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/util/random.h"

using namespace hexable;

namespace {
struct Case {
  HexSplit split;
  OctField field;
};

// A jittered grid or an edge fan split into tets, with one of the three random field kinds.
Case random_case(std::uint64_t seed) {
  Rng rng(seed);
  const int shape = rng.below(3);
  const HexMesh h = shape == 0 ? hex_edge_fan(3 + rng.below(5), 1 + rng.below(2))
                                : jittered_grid(1 + rng.below(3), 1 + rng.below(3), 1 + rng.below(2), 0.2, rng.fork());
  Case c{split_hexes(h.points, h.hexes), {}};
  std::vector<Quat> frames;
  switch (rng.below(3)) {
    case 0: frames = uniform_random_frames(c.split.mesh.num_tets(), rng.fork()); break;
    case 1: frames = smooth_random_frames(c.split.mesh, rng.fork()); break;
    default: frames = perturbed_frames(c.split.frames, 0.3, rng.fork()); break;
  }
  c.field = field_from_frames(c.split.mesh, frames);
  return c;
}

std::vector<Oct> random_gauge(int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Oct> g(n);
  for (Oct& x : g) x = Oct::from_id(rng.below(24));
  return g;
}

// The edge type as seen in space: kind, index, and the world direction of its axis.
void expect_same_type(const OctField& f0, const EdgeType& a, const OctField& f1, const EdgeType& b) {
  RC_ASSERT(a.kind == b.kind);
  RC_ASSERT(a.index4 == b.index4);
  RC_ASSERT(a.valence == b.valence);
  // Interior holonomies are conjugated by the start chart; a boundary edge's open-path product
  // is not a conjugate, only what it does to the normals is invariant.
  if (!a.boundary) RC_ASSERT(a.holonomy.cls() == b.holonomy.cls());
  if (a.kind == EdgeKind::admissible) {
    const Vec3 wa = rotate(f0.frames[a.axis_tet], dir_vector(a.axis));
    const Vec3 wb = rotate(f1.frames[b.axis_tet], dir_vector(b.axis));
    for (int k = 0; k < 3; ++k) RC_ASSERT(std::abs(wa[k] - wb[k]) < 1e-9);
  }
}
}  // namespace

RC_GTEST_PROP(FieldGauge, Derived_matchings_are_consistent_and_symmetry_invariant, ()) {
  const auto seed = *rc::gen::arbitrary<std::uint64_t>();
  const Case c = random_case(seed);
  const TetMesh& m = c.split.mesh;
  validate(m, c.field);
  // Multiplying frames by octahedral symmetries (F' = F g) keeps the axis sets, so the derived
  // matchings are the gauge-transformed ones R'_ij = g_j^-1 R_ij g_i.
  const auto g = random_gauge(m.num_tets(), seed ^ 77);
  std::vector<Quat> frames = c.field.frames;
  for (int t = 0; t < m.num_tets(); ++t) frames[t] = quat_mul(frames[t], g[t].quaternion());
  const OctField f2 = field_from_frames(m, frames);
  validate(m, f2);
  for (int h = 0; h < m.num_half_faces(); ++h)
    if (m.opposite[h] >= 0)
      RC_ASSERT(f2.matching[h] == g[m.opposite[h] / 4].inverse() * c.field.matching[h] * g[h / 4]);
}

RC_GTEST_PROP(FieldGauge, Chart_change_leaves_edge_types_and_graph_unchanged, ()) {
  const auto seed = *rc::gen::arbitrary<std::uint64_t>();
  const Case c = random_case(seed);
  const TetMesh& m = c.split.mesh;
  const OctField f2 = change_gauge(m, c.field, random_gauge(m.num_tets(), seed ^ 99));
  validate(m, f2);
  const FieldGraph g1 = field_singularity_graph(m, c.field), g2 = field_singularity_graph(m, f2);
  for (int e = 0; e < m.num_edges(); ++e) expect_same_type(c.field, g1.types[e], f2, g2.types[e]);
  RC_ASSERT(g1.arcs.size() == g2.arcs.size());
  for (std::size_t a = 0; a < g1.arcs.size(); ++a) {
    RC_ASSERT(std::ranges::equal(g1.edges(g1.arcs[a]), g2.edges(g2.arcs[a])));
    RC_ASSERT(g1.arcs[a].index4 == g2.arcs[a].index4);
  }
  RC_ASSERT(g1.nodes.size() == g2.nodes.size());
  for (std::size_t n = 0; n < g1.nodes.size(); ++n) {
    RC_ASSERT(g1.nodes[n].vertex == g2.nodes[n].vertex);
    RC_ASSERT(g1.nodes[n].cls == g2.nodes[n].cls);
  }
}

RC_GTEST_PROP(FieldGauge, Changing_the_start_tet_conjugates_the_holonomy, ()) {
  const auto seed = *rc::gen::arbitrary<std::uint64_t>();
  const Case c = random_case(seed);
  const TetMesh& m = c.split.mesh;
  for (int e = 0; e < m.num_edges(); ++e) {
    if (m.edge_boundary[e]) continue;
    const Oct h0 = holonomy(m, c.field, e, 0);
    for (int k = 1; k < m.fan_size(e); ++k) {
      const Oct t = fan_transport(m, c.field, e, 0, k);
      RC_ASSERT(holonomy(m, c.field, e, k) == t * h0 * t.inverse());
    }
  }
}
