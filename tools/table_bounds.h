// The bounds of a vertex-type table (thesis 2.1.3: interior valences D, boundary valences B, at
// most H hexahedra at a boundary vertex) as options, shared by `enumerate`, which writes such
// tables, and by `check`, `field` and `repair`, which with any of them type every node against a
// table under those bounds beside the standard one (the `node_tables` report object,
// docs/formats.md; docs/meshability.md, "Tables with other bounds").
#pragma once
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/field/node_table_class.h"
#include "enumerate/vertex_types.h"

namespace hexable::cli {

struct TableBoundOptions {
  std::string interior = "3,4,5", boundary = "1,2,3,4";
  int max_hexahedra = 8;
  std::vector<CLI::Option*> given;  // the three options, to tell whether any was given
  bool asked() const;
  // The bounds parsed and checked (hexable::Error naming the bad value).
  enumerate::EnumerationBounds bounds() const;
};

// --interior-valences, --boundary-valences, --max-hexahedra; `what` ends each help text.
void add_table_bound_options(CLI::App& sub, TableBoundOptions& o, const std::string& what);
// `what` for the commands that type nodes against the larger table.
inline constexpr const char* kNodeTablesHelp =
    "; any of these options also types every node against a table under these bounds (report: node_tables)";

// `node_tables`: the larger table enumerated, every node of `g` (typed with `standard`) typed
// against it too; the bounds, the larger table's size, counts per class and one entry per node.
// With one-ring verdicts (per vertex: -1 not tested, 0 failed, 1 passed) also the classes
// against the one-ring test.
nlohmann::ordered_json node_tables_report(const TetMesh& m, const OctField& f, const FieldGraph& g,
                                          const SignatureTable& standard, const TableBoundOptions& o,
                                          const std::vector<signed char>& one_ring = {});
// {reason, hexahedra, detail} of a node's type miss (node_type_miss.h).
nlohmann::ordered_json miss_json(const NodeTypeMiss& m);
// The same for people: the counts, the nodes not of the standard table, the one-ring counts.
void print_node_tables(const nlohmann::ordered_json& j);

}  // namespace hexable::cli
