// A hint for the chart-merging search from the problem's geometry alone (merge_hint.h,
// docs/merging.md "Hints"): the smooth field of [RSL16] aligned to the boundary normals and the
// creases of the boundary (core/field/sh), its matchings in the coordinates of 5.1.2 (each
// tetrahedron's singular edge and boundary normal to +u and +v by the frame axes nearest to
// them). The thesis leaves the freedom that eqs. 5.6-5.9 do not decide to "the smoothest
// solution" (5.1.3); this field knows the boundary but not the prescribed interior arcs, so the
// search uses it only at faces on the fans of boundary edges, where the candidates are the four
// rotations about the normal that the 2D cross field of the boundary decides (Algorithm 3).
#pragma once
#include <vector>

#include "core/merge/problem/merge_problem.h"

namespace hexable {

// One matching per half-face of p.mesh; empty if the smooth field cannot be built (degenerate
// boundary triangles).
std::vector<Oct> geometric_hint(const MergeProblem& p);

// True if the face of half-face h has an edge on the boundary (it lies on that edge's fan).
bool on_boundary_fan(const TetMesh& m, int h);

}  // namespace hexable
