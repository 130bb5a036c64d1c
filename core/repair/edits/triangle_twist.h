// The one-triangle unzip shared by the edge repairs of 7.3.2: a disk of a single interior
// triangle containing the defective edge e, twisted by a group element h (disk_twist.h) --
// an arc unzipped out of e through the triangle's other two edges. All 23 non-trivial h are
// tried on each candidate triangle (the targets of the thesis, rot(u, pi/2) for wedges or a
// meshable remainder for compound monodromies, are among them); kept is the choice that leaves
// e without defect and the fewest non-meshable edges on the triangle, and only when that is
// fewer than before (so the number of non-meshable edges never grows). Candidates must not be
// feature faces, and their other two edges must be interior and off feature curves.
#pragma once
#include <vector>

#include "core/field/oct_field.h"
#include "core/repair/edits/repair_outcome.h"

namespace hexable {

// `faces`: interior half-faces containing e (the W side is the half-face's tetrahedron).
RepairOutcome best_triangle_twist(const TetMesh& m, OctField& f, int e, const std::vector<int>& faces);

}  // namespace hexable
