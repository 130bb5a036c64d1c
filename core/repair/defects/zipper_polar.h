// Zipper node repair by polar-sector repair, strategy S3 (thesis 7.2.3, 7.3.3 "Polar sector
// repair", Fig. 7.7d, 7.13b-c): the arcs at the zipper node p stay; instead a regular streamline
// through the tip of the parabolic sector is unzipped into a +-1/4 pair whose -1/4 arc opens the
// sector into a quad sector, turning p into a meshable node (signature (1,3,3) in Fig. 7.13c) at
// the cost of two zipper nodes in the one-ring. As for feature-feature polar sectors, the disk is
// one interior triangle (p, x, y) whose edges at p are regular: twisting it by a quarter turn
// about a frame axis (the thesis's rot(u, -pi/2) about the sector normal u, which the smooth
// field would give only approximately, is among the six tried) unzips the arc (p, x) + (p, y)
// through the sector. Kept is the first triangle and turn (in half-face order) after which p is
// meshable, the vertices x, y that became non-meshable are only zipper nodes, and the triangle's
// edges are no less meshable than before; otherwise the field is unchanged and the reason given.
// The thesis's shortcut (collapsing a regular edge from p to a -1/4 arc crossing the sector) is
// not implemented.
#pragma once
#include "core/field/singularity_graph.h"
#include "core/repair/edits/repair_outcome.h"

namespace hexable {

RepairOutcome open_zipper_sector(const TetMesh& m, OctField& f, int p, const SignatureTable& table);

}  // namespace hexable
