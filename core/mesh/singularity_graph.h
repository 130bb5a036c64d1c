// Edge index and the singularity graph of a hex mesh (thesis 2.1.1-2.1.2, eq. 2.1). The index
// of an edge is a quarter-integer held as its numerator over 4: (4 - val_h(e)) for interior
// edges, (2 - val_h(e)) for boundary edges. Singular edges (index != 0) are grouped into arcs
// that meet at nodes; the precise rules are in docs/hexmesh.md.
#pragma once
#include <array>
#include <vector>

#include "core/io/vtk_legacy.h"
#include "core/mesh/hex_mesh.h"

namespace hexable {

// idx(e) * 4, exact.
inline int edge_index_quarters(const HexTopology& t, int e) {
  return (t.edge_boundary[e] ? 2 : 4) - t.edge_valence[e];
}

struct SingularArc {
  std::vector<int> edges;          // in order along the arc
  std::vector<int> vertices;       // edges.size() + 1 for open arcs, edges.size() for closed ones
  int index_quarters = 0;          // the common index of its edges, times 4
  bool boundary = false;           // made of boundary edges (otherwise interior edges)
  bool closed = false;             // a cycle without nodes
};

struct SingularityGraph {
  std::vector<int> nodes;          // vertex ids, ascending
  std::vector<char> is_node;       // per vertex
  std::vector<SingularArc> arcs;   // ordered by their smallest edge id
  std::vector<int> edge_arc;       // per edge: its arc, or -1 for regular edges
  int num_open_arcs() const;
  int num_closed_arcs() const;
};

// `nonmanifold` flags vertices whose link is neither a sphere nor a disc; those are nodes
// whenever they touch a singular edge.
SingularityGraph singularity_graph(const HexTopology& topo, const std::vector<char>& nonmanifold);

// The graph as VTK lines (one per singular edge) with cell data `valence` (val_h), `index`
// (idx(e) as a number), `arc` and `boundary` (0/1), and point data `node` (0/1) and
// `hex_valence` (val_h of the vertex); only the vertices of singular edges are written.
io::VtkLegacy singularity_graph_vtk(const HexMesh& mesh, const HexTopology& topo, const SingularityGraph& graph);

}  // namespace hexable
