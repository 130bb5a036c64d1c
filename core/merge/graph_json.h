// hexable's own chart-merging input (docs/formats.md, "Graph JSON"): a tet mesh file and a
// singularity graph on its edges -- the index of every singular edge and the vertex type
// (thesis 2.1.3, data/vertex_types/) of every node -- from which the constraints of 5.1.1 are
// derived (core/merge/typed_nodes.h). The mesh is split as 5.1 requires (mesh_split.h; vertex ids
// are kept), so any tet mesh whose edges carry the graph will do. The writer produces the graph
// of a hex mesh (`hexable merge HEX --from-hex --write-graph g.json`), a feasible example.
#pragma once
#include <string>
#include <vector>

#include "core/merge/merge_problem.h"
#include "core/mesh/hex_mesh.h"
#include "core/topology/vertex_type_table.h"

namespace hexable {

struct GraphInput {
  MergeProblem problem;
  std::string mesh_path;  // as resolved against the JSON file's folder
  int splits = 0;         // edge splits of 5.1
  std::vector<std::string> warnings;
};

// Errors name the file and the entry ("g.json: edges[3]: v12-v40 is not an edge of tets.vtk").
GraphInput read_graph_json(const std::string& path, const VertexTypeTable& types);
GraphInput read_graph_json_text(const std::string& text, const std::string& file, const VertexTypeTable& types);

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

// The JSON text: p's singular edges (p.index4) and `nodes`, the mesh named `mesh_name`.
std::string write_graph_json(const MergeProblem& p, const std::vector<GraphNode>& nodes, const std::string& mesh_name);
// The tetrahedra of m as legacy VTK (cell type 10), for the mesh beside the JSON file.
std::string write_tet_mesh_vtk(const TetMesh& m);

// The nodes of a hex mesh's singularity graph with their types: every vertex at a singular edge
// whose type is not that of a point inside an arc (is_arc_point_type). Vertex ids are the hex
// mesh's, which the 24-tetrahedra split keeps. hexable::Error naming the vertex when its link is
// no table type.
std::vector<GraphNode> hex_graph_nodes(const HexMesh& hex, const VertexTypeTable& types);

}  // namespace hexable
