// Eq. 2.3 (thesis 2.1.4) on an octahedral field: the octahedral Hopf-Poincare sum of its
// singularity graph, with the node terms from the nodes' vertex types (the table's
// hopf_poincare term: (1 - T/8) inside, (1 - T/4)/2 on the boundary, T the type's number of
// hexahedra) and the arc terms minus the index of every non-closed arc, exact. The thesis states
// it for boundary-aligned locally meshable fields ([LZC+18], supplementary material); it is
// defined here when every node is valid and typed and no arc is compound (docs/field.md,
// "Eq. 2.3 on fields", also says why it then vanishes).
#pragma once
#include <nlohmann/json.hpp>
#include <optional>

#include "core/field/singularity_graph.h"
#include "core/mesh/hopf_poincare.h"

namespace hexable {

// The same two sums as for a hex mesh; nullopt when the graph has an untyped or invalid node or
// a compound arc. `hexable field` and `hexable repair` report it.
std::optional<HexHopfPoincare> field_hopf_poincare(const FieldGraph& g);

inline bool operator==(const HexHopfPoincare& a, const HexHopfPoincare& b) {
  return a.node_terms == b.node_terms && a.arc_terms == b.arc_terms;
}
// {"total", "node_terms", "arc_terms"}, exact fractions as text (as the hex mesh report); null
// when not defined.
nlohmann::ordered_json hopf_poincare_json(const std::optional<HexHopfPoincare>& h);

}  // namespace hexable
