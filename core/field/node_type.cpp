#include "core/field/node_type.h"

#include <algorithm>
#include <filesystem>

#include "core/field/surface_sector.h"

namespace hexable {

SignatureTable index_vertex_types(std::shared_ptr<const VertexTypeTable> types) {
  SignatureTable t;
  t.types = std::move(types);
  const auto& in = t.types->interior().types;
  for (int i = 0; i < static_cast<int>(in.size()); ++i)
    if (in[i].signature.size() == 3) t.interior.emplace(std::array<int, 3>{in[i].signature[0], in[i].signature[1], in[i].signature[2]}, i);
  const auto& bd = t.types->boundary().types;
  for (int i = 0; i < static_cast<int>(bd.size()); ++i) t.boundary[class_key(singular_link_vertices(bd[i]))].push_back(i);
  return t;
}

SignatureTable load_signature_tables(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  const fs::path dir = fs::is_directory(p) ? p : p.parent_path();
  if (!fs::exists(dir / "interior.json")) return {};
  return index_vertex_types(std::make_shared<const VertexTypeTable>(VertexTypeTable::load(dir.string())));
}

int interior_node_type(const SignatureTable& table, int plus, int minus) {
  const int twice_j = 12 - 3 * plus - minus;
  if (twice_j < 0 || twice_j % 2 != 0) return -1;
  const auto it = table.interior.find({plus, twice_j / 2, minus});
  return it == table.interior.end() ? -1 : it->second;
}

namespace {

// The boundary half-face (v, x, .) that starts the sector after edge {v, x}.
int face_after(const TetMesh& m, int v, int x) {
  for (int t : vertex_tets(m, v)) {
    for (int i = 0; i < 4; ++i) {
      const int h = half_face(t, i);
      if (m.tets[t][i] != v && m.opposite[h] < 0 && face_from_vertex(m, h, v)[1] == x) return h;
    }
  }
  return -1;
}

}  // namespace

bool boundary_ring(const TetMesh& m, const OctField& f, int v, const std::vector<VisibleEdge>& edges, VisibleRing& ring) {
  std::vector<int> cuts;
  for (const VisibleEdge& s : edges)
    if (s.boundary) cuts.push_back(s.far);
  const auto is_cut = [&](int x) { return std::find(cuts.begin(), cuts.end(), x) != cuts.end(); };
  if (cuts.empty()) {
    // Start after the smallest boundary neighbour: the walk's axis comparisons then do not
    // depend on the numbering of the tetrahedra.
    int first = -1;
    for (int t : vertex_tets(m, v))
      for (int i = 0; i < 4; ++i) {
        const int h = half_face(t, i);
        if (m.tets[t][i] == v || m.opposite[h] >= 0) continue;
        const int x = face_from_vertex(m, h, v)[1];
        if (first < 0 || x < first) first = x;
      }
    const int h0 = first < 0 ? -1 : face_after(m, v, first);
    if (h0 < 0) return false;
    const SurfaceSector s = walk_surface_sector(m, f, v, h0, SurfaceKind::boundary, is_cut);
    ring.full_turn = s.valence;
    return s.aligned && face_from_vertex(m, s.faces.back(), v)[2] == face_from_vertex(m, h0, v)[1];
  }
  int x = *std::min_element(cuts.begin(), cuts.end());
  for (std::size_t i = 0; i < cuts.size(); ++i) {
    const int h0 = face_after(m, v, x);
    if (h0 < 0) return false;
    const SurfaceSector s = walk_surface_sector(m, f, v, h0, SurfaceKind::boundary, is_cut);
    if (!s.aligned) return false;
    ring.fars.push_back(x);
    ring.sectors.push_back(s.valence);
    x = face_from_vertex(m, s.faces.back(), v)[2];
    if (!is_cut(x)) return false;
  }
  return x == ring.fars[0];
}

std::vector<VisibleEdge> visible_edges(const TetMesh& m, int v, std::span<const int> ev, std::span<const EdgeType> types) {
  std::vector<VisibleEdge> edges;
  for (std::size_t k = 0; k < ev.size(); ++k) {
    const int e = ev[k], far = m.edges[e][0] == v ? m.edges[e][1] : m.edges[e][0];
    edges.push_back({far, types[k].boundary, types[k].index4, unit(sub(m.points[far], m.points[v]))});
  }
  return edges;
}

std::vector<int> singular_edges_at(const TetMesh& m, std::span<const EdgeType> types, int v) {
  std::vector<int> ev;
  for (int t : vertex_tets(m, v))
    for (int e : m.tet_edges[t])
      if ((m.edges[e][0] == v || m.edges[e][1] == v) && types[e].kind != EdgeKind::regular) ev.push_back(e);
  std::sort(ev.begin(), ev.end());
  ev.erase(std::unique(ev.begin(), ev.end()), ev.end());
  return ev;
}

int frames_boundary_turn(const TetMesh& m, const OctField& f, std::span<const EdgeType> types, int v) {
  const std::vector<int> ev = singular_edges_at(m, types, v);
  std::vector<EdgeType> et;
  for (int e : ev) et.push_back(types[e]);
  VisibleRing ring;
  if (!boundary_ring(m, f, v, visible_edges(m, v, ev, et), ring)) return -1;
  if (ring.fars.empty()) return ring.full_turn;
  int sum = 0;
  for (int k : ring.sectors) sum += k;
  return sum;
}

std::vector<int> boundary_node_types(const TetMesh& m, const OctField& f, const SignatureTable& table, int v,
                                     std::span<const int> ev, std::span<const EdgeType> types) {
  if (table.empty()) return {};
  const std::vector<VisibleEdge> edges = visible_edges(m, v, ev, types);
  const auto it = table.boundary.find(class_key(edges));
  if (it == table.boundary.end()) return {};
  VisibleRing ring;
  if (!boundary_ring(m, f, v, edges, ring)) return {};
  std::vector<int> out;
  for (int i : it->second) {
    const VertexTypeEntry& t = table.types->boundary().types[i];
    const std::vector<SingularLinkVertex> ls = singular_link_vertices(t);
    if (TypeMatcher(t, ls, edges, ring).run()) out.push_back(i);
  }
  return out;
}

std::string node_type_id(const SignatureTable& table, bool boundary, int type) {
  if (type < 0 || table.empty()) return "";
  return (boundary ? table.types->boundary() : table.types->interior()).types[type].id;
}

}  // namespace hexable
