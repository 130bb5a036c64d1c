// Frames for fixed matchings (thesis 5.1.4 and 7.3.2). The matchings of chart merging fix the
// topology; the frames are the smoothest ones with those matchings and with their aligned axes
// (+u along the singular edge, +v along the boundary normal, merge_problem.h) on the geometry.
//  - eigen_frames: the uniformly weighted Dirichlet energy (5.14), sum over dual edges of
//    |q_i Q_ij - q_j|^2 with the quaternion lifts Q_ij of the matchings, plus alignment penalties
//    omega_a |q_i a - d q_i|^2 (= omega_a |F_i a - d|^2 for unit q_i), with the unit-norm
//    constraints relaxed to sum |q_i|^2 = n: the eigenvector of the smallest eigenvalue, found by
//    inverse iteration (Eigen conjugate gradients), then normalised and projected onto the
//    alignment constraints (q_a = Q diag(1,1,0,0) Q^-1 q).
//  - The lifts are signed so that every dual cycle around an interior edge lifts to the rotation
//    of its holonomy with positive first component (the double-cover correction of 5.1.4), by
//    zippering the signs with lift_sign_of_product-style products around edge fans.
//  - smooth_frames: Algorithm 5 (LocallyAlignedSmoothField), iterative averaging of the
//    neighbours' frames moved into each chart, sign-corrected per neighbour by the dot product,
//    with projection; also the initialisation of the inverse iteration.
#pragma once
#include <vector>

#include "core/merge/merge_problem.h"

namespace hexable {

struct FrameOptions {
  double alignment_weight = 10;  // omega_a
  int eigen_iterations = 2;      // inverse iteration steps
  int smoothing_iterations = 30;  // Algorithm 5 sweeps (initialisation)
};

struct FrameStats {
  double energy = 0;               // (5.14) of the result, unit frames
  double max_alignment_deg = 0;    // largest angle between an aligned axis and its direction
  int cg_iterations = 0;
};

// Frames of a tetrahedron's alignment: q with F a = d exactly, nearest to q (projection).
Quat project_alignment(const MergeProblem& p, int t, const Quat& q);

// Quaternion lifts of the matchings per half-face, signed by zippering as above.
std::vector<Quat> signed_lifts(const MergeProblem& p, const std::vector<Oct>& matching);

std::vector<Quat> smooth_frames(const MergeProblem& p, const std::vector<Oct>& matching, int iterations);
std::vector<Quat> eigen_frames(const MergeProblem& p, const std::vector<Oct>& matching,
                               const FrameOptions& options = {}, FrameStats* stats = nullptr);

double dirichlet_energy(const MergeProblem& p, const std::vector<Oct>& matching, const std::vector<Quat>& frames);
double max_alignment_error_deg(const MergeProblem& p, const std::vector<Quat>& frames);

}  // namespace hexable
