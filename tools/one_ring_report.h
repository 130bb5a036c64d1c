// The `one_ring` object of the check and repair reports (docs/formats.md, "Check report"): the
// one-ring seamless-map test (core/param/one_ring.h) at the vertices --vertices selects, and the
// two verdicts side by side on those vertices: the table verdict of the local check
// (core/repair/check/meshability.h) against the one-ring verdict.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/repair/check/meshability.h"

namespace hexable::cli {

// `per_vertex`, when given, receives the verdict per vertex: -1 not tested, 0 failed, 1 passed.
nlohmann::ordered_json one_ring_report(const TetMesh& m, const OctField& f, const Meshability& table_verdict,
                                       const std::string& which, std::vector<signed char>* per_vertex = nullptr);

}  // namespace hexable::cli
