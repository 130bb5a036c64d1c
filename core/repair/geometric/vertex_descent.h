// One descent step of a vertex position on a local energy, shared by the mesh smoothing and the
// singular vertex relocation of thesis 7.4.2: the gradient by central differences, restricted to
// the vertex's freedom (vertex_freedom.h), then a backtracking line search from a step of a
// quarter of the shortest edge at the vertex, halving until the energy decreases (Armijo) with
// every tetrahedron of the star positively oriented (volume above 1e-12 l^3, l its longest edge)
// and the position allowed; the first such step is taken if the guard (graph_guard.h) accepts
// it. A step that finds none leaves the vertex where it was, so no tetrahedron is ever inverted.
#pragma once
#include <functional>

#include "core/mesh/tet_mesh.h"
#include "core/repair/geometric/graph_guard.h"
#include "core/repair/geometric/vertex_freedom.h"

namespace hexable {

// The energy of the terms that depend on one vertex, with that vertex at x; +infinity where
// the energy is not defined (a barrier).
using LocalEnergy = std::function<double(const Vec3& x)>;

struct DescentStep {
  bool moved = false;
  double energy_before = 0, energy_after = 0;
};

// Whether every tetrahedron of the star of v is positively oriented with v at x.
bool star_positive(const TetMesh& m, int v, const Vec3& x);

// One step for v; on success m.points[v] is the new position.
DescentStep descend_vertex(TetMesh& m, int v, const VertexFreedom& freedom, const LocalEnergy& energy,
                           const GraphGuard& guard);

}  // namespace hexable
