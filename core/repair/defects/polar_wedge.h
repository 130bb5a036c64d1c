// Polar sector wedge repair (thesis 7.3.2, 7.4.1 step 1): an edge with a sector of valence 0
// between two feature faces (edge_sectors.h) gets an index 1/4 arc unzipped into the wedge. The
// disk is one non-feature triangle inside the sector (the thesis's splitting guarantees one);
// its two other edges become the unzipped arc. The twist is searched by triangle_twist.h (the
// thesis's rot(u, pi/2), u the aligned axis, is among the candidates); kept only when it
// removes the wedge without adding non-meshable edges on the triangle. Applied edge by edge:
// a wedge along a long feature arc gets one small arc per edge (the thesis unzips one arc
// along the whole wedge; the zigzag this leaves is for 7.4.2). A wedge of a single tetrahedron
// has no triangle inside: the driver's step (1) first splits its edge opposite the wedge edge
// (core/mesh/tet_edit.h), which makes one, as the thesis's splitting does.
#pragma once
#include "core/field/oct_field.h"
#include "core/repair/edits/repair_outcome.h"

namespace hexable {

RepairOutcome repair_polar_wedge(const TetMesh& m, OctField& f, int e);

}  // namespace hexable
