// Up-front checks of a prescribed singularity graph (thesis 5.1: "we assume our input S satisfies
// the local necessary conditions from Chapter 2.1 and the global necessary condition (2.3)"), run
// before chart merging so that a graph no hex mesh can have is reported with its locations
// instead of as an unexplained INFEASIBLE:
//  - tangent continuity: an arc keeps its index through every vertex that is not a node;
//  - boundary: an interior arc meets the boundary only at its ends (nodes), and an arc does not
//    pass from the boundary into the interior except at a node;
//  - node types (2.1.3): the singular edges at every node -- indices, interior or boundary --
//    are those of some vertex type of the tables (data/vertex_types/, interior or boundary). The
//    number of hexahedra T of such a type follows from its singular edges by Euler's formula
//    (sphere: sum (6 - v) = 12; disc: sum inside (6 - v) + sum on the rim (3 - v) = 6, v the
//    hexahedra at a link vertex), so nodes beyond the tables' bounds (edge valences, T) are
//    listed as unchecked, not as failures;
//  - eq. 2.3 in exact rationals, with val_h(v) = T: an identity when the checks above pass
//    (docs/hexmesh.md, "Eq. 2.3"); when it fails, the vertices whose term differs from half the
//    indices of their edges are listed.
// A node is a vertex with one or more than two singular edges, with one boundary and one
// interior singular edge, or the centre of a corner constraint.
#pragma once
#include <string>
#include <vector>

#include "core/merge/problem/merge_problem.h"
#include "core/topology/vertex_type_table.h"
#include "core/util/rational.h"

namespace hexable {

struct PrecheckIssue {
  std::string check;  // "tangent continuity", "boundary", "node type", "eq. 2.3"
  std::string where;  // "v12", "v12 (e4, e9)"
  std::string detail;
};

struct PrecheckResult {
  std::vector<PrecheckIssue> failures;
  std::vector<PrecheckIssue> unchecked;  // nodes outside the bounds of the tables
  int nodes = 0, arcs = 0;
  Rational eq_2_3;  // node terms minus the indices of the open arcs
  bool ok() const { return failures.empty(); }
};

// Needs only mesh, index4 and the node constraints (for the corner centres); the alignment
// fields of p may be unassigned.
PrecheckResult precheck_graph(const MergeProblem& p, const VertexTypeTable& table);

}  // namespace hexable
