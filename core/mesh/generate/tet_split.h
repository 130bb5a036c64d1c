// The split of every tetrahedron into 4 hexahedra (one per corner: the corner, the midpoints of
// its 3 edges, the centres of its 3 faces and the cell centre). A hex edge from a tet corner to an
// edge midpoint has one hexahedron per tetrahedron around that tet edge, so tet meshes give high
// valences. Tets may come in either orientation; each is used positively oriented.
#pragma once
#include <array>
#include <vector>

#include "core/mesh/hex_mesh.h"

namespace hexable {

// Throws hexable::Error for a degenerate (zero volume) tetrahedron or an id out of range.
HexMesh split_tets_into_hexes(const std::vector<std::array<double, 3>>& points,
                              const std::vector<std::array<int, 4>>& tets);

}  // namespace hexable
