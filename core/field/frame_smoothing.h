// Frame re-optimisation with fixed matchings and alignment, Algorithm 5 "LocallyAlignedSmoothField"
// (thesis 7.3.2), the one implementation used by the repair driver and by chart merging
// (core/merge/frames/frames.h). Gauss-Seidel sweeps in tetrahedron order (deterministic, independent of
// the thread count): each frame becomes the normalised sum of itself and its face neighbours'
// frames brought into its chart by the fixed matchings (q_j q(R_ij)), then projected onto its
// alignment constraints by a caller-given projection, so the sweep is agnostic of how charts
// are aligned. The quaternion sign of each neighbour's contribution (the double cover, 5.1.4):
//  - with signed lifts (merge: one lift per half-face whose products around every edge are the
//    lifted holonomies), the lift itself: the sweep then descends the same quadratic energy as
//    the eigen relaxation (5.14) and keeps the winding of high-valence edges (valence 6, 7) that
//    a sign chosen per neighbour cannot see;
//  - without lifts (repairs: fields with arbitrary matchings), the sign nearest to the current
//    frame, which keeps whatever winding the field has locally.
// Matchings are not touched, so edge kinds and the singularity graph's arcs are unchanged;
// valences and boundary types, which read the frames, may change.
#pragma once
#include <functional>
#include <vector>

#include "core/field/oct_field.h"

namespace hexable {

// The frame of tetrahedron t nearest to q (unit or not) that meets t's alignment constraints.
using FrameProjection = std::function<Quat(int t, const Quat& q)>;

void locally_aligned_smooth_field(const TetMesh& m, const std::vector<Oct>& matching, std::vector<Quat>& frames,
                                  int iterations, const FrameProjection& project, const std::vector<Quat>& lifts = {});

// The same sweeps (nearest signs) on the tetrahedra `tets` alone, in that order, the others held
// fixed: frames following local edits of the matchings (arc_tightening.h).
void locally_aligned_smooth_tets(const TetMesh& m, const std::vector<Oct>& matching, std::vector<Quat>& frames,
                                 const std::vector<int>& tets, int iterations, const FrameProjection& project);

// The repair driver's projection: for each boundary or feature face of the tetrahedron (in
// half-face order), the smallest rotation taking the frame axis nearest to the face normal onto
// the normal, i.e. the nearest frame with that axis on it (project_rotation, core/util/rotation.h;
// [GJTP17] projection; with two faces the second projection wins on its axis, which
// is exact when the normals are orthogonal and approximate otherwise -- chart merging splits
// such tetrahedra first, core/merge/inputs/mesh_split.h; the repair driver does not).
Quat project_to_constrained_faces(const TetMesh& m, int t, const Quat& q);

// Algorithm 5 with project_to_constrained_faces and nearest signs, in place.
void smooth_frames_fixed_matchings(const TetMesh& m, OctField& f, int iterations);

}  // namespace hexable
