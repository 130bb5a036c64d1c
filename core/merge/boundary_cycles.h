// Boundary vertex cycles: derived constraints of chart merging (thesis 5.1.3, Algorithm 3, the
// "2D chart-zippering" of the boundary charts). Around a boundary vertex p, the boundary
// tetrahedra at p are joined by the interior fans of the boundary edges at p; concatenated, they
// form a closed dual path. In the link of p (a disc) that path runs along the disc's boundary, so
// its holonomy is a product of conjugates of the fan holonomies of the interior edges at p
// (eq. 5.6). Where those are all regular, it is the identity, whatever the boundary edges at p
// (feature curves and corners included: their fans are on the path, not encircled by it).
// The constraint is implied by eqs. 5.6-5.9 (it removes no solution), but closes with one
// unknown matching left where the boundary edges' own constraints (a rotation about the normal,
// 4 values) leave a choice that only the interior fans decide, many steps later.
#pragma once
#include <vector>

#include "core/merge/merge_problem.h"

namespace hexable {

struct BoundaryCycle {
  int vertex = -1;
  int edge = -1;           // a boundary edge at the vertex (for reports)
  std::vector<int> steps;  // half-faces crossed, in order; their product is the identity
};

// One cycle per boundary vertex whose incident interior edges are all regular (S(e) = 0) and whose
// link is a disc; other boundary vertices get none.
std::vector<BoundaryCycle> boundary_vertex_cycles(const MergeProblem& p);

}  // namespace hexable
