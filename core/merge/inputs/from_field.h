// Feasible chart-merging inputs from octahedral fields: the singularity graph of a
// locally meshable field on any tet mesh, with node constraints (5.1.1, C4) read off the field's
// own matchings, the way the inputs of [LZC+18] were extracted from fields. The mesh is split as
// 5.1 requires (the field carried to the pieces: a piece keeps its tetrahedron's frame, faces
// inside an old tetrahedron get the identity), every chart is turned into the coordinate choice
// of 5.1.2 (singular edge +u, normal +v), and the field's matchings in that gauge are a reference
// solution: the constraints are its own (add_node_constraints, from_hex.h), so the problem is
// feasible. This is exact where the types of graph JSON are not: corners and sectors come from
// the field's transports, not from the directions of the tet edges at the node.
#pragma once
#include <vector>

#include "core/field/oct_field.h"
#include "core/merge/problem/merge_problem.h"

namespace hexable {

struct FieldMergeInput {
  MergeProblem problem;         // split, aligned, validated
  std::vector<Oct> reference;   // per half-face: the field's matchings in the gauge of 5.1.2
  std::vector<int> tet_parent;  // per tetrahedron of problem.mesh: its tetrahedron in the field's mesh
  int splits = 0;
};

// hexable::Error, prefixed with `where`, for a compound edge, an axis of a singular edge along
// the normal of its boundary face, or a reference that violates its own constraints.
FieldMergeInput merge_problem_from_field(const TetMesh& m, const OctField& f, const std::string& where);

}  // namespace hexable
