// Pillowing (thesis 2.1.1, sheet insertion [MESB08]): a layer of hexahedra inserted around a set S
// of cells. Every quad between S and the rest (or the mesh boundary) becomes the outer face of a
// new hexahedron whose inner face is made of copies of its vertices, and the cells of S move onto
// the copies. It creates valence-3 edges along the convex edges of S and valence-5 ones outside.
#pragma once
#include <vector>

#include "core/mesh/hex_mesh.h"
#include "core/util/random.h"

namespace hexable {

// Each vertex of the surface of S gets one copy per group of S cells that meet around it across
// quads interior to S. If S is locally too thin (cells meeting only at an edge) the result may be
// invalid: callers validate it (random_pillow() retries).
HexMesh pillow(const HexMesh& mesh, const std::vector<int>& cells);

// `cells` grown until around every edge its cells form one contiguous fan and around every
// vertex one group joined across quads (adding the whole star where that fails), which is
// what pillow() needs to give a valid mesh. Sorted.
std::vector<int> pillowable_closure(const HexMesh& mesh, const HexTopology& topo, std::vector<int> cells);

// A random face-connected set of about `size` cells grown from a random seed cell.
std::vector<int> random_connected_cells(const HexMesh& mesh, const HexTopology& topo, Rng& rng, int size);

// Pillows the pillowable closure of a random connected set of 1..max_size cells; retries with
// new sets until the result passes validate() and has only sphere/disc vertex links; returns the
// input if no try succeeds.
HexMesh random_pillow(const HexMesh& mesh, Rng& rng, int max_size);

// Each new inner vertex moves by this fraction towards the mean centroid of the S cells sharing
// it, so that the 24-tetrahedra split of pillowed meshes has positive volumes (hex_to_tet.h).
inline constexpr double kPillowShrink = 0.25;

}  // namespace hexable
