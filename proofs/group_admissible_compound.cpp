// 10 admissible elements (identity and the 9 rotations about frame axes) and 14 compound ones;
// every compound element is the product of two non-identity admissible elements, which is why a
// compound arc can be unzipped into two meshable arcs (thesis 7.2.2, after [JHW+14]).
#include "core/group/octahedral.h"
#include "proofs/harness/claim.h"

HEXABLE_CLAIM(group_admissible_compound,
              "10 elements are admissible and 14 compound; every compound element is a product "
              "of two non-identity admissible elements",
              "thesis 4.2 and 7.2.2 ([JHW+14])", false) {
  using hexable::Oct;
  int admissible = 0, compound = 0;
  for (int i = 0; i < 24; ++i) {
    const Oct g = Oct::from_id(i);
    const auto& n = g.axis();
    const int support = (n[0] != 0) + (n[1] != 0) + (n[2] != 0);
    v.check(g.admissible() == (support <= 1), g.name() + ": admissible flag disagrees with its axis");
    if (g.admissible()) {
      ++admissible;
      continue;
    }
    ++compound;
    int ways = 0;
    std::string witness;
    for (int a = 1; a < 24; ++a)
      for (int b = 1; b < 24; ++b) {
        const Oct A = Oct::from_id(a), B = Oct::from_id(b);
        if (A.admissible() && B.admissible() && A * B == g) {
          if (ways++ == 0) witness = A.name() + " * " + B.name();
        }
      }
    v.check(ways > 0, g.name() + " is not a product of two admissible elements");
    v.note(g.name() + " (" + hexable::class_name(g.cls()) + ") = " + witness + "  [" +
           std::to_string(ways) + " ways]");
  }
  v.check(admissible == 10, "admissible count " + std::to_string(admissible));
  v.check(compound == 14, "compound count " + std::to_string(compound));
}
