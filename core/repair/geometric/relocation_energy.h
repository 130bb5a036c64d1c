// The energy of the singular vertex relocation of thesis 7.4.2, E_a + E_s + E_c + E_d + E_r, with
// the thesis's weights (w_a = w_s = w_c = w_r = 1, w_d = 0.001) and its scale s = 0.1 Vol^(1/3):
//  E_a = w_a/s sum_{e_ij in E_h} |(x_i - x_j) x d_ij|^2 / l_ij over the meshable interior
//        singular edges, d_ij the mean over the fan of the edge's rotation axis in each chart;
//  E_s = w_s/s sum_{e_ij in E_C} |x_i - x_j|^2 / l_ij over the compound edges and the singular
//        edges at zipper nodes (shrunk so that a later collapse can remove them);
//  E_c = w_c/s sum |x_i + x_k - 2 x_j|^2 / (l_ij + l_jk) over pairs of meshable singular edges
//        e_ij, e_jk at a vertex j with exactly those two singular edges (an arc passing through);
//  E_d = w_d sum_{v in V_S} sum_{t in T_v} log(tr(J_t^T J_t) / det(J_t)^(2/3)), the barrier that
//        keeps the tetrahedra at singular vertices valid (the thesis's virtual boundary tets and
//        surface term are not needed: surface vertices move within their planes only);
//  E_r the repulsion between arcs (repulsion_energy.h).
// The lengths l are those of the mesh when the terms are built (constants of the problem).
#pragma once
#include <array>
#include <vector>

#include "core/field/oct_field.h"
#include "core/repair/check/meshability.h"
#include "core/repair/geometric/repulsion_energy.h"

namespace hexable {

struct RelocationWeights {
  double align = 1, shrink = 1, curvature = 1, deformation = 0.001, repulsion = 1;
  // Not the thesis's: a relocation step may not take a tetrahedron of the star below this scaled
  // Jacobian (or below the star's worst, if lower); 0: no floor. E_d alone (w_d = 0.001) let the
  // repeated calls of the two-stage scheme flatten the stars at zipper nodes (docs/repair.md).
  double min_quality = 0;
};

struct RelocationEnergy {
  struct Pair {
    int i, j;
    double weight;  // w/(s l)
    Vec3 d{};       // E_a: the unit axis; E_s: zero
    bool align = false;
  };
  struct Triple {
    int i, j, k;
    double weight;  // w_c/(s (l_ij + l_jk))
  };
  std::vector<Pair> pairs;
  std::vector<Triple> triples;
  std::vector<RepulsionTerm> repulsion;  // E_r
  std::vector<int> tet_weight;          // per tetrahedron: its singular vertices (E_d multiplicity)
  std::vector<char> singular;           // V_S: vertices on singular edges
  std::vector<std::vector<int>> vertex_pairs, vertex_triples, vertex_repulsion;  // per vertex, the terms with it
  double deformation_weight = 0.001;
  double scale = 1;                     // s

  // The terms containing v, with v at x; +infinity when a tetrahedron at v is inverted.
  double local(const TetMesh& m, int v, const Vec3& x) const;
  // The whole energy, by term (E_a, E_s, E_c, E_d, E_r).
  std::array<double, 5> parts(const TetMesh& m) const;
};

// The terms of the field's singularity graph as the check reads it (now = check_meshability).
RelocationEnergy relocation_energy(const TetMesh& m, const OctField& f, const Meshability& now,
                                   const RelocationWeights& w = {});

// d_ij: the rotation axis of the admissible interior edge e in each chart of its fan, in world
// coordinates and oriented along edges[e][0] -> edges[e][1], averaged and made unit.
Vec3 mean_edge_axis(const TetMesh& m, const OctField& f, int e, const EdgeType& t);

}  // namespace hexable
