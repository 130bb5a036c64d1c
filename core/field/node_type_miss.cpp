#include "core/field/node_type_miss.h"

#include <algorithm>
#include <cstdlib>

#include "core/util/error.h"

namespace hexable {

const char* type_miss_name(TypeMiss m) {
  switch (m) {
    case TypeMiss::typed: return "typed";
    case TypeMiss::beyond_bounds: return "beyond_bounds";
    case TypeMiss::no_hex_vertex: return "no_hex_vertex";
    case TypeMiss::ring_unread: return "ring_unread";
    case TypeMiss::sector_angles: return "sector_angles";
    case TypeMiss::placement: return "placement";
  }
  return "?";
}

namespace {

std::string list_string(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += (s.empty() ? "" : ",") + std::to_string(x);
  return s;
}

// The first edge valence outside the table's sets, as a detail; "" when all are inside.
std::string valence_beyond(const VertexTypeConvention& c, const std::vector<VisibleEdge>& edges) {
  for (const VisibleEdge& e : edges) {
    const int valence = (e.boundary ? 2 : 4) - e.index4;
    const std::vector<int>& set = e.boundary ? c.boundary_valences : c.interior_valences;
    if (std::find(set.begin(), set.end(), valence) == set.end())
      return std::string(e.boundary ? "a boundary" : "an interior") + " edge of valence " + std::to_string(valence) +
             " (the table's " + (e.boundary ? "B" : "D") + ": " + list_string(set) + ")";
  }
  return "";
}

// H above the table's bound, as a detail; "" when within it (or when the table has none).
std::string hexahedra_beyond(const VertexTypeConvention& c, int hexahedra) {
  if (!c.max_hexahedra || hexahedra <= *c.max_hexahedra) return "";
  return std::to_string(hexahedra) + " hexahedra (the table's H: at most " + std::to_string(*c.max_hexahedra) + ")";
}

// The sectors of type t as the match of `m` places it on the ring (counter-clockwise from
// ring.fars[0]), or its full turn when the ring has no boundary singular edge.
std::vector<int> type_sectors(const VertexTypeEntry& t, const TypeMatcher& m, const std::vector<VisibleEdge>& edges,
                              const VisibleRing& ring) {
  const int L = static_cast<int>(t.boundary.size());
  std::vector<int> far, pos;
  for (int i = L - 1; i >= 0; --i) {
    const int s = m.slot()[t.boundary[i]];
    if (s >= 0) far.push_back(edges[m.match()[s]].far), pos.push_back(L - 1 - i);
  }
  if (far.empty()) return {L};
  const std::size_t n = far.size();
  const std::size_t r = std::find(far.begin(), far.end(), ring.fars[0]) - far.begin();
  std::vector<int> out;
  for (std::size_t i = 0; i < n; ++i) {
    const int k = (pos[(i + r + 1) % n] - pos[(i + r) % n] + L) % L;
    out.push_back(k == 0 ? L : k);
  }
  return out;
}

NodeTypeMiss interior_miss(const SignatureTable& table, const std::vector<VisibleEdge>& edges, NodeTypeMiss out) {
  const VertexTypeConvention& c = table.types->interior().convention;
  out.detail = valence_beyond(c, edges);
  const int max_d = c.interior_valences.empty() ? 0 : c.interior_valences.back();
  if (out.detail.empty() && max_d > 5) out.detail = hexahedra_beyond(c, out.hexahedra);
  if (!out.detail.empty()) {
    out.miss = TypeMiss::beyond_bounds;
    return out;
  }
  const ClassKey key = class_key(edges);
  for (const VertexTypeEntry& t : table.types->interior().types)
    if (class_key(singular_link_vertices(t)) == key) {
      // Nodes are looked up by signature, which names the valences 3, 4, 5 only.
      const bool signature = std::all_of(edges.begin(), edges.end(), [](const VisibleEdge& e) { return std::abs(e.index4) == 1; });
      out.miss = signature ? TypeMiss::typed : TypeMiss::placement;
      if (!signature) out.detail = "type " + t.id + " has these edges; interior nodes are typed by signature (valences 3-5)";
      return out;
    }
  out.miss = TypeMiss::no_hex_vertex;
  out.detail = "no interior type has these singular edges (" + class_string(key) + ")";
  return out;
}

}  // namespace

NodeTypeMiss type_miss(const SignatureTable& table, bool boundary, const std::vector<VisibleEdge>& edges,
                       const VisibleRing* ring) {
  if (table.empty()) throw Error("type_miss: the table is empty");
  NodeTypeMiss out;
  int sum = 0;
  for (const VisibleEdge& e : edges) sum += e.index4;
  out.hexahedra = (boundary ? 4 : 8) - sum;
  if (!boundary) return interior_miss(table, edges, out);
  const VertexTypeConvention& c = table.types->boundary().convention;
  out.detail = valence_beyond(c, edges);
  if (out.detail.empty()) out.detail = hexahedra_beyond(c, out.hexahedra);
  if (!out.detail.empty()) {
    out.miss = TypeMiss::beyond_bounds;
    return out;
  }
  const ClassKey key = class_key(edges);
  const auto it = table.boundary.find(key);
  if (out.hexahedra < 1 || it == table.boundary.end()) {
    out.miss = TypeMiss::no_hex_vertex;
    out.detail = out.hexahedra < 1 ? std::to_string(out.hexahedra) + " hexahedra by Euler's formula"
                                   : "no boundary type has these singular edges (" + class_string(key) + ")";
    return out;
  }
  if (ring == nullptr) {
    out.miss = TypeMiss::ring_unread;
    out.detail = "the frames' boundary sectors at the node could not be read";
    return out;
  }
  VisibleRing unchecked = *ring;
  unchecked.sectors.clear();
  unchecked.full_turn = -1;
  out.miss = TypeMiss::placement;
  for (int i : it->second) {
    const VertexTypeEntry& t = table.types->boundary().types[i];
    const std::vector<SingularLinkVertex> ls = singular_link_vertices(t);
    if (TypeMatcher(t, ls, edges, *ring).run()) {
      out.miss = TypeMiss::typed;
      out.detail.clear();
      return out;
    }
    TypeMatcher loose(t, ls, edges, unchecked);
    if (out.closest < 0 && loose.run()) {
      out.miss = TypeMiss::sector_angles;
      out.closest = i;
      const std::vector<int> read = ring->fars.empty() ? std::vector<int>{ring->full_turn} : ring->sectors;
      out.detail = "the frames read sectors " + list_string(read) + " (quarter turns), type " + t.id + " has " +
                   list_string(type_sectors(t, loose, edges, *ring));
    }
  }
  if (out.miss == TypeMiss::placement)
    out.detail = std::to_string(it->second.size()) + " types have these singular edges (" + class_string(key) +
                 "); none fits their directions and cyclic order";
  return out;
}

NodeTypeMiss node_type_miss(const TetMesh& m, const OctField& f, const SignatureTable& table, int v,
                            std::span<const int> ev, std::span<const EdgeType> types) {
  const std::vector<VisibleEdge> edges = visible_edges(m, v, ev, types);
  const bool boundary = m.vertex_boundary[v];
  VisibleRing ring;
  const bool read = boundary && boundary_ring(m, f, v, edges, ring);
  return type_miss(table, boundary, edges, read ? &ring : nullptr);
}

NodeTypeMiss node_type_miss(const TetMesh& m, const OctField& f, const SignatureTable& table, const FieldGraph& g, int v) {
  const std::vector<int> ev = singular_edges_at(m, g, v);
  std::vector<EdgeType> types;
  for (int e : ev) types.push_back(g.types[e]);
  return node_type_miss(m, f, table, v, ev, types);
}

}  // namespace hexable
