#include "core/merge/inputs/field_graph_input.h"

#include <algorithm>
#include <cmath>

#include "core/field/edge_type.h"
#include "core/field/singularity_graph.h"
#include "core/merge/inputs/mesh_split.h"
#include "core/merge/problem/typed_nodes.h"
#include "core/util/error.h"

namespace hexable {

namespace {

std::vector<int> indices_of(const std::vector<EdgeType>& types) {
  std::vector<int> index4(types.size(), 0);
  for (int e = 0; e < static_cast<int>(types.size()); ++e) {
    if (types[e].kind == EdgeKind::compound) throw Error(edge_name(e) + ": compound edge, no index to prescribe");
    if (types[e].kind == EdgeKind::admissible) index4[e] = types[e].index4;
  }
  return index4;
}

}  // namespace

std::vector<int> field_edge_indices(const TetMesh& m, const OctField& f) { return indices_of(edge_types(m, f)); }

FieldGraphInput field_graph_input(const TetMesh& m, const OctField& f, const SignatureTable& table,
                                  const std::string& where) {
  if (table.empty()) throw Error(where + ": the vertex type tables are needed to type the nodes");
  FieldGraphInput out;
  const FieldGraph g = field_singularity_graph(m, f, table);  // its edge types give the indices
  try {
    out.index4 = indices_of(g.types);
  } catch (const Error& e) {
    throw Error(where + ": " + e.what());
  }
  SplitResult sr = split_for_merging({m, out.index4});
  MergeProblem p;
  p.mesh = std::move(sr.mesh);
  p.index4 = std::move(sr.index4);
  assign_alignment(p);
  for (const FieldNode& n : g.nodes) {
    const std::string at = where + ": node " + vert_name(n.vertex);
    if (n.cls != NodeClass::valid || n.type < 0)
      throw Error(at + " is " + (n.cls == NodeClass::valid ? "untyped" : node_class_name(n.cls)) +
                  " (no vertex type of the tables): only the graph of a locally meshable field can be merged");
    const VertexTypeList& list = n.boundary ? table.types->boundary() : table.types->interior();
    const VertexTypeEntry* fit = nullptr;
    std::string why;
    for (int c : node_type_candidates(m, f, table, g, n)) {
      const std::size_t before = p.nodes.size();
      try {
        add_type_constraints(p, n.vertex, list.types[c], at);
        fit = &list.types[c];
      } catch (const Error& e) {
        if (why.empty()) why = e.what();
      }
      p.nodes.resize(before);
      if (fit) break;
    }
    if (!fit) throw Error(why.empty() ? at + ": no candidate type" : why);
    if (!is_arc_point_type(*fit)) out.nodes.push_back({n.vertex, fit->id});
  }
  return out;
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
