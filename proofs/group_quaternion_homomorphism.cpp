// The quaternion lifts multiply like the matrices, up to the sign of the double cover.
#include <cmath>

#include "core/group/octahedral.h"
#include "proofs/harness/claim.h"

HEXABLE_CLAIM(group_quaternion_homomorphism,
              "q(a) q(b) = +-q(ab) for all 24^2 pairs, the sign given by lift_sign; q(g) maps to "
              "the matrix of g",
              "thesis 4.2 and 5.1.4 (double cover)", false) {
  using hexable::Oct;
  for (int a = 0; a < 24; ++a) {
    const Oct A = Oct::from_id(a);
    const auto m = hexable::quat_to_matrix(A.quaternion());
    double err = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) err = std::max(err, std::abs(m[i][j] - A.matrix()[i][j]));
    v.check(err < 1e-12, A.name() + ": quaternion and matrix disagree");
    for (int b = 0; b < 24; ++b) {
      const Oct B = Oct::from_id(b);
      const auto q = hexable::quat_mul(A.quaternion(), B.quaternion());
      const int s = hexable::lift_sign(A, B);
      double d = 0;
      for (int k = 0; k < 4; ++k) d = std::max(d, std::abs(q[k] - s * (A * B).quaternion()[k]));
      v.check(d < 1e-12, A.name() + " " + B.name() + ": quaternion product is not +-q(ab)");
    }
  }
}
