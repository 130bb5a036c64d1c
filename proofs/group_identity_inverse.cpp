#include "core/group/octahedral.h"
#include "proofs/harness/claim.h"

HEXABLE_CLAIM(group_identity_inverse,
              "g0 is a two-sided identity and every element has a two-sided inverse (24 elements)",
              "thesis 4.2", false) {
  using hexable::Oct;
  for (int i = 0; i < 24; ++i) {
    const Oct g = Oct::from_id(i);
    v.check(g * Oct::identity() == g && Oct::identity() * g == g, g.name() + ": identity fails");
    v.check((g * g.inverse()).is_identity() && (g.inverse() * g).is_identity(),
            g.name() + ": inverse fails");
  }
}
