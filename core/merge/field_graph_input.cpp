#include "core/merge/field_graph_input.h"

#include <algorithm>
#include <cmath>

#include "core/field/edge_type.h"
#include "core/merge/mesh_split.h"
#include "core/merge/typed_nodes.h"
#include "core/util/error.h"

namespace hexable {

std::vector<int> field_edge_indices(const TetMesh& m, const OctField& f) {
  const std::vector<EdgeType> types = edge_types(m, f);
  std::vector<int> index4(m.num_edges(), 0);
  for (int e = 0; e < m.num_edges(); ++e) {
    if (types[e].kind == EdgeKind::compound) throw Error(edge_name(e) + ": compound edge, no index to prescribe");
    if (types[e].kind == EdgeKind::admissible) index4[e] = types[e].index4;
  }
  return index4;
}

std::vector<GraphNode> type_graph_nodes(const TetMesh& m, const std::vector<int>& index4, const VertexTypeTable& table) {
  SplitResult sr = split_for_merging({m, index4});
  MergeProblem p;
  p.mesh = std::move(sr.mesh);
  p.index4 = std::move(sr.index4);
  assign_alignment(p);
  std::vector<char> singular(m.num_vertices(), 0);
  for (int e = 0; e < m.num_edges(); ++e)
    if (index4[e] != 0) singular[m.edges[e][0]] = singular[m.edges[e][1]] = 1;
  std::vector<GraphNode> nodes;
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (!singular[v]) continue;
    const VertexTypeList& list = table.list(m.vertex_boundary[v] ? VertexKind::boundary : VertexKind::interior);
    const VertexTypeEntry* fit = nullptr;
    for (const VertexTypeEntry& type : list.types) {
      const std::size_t before = p.nodes.size();
      try {
        add_type_constraints(p, v, type, "");
        fit = &type;
      } catch (const Error&) {
      }
      p.nodes.resize(before);
      if (fit) break;
    }
    if (!fit) throw Error(vert_name(v) + ": no vertex type of the table fits its singular edges");
    if (!is_arc_point_type(*fit)) nodes.push_back({v, fit->id});
  }
  return nodes;
}

std::vector<Vec3> box_points(Rng& rng, std::array<double, 3> size, int n) {
  const double volume = size[0] * size[1] * size[2];
  const double h = std::cbrt(volume / std::max(n, 8));
  std::array<int, 3> cells{};
  for (int k = 0; k < 3; ++k) cells[k] = std::max(1, static_cast<int>(std::lround(size[k] / h)));
  std::vector<Vec3> points;
  for (int i = 0; i <= cells[0]; ++i)
    for (int j = 0; j <= cells[1]; ++j)
      for (int k = 0; k <= cells[2]; ++k) {
        const std::array<int, 3> at = {i, j, k};
        Vec3 p{};
        for (int d = 0; d < 3; ++d) {
          const double step = size[d] / cells[d];
          const bool on_side = at[d] == 0 || at[d] == cells[d];
          // Coordinates on a box side stay on it; the others move by up to 30% of a cell.
          p[d] = at[d] * step + (on_side ? 0.0 : (rng.uniform() - 0.5) * 0.6 * step);
        }
        points.push_back(p);
      }
  return points;
}

}  // namespace hexable
