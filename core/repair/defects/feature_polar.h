// Feature-feature polar sector repair (thesis 7.3.3 "Feature-feature Polar Sector Repair", 7.4.1
// step 2); the sectors and their detection are core/repair/check/feature_sectors.h.
// The repair unzips an arc of index -1/4 about the normal axis into the sector. The disk is one
// non-feature triangle (v, x_i, y) on a regular edge {v, x_i} inside the sector, its third vertex y
// off every feature and the boundary; a sector of a single triangle gets a split of its outer edge
// {x_0, x_1} first (core/mesh/tet_edit.h), which makes the inner edge. The twist is searched over
// the 23 non-trivial elements (the thesis's rot(u, -pi/2), u the normal axis, among them): kept
// is the one that opens the sector (fewer polar sectors at v) and leaves the triangle's edges
// meshable, preferring {v, y} of index -1/4. The zipper node this creates at y is for step (5).
#pragma once
#include <vector>

#include "core/field/oct_field.h"
#include "core/repair/check/feature_sectors.h"
#include "core/repair/edits/repair_outcome.h"

namespace hexable {

// Repairs one polar sector at v (the mesh may be split, vertex ids stay valid); otherwise the
// reason, with m and f untouched.
RepairOutcome repair_feature_polar_sector(TetMesh& m, OctField& f, int v);

}  // namespace hexable
