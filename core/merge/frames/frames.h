// Frames for fixed matchings (thesis 5.1.4 and 7.3.2). The matchings of chart merging fix the
// topology; the frames are the smoothest ones with those matchings and with their aligned axes
// (+u along the singular edge, +v along the boundary normal, merge_problem.h) on the geometry.
//  - eigen_frames: the uniformly weighted Dirichlet energy (5.14), sum over dual edges of
//    |q_i Q_ij - q_j|^2 with the quaternion lifts Q_ij of the matchings, plus alignment penalties
//    omega_a |q_i a - d q_i|^2 (= omega_a |F_i a - d|^2 for unit q_i), with the unit-norm
//    constraints relaxed to sum |q_i|^2 = n: the eigenvector of the smallest eigenvalue, found by
//    inverse iteration (Eigen conjugate gradients), then normalised and projected onto the
//    alignment constraints (q_a = Q diag(1,1,0,0) Q^-1 q).
//  - The lifts are signed (the double-cover correction of 5.1.4) so that the lifted holonomy of
//    every interior edge of index S, in the chart of its first fan tetrahedron, is the lift of
//    the rotation by 2 pi S about u, (cos pi S, sin pi S u): zippering of the signs around edge
//    fans, one sign per face (the two half-faces carry conjugate lifts). For |S| <= 1/4 this is
//    the thesis' rule "positive first component"; for S = -1/2 and -3/4 (valence 6, 7) it picks
//    the winding the thesis rule would miss. Limit: a lift knows the rotation only mod 720
//    degrees, i.e. S mod 2, so index -1 (valence 8) lifts like +1 (the holonomy is the identity,
//    and edge types by holonomy read the edge as regular), -5/4 (valence 9) like 3/4 and -3/2
//    (valence 10) like 1/2, and the relaxed frames need not wind the long way (measured on edge
//    fans: valence 9 reads -1/4 on one arc edge, 10 reads +1/2); verify_graph reports the edge
//    (docs/formats.md). libSCOF inputs (index >= -1/4 inside) never have them.
//  - smooth_frames: Algorithm 5 (LocallyAlignedSmoothField, core/field/frame_smoothing.h)
//    with the projection above, from frames transported along a spanning forest. With the
//    signed lifts it is the initialisation of the inverse iteration (same energy, same winding);
//    without (FrameMethod::averaging, the thesis' per-neighbour sign), each neighbour's sign is
//    the nearest one, which finds the winding of valences 3-5 but not reliably of 6 and 7 (a
//    half turn has two nearest windings; -3/4 is reached as +1/4). With signed lifts alone the
//    averaging stalls in local minima of the projected iteration (a boundary edge of the
//    valence-5 fan reads -1/4), so the eigen relaxation is the method for high valences.
#pragma once
#include <vector>

#include "core/merge/problem/merge_problem.h"

namespace hexable {

struct FrameOptions {
  double alignment_weight = 10;   // omega_a
  int eigen_iterations = 2;       // inverse iteration steps
  int cg_iterations = 60;         // per step (docs/performance.md: energies within 1e-5 of 150)
  int smoothing_iterations = 30;  // Algorithm 5 sweeps (initialisation)
  int refine_sweeps = 100;        // Algorithm 5 sweeps after the relaxation, on unit frames
};

struct FrameStats {
  double energy = 0;             // (5.14) of the result, unit frames
  double max_alignment_deg = 0;  // largest angle between an aligned axis and its direction
  int cg_iterations = 0;
};

// Frames of a tetrahedron's alignment: q with F a = d exactly, nearest to q (projection).
Quat project_alignment(const MergeProblem& p, int t, const Quat& q);

// Quaternion lifts of the matchings per half-face, signed by zippering as above.
std::vector<Quat> signed_lifts(const MergeProblem& p, const std::vector<Oct>& matching);

// lifts: signed_lifts(p, matching), or empty for the nearest sign per neighbour.
std::vector<Quat> smooth_frames(const MergeProblem& p, const std::vector<Oct>& matching, int iterations,
                                const std::vector<Quat>& lifts = {});
std::vector<Quat> eigen_frames(const MergeProblem& p, const std::vector<Oct>& matching,
                               const FrameOptions& options = {}, FrameStats* stats = nullptr);

double dirichlet_energy(const MergeProblem& p, const std::vector<Oct>& matching, const std::vector<Quat>& frames);
double max_alignment_error_deg(const MergeProblem& p, const std::vector<Quat>& frames);

}  // namespace hexable
