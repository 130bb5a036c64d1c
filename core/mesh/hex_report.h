// The report of `hexable hexmesh`: the JSON with exactly the keys later checks parse
// and the short readable summary, from a HexAnalysis (vertex types only if it was made with a
// table).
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
// (listed by id) and the most frequent vertex types.
std::string hex_report_text(const HexAnalysis& a);

}  // namespace hexable
