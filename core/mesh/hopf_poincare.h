// The global necessary condition eq. 2.3 (thesis 2.1.4), evaluated exactly, and the quad-mesh
// Hopf-Poincare formula eq. 2.4 on each boundary component.
#pragma once
#include <vector>

#include "core/mesh/hex_mesh.h"
#include "core/mesh/hex_singularity_graph.h"
#include "core/util/rational.h"

namespace hexable {

// Eq. 2.3: node_terms = sum over boundary nodes of (1 - val_h(v)/4)/2 plus the sum over interior
// nodes of (1 - val_h(v)/8); arc_terms = minus the sum of idx over the non-closed arcs.
struct HexHopfPoincare {
  Rational node_terms, arc_terms;
  Rational total() const { return node_terms + arc_terms; }
};
HexHopfPoincare hex_hopf_poincare(const HexTopology& topo, const SingularityGraph& graph);

// Eq. 2.4 on one connected component of the boundary quad mesh (quads joined across edges):
// sum of idx(v) = (4 - quad valence)/4 over its vertices, against V - E + F of the component.
// The boundary of a hex mesh is closed, so eq. 2.4 has no surface-boundary term here.
struct QuadHopfPoincare {
  int component = 0;
  Rational sum;
  int euler_characteristic = 0;
  int quads = 0;
};
std::vector<QuadHopfPoincare> quad_hopf_poincare(const HexTopology& topo);

}  // namespace hexable
