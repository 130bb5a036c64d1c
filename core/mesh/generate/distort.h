// Geometric distortions of a hex mesh that keep its combinatorics, for the hex-induced field
// (core/mesh/hex_to_tet.h): cells far from cubes, with non-planar faces, whose frames are far
// from their parametric axes, while the singularity graph (thesis 2.1) stays that of the input.
// They may invert cells; callers that need a valid 24-tet split check it (split_hexes throws).
#pragma once
#include "core/mesh/hex_mesh.h"
#include "core/util/random.h"

namespace hexable {

// Every used vertex, boundary ones included, moved by a random vector with coordinates uniform in
// [-amount, amount] times the shortest hex edge at that vertex.
HexMesh jittered(HexMesh mesh, Rng& rng, double amount);

// A rotation of every vertex about the vertical axis through the centre of the bounding box by
// `angle` (radians) times its relative height in the box (0 at the bottom, 1 at the top).
HexMesh twisted(HexMesh mesh, double angle);

}  // namespace hexable
