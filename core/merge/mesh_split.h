// The mesh splits of thesis 5.1 ("Splitting the input mesh") that the coordinate choice of
// 5.1.2 needs, by edge splits that keep the singularity graph: a split singular edge leaves two
// halves of its index, all new edges are regular. Each violation -- a tetrahedron at two
// singular edges, with two boundary faces, at an interior singular edge while having a boundary
// face, or with a boundary face not containing its singular edge -- is removed by splitting an
// edge from a vertex of one offending element to a vertex of the other only (which separates
// them into different tetrahedra). Not done: the splits of singular edges between two nodes and
// of regular edges joining two singular vertices (the thesis' remaining conditions; the solver
// does not need them).
#pragma once
#include <vector>

#include "core/mesh/tet_mesh.h"

namespace hexable {

struct SplitInput {
  TetMesh mesh;
  std::vector<int> index4;  // per edge
};

struct SplitResult {
  TetMesh mesh;
  std::vector<int> index4;
  int splits = 0;
};

// Splits until assign_alignment() accepts the result (at most max_rounds rounds; throws
// hexable::Error naming a remaining tetrahedron otherwise).
SplitResult split_for_merging(const SplitInput& in, int max_rounds = 8);

}  // namespace hexable
