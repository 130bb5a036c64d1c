// Fuzz target: closest() on arbitrary bytes read as a quaternion (first byte even) or a 3x3
// matrix (odd). Either hexable::Error is thrown, or an element g is returned, and then:
//  - g is optimal: no element scores higher (trace(h^T M) for matrices, |<q, q(h)>| for
//    quaternions, recomputed here), up to rounding;
//  - closest is equivariant under the group on both sides, closest(h x) = h closest(x) and
//    closest(x h) = closest(x) h, wherever the best score leads the second best by more than
//    rounding. On exact ties it is not (ties go to the smallest id), but the element returned
//    for h x is still optimal for h x, which the first check covers.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/group/octahedral.h"
#include "core/util/error.h"
#include "fuzz/fuzz_check.h"

namespace {

using namespace hexable;

double score(Oct g, const Mat3d& m) {
  double s = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s += g.matrix()[i][j] * m[i][j];
  return s;
}

double score(Oct g, const Quat& q) { return std::abs(quat_dot(q, g.quaternion())); }

// h M and M h: signed permutations of the entries, so exact.
Mat3d times(Oct h, const Mat3d& m) {
  Mat3d r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i][j] += h.matrix()[i][k] * m[k][j];
  return r;
}
Mat3d times(const Mat3d& m, Oct h) {
  Mat3d r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i][j] += m[i][k] * h.matrix()[k][j];
  return r;
}
Quat times(Oct h, const Quat& q) { return quat_mul(h.quaternion(), q); }
Quat times(const Quat& q, Oct h) { return quat_mul(q, h.quaternion()); }

// Checks optimality of closest(x) and, away from ties, its equivariance; `scale` bounds the
// size of the scores, so that 1e-9 * scale exceeds their rounding (and 1e-300 that of
// subnormal entries).
template <class X>
void check(const X& x, double scale) {
  const Oct g = closest(x);
  fuzz::require(g.id() >= 0 && g.id() < Oct::order, "closest returned an id out of range");
  const double tol = 1e-9 * scale + 1e-300;
  const double best = score(g, x);
  double second = -INFINITY;
  for (int i = 0; i < Oct::order; ++i) {
    const Oct h = Oct::from_id(i);
    fuzz::require(score(h, x) <= best + tol, "closest did not return the best element");
    if (h != g) second = std::max(second, score(h, x));
  }
  if (!(best - second > 2 * tol) || !std::isfinite(best)) return;
  for (int i = 0; i < Oct::order; ++i) {
    const Oct h = Oct::from_id(i);
    fuzz::require(closest(times(h, x)) == h * g, "closest(h x) is not h closest(x)");
    fuzz::require(closest(times(x, h)) == g * h, "closest(x h) is not closest(x) h");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const bool matrix = data[0] & 1;
  double v[9] = {};
  std::memcpy(v, data + 1, std::min(size - 1, sizeof v));
  double scale = 0;
  for (int i = 0; i < (matrix ? 9 : 4); ++i) scale = std::max(scale, std::abs(v[i]));
  try {
    if (matrix) {
      Mat3d m;
      for (int i = 0; i < 9; ++i) m[i / 3][i % 3] = v[i];
      check(m, 3 * scale);
    } else {
      check(Quat{v[0], v[1], v[2], v[3]}, 2 * scale);
    }
  } catch (const Error&) {
  }
  return 0;
}
