#include "core/field/field_hopf_poincare.h"

namespace hexable {

std::optional<HexHopfPoincare> field_hopf_poincare(const FieldGraph& g) {
  if (!g.vertex_types) return std::nullopt;
  std::int64_t nodes8 = 0, arcs4 = 0;
  for (const FieldNode& n : g.nodes) {
    if (n.cls != NodeClass::valid || n.type < 0) return std::nullopt;
    const VertexTypeList& list = n.boundary ? g.vertex_types->boundary() : g.vertex_types->interior();
    nodes8 += list.types[n.type].hopf_poincare_eighths;
  }
  for (const FieldArc& a : g.arcs) {
    if (a.kind == EdgeKind::compound) return std::nullopt;
    if (!a.closed) arcs4 -= a.index4;
  }
  return HexHopfPoincare{Rational(nodes8, 8), Rational(arcs4, 4)};
}

nlohmann::ordered_json hopf_poincare_json(const HexHopfPoincare& h) {
  return {{"total", h.total().str()}, {"node_terms", h.node_terms.str()}, {"arc_terms", h.arc_terms.str()}};
}

}  // namespace hexable
