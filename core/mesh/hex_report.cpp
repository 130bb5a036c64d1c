#include "core/mesh/hex_report.h"

#include <algorithm>
#include <sstream>

namespace hexable {

namespace {

nlohmann::ordered_json histogram(const std::map<int, int>& h) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [valence, count] : h) j[std::to_string(valence)] = count;
  return j;
}

std::string histogram_text(const std::map<int, int>& h) {
  if (h.empty()) return "none";
  std::string s;
  for (const auto& [valence, count] : h) s += (s.empty() ? "" : ", ") + std::to_string(count) + " x " + std::to_string(valence);
  return s;
}

}  // namespace

nlohmann::ordered_json hex_report_json(const HexAnalysis& a) {
  const auto& types = a.vertex_types;
  const HexTopology& t = a.topo;
  nlohmann::ordered_json j;
  j["vertices"] = t.num_used_vertices();
  j["hexahedra"] = t.hex_quads.size();
  j["faces"] = t.num_quads();
  j["edges"] = t.num_edges();
  j["boundary_faces"] = t.boundary_quads.size();
  j["interior_edge_valence"] = histogram(a.interior_edge_valence);
  j["boundary_edge_valence"] = histogram(a.boundary_edge_valence);
  j["nonmanifold_vertices"] = a.nonmanifold_vertices.size();
  j["singular_nodes"] = a.graph.nodes.size();
  j["singular_arcs"] = {{"open", a.graph.num_open_arcs()}, {"closed", a.graph.num_closed_arcs()}};
  if (types) {
    nlohmann::ordered_json vt = nlohmann::ordered_json::object();
    for (const auto& [id, n] : types->by_type) vt[id] = n;
    vt["outside"] = types->outside;
    j["vertex_types"] = vt;
  }
  j["hopf_poincare"] = {{"total", a.hopf_poincare.total().str()},
                        {"node_terms", a.hopf_poincare.node_terms.str()},
                        {"arc_terms", a.hopf_poincare.arc_terms.str()}};
  nlohmann::ordered_json q = nlohmann::ordered_json::array();
  for (const auto& c : a.quad_hopf_poincare)
    q.push_back({{"component", c.component}, {"sum", c.sum.str()}, {"euler_characteristic", c.euler_characteristic}});
  j["quad_hopf_poincare"] = q;
  return j;
}

std::string hex_report_text(const HexAnalysis& a) {
  const auto& types = a.vertex_types;
  const HexTopology& t = a.topo;
  std::ostringstream s;
  s << t.hex_quads.size() << " hexahedra, " << t.num_used_vertices() << " vertices, " << t.num_quads() << " faces ("
    << t.boundary_quads.size() << " on the boundary), " << t.num_edges() << " edges\n";
  if (!t.unused_vertices.empty()) s << t.unused_vertices.size() << " vertices are not used by any hexahedron\n";
  s << "interior edge valences: " << histogram_text(a.interior_edge_valence) << "\n";
  s << "boundary edge valences: " << histogram_text(a.boundary_edge_valence) << "\n";
  const auto boundary_nodes = std::count_if(a.graph.nodes.begin(), a.graph.nodes.end(), [&](int v) { return t.vertex_boundary[v]; });
  const auto interior_arcs = std::count_if(a.graph.arcs.begin(), a.graph.arcs.end(), [](const SingularArc& arc) { return !arc.boundary; });
  s << "singularity graph: " << a.graph.nodes.size() << " nodes (" << boundary_nodes << " on the boundary), "
    << a.graph.num_open_arcs() << " open and " << a.graph.num_closed_arcs() << " closed arcs (" << interior_arcs
    << " interior, " << a.graph.arcs.size() - interior_arcs << " on the boundary)\n";
  const auto& hp = a.hopf_poincare;
  s << "eq. 2.3: nodes " << hp.node_terms.str() << ", arcs " << hp.arc_terms.str() << ", total " << hp.total().str()
    << (hp.total().is_zero() ? " (holds)" : " (does not vanish)") << "\n";
  for (const auto& c : a.quad_hopf_poincare)
    s << "eq. 2.4 on boundary component " << c.component << " (" << c.quads << " quads): sum " << c.sum.str()
      << ", Euler characteristic " << c.euler_characteristic << (c.sum == Rational(c.euler_characteristic) ? "" : " (differs)")
      << "\n";
  if (!a.nonmanifold_vertices.empty()) {
    s << a.nonmanifold_vertices.size() << " non-manifold vertices (link neither sphere nor disc, or glued across no common quad):";
    const std::size_t shown = std::min<std::size_t>(a.nonmanifold_vertices.size(), 20);
    for (std::size_t i = 0; i < shown; ++i) s << " v" << a.nonmanifold_vertices[i];
    if (shown < a.nonmanifold_vertices.size()) s << " ...";
    s << "\n  eq. 2.3 is an identity only for sphere and disc links, so its sum need not vanish here\n";
  }
  if (types) {
    std::vector<std::pair<int, std::string>> top;
    for (const auto& [id, n] : types->by_type) top.emplace_back(-n, id);
    std::sort(top.begin(), top.end());
    s << "vertex types:";
    for (std::size_t i = 0; i < std::min<std::size_t>(top.size(), 8); ++i) s << " " << top[i].second << " " << -top[i].first;
    if (top.size() > 8) s << " ... (" << top.size() << " types)";
    s << "; outside the tables " << types->outside << "\n";
  }
  return s.str();
}

}  // namespace hexable
