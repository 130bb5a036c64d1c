// The orientation-aware code (core/topology/link_code.h) and nauty's canonical labelling
// (enumerate/nauty_certificate.h) are independent isomorphism tests; on the vertex-type tables
// (thesis 2.1.3) they must agree: nauty's classes (mirror images identified, by Whitney) are
// exactly the pairs {type, mirror_of}, and nauty's automorphism groups find a reflection
// exactly for the achiral types. So nauty alone recounts both numbers.
#include <map>

#include "core/topology/vertex_type_table.h"
#include "enumerate/nauty_certificate.h"
#include "enumerate/vertex_types.h"
#include "proofs/harness/claim.h"

namespace {
using namespace hexable;

void check_list(const VertexTypeTable& table, const VertexTypeList& list, const std::string& label,
                proofs::Verdict& v) {
  std::map<enumerate::NautyCertificate, std::vector<std::string>> classes;
  for (const auto& e : list.types) {
    const auto cert = enumerate::nauty_certificate(e.link());
    classes[cert].push_back(e.id);
    v.check(cert.has_reflection == e.achiral(), label + " " + e.id + ": nauty " +
                                                    (cert.has_reflection ? "finds" : "finds no") +
                                                    " reflection, the code says " + (e.achiral() ? "achiral" : "chiral"));
  }
  int nauty_distinct = 0;
  for (const auto& [cert, ids] : classes) {
    const auto* first = table.find(ids.front());
    const bool pair_ok = ids.size() == 1 ? first->achiral() : ids.size() == 2 && first->mirror_of == ids[1];
    v.check(pair_ok, label + ": nauty class {" + ids.front() + (ids.size() > 1 ? ", " + ids[1] : "") +
                         (ids.size() > 2 ? ", ..." : "") + "} is not a type and its mirror");
    nauty_distinct += cert.has_reflection ? 1 : 2;
  }
  v.note(label + " " + vertex_kind_name(list.kind) + ": nauty classes " + std::to_string(classes.size()) +
         " (mirror identified), counted with reflections " + std::to_string(nauty_distinct) +
         " (mirror distinct); code classes " + std::to_string(list.types.size()));
  v.check(nauty_distinct == static_cast<int>(list.types.size()), label + ": nauty's mirror-distinct count differs");
}
}  // namespace

HEXABLE_CLAIM(vertex_nauty_agrees,
              "nauty's canonical labelling and the orientation-aware code give the same classes: "
              "nauty classes = {type, mirror}, nauty reflections = achiral types",
              "thesis 2.1.3; nauty 2.8 densenauty", false) {
  const auto table = VertexTypeTable::load(ctx.data_dir + "/vertex_types");
  check_list(table, table.interior(), "table", v);
  check_list(table, table.boundary(), "table", v);
  // Also a wider fresh enumeration, where chirality is commoner: D = {3..6}, B = {1..5}, H = 9.
  const enumerate::EnumerationBounds wide{{3, 4, 5, 6}, {1, 2, 3, 4, 5}, 9};
  const auto wide_table = VertexTypeTable::from_lists(enumerate::interior_types(wide), enumerate::boundary_types(wide),
                                                      "enumeration D=3..6 B=1..5 H=9");
  check_list(wide_table, wide_table.interior(), "D=3..6 B=1..5 H=9", v);
  check_list(wide_table, wide_table.boundary(), "D=3..6 B=1..5 H=9", v);
}
