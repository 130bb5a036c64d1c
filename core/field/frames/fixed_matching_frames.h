// Frames for fixed matchings (thesis 5.1.4, eq. 5.14; 7.3.2, Algorithm 5): the smoothest unit
// frames with the given matchings and alignment, for any field (chart merging's result, a
// repaired field, a field file). One implementation, used by `merge`, `repair -o` and
// `hexable frames`:
//  1. lifts signed by zippering (signed_lifts.h), so the energy below knows each edge's winding;
//  2. start: frames transported along a spanning forest and sweeps of Algorithm 5 with the
//     lifts and the projection onto the alignment;
//  3. the relaxation of 5.14: the eigenvector of the smallest eigenvalue of
//     sum over faces |q_i L_ij^* - q_j|^2 + omega_a sum |q_i a - d q_i|^2 with sum |q_i|^2 = n
//     (inverse iteration, Eigen conjugate gradients), projected onto the alignment;
//  4. 100 sweeps of Algorithm 5 on unit frames, then refinement on unit quaternions: L-BFGS
//     (LBFGS++) on the same energy with q_t = B_t x_t / |x_t|, B_t an orthonormal basis of the quaternions meeting t's alignment (4 columns free,
//     2 with one aligned axis: eq. 5.15, none with two), so alignment is exact throughout;
//  5. while faces still round to another matching (closest(F_j^T F_i) != R_ij), step 4 runs
//     again with a penalty on every face whose deviation from its matching is not inside the
//     identity's Voronoi cell of the group by a margin (the constraint "closest() of the frames
//     is the matching" made a smooth term), its weight x10 per round, at most `penalty_rounds`
//     rounds: continuation from the smooth frames towards exactness;
//  6. if faces still disagree, steps 2-5 once more from a converged relaxation (more inverse
//     iterations), the result that disagrees less kept;
//  7. if faces still disagree, the local fix-up: around each such face a patch of 1, 2, 3, then
//     5 face rings is re-solved (steps 4-5 on the patch's frames, the others held fixed, a
//     stronger penalty), kept where it realizes more of the patch's matchings. A global run's
//     line search ends for all faces at once; a patch's ends for its own.
// Deterministic: every sum runs in a fixed order on one thread (the CG products on OpenMP
// threads, row by row, give the same sums for any thread count).
#pragma once
#include <vector>

#include "core/field/frames/frame_constraints.h"
#include "core/group/octahedral.h"
#include "core/mesh/tet_mesh.h"

namespace hexable {

struct FixedFrameOptions {
  double alignment_weight = 10;  // omega_a of the relaxation
  int eigen_iterations = 2;      // inverse iteration steps
  int cg_iterations = 60;        // per step
  int smoothing_iterations = 30; // Algorithm 5 sweeps of the start
  int lbfgs_iterations = 300;    // per refinement run
  int penalty_rounds = 3;        // step 5; 0: the energy (5.14) only
  double penalty_start = 10;     // step 5's first penalty weight, x10 per round
  int refine_sweeps = 100;       // Algorithm 5 sweeps on unit frames after step 3
  bool refine = true;            // false: no L-BFGS (steps 1-3 and the sweeps)
  bool retry = true;             // step 6
  bool local_fixup = true;       // step 7
  int retry_eigen_iterations = 10, retry_cg_iterations = 500;
};

struct FixedFrameStats {
  double relaxed_energy = 0;     // (5.14) with the signed lifts after step 3, unit frames
  double energy = 0;             // ... of the result (uniform weights)
  double max_alignment_deg = 0;  // largest angle between an aligned axis and its direction
  int cg_iterations = 0, lbfgs_iterations = 0, penalty_rounds = 0;
  bool retried = false;          // step 6 ran
  int fixed_locally = 0;         // faces step 7 made agree
  std::vector<int> unrealized;   // lower half-faces still disagreeing, ascending
};

// The local variant (step 7, and the repair's patches): steps 4-5 on the frames of the
// tetrahedra within `rings` face rings of `seeds`, from `frames`, the others held fixed, over the
// interior faces at the patch, with the given lifts (signed_lifts of `matching`). The patch's
// frames are replaced only when fewer of its faces disagree; returns how many disagree after.
struct PatchOptions {
  int rings = 2;
  double penalty_start = 100;
  int penalty_rounds = 4;
  int lbfgs_iterations = 200;
};
int refit_frame_patch(const TetMesh& m, const std::vector<Oct>& matching, const FrameConstraints& c,
                      const std::vector<Quat>& lifts, std::vector<Quat>& frames, const std::vector<int>& seeds,
                      const PatchOptions& o = {});

// Step 7 on `frames`: returns the interior faces (lower half-faces) still disagreeing.
std::vector<int> realize_matchings_locally(const TetMesh& m, const std::vector<Oct>& matching, const FrameConstraints& c,
                                           const std::vector<Quat>& lifts, std::vector<Quat>& frames);

std::vector<Quat> frames_for_fixed_matchings(const TetMesh& m, const std::vector<Oct>& matching,
                                             const FrameConstraints& c, const FixedFrameOptions& o = {},
                                             FixedFrameStats* stats = nullptr);

// Step 2 alone: frames from a spanning forest and `iterations` sweeps of Algorithm 5; with empty
// lifts each neighbour takes the nearest sign (the thesis's averaging, 7.3.2).
std::vector<Quat> averaged_frames(const TetMesh& m, const std::vector<Oct>& matching, const FrameConstraints& c,
                                  int iterations, const std::vector<Quat>& lifts);

// (5.14) of unit frames with the given lifts: sum over interior faces of |q_i L_ij^* - q_j|^2.
double lifted_energy(const TetMesh& m, const std::vector<Quat>& lifts, const std::vector<Quat>& frames);
double max_alignment_error_deg(const FrameConstraints& c, const std::vector<Quat>& frames);

}  // namespace hexable
