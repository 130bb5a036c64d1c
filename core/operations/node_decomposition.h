// Singular node decomposition by detaching singular arcs (thesis 7.3.3, Theorem 2, Fig. 7.9b),
// in a restricted form. At a non-meshable vertex v, an arc through two of its singular edges
// e0 = (v, a) and e1 = (v, b) is unzipped off v across a disk of triangles (v, w_i, w_{i+1})
// along a path a = w_0, ..., w_k = b in the link of v (shortest, through link vertices whose
// edges to v are regular and off feature curves, no feature faces): the twist makes e0 regular
// and moves the arc onto the link path, around v. Where the thesis finds the parallel edge e1 by
// a cone-bounded dual path search and knows the result in advance, this searches all pairs of
// singular edges at v (two link paths each: the shortest, and the shortest avoiding its inner
// vertices) and keeps the first candidate that lowers the number of non-meshable vertices among
// v and the path (local_check.h; only their edges change) without adding non-meshable edges on the disk boundary.
// Detaching zipper nodes by zipping is not implemented.
#pragma once
#include "core/field/singularity_graph.h"
#include "core/operations/repair_outcome.h"

namespace hexable {

RepairOutcome detach_singular_arc(const TetMesh& m, OctField& f, int v, const SignatureTable& table,
                                  int max_candidates = 4);

}  // namespace hexable
