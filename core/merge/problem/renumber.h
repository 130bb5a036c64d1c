// Another numbering of a chart-merging problem (docs/merging.md, "Numbering"): the same mesh and
// constraints with the tetrahedra permuted and each tetrahedron's vertices in another order (an
// even permutation, so every tetrahedron keeps its orientation). Vertex ids stay, so edges keep
// their orientation (edges[e][0] < edges[e][1]) and with it the axis signs of node elements.
// The search follows the numbering (phase and candidate orders), so what it costs on an input
// is a distribution over numberings; tests and `hexable merge --renumber SEED` sample it.
#pragma once
#include <cstdint>
#include <vector>

#include "core/merge/problem/merge_problem.h"

namespace hexable {

struct Renumbering {
  std::vector<int> tet;        // old tetrahedron -> new
  std::vector<int> half_face;  // old half-face -> new
};

// Seeded and deterministic; tet_edge and tet_boundary are carried when the input has them.
MergeProblem renumber(const MergeProblem& p, std::uint64_t seed, Renumbering* map = nullptr);

// Per-half-face values (matchings) of the old numbering in the new one: out[map.half_face[h]] = in[h].
std::vector<Oct> renumbered(const std::vector<Oct>& in, const Renumbering& map);
// And back: out[h] = in[map.half_face[h]].
std::vector<Oct> numbered_back(const std::vector<Oct>& in, const Renumbering& map);

}  // namespace hexable
