// Property tests of the closest-element routine (rapidcheck; seeds fixed by RC_PARAMS in CI).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "core/group/octahedral.h"

using hexable::Oct;
using hexable::Quat;

namespace {
// A random unit quaternion from four integers; rapidcheck shrinks integers well.
rc::Gen<Quat> genRotation() {
  return rc::gen::map(
      rc::gen::suchThat(rc::gen::container<std::vector<int>>(4, rc::gen::inRange(-100000, 100001)),
                        [](const std::vector<int>& v) {
                          return v[0] != 0 || v[1] != 0 || v[2] != 0 || v[3] != 0;
                        }),
      [](const std::vector<int>& v) {
        const double n = std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] +
                                   double(v[2]) * v[2] + double(v[3]) * v[3]);
        return Quat{v[0] / n, v[1] / n, v[2] / n, v[3] / n};
      });
}
rc::Gen<Oct> genElement() {
  return rc::gen::map(rc::gen::inRange(0, Oct::order), [](int i) { return Oct::from_id(i); });
}
hexable::Mat3d times(const hexable::Mat3d& r, const hexable::Mat3i& g) {
  hexable::Mat3d m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) m[i][j] += r[i][k] * g[k][j];
  return m;
}
}  // namespace

RC_GTEST_PROP(ClosestProperty, Closest_of_matrix_is_right_equivariant, ()) {
  const Quat q = *genRotation();
  const Oct g = *genElement();
  const auto r = hexable::quat_to_matrix(q);
  RC_ASSERT(hexable::closest(times(r, g.matrix())) == hexable::closest(r) * g);
}

RC_GTEST_PROP(ClosestProperty, Closest_of_quaternion_is_right_equivariant, ()) {
  const Quat q = *genRotation();
  const Oct g = *genElement();
  RC_ASSERT(hexable::closest(hexable::quat_mul(q, g.quaternion())) == hexable::closest(q) * g);
}

RC_GTEST_PROP(ClosestProperty, Closest_of_matrix_and_quaternion_agree, ()) {
  const Quat q = *genRotation();
  RC_ASSERT(hexable::closest(hexable::quat_to_matrix(q)) == hexable::closest(q));
}

RC_GTEST_PROP(ClosestProperty, Small_perturbation_maps_back_to_the_element, ()) {
  const Oct g = *genElement();
  // Distinct elements are >= 90 degrees apart, so anything within 45 degrees is closest to g.
  const int tenth_deg = *rc::gen::inRange(0, 440);
  const Quat axis = *genRotation();
  const double n = std::sqrt(axis[1] * axis[1] + axis[2] * axis[2] + axis[3] * axis[3]);
  RC_PRE(n > 1e-6);
  const double half = tenth_deg * M_PI / 3600.0;
  const Quat eps{std::cos(half), std::sin(half) * axis[1] / n, std::sin(half) * axis[2] / n,
                 std::sin(half) * axis[3] / n};
  const Quat perturbed = hexable::quat_mul(g.quaternion(), eps);
  RC_ASSERT(hexable::closest(perturbed) == g);
  RC_ASSERT(hexable::closest(hexable::quat_to_matrix(perturbed)) == g);
  const Quat scaled{3 * perturbed[0], 3 * perturbed[1], 3 * perturbed[2], 3 * perturbed[3]};
  RC_ASSERT(hexable::closest(scaled) == g);  // non-unit input is normalised
}
