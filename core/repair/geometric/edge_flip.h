// The 3-2 edge swap of thesis 7.4.2 ("Edge swapping") on a tet mesh with its field: the mesh
// operation is flip_edges_3_2 (core/mesh/tet_edit.h); the field follows as the thesis says, by
// transforming the charts of the three tetrahedra so that the matching across every face at the
// edge is the identity (possible exactly when the edge is regular: its holonomy is the identity),
// after which the two new tetrahedra share that chart, their new face gets the identity and
// every outer face keeps its (transformed) matching. The gauge change leaves the field's axes in
// space as they were, so every other edge keeps its holonomy and type.
#pragma once
#include <vector>

#include "core/field/oct_field.h"
#include "core/mesh/tet_edit.h"

namespace hexable {

// Why the flip of e is refused on the field (flip_refusal, or a singular edge), or empty.
std::string field_flip_refusal(const TetMesh& m, const OctField& f, int e);

// Flips the edges (each allowed, pairwise disjoint fans) and carries the field across.
void flip_mesh_edges(TetMesh& m, OctField& f, const std::vector<int>& edges);

}  // namespace hexable
