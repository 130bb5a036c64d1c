// Edge index and the singularity graph of a hex mesh (thesis 2.1.1-2.1.2, eq. 2.1). The index
// of an edge is a quarter-integer held as its numerator over 4 (core/topology/quarter_index.h):
// (4 - val_h(e)) for interior edges, (2 - val_h(e)) for boundary edges. Singular edges
// (index != 0) are grouped into arcs that meet at nodes (core/topology/arc_tracing.h); the
// precise rules are in docs/hexmesh.md.
#pragma once
#include <array>
#include <vector>

#include "core/io/vtk_legacy.h"
#include "core/mesh/hex_mesh.h"
#include "core/topology/arc_tracing.h"

namespace hexable {

struct VertexTypeEntry;

// 4 * idx(e), exact.
inline int edge_index4(const HexTopology& t, int e) {
  return (t.edge_boundary[e] ? 2 : 4) - t.edge_valence[e];
}

// Arcs (SingularArcs: arcs, their edges and vertices, edge_arc) and nodes.
struct SingularityGraph : SingularArcs {
  std::vector<int> nodes;          // vertex ids, ascending
  std::vector<char> is_node;       // per vertex
};

// `nonmanifold` flags vertices whose link is neither a sphere nor a disc; those are nodes
// whenever they touch a singular edge.
SingularityGraph singularity_graph(const HexTopology& topo, const std::vector<char>& nonmanifold);

// The graph in the one graph layout (core/mesh/graph_layout_vtk.h): arcs as poly-lines with
// their edges' valence, nodes with their hex valence and, given `types` (per vertex, as
// HexAnalysis::vertex_type), their vertex type.
io::VtkLegacy singularity_graph_vtk(const HexMesh& mesh, const HexTopology& topo, const SingularityGraph& graph,
                                    const std::vector<const VertexTypeEntry*>* types = nullptr);

}  // namespace hexable
