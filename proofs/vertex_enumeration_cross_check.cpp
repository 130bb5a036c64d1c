// Completeness of the generators of enumerate/ (thesis 2.1.3), each checked by an independent
// construction. The boundary table (triangle shelling) must equal the discs grown vertex by
// vertex along canonical orderings. Every interior type minus the open star of a vertex is a
// disc with boundary counts deg - 2 in {1,2,3} and at most 17 triangles, so coning the discs of
// the shelling generator must give exactly the interior table (canonical orderings).
#include <algorithm>
#include <set>

#include "core/topology/vertex_type_table.h"
#include "enumerate/growing_link.h"
#include "enumerate/triangulations.h"
#include "proofs/harness/claim.h"

namespace {
using hexable::LinkCode;
using hexable::VertexLink;

bool valences_in(const hexable::LinkRotation& rot, const std::vector<int>& inner, const std::vector<int>& bd) {
  for (int x = 0; x < rot.num_vertices; ++x) {
    const auto& set = rot.on_boundary(x) ? bd : inner;
    if (std::find(set.begin(), set.end(), static_cast<int>(rot.valence[x])) == set.end()) return false;
  }
  return true;
}

std::set<LinkCode> table_codes(const hexable::VertexTypeList& list) {
  std::set<LinkCode> out;
  for (const auto& e : list.types) out.insert(hexable::enumerate::oriented_code(e.link()));
  return out;
}
}  // namespace

HEXABLE_CLAIM(vertex_enumeration_cross_check,
              "two disc generators (shelling, vertex addition) give the same 237 boundary types; coning the "
              "shelling generator's discs gives exactly the 11 interior types",
              "thesis 2.1.3", false) {
  using namespace hexable;
  namespace en = hexable::enumerate;
  const auto table = VertexTypeTable::load(ctx.data_dir + "/vertex_types");
  const auto& bconv = table.boundary().convention;
  const int h = bconv.max_hexahedra.value_or(8);

  // Boundary types by the vertex-addition generator.
  std::set<LinkCode> by_vertices;
  for (const auto& d : en::disc_triangulations_by_vertices(en::ValenceSet(bconv.interior_valences),
                                                           en::ValenceSet(bconv.boundary_valences), h))
    by_vertices.insert(en::oriented_code(d));
  v.note("vertex-addition generator: " + std::to_string(by_vertices.size()) + " boundary types");
  v.check(by_vertices == table_codes(table.boundary()), "the vertex-addition generator disagrees with the boundary table");

  // Interior types by coning discs.
  const auto& iconv = table.interior().convention;
  std::vector<int> cone_counts;
  for (int d : iconv.interior_valences)
    if (d - 2 >= 1) cone_counts.push_back(d - 2);
  int max_d = 0;
  for (int d : iconv.interior_valences) max_d = std::max(max_d, d);
  if (!v.check(max_d <= 5, "the cross-check needs interior valences <= 5")) return;
  std::set<LinkCode> from_discs;
  const auto discs = en::disc_triangulations(en::ValenceSet(iconv.interior_valences), en::ValenceSet(cone_counts), 20 - 3);
  for (const auto& d : discs) {
    LinkRotation rot;
    build_link_rotation(d, rot);
    const auto cycle = rot.boundary_cycle();
    const int len = static_cast<int>(cycle.size()), apex = d.num_vertices;
    VertexLink s{d.num_vertices + 1, d.triangles};
    for (int i = 0; i < len; ++i) s.triangles.push_back({cycle[(i + 1) % len], cycle[i], apex});
    LinkRotation srot;
    if (!v.check(build_link_rotation(s, srot), "a coned disc is no sphere")) continue;
    if (valences_in(srot, iconv.interior_valences, {})) from_discs.insert(en::oriented_code(s));
  }
  v.note(std::to_string(discs.size()) + " discs with <= 17 triangles give " + std::to_string(from_discs.size()) +
         " interior types");
  v.check(from_discs == table_codes(table.interior()), "coned discs do not give the interior table");
}
