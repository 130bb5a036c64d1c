// Singular node decomposition (thesis 7.3.3, Theorem 2, Fig. 7.9), 7.4.1 step (3). At a
// non-meshable vertex v, singular edges are detached one at a time:
//  - detaching a singular arc (Fig. 7.9b): for a singular edge e0 = (v, a), the cone-bounded
//    dual-path search (dual_path_search.h) finds the edge e1 = (v, b) continuing its arc through
//    v and a strip of star tetrahedra between them; one of the strip's two surfaces, the disk of
//    triangles (v, w_i, w_i+1) along a link path a ... b, is twisted so that e0 becomes regular
//    (arc_zip.h): e1 becomes regular with it and the arc is moved onto the link path, off v;
//  - detaching a zipper node (Fig. 7.9c): for e1, the search finds e2 leaving v along the same
//    axis with the opposite index; zipping e2 into e1 across the disk removes both from v and
//    leaves, at worst, a zipper node in the vicinity.
// Arcs are tried first (the thesis gives them priority, they create no zipper nodes). A
// candidate is kept only when both edges become regular (they leave v) and it lowers the
// number of non-meshable vertices among v and the path (arcs), or the number of those that are
// not zipper nodes without raising the total (zipper nodes) -- star-local checks
// (local_check.h); only the path vertices' edges change -- and adds no non-meshable edge on the
// disk boundary. Otherwise the field is restored and the
// reason reported. Singular edges on feature curves or the boundary are not detached; disks avoid
// feature faces and feature curves, the thesis's conditions (i)-(ii) for feature vertices in the
// conservative form "do not cross features".
#pragma once
#include "core/field/singularity_graph.h"
#include "core/repair/edits/repair_outcome.h"

namespace hexable {

struct DecompositionOptions {
  int max_candidates = 4;       // disks twisted (and checked) per call at most
  double cone_deg = 100.0;      // the search cone of 7.3.3
};

RepairOutcome detach_singular_arc(const TetMesh& m, OctField& f, int v, const SignatureTable& table,
                                  const DecompositionOptions& o = {});
RepairOutcome detach_zipper_node(const TetMesh& m, OctField& f, int v, const SignatureTable& table,
                                 const DecompositionOptions& o = {});

}  // namespace hexable
