// Detaching an arc from a boundary vertex across a disk in the vertex's link (thesis 7.3.3, the
// feature-singular polar sectors of Fig. 7.10; 7.4.1 step (3)). At a non-meshable boundary vertex
// v, an interior singular edge e0 = (v, a) is moved off v by twisting a disk of triangles
// (v, w_i, w_i+1) along a path a = w_0 ... w_k = b in the link of v so that e0 becomes regular
// (arc_zip.h):
//  - a touching arc (Fig. 7.10c-d): e0 and e1 = (v, b) are the only interior singular edges at
//    v, of one index; the twist makes both regular and the arc runs a ... b, off v;
//  - an arc with no partner (Fig. 7.10a-b, "e0 orthogonally ends on the boundary surface ... the
//    other counterpart e1 does not exist"): b is a neighbour with (v, b) a boundary edge whose
//    faces are within 45 degrees of orthogonal to e0's axis; the arc then ends at b, and (v, b)
//    on the disk's rim changes by a rotation about that axis, which keeps it regular exactly when
//    the axis is the normal axis there (the thesis's "boundary face whose normal is parallel to
//    the edge axis of e0").
// Where the thesis builds the disk from a cone-bounded dual path (dual_path_search.h, which reads
// the frames for its cone), this searches link paths breadth first, shortest first, from the
// matchings and the mesh alone: after repairs that changed matchings but not frames, the cone can
// miss a partner the link path still finds. Disk triangles are interior and off feature
// surfaces, inner edges (v, w_i) regular and off features, (v, b) off feature curves. A
// candidate is kept when e0 (and e1) became regular, no rim edge became non-meshable and the
// non-meshable vertices among v and the path decreased (star-local checks, local_check.h);
// otherwise the field is restored and the reason reported.
#pragma once
#include "core/field/singularity_graph.h"
#include "core/repair/edits/repair_outcome.h"

namespace hexable {

struct BoundaryArcOptions {
  int max_candidates = 6;  // disks twisted (and checked) per call at most
  int max_path = 6;        // link edges of a path a ... b at most
};

RepairOutcome detach_boundary_arc(const TetMesh& m, OctField& f, int v, const SignatureTable& table,
                                  const BoundaryArcOptions& o = {});

}  // namespace hexable
