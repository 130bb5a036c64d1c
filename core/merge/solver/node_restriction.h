// A node constraint (eqs. 5.7-5.9) on a subset of its elements, as both searches restrict with it:
// the elements whose dual paths are determined, together with those whose one open unknown (a
// matching or a patch) is the same, are implied by the constraint, so that unknown takes only the
// values that satisfy them (the decidable corners and patches of Algorithm 4).
#pragma once
#include <algorithm>
#include <bit>
#include <cstdint>

#include "core/merge/problem/merge_problem.h"

namespace hexable::merge_solver {

// True if one g in Oct maps the targets of the elements in `subset` onto their transported axes;
// `mat` looks the matchings up by half-face.
template <class F>
bool node_holds(const NodeConstraint& c, const F& mat, std::uint32_t subset = ~0u) {
  Dir moved[16];
  const std::size_t n = std::min<std::size_t>(c.elements.size(), 16);
  for (std::size_t i = 0; i < n; ++i) {
    if (!((subset >> i) & 1u)) continue;
    Oct r;
    for (int h : c.elements[i].path) r = mat(h) * r;
    moved[i] = r.apply(c.elements[i].axis);
  }
  for (int id = 0; id < Oct::order; ++id) {
    const Oct g = Oct::from_id(id);
    bool ok = true;
    for (std::size_t i = 0; ok && i < n; ++i) ok = !((subset >> i) & 1u) || g.apply(c.elements[i].target) == moved[i];
    if (ok) return true;
  }
  return false;
}

// The elements of a node constraint that restrict the unknown element i waits for (owner[j]: the
// one undetermined matching or patch on element j's path, -1 if none): those of `known` and every
// element with the same owner; 0 unless i is the first of them and they are at least two (one
// element alone holds for some rotation).
inline std::uint32_t node_subset(const int* owner, int n, int i, std::uint32_t known) {
  std::uint32_t subset = known;
  for (int j = 0; j < n; ++j)
    if (owner[j] == owner[i]) {
      if (j < i) return 0;
      subset |= 1u << j;
    }
  return std::popcount(subset) < 2 ? 0 : subset;
}

}  // namespace hexable::merge_solver
