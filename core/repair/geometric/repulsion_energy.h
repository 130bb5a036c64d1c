// The repulsion energy E_r of thesis 7.4.2, which keeps singular arcs from getting too close:
// E_r = 0.1 w_r / s sum_{v_i in V_r} E_ri, E_ri = |x_i - p^_i|^2 / (2 d_i) when d_i <= tl_min,
// with d_i the distance from p_i to the closest point p'_i of another arc, tl_min the smallest
// target edge length (target_edge_length.h, as the mesh improvement's) of
// the vertices of v_i's arc, and p^_i = (p_i + p'_i)/2 + tl_min (p_i - p'_i)/|p_i - p'_i| the
// point v_i is pushed to. The thesis's V_r holds the vertices of the arcs made by splitting
// zipper nodes; the graph does not record which arcs those are, so V_r here holds the inner
// vertices of every interior arc, and the other arcs are the interior arcs that share no vertex
// with it (arcs meeting at a node are not pushed apart there). p'_i, d_i and tl_min are
// constants of the problem, read from the mesh when the terms are built.
#pragma once
#include <vector>

#include "core/field/singularity_graph.h"
#include "core/mesh/tet_mesh.h"

namespace hexable {

struct RepulsionTerm {
  int v = -1;
  Vec3 target{};       // p^_i
  double weight = 0;   // 0.1 w_r / (2 s d_i)
};

std::vector<RepulsionTerm> repulsion_terms(const TetMesh& m, const SingularArcs& g, double scale, double w_r);

// The closest point to p on the segment [a, b].
Vec3 closest_on_segment(const Vec3& p, const Vec3& a, const Vec3& b);

}  // namespace hexable
