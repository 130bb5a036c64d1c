// The cases the tests of the geometric step (7.4.2) draw: a jittered 2x2x2 feature cube
// (tests/repair/fixtures/feature_cube.h) with a perturbed, smooth random or uniform random field.
#pragma once
#include "core/field/edge_type.h"
#include "core/field/random_field.h"
#include "core/util/random.h"
#include "tests/repair/fixtures/feature_cube.h"

namespace hexable::test {

inline constexpr int kGeometricSide = 2;

struct GeometricCase {
  HexSplit s;
  OctField f;
};

inline GeometricCase draw_geometric_case(Rng& rng) {
  const double jitter = rng.below(31) / 100.0;
  const int kind = rng.below(3);
  const std::uint64_t seed = 1 + rng.below(1 << 30);
  GeometricCase c{feature_cube(kGeometricSide, jitter), {}};
  const TetMesh& m = c.s.mesh;
  c.f = kind == 0   ? field_from_frames(m, perturbed_frames(c.s.frames, 0.8, seed))
        : kind == 1 ? field_from_frames(m, smooth_random_frames(m, seed))
                    : field_from_frames(m, uniform_random_frames(m.num_tets(), seed));
  return c;
}

inline bool same_edge_type(const EdgeType& x, const EdgeType& y) {
  return x.kind == y.kind && x.index4 == y.index4 && x.valence == y.valence && x.boundary == y.boundary &&
         x.holonomy == y.holonomy;
}

}  // namespace hexable::test
