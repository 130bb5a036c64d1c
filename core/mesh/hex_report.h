// The report of `hexable hexmesh`: the JSON whose keys later checks parse (issue 4) and the short
// readable summary, from a HexAnalysis (vertex types only if it was made with a table).
#pragma once
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/hex_analysis.h"

namespace hexable {

nlohmann::ordered_json hex_report_json(const HexAnalysis& a);

// A few lines: sizes, edge valences, singularity graph, eq. 2.3 and 2.4, non-manifold vertices
// (listed by id), the most frequent vertex types, and `warnings` from the reader.
std::string hex_report_text(const HexAnalysis& a, const std::vector<std::string>& warnings);

}  // namespace hexable
