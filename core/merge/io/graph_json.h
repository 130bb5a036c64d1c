// hexable's own chart-merging input (docs/formats.md, "Graph JSON"): a tet mesh file and a
// singularity graph on its edges -- the index of every singular edge and the vertex type
// (thesis 2.1.3, data/vertex_types/) of every node -- from which the constraints of 5.1.1 are
// derived (core/merge/problem/typed_nodes.h). The mesh is split as 5.1 requires (mesh_split.h; vertex ids
// are kept), so any tet mesh whose edges carry the graph will do. The writer produces the graph
// of a hex mesh (`hexable merge HEX --from-hex --write-graph g.json`), a feasible example.
#pragma once
#include <string>
#include <vector>

#include "core/merge/inputs/typed_graph.h"
#include "core/topology/vertex_type_table.h"

namespace hexable {

// Errors name the file and the entry ("g.json: edges[3]: v12-v40 is not an edge of tets.vtk").
GraphInput read_graph_json(const std::string& path, const VertexTypeTable& types);
GraphInput read_graph_json_text(const std::string& text, const std::string& file, const VertexTypeTable& types);

// The JSON text: p's singular edges (p.index4) and `nodes`, the mesh named `mesh_name`.
std::string write_graph_json(const MergeProblem& p, const std::vector<GraphNode>& nodes, const std::string& mesh_name);

}  // namespace hexable
