// Feasible chart-merging inputs from hex meshes (`--from-hex`): the 24-tetrahedra split
// of every hexahedron (core/mesh/hex_to_tet.h) with the hex edge indices on the hex edges, and the
// node constraints of 5.1.1 (C4) read off the hexahedra at each vertex of the singularity graph.
// The IGM of the hex mesh (thesis 4.3) gives combinatorial matchings -- identity inside a
// hexahedron, the axis map of the shared quad between two -- which, in the coordinate choice of
// 5.1.2, form a reference solution: the constraints are its own, so the problem is feasible.
#pragma once
#include <vector>

#include "core/merge/problem/merge_problem.h"
#include "core/mesh/hex_mesh.h"

namespace hexable {

struct HexMergeInput {
  MergeProblem problem;
  std::vector<Oct> reference;       // per half-face: the hex matchings in the gauge of 5.1.2
  std::vector<Quat> hex_frames;     // per tetrahedron: the hex frame in that gauge
  std::vector<int> tet_hex;
};

// Throws hexable::Error for hex meshes the split rejects (inverted hexahedra, see hex_to_tet.h).
HexMergeInput merge_problem_from_hex(const HexMesh& hex);

// Node constraints of one vertex from the matchings of a solution: tangent continuity at
// interior arc vertices, corners (5.8) at interior nodes where the edges span a frame, sectors
// (5.9) between consecutive boundary singular edges, and a star constraint otherwise (and for
// interior arcs reaching the boundary).
void add_node_constraints(MergeProblem& p, int v, const std::vector<Oct>& solution);

}  // namespace hexable
