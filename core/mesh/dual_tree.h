// The breadth-first spanning forest of the dual graph of a tet mesh (tetrahedra joined across
// interior faces), from the lowest tetrahedron of each component and its faces in order: the
// tree along which the seamless map is integrated and its charts gauged (thesis 7.5.1).
#pragma once
#include <functional>

#include "core/mesh/tet_mesh.h"

namespace hexable {

// `root(t)` for each component's first tetrahedron, then `tree_face(i, h, j)` for each tree
// face, h the half-face of i (already reached) to j (reached through it), in breadth-first order.
void walk_dual_tree(const TetMesh& m, const std::function<void(int)>& root,
                    const std::function<void(int, int, int)>& tree_face);

}  // namespace hexable
