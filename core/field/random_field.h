// Seeded random frames for stress tests (thesis 7.4, Fig. 7.19 uses independent uniform random
// frames per tetrahedron): uniform, smooth (a low-frequency random rotation field), and small
// perturbations of given frames (e.g. hex-induced ones). All from hexable::Rng, so they
// reproduce bit for bit.
#pragma once
#include <cstdint>
#include <vector>

#include "core/group/octahedral.h"
#include "core/field/oct_field.h"
#include "core/mesh/hex_mesh.h"
#include "core/mesh/tet_mesh.h"

namespace hexable {

std::vector<Quat> uniform_random_frames(int num_tets, std::uint64_t seed);

// q(x) = exp(r(x)/2) at each tetrahedron's centroid, r a sum of three random sinusoidal
// rotation-vector waves of one to two periods across the bounding box, amplitude up to pi.
std::vector<Quat> smooth_random_frames(const TetMesh& m, std::uint64_t seed);

// Each frame rotated by an independent random rotation of angle at most max_angle (radians).
std::vector<Quat> perturbed_frames(std::vector<Quat> frames, double max_angle, std::uint64_t seed);

Vec3 tet_centroid(const TetMesh& m, int t);

// The hex-induced field of `cells` (split_hexes, core/mesh/hex_to_tet.h) as `exact`, and the same
// field in a random gauge (one group element per tetrahedron) with its frames perturbed by up to
// max_angle as `field`: matchings the frames no longer derive everywhere, for tests and
// benchmarks of frames for fixed matchings.
struct PerturbedHexField {
  TetMesh mesh;
  OctField exact, field;
};
PerturbedHexField perturbed_hex_field(const HexMesh& cells, double max_angle, std::uint64_t seed);

}  // namespace hexable
