#include "core/merge/inputs/typed_graph.h"

#include "core/merge/inputs/mesh_split.h"
#include "core/merge/problem/typed_nodes.h"
#include "core/mesh/hex_analysis.h"
#include "core/mesh/hex_singularity_graph.h"
#include "core/util/error.h"

namespace hexable {

GraphInput graph_problem(const TetMesh& m0, std::vector<int> index4, const std::vector<TypedNode>& nodes,
                         const std::string& file) {
  GraphInput g;
  SplitResult sr = split_for_merging({m0, std::move(index4)});
  g.splits = sr.splits;
  MergeProblem& p = g.problem;
  p.mesh = std::move(sr.mesh);
  p.index4 = std::move(sr.index4);
  assign_alignment(p);
  std::vector<char> is_node(p.mesh.num_vertices(), 0);
  for (const TypedNode& n : nodes) {
    is_node[n.vertex] = 1;
    add_type_constraints(p, n.vertex, *n.type, n.where);
  }
  for (int v = 0; v < p.mesh.num_vertices(); ++v)
    if (!is_node[v]) add_arc_point_constraints(p, v, file);
  validate(p);
  return g;
}

std::vector<GraphNode> hex_graph_nodes(const HexMesh& hex, const VertexTypeTable& types) {
  // The vertex types come from the hex analysis (core/mesh/hex_analysis.h), as for `hexmesh`.
  const HexAnalysis a = analyze_hex_mesh(hex, &types);
  std::vector<char> at_singular(hex.points.size(), 0);
  for (int e = 0; e < a.topo.num_edges(); ++e)
    if (edge_index4(a.topo, e) != 0) at_singular[a.topo.edge_vertices[e][0]] = at_singular[a.topo.edge_vertices[e][1]] = 1;
  std::vector<GraphNode> out;
  for (int v = 0; v < static_cast<int>(hex.points.size()); ++v) {
    if (!at_singular[v]) continue;
    const VertexTypeEntry* type = a.vertex_type[v];
    if (!type)
      throw Error("hex vertex " + vert_name(v) +
                  ": its link is no type of the vertex type tables (beyond their bounds, or not a sphere or disc), "
                  "so the graph JSON cannot name it; merge the hex mesh with --from-hex instead");
    if (!is_arc_point_type(*type)) out.push_back({v, type->id});
  }
  return out;
}

}  // namespace hexable
