#include "core/field/node_table_class.h"

#include "core/util/error.h"

namespace hexable {

const char* node_table_class_name(NodeTableClass c) {
  switch (c) {
    case NodeTableClass::standard: return "standard";
    case NodeTableClass::wider_only: return "wider_only";
    case NodeTableClass::none: return "none";
    case NodeTableClass::defect: return "defect";
  }
  return "?";
}

std::vector<NodeTableVerdict> node_table_classes(const TetMesh& m, const OctField& f, const FieldGraph& standard,
                                                 const SignatureTable& table, const SignatureTable& wider) {
  if (wider.empty()) throw Error("node_table_classes: the larger table is empty");
  std::vector<NodeTableVerdict> out;
  out.reserve(standard.nodes.size());
  std::vector<EdgeType> types;
  for (const FieldNode& n : standard.nodes) {
    NodeTableVerdict x;
    x.vertex = n.vertex, x.boundary = n.boundary, x.type = n.type;
    if (n.cls == NodeClass::valid || n.cls == NodeClass::unmatched) {
      // The node pass of the graph again, on the same edges, with the larger table: the classes
      // before `unmatched` do not read the table, so only the type can change.
      const std::vector<int> ev = singular_edges_at(m, standard, n.vertex);
      types.clear();
      for (int e : ev) types.push_back(standard.types[e]);
      FieldNode w;
      classify_vertex(m, f, wider, n.vertex, ev, types, w);
      if (w.cls == NodeClass::valid) x.wider_type = w.type;
      if (n.cls != NodeClass::valid && !table.empty()) x.miss = node_type_miss(m, f, table, n.vertex, ev, types);
      if (w.cls != NodeClass::valid) x.wider_miss = node_type_miss(m, f, wider, n.vertex, ev, types);
      x.cls = n.cls == NodeClass::valid         ? NodeTableClass::standard
              : w.cls == NodeClass::valid ? NodeTableClass::wider_only
                                          : NodeTableClass::none;
    }
    out.push_back(x);
  }
  return out;
}

}  // namespace hexable
