// A prescribed singularity graph on a tet mesh as a chart-merging problem (thesis 5.1): the
// index of every singular edge and the vertex type (2.1.3, data/vertex_types/) of every node,
// from which the node constraints of 5.1.1 are derived (core/merge/problem/typed_nodes.h). The
// mesh is split as 5.1 requires (mesh_split.h; vertex ids are kept). The graph JSON reader
// (core/merge/io/graph_json.h) and the graph of a field (field_graph_input.h) build on it; the
// nodes of a hex mesh's graph are the writer's feasible example.
#pragma once
#include <string>
#include <vector>

#include "core/merge/problem/merge_problem.h"
#include "core/mesh/hex_mesh.h"
#include "core/topology/vertex_type_table.h"

namespace hexable {

struct GraphInput {
  MergeProblem problem;
  std::string mesh_path;  // as resolved against the JSON file's folder
  int splits = 0;         // edge splits of 5.1
  std::vector<std::string> warnings;
};

struct TypedNode {
  int vertex = -1;
  const VertexTypeEntry* type = nullptr;
  std::string where;  // prefix of its errors ("g.json: nodes[2]")
};
// The problem of a graph as the reader builds it: m0 split as 5.1 requires (vertex ids kept),
// aligned, the constraints of each node's type, arc-point constraints at the other vertices on
// singular edges (their errors prefixed with `file`), validated.
GraphInput graph_problem(const TetMesh& m0, std::vector<int> index4, const std::vector<TypedNode>& nodes,
                         const std::string& file);

struct GraphNode {
  int vertex = -1;
  std::string type;  // table id
};

// The nodes of a hex mesh's singularity graph with their types: every vertex at a singular edge
// whose type is not that of a point inside an arc (is_arc_point_type). Vertex ids are the hex
// mesh's, which the 24-tetrahedra split keeps. hexable::Error naming the vertex when its link is
// no table type.
std::vector<GraphNode> hex_graph_nodes(const HexMesh& hex, const VertexTypeTable& types);

}  // namespace hexable
