#include "core/group/octahedral.h"
#include "proofs/harness/claim.h"

HEXABLE_CLAIM(group_associativity, "The product table is associative (all 24^3 triples)",
              "thesis 4.2", false) {
  using hexable::Oct;
  for (int a = 0; a < 24; ++a)
    for (int b = 0; b < 24; ++b)
      for (int c = 0; c < 24; ++c) {
        const Oct A = Oct::from_id(a), B = Oct::from_id(b), C = Oct::from_id(c);
        v.check((A * B) * C == A * (B * C), "(g" + std::to_string(a) + " g" + std::to_string(b) +
                                                ") g" + std::to_string(c) + " differs");
      }
}
