// The one-ring test's results as the `one_ring` object of `hexable check --json`
// (docs/formats.md, "Check report"): counts, run time and one entry per failed vertex with the
// node class and vertex type the singularity graph gives it.
#pragma once
#include <nlohmann/json.hpp>
#include <vector>

#include "core/field/singularity_graph.h"
#include "core/param/one_ring.h"

namespace hexable {

nlohmann::ordered_json one_ring_json(const std::vector<OneRingResult>& results, const FieldGraph& g, double seconds);

}  // namespace hexable
