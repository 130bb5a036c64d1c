// Edge split and edge collapse of a tet mesh carrying an octahedral field and feature tags
// (thesis 7.3.2 "Repair Compound Singular Edge": splitting [JHW+14], collapsing [LLX+12]; 7.4.1
// step 1). The mesh operations and their mesh and feature conditions are core/mesh/tet_edit.h,
// the transfer of the field core/field/field_transfer.h; this is what each edit keeps of the
// field and the field's own condition.
//
// Split: both halves of a tetrahedron keep its frame, the new inner faces get the identity, the
// other half-faces (halves of old faces) their old matching. Every edge keeps its type, the two
// halves of the split edge take its type and the new edges {m, c} are regular: the singularity
// graph is unchanged (tests check it).
//
// Collapse of a into b: the tetrahedra that stay keep their frames and matchings; across a merged
// face the matching is composed through the deleted tetrahedron t (R_{n->n'} = R_{t->n'} R_{n->t}),
// which is exact: every loop that avoids the collapsed edge keeps its holonomy. A merged edge
// {b, c} gets the holonomy H(bc) H(ac) (in a common chart), so the collapse is refused when the
// matchings around the merged edges disagree -- both {a, c} and {b, c} singular, where the product
// could be any element (the collapse removes a compound edge; it does not fuse arcs). The merged
// edge then has the type of the singular one of the two (or is regular), and the singularity
// graph away from the collapsed edge is unchanged; the node at b gathers the arcs of a and b.
#pragma once
#include <span>
#include <string>
#include <vector>

#include "core/field/field_transfer.h"
#include "core/field/oct_field.h"
#include "core/mesh/tet_edit.h"
#include "core/repair/edits/repair_outcome.h"

namespace hexable {

// Splits e at its midpoint (never refused for an edge in range). changed_edges: the edges at
// the new vertex.
RepairOutcome split_mesh_edge(TetMesh& m, OctField& f, int e);

// The mesh, feature and field conditions of a collapse: why it is refused, or empty.
std::string collapse_field_refusal(const TetMesh& m, const OctField& f, const Collapse& c);
// Collapses when allowed (changed_edges: the edges at the kept vertex); otherwise the reason,
// with m and f untouched.
RepairOutcome collapse_mesh_edge(TetMesh& m, OctField& f, const Collapse& c);
// Several collapses at once, each allowed and with disjoint regions (collapse_region()).
void collapse_mesh_edges(TetMesh& m, OctField& f, const std::vector<Collapse>& collapses);

// The number of the given edges with a defect of the meshability check (meshability.h): how
// the repairs that edit the mesh accept a candidate.
int count_edge_defects(const TetMesh& m, const OctField& f, std::span<const int> edges);

// The invariants every edit keeps, for tests and tools (throws hexable::Error naming the first
// violation): validate(m) (opposite half-faces mutual and reversed, edge fans closed, positive
// orientation, surface tags symmetric); vertex stars are balls or half balls (link Euler
// characteristic 2 inside, 1 on the boundary); feature tags only on used elements; the derived
// connectivity equals a fresh build; validate(m, f) (R_ji = R_ij^-1, identity on the boundary)
// and unit frames.
void validate_mesh_and_field(const TetMesh& m, const OctField& f);

}  // namespace hexable
