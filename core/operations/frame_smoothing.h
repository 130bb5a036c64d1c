// Frame re-optimisation with fixed matchings and alignment, Algorithm 5 "LocallyAlignedSmoothField"
// (thesis 7.3.2): Gauss-Seidel sweeps in tetrahedron order; each frame becomes the normalised
// sum of itself and its face neighbours' frames brought into its chart by the fixed matchings
// (q_j q(R_ij), sign-aligned with q_i for the double cover), then projected onto its alignment
// constraints: for each boundary or feature face of the tetrahedron (in half-face order), the
// smallest rotation taking the frame axis nearest to the face normal onto the normal ([GJTP17]
// projection; with two faces the second projection wins on its axis, which is exact when the
// normals are orthogonal and approximate otherwise -- the thesis splits such tets first, which
// this library does not yet do). Matchings are not touched, so edge kinds and the singularity
// graph's arcs are unchanged; valences and boundary types, which read the frames, may change.
#pragma once
#include "core/field/oct_field.h"

namespace hexable {

void smooth_frames_fixed_matchings(const TetMesh& m, OctField& f, int iterations);

}  // namespace hexable
