// The mesh splits of thesis 5.1 ("Splitting the input mesh") that the coordinate choice of
// 5.1.2 needs, by edge splits that keep the singularity graph: a split singular edge leaves two
// halves of its index, all new edges are regular. Each violation -- a tetrahedron at two
// singular edges, with two boundary faces, at an interior singular edge while having a boundary
// face, or with a boundary face not containing its singular edge -- is removed by splitting an
// edge from a vertex of one offending element to a vertex of the other only (which separates
// them into different tetrahedra). Not done: the splits of singular edges between two nodes and
// of regular edges joining two singular vertices (the thesis' remaining conditions): the solver
// and the frames do not need them -- every tetrahedron has at most one aligned edge and normal
// without them, and hex-induced grids, whose corner arcs join two nodes, are solved exactly.
//
// split_problem() carries a whole merge problem across the splits: vertices keep their ids, and
// each node constraint keeps its meaning because every dual path is rerouted through the
// pieces of the tetrahedra it crossed (a path inside one old tetrahedron, or across the pieces
// of one old face, is homotopic to the old step: no singular edge lies inside a tetrahedron or
// face), starting in the piece that holds the element's edge (or normal) at the centre.
#pragma once
#include <vector>

#include "core/merge/problem/merge_problem.h"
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
  std::vector<int> tet_parent;                  // per tetrahedron: the input tetrahedron it is part of
  std::vector<std::array<int, 3>> split_edges;  // in order: {a, b, new midpoint vertex}
};

// The first tetrahedron violating the split conditions, or -1.
int first_split_conflict(const TetMesh& m, const std::vector<int>& index4);

// Splits until assign_alignment() accepts the result (at most max_rounds rounds; throws
// hexable::Error naming a remaining tetrahedron otherwise).
SplitResult split_for_merging(const SplitInput& in, int max_rounds = 8);

struct SplitProblem {
  MergeProblem problem;  // aligned (assign_alignment) and validated
  int splits = 0;
};
// p needs mesh, index4 and nodes; its alignment fields may be unassigned. Throws hexable::Error
// naming the constraint whose path cannot be rerouted.
SplitProblem split_problem(const MergeProblem& p);

}  // namespace hexable
