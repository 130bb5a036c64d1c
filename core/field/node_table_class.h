// Which table types a node of a field's singularity graph (thesis 2.1.3) against two tables: the
// standard one (11 interior, 237 boundary types within the thesis's bounds) and a larger one
// enumerated under other bounds ("our algorithms ... could be easily extended to other finite
// subsets specified by bounds on edge valence and number of incident hexahedra", 2.1.3):
//  - standard: the node has a type of the standard table (class `valid` there);
//  - wider_only: it has none there but one in the larger table (meshable, if at all, only beyond
//    the standard bounds);
//  - none: neither table types it (class `unmatched` in both);
//  - defect: zipper, turning-point and compound nodes, which no table can type.
// The larger table need not contain the standard one; the classes say which table typed the node.
#pragma once
#include <cstdint>
#include <vector>

#include "core/field/node_type_miss.h"
#include "core/field/singularity_graph.h"

namespace hexable {

enum class NodeTableClass : std::uint8_t { standard, wider_only, none, defect };
const char* node_table_class_name(NodeTableClass c);

struct NodeTableVerdict {
  int vertex = -1;
  bool boundary = false;
  NodeTableClass cls = NodeTableClass::defect;
  int type = -1;        // entry in the standard table (-1: none)
  int wider_type = -1;  // entry in the larger table (-1: none)
  // Why the standard table, and why the larger one, has no type for it (node_type_miss.h);
  // `typed` where it has one, and for defect nodes.
  NodeTypeMiss miss, wider_miss;
};

// One verdict per node of `standard` (the graph typed with the standard table `table`), in its
// node order; `wider` is the larger table (not empty).
std::vector<NodeTableVerdict> node_table_classes(const TetMesh& m, const OctField& f, const FieldGraph& standard,
                                                 const SignatureTable& table, const SignatureTable& wider);

}  // namespace hexable
