// Singular vertex relocation (thesis 7.4.2): the vertices on singular edges move to lower
// E_a + E_s + E_c + E_d + E_r (relocation_energy.h), subject to the feature constraints (feature
// points fixed, curve vertices along the curve, surface vertices in the surface:
// vertex_freedom.h). The thesis solves the whole problem at once (TinyAD with CoMISo); here each
// singular vertex in id order takes one descent step on the terms that contain it
// (vertex_descent.h) per sweep, a block coordinate descent that lowers the energy at every step
// and never inverts a tetrahedron. Only positions change: matchings stay, and the guard
// (graph_guard.h), when on, keeps the edge types and the check's reading of the singularity graph.
#pragma once
#include <array>

#include "core/repair/geometric/relocation_energy.h"

namespace hexable {

struct RelocationReport {
  int sweeps = 0, moves = 0;
  int singular_vertices = 0, movable = 0;   // V_S, and those not fixed by features
  int align_edges = 0, shrink_edges = 0, curvature_pairs = 0, repulsion_vertices = 0;
  std::array<double, 5> energy_before{}, energy_after{};  // E_a, E_s, E_c, E_d, E_r
  double total_before() const { return sum(energy_before); }
  double total_after() const { return sum(energy_after); }
  static double sum(const std::array<double, 5>& e) { return e[0] + e[1] + e[2] + e[3] + e[4]; }
};

// Up to `sweeps` sweeps; stops after a sweep that moves no vertex.
RelocationReport relocate_singular_vertices(TetMesh& m, const OctField& f, const SignatureTable& table,
                                            const Meshability& now, int sweeps, const RelocationWeights& w = {},
                                            bool guard = true);

}  // namespace hexable
