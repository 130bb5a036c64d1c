// Property tests of the closest-element routine (rapidcheck; seeds fixed by RC_PARAMS in CI).
// Rotations come in two classes drawn uniformly: integer 4-vectors over the whole range
// (gen::resize holds rapidcheck's size at its nominal 100, so early cases are not all near a
// few lattice points), and 4-vectors with entries in -2..2, where often several elements of the
// group are equally close (ties). closest() must pick one of the nearest elements (found here by
// brute force over the 24 lifts); off ties it is right equivariant. On a tie no choice can be
// both deterministic and equivariant under rounding, so there the choice for q g is only
// checked to be among the nearest.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "core/group/octahedral.h"

using hexable::Oct;
using hexable::Quat;

namespace {
enum RotationClass { kUniform, kLattice, kClasses };

// A random unit quaternion from four integers in -bound..bound; rapidcheck shrinks integers well.
rc::Gen<Quat> genRotation(int bound = 100000) {
  return rc::gen::map(
      rc::gen::suchThat(rc::gen::resize(100, rc::gen::container<std::vector<int>>(4, rc::gen::inRange(-bound, bound + 1))),
                        [](const std::vector<int>& v) {
                          return v[0] != 0 || v[1] != 0 || v[2] != 0 || v[3] != 0;
                        }),
      [](const std::vector<int>& v) {
        const double n = std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] +
                                   double(v[2]) * v[2] + double(v[3]) * v[3]);
        return Quat{v[0] / n, v[1] / n, v[2] / n, v[3] / n};
      });
}
// The class first, then a rotation of it.
Quat drawRotation(std::array<int, kClasses>& per_class) {
  const RotationClass c = *rc::gen::element(kUniform, kLattice);
  RC_TAG(c == kUniform ? "uniform" : "lattice");
  ++per_class[c];
  return *genRotation(c == kUniform ? 100000 : 2);
}
rc::Gen<Oct> genElement() {
  return rc::gen::map(rc::gen::inRange(0, Oct::order), [](int i) { return Oct::from_id(i); });
}
// The ids of the elements whose lifts are nearest to q: |<q, g>| within 1e-9 of the largest.
std::vector<int> nearest(const Quat& q) {
  double best = 0;
  for (int i = 0; i < Oct::order; ++i) best = std::max(best, std::abs(hexable::quat_dot(q, Oct::from_id(i).quaternion())));
  std::vector<int> out;
  for (int i = 0; i < Oct::order; ++i)
    if (std::abs(hexable::quat_dot(q, Oct::from_id(i).quaternion())) > best - 1e-9) out.push_back(i);
  return out;
}
bool among(const std::vector<int>& ids, const Oct& g) { return std::find(ids.begin(), ids.end(), g.id()) != ids.end(); }
hexable::Mat3d times(const hexable::Mat3d& r, const hexable::Mat3i& g) {
  hexable::Mat3d m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) m[i][j] += r[i][k] * g[k][j];
  return m;
}
}  // namespace

// Floors: each class in at least a third of the cases (a half expected), ties in a twentieth.
TEST(ClosestProperty, Closest_is_nearest_and_right_equivariant_off_ties) {
  std::array<int, kClasses> per_class{};
  int ties = 0;
  const bool ok = rc::check("closest is nearest and right equivariant off ties", [&] {
    const Quat q = drawRotation(per_class);
    const Oct g = *genElement();
    const auto r = hexable::quat_to_matrix(q);
    const Quat qg = hexable::quat_mul(q, g.quaternion());
    const std::vector<int> near = nearest(q), near_g = nearest(qg);
    RC_ASSERT(near.size() == near_g.size());
    RC_ASSERT(among(near, hexable::closest(q)));
    RC_ASSERT(among(near, hexable::closest(r)));
    RC_ASSERT(among(near_g, hexable::closest(qg)));
    RC_ASSERT(among(near_g, hexable::closest(times(r, g.matrix()))));
    const bool tie = near.size() > 1;
    RC_TAG(tie ? "tie" : "unique");
    ties += tie;
    if (tie) return;
    RC_ASSERT(hexable::closest(times(r, g.matrix())) == hexable::closest(r) * g);
    RC_ASSERT(hexable::closest(qg) == hexable::closest(q) * g);
    RC_ASSERT(hexable::closest(r) == hexable::closest(q));
  });
  EXPECT_TRUE(ok);
  const int cases = per_class[kUniform] + per_class[kLattice];
  EXPECT_GE(3 * per_class[kUniform], cases);
  EXPECT_GE(3 * per_class[kLattice], cases);
  EXPECT_GE(20 * ties, cases);
  std::printf("closest: %d uniform, %d lattice, %d ties\n", per_class[kUniform], per_class[kLattice], ties);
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
