// Splitting a compound singular edge into two admissible ones (thesis 7.3.2 after [JHW+14];
// 7.4.1 step 1; the driver collapses interior compound edges first, edge_collapse.h, and splits
// those the collapse conditions refuse and those touching the boundary). Every compound monodromy is a product of two admissible ones, so unzipping an
// admissible arc out of the compound edge e1 across one incident triangle (the disk D; its
// other two edges e2, e3 become the unzipped arc through the triangle's third vertex) leaves e1
// admissible (triangle_twist.h does the search and keeps the field's non-meshable edge count
// from growing). In a clean field e2, e3 are regular and end as a meshable +-1/4 arc; in a
// random field they may be singular already, and the split is then a local improvement.
// Boundary edges are treated the same way: there the twist restores the alignment of the
// normal axis (the boundary edge type of core/field/edge_type.h). The end vertices of e1
// typically stay non-meshable nodes (7.4.1: "the end vertices remain non-meshable"); the node
// decomposition of step (3) (node_decomposition.h) treats them next. The same split treats
// the other edge defects of meshability.h except polar wedges: an interior edge of valence 2
// (index 1/2, two +1/4 arcs zipped, 7.2.2) and a feature sector whose normal axis lies along
// the edge.
#pragma once
#include "core/field/oct_field.h"
#include "core/repair/edits/repair_outcome.h"

namespace hexable {

// Refuses (with the reason) meshable edges and polar wedges.
RepairOutcome split_edge(const TetMesh& m, OctField& f, int e1);

}  // namespace hexable
