// The smooth frame field of [RSL16] on the vertices of a tet mesh, in band-4 spherical-harmonic
// coefficients (sh_frame.h). Energy: E = sum over mesh edges {i, j} of |q_i - q_j|^2, uniform
// weights (every edge 1: the graph Laplacian, which keeps E invariant under rotations of the
// mesh). Constrained vertices (feature_constraints.h) are parameterised exactly: an axis along n
// leaves q = fixed + a u + b w (the circle q(base Rz(t)) relaxed to its plane), a corner is fixed.
//  1. Least squares: minimise E over the free coefficients (9 per free vertex, 2 per axis
//     vertex), an SPD sparse system solved by conjugate gradients (Jacobi preconditioner).
//  2. Projection: axis vertices to the exact nearest angle t = atan2(b, a) / 4; free vertices
//     in breadth-first order from the constrained ones, seeded by the nearest of up to four
//     already projected neighbour frames (so the result turns with the mesh).
//  3. Refinement: L-BFGS (LBFGS++) over per-vertex rotation parameters (a rotation vector about
//     the current frame for free vertices, the angle t for axis vertices), restarted from the
//     current frames. Stopping rule: a run ends when E fell by less than `delta` (relative)
//     over the last `past` iterations, after `run_iterations`, or when its line search fails;
//     runs repeat until one gains less than `delta` relative or `max_runs` are done. The best
//     point evaluated is kept, so refinement never raises E.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "core/field/sh/feature_constraints.h"

namespace hexable::sh {

struct SmoothOptions {
  double cg_tolerance = 1e-6;
  int cg_max_iterations = 1000;
  int run_iterations = 200;
  int past = 10;
  double delta = 1e-4;
  int max_runs = 4;
  std::function<void(const std::string&)> progress;  // may be empty
};

struct SmoothStats {
  double least_squares_energy = 0;  // E of the relaxed solution (not frames)
  double energy_projected = 0;      // E after projection: the start of refinement
  double energy_refined = 0;        // E after refinement, <= energy_projected
  int cg_iterations = 0;
  int lbfgs_iterations = 0;
  int lbfgs_runs = 0;
  double seconds_solve = 0, seconds_project = 0, seconds_refine = 0;
};

// One frame per vertex (unconstrained vertices of no tetrahedron keep the identity).
std::vector<Quat> smooth_vertex_frames(const TetMesh& m, const FeatureConstraints& c, const SmoothOptions& o = {},
                                       SmoothStats* stats = nullptr);

// E of vertex frames, from the closed form (5/3)(3 - sum P_ij^4) per edge.
double smoothness_energy(const TetMesh& m, const std::vector<Quat>& frames);

}  // namespace hexable::sh
