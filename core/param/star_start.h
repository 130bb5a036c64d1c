// Starts of the one-ring map that depend on the matchings and the geometry, not on the frames
// realising the matchings (thesis 7.5.1: "we can simply initialize with any target frame field
// satisfying det F > 0"). The charts start: frames re-derived within the star from its first
// tetrahedron's frame F_0 along a breadth-first spanning tree of the star's dual (its interior
// faces, lowest local index first), J_j = R_ij J_i with R_ij the matching (v_j = R_ij v_i),
// J_0 = F_0^T. Every J_i is a rotation (det 1, locally injective), the map is conforming across
// every tree face exactly, and only the faces closing a loop about an edge of non-trivial
// holonomy (the singular edges through v) are not: the matchings' monodromy alone decides what
// is left to the optimisation, whatever the frames of the other tetrahedra say.
#pragma once
#include <Eigen/Core>

#include "core/param/star_system.h"

namespace hexable {

Eigen::VectorXd chart_start(const TetMesh& m, const OctField& f, const StarSystem& s);

}  // namespace hexable
