// Seeded randomness that reproduces bit for bit on every platform and thread count
// (std:: distributions do not promise that). Every random input in hexable comes from here.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>

namespace hexable {

// SplitMix64: small, fast, and a good enough generator for tests and sampling.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }  // [0, n)
  // A seed for an independent stream (e.g. per mesh or per thread chunk).
  std::uint64_t fork() { return next() ^ 0xD1B54A32D192ED03ull; }

 private:
  std::uint64_t state_;
};

// A uniformly distributed unit quaternion [w, x, y, z] (Shoemake's subgroup algorithm).
inline std::array<double, 4> random_unit_quaternion(Rng& rng) {
  const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  const double t2 = 2 * M_PI * u2, t3 = 2 * M_PI * u3;
  return {b * std::cos(t3), a * std::sin(t2), a * std::cos(t2), b * std::sin(t3)};
}

}  // namespace hexable
