// Thesis 2.1.3: boundary hex vertices with boundary edge valences 1..4, interior edge valences
// 3..5 and fewer than 9 hexahedra are "237 topologically different" types. The enumeration gives
// 237 exactly when mirror images count as distinct types, the regular boundary vertex counts,
// and "fewer than 9" means H = 8 (docs/vertex_types.md); 151 with mirror images identified.
#include <algorithm>
#include <map>

#include "core/topology/vertex_type_table.h"
#include "enumerate/vertex_types.h"
#include "proofs/harness/claim.h"

HEXABLE_CLAIM(vertex_boundary_count,
              "there are 237 boundary vertex types (B={1..4}, D={3,4,5}, H=8) with mirror images "
              "distinct, 151 with mirror images identified; the checked-in table is the enumeration",
              "thesis 2.1.3 ([LZC+18])", false) {
  namespace en = hexable::enumerate;
  const auto fresh = en::boundary_types({});
  const int distinct = static_cast<int>(fresh.types.size());
  const int identified = en::mirror_identified_count(fresh);
  v.check(distinct == 237, "mirror-distinct count " + std::to_string(distinct) + ", not 237");
  v.check(identified == 151, "mirror-identified count " + std::to_string(identified) + ", not 151");
  v.note("H=8, mirror images distinct: " + std::to_string(distinct) + "; identified: " + std::to_string(identified));
  std::map<int, int> per_t;
  int regular = 0;
  for (const auto& e : fresh.types) {
    ++per_t[e.num_hexahedra];
    // The regular boundary vertex: 4 hexahedra around one interior edge of valence 4.
    if (e.num_hexahedra == 4 && e.valence.size() == 5 &&
        std::count(e.valence.begin(), e.valence.end(), 4) == 1)
      ++regular;
  }
  v.check(regular == 1, "the regular boundary vertex is not in the table exactly once");
  std::string line = "types by hexahedra:";
  for (const auto& [t, c] : per_t) line += " " + std::to_string(t) + ":" + std::to_string(c);
  v.note(line);
  // The other readings of the thesis's sentence give other numbers.
  en::EnumerationBounds seven;
  seven.max_hexahedra = 7;
  const auto h7 = en::boundary_types(seven);
  v.note("other conventions: without the regular vertex " + std::to_string(distinct - 1) + "; H=7 (\"fewer than 8\") " + std::to_string(h7.types.size()) + " distinct / " +
         std::to_string(en::mirror_identified_count(h7)) + " identified");
  const auto table = hexable::VertexTypeTable::load(ctx.data_dir + "/vertex_types");
  v.check(hexable::vertex_type_list_json(table.boundary()) == hexable::vertex_type_list_json(fresh),
          "data/vertex_types/boundary.json differs from the fresh enumeration");
}
