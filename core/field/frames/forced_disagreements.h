// Interior faces where no frames that meet the alignment constraints can realize the matching
// (thesis 5.1.4: frames for fixed matchings with hard alignment), so that a disagreeing face of
// frame_report.h is either one of these, a consequence of the geometry and the constraints, or a
// failure of the solver.
//
// A face between tetrahedra i and j with matching R (matching[h], h the half-face of i) is
// realized when closest(F_j^T F_i) = R (derived_matching, oct_field.h), i.e. when the rotation
// X = R^T F_j^T F_i lies in the identity's cell of the octahedral group, whose rotations turn by
// at most kCellCircumradiusDeg (Mackenzie's largest disorientation of cubic symmetry). Any unit
// vector w bounds the angle of X below by the angle between w and X w. With w = e_a, a an axis
// of i aligned to the world direction d_i (F_i e_a = d_i), X e_a = R^T F_j^T d_i, so the angle is
// that between d_i and F_j (R e_a), where R e_a = s e_c:
//  - c an axis of j aligned to d_j: the angle between d_i and s d_j, known;
//  - otherwise, if j has an aligned axis b != c: F_j e_c is orthogonal to d_j = F_j e_b, so the
//    angle is at least the angle between d_i and that plane, asin |d_i . d_j|.
// A face is forced when one of these bounds exceeds the circumradius (with a margin that covers
// the solver's alignment error, far below it): every admissible pair of frames disagrees there.
// Neighbouring tetrahedra aligned to two singular edges that meet at a sharp angle are the case
// that occurs (docs/fields.md, "Faces no aligned frames can realize").
#pragma once
#include <vector>

#include "core/field/frames/frame_constraints.h"
#include "core/group/octahedral.h"
#include "core/mesh/tet_mesh.h"

namespace hexable {

// 2 acos(1 / sqrt(24 - 16 sqrt 2)) in degrees: the largest rotation angle of the identity's cell.
inline constexpr double kCellCircumradiusDeg = 62.799429619837994;
// The margin of a forced face over the circumradius, far above the solver's alignment error
// (about 1e-11 degrees, FixedFrameStats::max_alignment_deg) and far below the bounds that occur.
inline constexpr double kForcedMarginDeg = 1e-6;

// The forced faces, each by the lower of its two half-face ids, ascending (as frame_report.h lists
// disagreeing faces). `c` as the solver was given it (field_frame_constraints,
// merge_frame_constraints); empty `c.tets` gives none.
std::vector<int> forced_disagreements(const TetMesh& m, const std::vector<Oct>& matching, const FrameConstraints& c);

// Whether interior face h (either half-face) is forced; `c.tets` must cover the mesh.
bool forced_face(const TetMesh& m, const std::vector<Oct>& matching, const FrameConstraints& c, int h);

// The smallest angle, in degrees, that the residual of a face turns by for any frames meeting
// the alignments of its two tetrahedra (0 when they bound nothing): the bound above, for tests.
double forced_angle_deg(const TetAlignment& i, const TetAlignment& j, Oct r);

}  // namespace hexable
