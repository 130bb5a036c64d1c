// A small exact rational (64-bit numerator and denominator, always reduced, denominator > 0),
// enough for the Hopf-Poincare sums of thesis 2.1.4 whose terms have denominators 4 and 8.
// Overflow throws hexable::Error instead of wrapping.
#pragma once
#include <cstdint>
#include <numeric>
#include <string>

#include "core/util/error.h"

namespace hexable {

class Rational {
 public:
  constexpr Rational() = default;
  Rational(std::int64_t n) : num_(n) {}  // NOLINT: integers convert implicitly
  Rational(std::int64_t n, std::int64_t d) { set(n, d); }

  std::int64_t num() const { return num_; }
  std::int64_t den() const { return den_; }
  bool is_zero() const { return num_ == 0; }

  friend Rational operator+(Rational a, Rational b) {
    // Over a common reduced denominator so that sums of eighths stay small.
    const std::int64_t g = std::gcd(a.den_, b.den_);
    return from_wide(static_cast<__int128>(a.num_) * (b.den_ / g) + static_cast<__int128>(b.num_) * (a.den_ / g),
                     static_cast<__int128>(a.den_) * (b.den_ / g));
  }
  friend Rational operator-(Rational a) { return from_wide(-static_cast<__int128>(a.num_), a.den_); }
  friend Rational operator-(Rational a, Rational b) { return a + (-b); }
  friend Rational operator*(Rational a, Rational b) {
    return from_wide(static_cast<__int128>(a.num_) * b.num_, static_cast<__int128>(a.den_) * b.den_);
  }
  Rational& operator+=(Rational b) { return *this = *this + b; }
  Rational& operator-=(Rational b) { return *this = *this - b; }
  friend bool operator==(Rational a, Rational b) { return a.num_ == b.num_ && a.den_ == b.den_; }
  friend bool operator<(Rational a, Rational b) {
    return static_cast<__int128>(a.num_) * b.den_ < static_cast<__int128>(b.num_) * a.den_;
  }

  // "0", "2", "-3/8".
  std::string str() const { return den_ == 1 ? std::to_string(num_) : std::to_string(num_) + "/" + std::to_string(den_); }

 private:
  void set(__int128 n, __int128 d) {
    if (d == 0) throw Error("rational with zero denominator");
    if (d < 0) n = -n, d = -d;
    __int128 a = n < 0 ? -n : n, b = d;
    while (b != 0) {
      const __int128 t = a % b;
      a = b;
      b = t;
    }
    if (a > 1) n /= a, d /= a;
    constexpr __int128 kMax = INT64_MAX;
    if (n > kMax || -n > kMax || d > kMax) throw Error("rational arithmetic overflow");
    num_ = static_cast<std::int64_t>(n);
    den_ = static_cast<std::int64_t>(d);
  }
  static Rational from_wide(__int128 n, __int128 d) {
    Rational r;
    r.set(n, d);
    return r;
  }

  std::int64_t num_ = 0, den_ = 1;
};

}  // namespace hexable
