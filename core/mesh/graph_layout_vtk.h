// The one layout of every singularity-graph file (`hexmesh --graph-out`, `field --graph-out`,
// `check --graph-out`; docs/formats.md, "Singularity graph files"): legacy VTK with all mesh
// points (so a point's number is its vertex id), each arc a poly-line (cell type 4) through its
// vertices, each node a vertex cell (type 1), and the same cell arrays on every cell:
//   index       the arc's index S (eq. 2.3) as a number; 0 on nodes
//   compound    1 for a compound arc or node
//   boundary    1 for a boundary arc or node
//   node_class  nodes: 0 valid, 1 zipper, 2 turning point, 3 compound, 4 unmatched
//               (core/field/singularity_graph.h; hex graph nodes are 0); -1 on arcs
//   node_type   nodes: the number of the vertex type's table id (I03 -> 3, B017 -> 17,
//               `boundary` tells the table); -1 on arcs and untyped nodes
//   valence     arcs: the hex edge valence their index stands for (4 - 4S inside, 2 - 4S on the
//               boundary; the edges' own valence in a hex mesh); -1 on nodes and compound arcs
//   hex_valence nodes of a hex mesh: hexahedra at the vertex; -1 elsewhere
//   id          arcs: the arc's number; nodes: the vertex id (v12 -> 12)
#pragma once
#include <span>
#include <string>
#include <vector>

#include "core/io/vtk_legacy.h"
#include "core/topology/arc_tracing.h"

namespace hexable {

struct GraphArcCell {
  double index = 0;
  bool compound = false, boundary = false;
  int valence = -1;
};

struct GraphNodeCell {
  int vertex = -1;
  bool compound = false, boundary = false;
  int node_class = 0, node_type = -1, hex_valence = -1;
};

// `arc_cells` per arc of `arcs` (same order), then the nodes.
io::VtkLegacy graph_layout_vtk(const std::string& title, const std::vector<std::array<double, 3>>& points,
                               const SingularArcs& arcs, const std::vector<GraphArcCell>& arc_cells,
                               const std::vector<GraphNodeCell>& nodes);

// A cell added after the graph's (the pictures of `check`): no index, class or type, with its
// boundary flag and id.
void add_graph_layout_cell(io::VtkLegacy& vtk, int type, std::span<const int> ids, bool boundary, int id);

// The hex valence an arc of index4 = 4S stands for (4 - 4S inside, 2 - 4S on the boundary).
inline int valence_of_index(int index4, bool boundary) { return (boundary ? 2 : 4) - index4; }

}  // namespace hexable
