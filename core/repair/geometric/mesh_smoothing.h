// Tet mesh improvement by vertex smoothing (thesis 7.4.2, "Mesh Improving"; the thesis's own
// passes are edge splits, collapses and swaps, see docs/repair.md): each vertex of a region, in
// id order, takes descent steps (vertex_descent.h) on the sum of the shape distortion
// tr(J^T J) / det(J)^(2/3) of its star (tet_quality.h), within its freedom (vertex_freedom.h), so
// the boundary and features stay exact, no tetrahedron is inverted, and the connectivity and
// with it every matching of the field is untouched. Interior edge types cannot change either
// (the dihedral angles about an interior edge of a valid mesh add up to 2 pi); boundary and
// feature sectors keep their angles because surfaces move only within their planes; the guard, when on,
// (graph_guard.h) refuses the moves that would change how the check reads an edge or a node.
#pragma once
#include <vector>

#include "core/field/edge_type.h"
#include "core/repair/check/meshability.h"
#include "core/mesh/tet_mesh.h"

namespace hexable {

// The vertices within `rings` edge rings of a vertex on a singular edge (the thesis remeshes the
// 2-ring of the singularity graph); rings < 0: every vertex.
std::vector<char> singular_region(const TetMesh& m, const std::vector<EdgeType>& types, int rings);

struct SmoothingReport {
  int sweeps = 0;      // sweeps run
  int moves = 0;       // descent steps that moved a vertex
  int movable = 0;     // vertices of the region that may move (not fixed)
  double energy_before = 0, energy_after = 0;  // sum of the shape distortion over the region's stars
};

// Up to `sweeps` sweeps over the region; stops after a sweep that moves no vertex.
SmoothingReport smooth_tet_mesh(TetMesh& m, const OctField& f, const SignatureTable& table,
                                const std::vector<char>& region, int sweeps, bool guard = true);

}  // namespace hexable
