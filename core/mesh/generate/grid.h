// Structured hex grids (the regular mesh of thesis 2.1.1: every interior edge of valence 4).
#pragma once
#include <cstdint>

#include "core/mesh/hex_mesh.h"
#include "core/util/random.h"

namespace hexable {

// nx * ny * nz unit cubes, positively oriented, vertex (i, j, k) at id i + (nx+1)(j + (ny+1)k).
HexMesh structured_grid(int nx, int ny, int nz);

// structured_grid() with every interior vertex moved by up to `jitter` (a fraction of the unit
// spacing) in each coordinate, drawn from Rng(seed) in vertex order: distorted cells with the
// regular grid's combinatorics, for the geometric steps (frames, hex-to-tet splits).
HexMesh jittered_grid(int nx, int ny, int nz, double jitter, std::uint64_t seed);

// A grid with each dimension uniform in 1..max_cells.
HexMesh random_grid(Rng& rng, int max_cells);

}  // namespace hexable
