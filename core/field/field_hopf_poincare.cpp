#include "core/field/field_hopf_poincare.h"

namespace hexable {

std::optional<HexHopfPoincare> field_hopf_poincare(const FieldGraph& g) {
  if (!g.vertex_types) return std::nullopt;
  std::int64_t nodes8 = 0;
  for (const FieldNode& n : g.nodes) {
    if (n.cls != NodeClass::valid || n.type < 0) return std::nullopt;
    const VertexTypeList& list = n.boundary ? g.vertex_types->boundary() : g.vertex_types->interior();
    nodes8 += list.types[n.type].hopf_poincare_eighths;
  }
  for (const SingularArc& a : g.arcs)
    if (g.kind(a) == EdgeKind::compound) return std::nullopt;
  return HexHopfPoincare{Rational(nodes8, 8), Rational(-g.open_index4_sum(), 4)};
}

nlohmann::ordered_json hopf_poincare_json(const std::optional<HexHopfPoincare>& h) {
  if (!h) return nlohmann::ordered_json();
  return {{"total", h->total().str()}, {"node_terms", h->node_terms.str()}, {"arc_terms", h->arc_terms.str()}};
}

}  // namespace hexable
