// Thesis 2.1.3, eq. 2.2: a sphere triangulation with i, j, k vertices of degree 3, 4, 5 has
// 3i + 2j + k = 12. Of the 19 solutions, the PDF lost which are impossible; the exhaustive
// enumeration decides it: exactly 11 are realized, each by exactly one triangulation.
#include <map>

#include "core/topology/vertex_type_table.h"
#include "enumerate/vertex_types.h"
#include "proofs/harness/claim.h"

HEXABLE_CLAIM(vertex_interior_signatures,
              "of the 19 signatures (i,j,k) with 3i+2j+k=12, exactly 11 are realized by a sphere "
              "triangulation with degrees 3..5, each by exactly one (and the checked-in table is it)",
              "thesis 2.1.3, eq. 2.2", false) {
  const auto fresh = hexable::enumerate::interior_types({});
  std::map<std::vector<int>, std::vector<std::string>> by_signature;
  for (const auto& e : fresh.types) {
    int sum = 0;
    for (std::size_t d = 0; d < 3; ++d) sum += (6 - (3 + static_cast<int>(d))) * e.signature[d];
    v.check(sum == 12, e.id + ": signature violates 3i+2j+k=12");
    by_signature[e.signature].push_back(e.id);
  }
  int solutions = 0, realized = 0;
  std::string impossible;
  for (int n = 4; n <= 12; ++n)
    for (int i = 4; i >= 0; --i)
      for (int j = 6; j >= 0; --j) {
        const int k = 12 - 3 * i - 2 * j;
        if (k < 0 || i + j + k != n) continue;
        ++solutions;
        const std::vector<int> sig{i, j, k};
        const auto it = by_signature.find(sig);
        const std::string name = "(" + std::to_string(i) + "," + std::to_string(j) + "," + std::to_string(k) + ")";
        if (it == by_signature.end()) {
          impossible += " " + name;
          v.note("|V|=" + std::to_string(n) + " " + name + ": impossible");
          continue;
        }
        ++realized;
        v.check(it->second.size() == 1, name + " is realized " + std::to_string(it->second.size()) + " times");
        v.note("|V|=" + std::to_string(n) + " " + name + ": realized by " + it->second.front());
      }
  v.check(solutions == 19, "found " + std::to_string(solutions) + " solutions of 3i+2j+k=12, not 19");
  v.check(realized == 11, std::to_string(realized) + " signatures realized, not 11");
  v.check(by_signature.size() == fresh.types.size(), "a signature is realized by several types");
  v.note("impossible:" + impossible);
  const auto table = hexable::VertexTypeTable::load(ctx.data_dir + "/vertex_types");
  v.check(hexable::vertex_type_list_json(table.interior()) == hexable::vertex_type_list_json(fresh),
          "data/vertex_types/interior.json differs from the fresh enumeration");
}
