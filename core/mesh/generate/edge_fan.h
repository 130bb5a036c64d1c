// The fan of `valence` hexahedra around one interior edge (thesis 2.1, Fig. 2.2), stacked in
// layers: the smallest hex meshes with an interior singular edge of a chosen valence, which
// random meshes reach only with distorted cells.
#pragma once
#include "core/mesh/hex_mesh.h"

namespace hexable {

// `valence` (3 .. 7) hexahedra around the z axis, `layers` layers high: the central vertical
// edges are interior edges of that valence, the outer vertical edges boundary edges of valence 1.
// Throws hexable::Error for a valence outside 3..7 or fewer than one layer.
HexMesh hex_edge_fan(int valence, int layers = 1);

}  // namespace hexable
