// Boundary vertex cycles: derived constraints of chart merging (thesis 5.1.3, Algorithm 3, the
// "2D chart-zippering" of the boundary charts). Around a boundary vertex p, the boundary
// tetrahedra at p are joined by the interior fans of the boundary edges at p; concatenated, they
// form a closed dual path. In the link of p (a disc) that path runs along the disc's boundary, so
// its holonomy is a product of conjugates of the fan holonomies of the interior edges at p
// (eq. 5.6). Where those are all regular, it is the identity, whatever the boundary edges at p
// (feature curves and corners included: their fans are on the path, not encircled by it).
// Where one interior singular edge of index S ends at p on a smooth part of the boundary (no
// singular boundary edge at p, a `normal` node constraint tying the edge to the normal), it is
// rot(v, 2 pi idx(p)) with idx(p) = S (Algorithm 3: "the index of an incident interior singular
// edge"); the sign depends on the edge's orientation against the path's, so both signs are
// allowed. The constraint is implied by eqs. 5.6-5.9 (it removes no solution), but closes with
// one unknown matching left where the boundary edges' own constraints (a rotation about the
// normal, 4 values) leave a choice that only the interior fans decide, many steps later.
#pragma once
#include <cstdint>
#include <vector>

#include "core/merge/problem/merge_problem.h"

namespace hexable {

struct BoundaryCycle {
  int vertex = -1;
  int edge = -1;           // a boundary edge at the vertex (for reports)
  std::vector<int> steps;  // half-faces crossed, in order, from the chart of a boundary tetrahedron
  std::uint32_t allowed = 0;  // the values their product may take (a mask over Oct)
};

// One cycle per boundary vertex whose link is a disc and whose incident interior edges are all
// regular (S(e) = 0), or have one singular edge as above; other boundary vertices get none.
std::vector<BoundaryCycle> boundary_vertex_cycles(const MergeProblem& p);

}  // namespace hexable
