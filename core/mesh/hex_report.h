// The report of `hexable hexmesh`: the JSON whose keys later checks parse (issue 4) and the short
// readable summary. Built from a HexAnalysis and, optionally, the vertex-type counts.
#pragma once
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/hex_analysis.h"

namespace hexable {

// Vertex-type counts by table id, plus the vertices outside the tables (non-manifold ones
// included).
struct VertexTypeCounts {
  std::map<std::string, int> by_type;
  int outside = 0;
};

nlohmann::ordered_json hex_report_json(const HexAnalysis& a, const std::optional<VertexTypeCounts>& types);

// A few lines: sizes, edge valences, singularity graph, eq. 2.3 and 2.4, non-manifold vertices
// (listed by id), the most frequent vertex types, and `warnings` from the reader.
std::string hex_report_text(const HexAnalysis& a, const std::optional<VertexTypeCounts>& types,
                            const std::vector<std::string>& warnings);

}  // namespace hexable
