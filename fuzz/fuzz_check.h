// The explicit checks of the fuzz targets: a property that fails prints what failed and aborts,
// which libFuzzer records as a crash and the corpus replay reports (assert would vanish in
// Release builds), and the comparisons that say "read back unchanged".
#pragma once
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace hexable::fuzz {

[[noreturn]] inline void fail(const char* what, const char* detail = "") {
  std::fprintf(stderr, "fuzz check failed: %s%s%s\n", what, *detail ? ": " : "", detail);
  std::abort();
}

inline void require(bool ok, const char* what) {
  if (!ok) fail(what);
}

// Equal doubles, with NaN equal to NaN: the readers accept "nan", and a written NaN reads back
// as a NaN (the writers print 17 significant digits, so every finite value reads back exactly).
inline bool same_real(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }
inline bool same_reals(double a, double b) { return same_real(a, b); }

template <std::size_t N>
bool same_reals(const std::array<double, N>& a, const std::array<double, N>& b) {
  for (std::size_t i = 0; i < N; ++i)
    if (!same_real(a[i], b[i])) return false;
  return true;
}

template <class T>
bool same_reals(const std::vector<T>& a, const std::vector<T>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!same_reals(a[i], b[i])) return false;
  return true;
}

}  // namespace hexable::fuzz
