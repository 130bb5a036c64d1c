// Zipper node repair by unzipping, strategy S2 (thesis 7.2.3, 7.3.3 "Unzipping", Fig. 7.7c,
// 7.16c-d): the regular streamline that continues the two arcs A (index I) and B (-I) of a
// fundamental zipper node p is unzipped into a pair of arcs of index +-1/4, so that A and B both
// pass through p. The streamline is not traced (the field need not be integrable); as in the
// thesis, the axis of A's first edge e0 = (p, a) gives the search direction u = -u_e0, and a
// strip of triangles is grown from e0 in that direction, bounded by two edge paths from a and
// from p: at the front edge (x, y) the side that lags behind along u grows by the triangle
// (x, y, z) whose new path edge points most along u (within 80 degrees: a sideways edge would
// turn the unzipped arc's axis; the thesis's dual path allows 100 degrees). The strip ends
// where the front edge reaches the boundary (the arcs then end orthogonally on it). Twisting
// the strip so that e0 becomes regular (arc_zip.h) moves A's index onto the path from a, which
// continues A back past p, and gives the path from p the index -I: B continues through p.
// The thesis also stops at another zipper node p' of matching direction; that ending is not
// implemented. Kept only when the non-meshable vertices among p and the strip decrease and no
// edge of the strip's boundary becomes non-meshable; otherwise the field is restored and the
// reason reported (no strip to the boundary within the cone, a singular edge across the strip,
// a feature face, or a result that is not better).
#pragma once
#include "core/field/singularity_graph.h"
#include "core/repair/edits/repair_outcome.h"

namespace hexable {

RepairOutcome unzip_zipper_node(const TetMesh& m, OctField& f, const FieldGraph& g, int p,
                                const SignatureTable& table, int max_triangles = 200);

}  // namespace hexable
