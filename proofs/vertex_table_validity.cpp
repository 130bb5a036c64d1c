// Every checked-in vertex type (thesis 2.1.3) is what it claims: a simplicial sphere (Euler
// characteristic 2) or disc (1) within the table's bounds, with the stated valences, boundary
// cycle, mirror partner and eq. 2.3 term; and no two entries are isomorphic.
#include <algorithm>
#include <map>
#include <set>

#include "core/topology/vertex_type_table.h"
#include "proofs/harness/claim.h"

namespace {

// Euler characteristic V - E + F counted directly from the triangle list.
int euler_characteristic(const hexable::VertexTypeEntry& e) {
  std::set<std::pair<int, int>> edges;
  for (const auto& t : e.triangles)
    for (int i = 0; i < 3; ++i) edges.insert(std::minmax(t[i], t[(i + 1) % 3]));
  return static_cast<int>(e.valence.size()) - static_cast<int>(edges.size()) + static_cast<int>(e.triangles.size());
}

bool in(const std::vector<int>& set, int x) { return std::find(set.begin(), set.end(), x) != set.end(); }

}  // namespace

HEXABLE_CLAIM(vertex_table_validity,
              "every table entry is a simplicial sphere (chi=2) or disc (chi=1) within its bounds, with "
              "correct valences, boundary, mirror and eq. 2.3 term; no two entries are isomorphic",
              "thesis 2.1.3 and eq. 2.3", false) {
  using namespace hexable;
  const auto table = VertexTypeTable::load(ctx.data_dir + "/vertex_types");
  for (const auto* list : {&table.interior(), &table.boundary()}) {
    const bool disc = list->kind == VertexKind::boundary;
    const auto& conv = list->convention;
    std::map<LinkCode, std::string> seen;
    for (const auto& e : list->types) {
      const std::string id = e.id;
      v.check(euler_characteristic(e) == (disc ? 1 : 2), id + ": wrong Euler characteristic");
      // Simplicial: no two triangles on the same three vertices, no vertex repeated.
      std::set<std::array<int, 3>> vertex_sets;
      for (auto t : e.triangles) {
        std::sort(t.begin(), t.end());
        v.check(t[0] != t[1] && t[1] != t[2], id + ": degenerate triangle");
        v.check(vertex_sets.insert(t).second, id + ": two triangles on the same vertices");
      }
      LinkRotation rot;
      if (!v.check(build_link_rotation(e.link(), rot), id + ": not an oriented sphere/disc")) continue;
      v.check((rot.shape == LinkShape::disc) == disc, id + ": wrong shape");
      std::vector<int> counted(e.valence.size(), 0);
      for (const auto& t : e.triangles)
        for (int x : t) ++counted[x];
      v.check(counted == e.valence, id + ": 'valence' is not the number of triangles per vertex");
      v.check(static_cast<int>(e.triangles.size()) == e.num_hexahedra, id + ": num_hexahedra");
      for (int x = 0; x < rot.num_vertices; ++x) {
        const bool boundary_vertex = rot.on_boundary(x);
        v.check(boundary_vertex ? in(conv.boundary_valences, e.valence[x]) : in(conv.interior_valences, e.valence[x]),
                id + ": vertex " + std::to_string(x) + " has a valence outside the bounds");
      }
      if (conv.max_hexahedra) v.check(e.num_hexahedra <= *conv.max_hexahedra, id + ": too many hexahedra");
      v.check(e.boundary == rot.boundary_cycle(), id + ": boundary is not the boundary cycle");
      const int hp = disc ? 4 - e.num_hexahedra : 8 - e.num_hexahedra;  // (1 - T/4)/2 or 1 - T/8, in eighths
      v.check(e.hopf_poincare_eighths == hp, id + ": wrong eq. 2.3 term");
      const auto* mirror = table.find(e.mirror_of);
      if (v.check(mirror != nullptr, id + ": mirror_of names nothing")) {
        v.check(mirror->mirror_of == id, id + ": its mirror's mirror is not itself");
        v.check(table.classify(mirror_link(e.link())) == e.mirror_of, id + ": the mirror image is not mirror_of");
      }
      const auto code = canonical_link(rot, MirrorImages::distinct).code;
      const auto [it, fresh] = seen.emplace(code, id);
      v.check(fresh, id + " is isomorphic to " + it->second);
    }
    v.note(std::string(vertex_kind_name(list->kind)) + ": " + std::to_string(list->types.size()) +
           " entries checked, pairwise non-isomorphic");
  }
}
