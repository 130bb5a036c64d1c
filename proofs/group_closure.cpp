// Closure: the product of any two of the 24 signed permutation matrices of det +1 is again one
// of them, and the product table says which (thesis 4.2).
#include "core/group/octahedral.h"
#include "proofs/harness/claim.h"

HEXABLE_CLAIM(group_closure, "The 24 rotations of the cube are closed under products (24^2 pairs)",
              "thesis 4.2", false) {
  using hexable::Oct;
  for (int a = 0; a < 24; ++a)
    for (int b = 0; b < 24; ++b) {
      const auto& A = Oct::from_id(a).matrix();
      const auto& B = Oct::from_id(b).matrix();
      hexable::Mat3i ab{};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          for (int k = 0; k < 3; ++k) ab[i][j] += A[i][k] * B[k][j];
      v.check((Oct::from_id(a) * Oct::from_id(b)).matrix() == ab,
              "g" + std::to_string(a) + " * g" + std::to_string(b) + " disagrees with the matrix product");
    }
}
