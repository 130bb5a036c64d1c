// The integrable Jacobian optimisation of thesis 7.5.1 on a whole mesh: from J_i = F_i^-1
// (locally injective: det J_i = 1), minimise
//   E = sum_i w_i S_D(J_i) + mu |C x|^2
// (eq. 7.1 with volume weights w_i = vol_i / mean volume; C the rows of seamless_system.h) for
// mu = 1, 10, 100, ... until max |C x| < tolerance (or the residual stalls), each stage by
// projected Newton (jacobian_energy.h: per-tetrahedron Hessians projected onto the PSD cone)
// with a line search first cut to 0.8 of the longest step that inverts no tetrahedron, then
// backtracked (Armijo), so no iterate passes through det J = 0 (7.5.1, "Implementation
// Details"). The method of the
// one-ring test (one_ring.h) on every tetrahedron at once. All rows, alignment included, are
// penalised: they are not feasible at the start when the frames are not aligned exactly. The
// smoothness term E_S is left out; the topology it protects is checked on the map
// (map_validity.h). The linear systems (the Hessian, 9 n unknowns, with the pattern of C^T C)
// are solved by CHOLMOD's supernodal Cholesky (spd_solver.h), one symbolic analysis for the run.
// Finally x is projected onto C x = 0: x -= (C^T C + eps I)^-1 C^T C x, three times, which
// leaves a residual at round-off and moves J by about the residual before it.
#pragma once
#include <Eigen/Core>
#include <functional>

#include "core/param/seamless/seamless_system.h"

namespace hexable {

struct IntegrableOptions {
  double penalty_start = 1, penalty_factor = 10, penalty_max = 1e11;
  int newton_per_stage = 30;
  double tolerance = 1e-7;  // max |C x| before the projection
  // The per-tetrahedron loops run in parallel (OpenMP) from this many tetrahedra on: below, a
  // parallel region costs more than the loop. Results are the same either way.
  int parallel_min_tets = 4096;
  // Stop when three stages (from the fifth on) left the residual above this fraction of what
  // it was (a stall).
  double stall_ratio = 0.5;
};

struct IntegrableResult {
  Eigen::VectorXd x;
  bool converged = false;          // max |C x| < tolerance before the projection
  double residual = 0;             // max |C x| when the continuation stopped
  double projected_residual = 0;   // after the projection (only when converged)
  double initial_residual = 0;
  int newton_steps = 0, stages = 0;
  int worst_group = -1;            // the group with the largest residual when not converged
  bool stalled = false;            // stopped by the stall test (options)
};

// `progress(mu, newton_steps, residual)` after each stage, if given.
using IntegrableProgress = std::function<void(double, int, double)>;

IntegrableResult optimise_jacobians(const SeamlessSystem& s, const IntegrableOptions& o = {},
                                    const IntegrableProgress& progress = {});

}  // namespace hexable
