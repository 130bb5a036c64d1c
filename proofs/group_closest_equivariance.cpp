// closest() is right-equivariant, closest(R g) = closest(R) g, so matchings derived from frames
// do not depend on which of the 24 equivalent quaternions represents a frame (thesis 4.2).
#include <set>

#include "core/group/octahedral.h"
#include "core/util/random.h"
#include "proofs/harness/claim.h"

HEXABLE_CLAIM(group_closest_equivariance,
              "closest(R g) = closest(R) g and closest(q) = closest(matrix(q)) for 2000 uniform "
              "random rotations R and all 24 g",
              "thesis 4.2 (matchings from frames)", true) {
  using hexable::Oct;
  hexable::Rng rng(ctx.seed);
  std::set<int> reached;
  for (int s = 0; s < 2000; ++s) {
    const auto q = hexable::random_unit_quaternion(rng);
    const auto r = hexable::quat_to_matrix(q);
    const Oct c = hexable::closest(r);
    reached.insert(c.id());
    v.check(hexable::closest(q) == c, "sample " + std::to_string(s) + ": matrix and quaternion disagree");
    for (int i = 0; i < 24; ++i) {
      const Oct g = Oct::from_id(i);
      hexable::Mat3d rg{};
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          for (int k = 0; k < 3; ++k) rg[a][b] += r[a][k] * g.matrix()[k][b];
      v.check(hexable::closest(rg) == c * g,
              "sample " + std::to_string(s) + ", " + g.name() + ": not equivariant");
    }
  }
  // The samples must reach every closest element, so each of the 24 cells of the rotation group
  // is exercised (2000 uniform samples miss one with probability below 1e-30).
  v.floor(static_cast<std::int64_t>(reached.size()), 24, "of the 24 elements reached as closest(R)");
}
