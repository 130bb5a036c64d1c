// The counts of the local meshability check (meshability.h) as JSON, one form for every report
// that carries them: `before` and `after` of `hexable repair --json`, `counts` of `hexable check
// --json` (docs/formats.md, "Repair report" and "Check report"), so that the two compare key
// by key; and as the one line the progress messages print.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "core/repair/check/meshability.h"

namespace hexable {

nlohmann::ordered_json meshability_counts_json(const MeshabilityCounts& c);

// "E non-meshable edges, V non-meshable vertices, Z zipper nodes, C compound edges".
std::string meshability_counts_line(const MeshabilityCounts& c);

// All counts zero: no edge or vertex the local check rejects.
bool locally_meshable(const MeshabilityCounts& c);

}  // namespace hexable
