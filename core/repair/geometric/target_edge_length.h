// The target edge length tl_v of thesis 7.4.2, shared by the mesh improvement's edge splits
// (mesh_improvement.h) and the repulsion energy (repulsion_energy.h): per vertex, the mean
// length of the edges at it, read from the mesh as it is; NaN for a vertex on no edge.
#pragma once
#include <vector>

#include "core/mesh/tet_mesh.h"

namespace hexable {

std::vector<double> target_edge_lengths(const TetMesh& m);

}  // namespace hexable
