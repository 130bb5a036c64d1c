// Zipper node repair by zipping, strategy S1 (thesis 7.2.3, 7.3.3 "Zipping", Fig. 7.13a): the two
// arcs A1 (+1/4) and A2 (-1/4) leaving a fundamental zipper node p are zipped together entirely,
// so that both become regular. The disk D is a strip of mesh triangles between the arcs, grown
// greedily from the triangle (p, a1, b1): at the front edge (a_i, b_j) the next triangle adds
// a_{i+1} or b_{j+1} (the shorter new edge when both exist). It ends where the arcs meet again
// or where both end (typically on the boundary: the closing edge then lies on the boundary and
// the twist, about the normal axis for arcs ending orthogonally, leaves it regular). The zip is
// kept only when A1, A2 end regular and every other edge of dD stays meshable; otherwise the
// field is restored and the reason reported (no strip of triangles between the arcs, a singular
// edge inside it, a feature face in it, or a remainder that is not meshable).
#pragma once
#include <string>

#include "core/field/singularity_graph.h"
#include "core/repair/edits/repair_outcome.h"

namespace hexable {

// The vertex lists of the interior, open arcs of g ending at p, each starting at p (two for a
// fundamental zipper node). Shared by the three strategies S1-S3.
std::vector<std::vector<int>> arcs_from(const FieldGraph& g, int p);
// arcs_from(g, p) when exactly two arcs end at p (a fundamental zipper node); else empty, with
// `reason` saying how many do.
std::vector<std::vector<int>> zipper_arcs(const FieldGraph& g, int p, std::string& reason);

RepairOutcome zip_zipper_node(const TetMesh& m, OctField& f, const FieldGraph& g, int p, int max_triangles = 400);

}  // namespace hexable
