// The integrable Jacobian optimisation of thesis 7.5.1 on a whole mesh: from J_i = F_i^-1
// (locally injective: det J_i = 1), minimise
//   E = sum_i w_i S_D(J_i) + mu |C x|^2
// (eq. 7.1 with volume weights w_i = vol_i / mean volume; C the rows of seamless_system.h) for
// mu = 1e3, 1e5, ... (x100) until max |C x| < tolerance (or the residual stalls or cannot reach
// it in the stages left), each stage by the
// projected Newton of projected_newton.h, no iterate passing through det J = 0. The unknowns are
// the corner classes of cut_space.h (about 3 per vertex, the glued faces integrable exactly)
// as soon as their least-squares fit to the current Jacobians is locally injective (for
// fields near integrable, from the start); until then the 9 entries of every J_i. All rows left,
// alignment included, are penalised: they are not feasible at the start when the frames are
// not aligned exactly. The smoothness term E_S is left out; the topology it protects is checked
// on the map (map_validity.h). Finally x is projected onto C x = 0 in the space of the last
// stage, which leaves a residual at round-off and moves J by about the residual before it; it is
// tried from the second stage on once the residual is below project_from, and kept when the
// map stays injective (the remaining stages then are not run).
// When the hard alignment forces a tetrahedron flat (cut_space.h) no valid map exists and
// nothing is optimised.
#pragma once
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "core/param/seamless/cut_space.h"
#include "core/param/seamless/seamless_system.h"

namespace hexable {

struct IntegrableOptions {
  // Four stages to 1e-7 on hex-induced fields where 1, 10, ... took ten (docs/performance.md).
  double penalty_start = 1e3, penalty_factor = 100, penalty_max = 1e11;
  int newton_per_stage = 30;
  double tolerance = 1e-7;  // max |C x| before the projection
  // The per-tetrahedron loops run in parallel (OpenMP) from this many tetrahedra on: below, a
  // parallel region costs more than the loop. Results are the same either way.
  int parallel_min_tets = 4096;
  // Stop when three stages (from the fifth on) left the residual above this fraction of what
  // it was (a stall; with the defaults only the fifth stage, mu = 1e11, is tested).
  double stall_ratio = 0.5;
  // Stop when, from the second stage on, the residual is above reach_margin * tolerance *
  // penalty_factor^(stages left): a feasible problem's residual falls about as mu grows (1/mu
  // once mu dominates), so it could not reach the tolerance (docs/seamless_map.md). 0: never.
  double reach_margin = 10;
  // From the second stage on, a residual at most this (and above the tolerance) is projected
  // at once when the projection keeps the map injective (integrable_jacobians.cpp); 0: never.
  double project_from = 1e-3;
  // The corner classes are used once their fit has every det J_i above this.
  double reduce_min_det = 1e-8;
  // Refits of the first fit with its inverted tetrahedra weighted tenfold (integrable_jacobians.cpp).
  int fit_reweightings = 8;
};

struct IntegrableResult {
  Eigen::VectorXd x;
  bool converged = false;          // max |C x| < tolerance before the projection, or early_projection
  bool early_projection = false;   // projected from a residual up to project_from (options)
  double residual = 0;             // max |C x| when the continuation stopped
  double projected_residual = 0;   // after the projection (only when converged)
  double initial_residual = 0;
  int newton_steps = 0, stages = 0;
  int worst_group = -1;            // the group with the largest residual when not converged
  bool stalled = false;            // stopped by the stall or the out-of-reach test (options)
  bool reduced = false;            // ended on the corner classes of cut_space.h
  int full_steps = 0;              // Newton steps on the per-tetrahedron Jacobians
  int unknowns = 0;                // of the last stage
  int factorizations = 0, cg_iterations = 0;  // of the Newton steps (projected_newton.h)
  int refits = 0;                  // reweighted fits of the start (fit_reweightings)
  // The tetrahedra the hard alignment forces flat (cut_space.h): when there are any, no valid
  // map exists and the continuation is not run (x stays F^-1).
  std::vector<int> flat_tets;
};

// `progress(mu, newton_steps, residual, stage_end)` after each Newton step on the corner classes
// (stage_end false) and after each stage (true), if given.
using IntegrableProgress = std::function<void(double, int, double, bool)>;

// `cut` with no columns (a degenerate tetrahedron): the per-tetrahedron Jacobians throughout.
IntegrableResult optimise_jacobians(const SeamlessSystem& s, const CutSpace& cut, const IntegrableOptions& o = {},
                                    const IntegrableProgress& progress = {});

}  // namespace hexable
