#include "core/field/sh/sh_frame.h"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

#include "core/util/error.h"

namespace hexable::sh {

namespace {

// The 15 quartic monomials x^a y^b z^c, a + b + c = 4. Every map of the module is a fixed
// matrix between these, the band-4 coefficients and values at sample points, computed once by
// least squares on samples where the fit is exact (quartics on the sphere span bands 0, 2, 4).
struct Monomials {
  std::array<std::array<int, 3>, 15> exp{};
  std::array<double, 15> multinomial{};  // 4! / (a! b! c!)
  Monomials() {
    const int fact[5] = {1, 1, 2, 6, 24};
    int k = 0;
    for (int a = 4; a >= 0; --a)
      for (int b = 4 - a; b >= 0; --b, ++k) {
        exp[k] = {a, b, 4 - a - b};
        multinomial[k] = 24.0 / (fact[a] * fact[b] * fact[4 - a - b]);
      }
  }
};

double ipow(double x, int n) {
  double r = 1;
  for (int i = 0; i < n; ++i) r *= x;
  return r;
}

struct Tables {
  static constexpr int kSamples = 50;
  Monomials mono;
  std::array<Vec3, kSamples> samples{};
  Eigen::Matrix<double, 9, kSamples> band4;  // values at samples -> band-4 coefficients
  Eigen::Matrix<double, 9, 15> of_mono;      // monomial coefficients -> band-4 coefficients
  Eigen::Matrix<double, 15, 9> to_mono;      // band-4 coefficients -> homogeneous quartic
  double scale = 1;                          // makes |q(R)| = 1
  Coeffs q0;
  std::array<Mat9, 3> gen;
  double tnorm2 = 0;

  Tables() {
    // Fibonacci points: well spread, so the least-squares fits are well conditioned.
    const double golden = std::numbers::pi * (3 - std::sqrt(5.0));
    for (int k = 0; k < kSamples; ++k) {
      const double z = 1 - (2 * k + 1) / double(kSamples), r = std::sqrt(1 - z * z);
      samples[k] = {r * std::cos(golden * k), r * std::sin(golden * k), z};
    }
    Eigen::Matrix<double, kSamples, 15> fit, mono_at;
    Eigen::Matrix<double, kSamples, 9> y_at;
    for (int k = 0; k < kSamples; ++k) {
      const auto [x, y, z] = samples[k];
      const std::array<double, 9> yk = basis(samples[k]);
      const double low[6] = {1, x * y, y * z, x * z, x * x - y * y, 2 * z * z - x * x - y * y};
      for (int j = 0; j < 6; ++j) fit(k, j) = low[j];
      for (int j = 0; j < 9; ++j) fit(k, 6 + j) = y_at(k, j) = yk[j];
      for (int j = 0; j < 15; ++j) mono_at(k, j) = monomial(j, samples[k]);
    }
    const Eigen::Matrix<double, 15, kSamples> pinv = fit.completeOrthogonalDecomposition().pseudoInverse();
    band4 = pinv.bottomRows<9>();
    of_mono = band4 * mono_at;
    to_mono = mono_at.completeOrthogonalDecomposition().solve(y_at);
    scale = 1;
    q0 = raw_frame(Mat3d{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}});
    scale = 1 / q0.norm();
    q0 *= scale;
    for (int a = 0; a < 3; ++a) {
      Vec3 e = {0, 0, 0};
      e[a] = 1;
      for (int j = 0; j < 9; ++j) {
        // d/dt p_j(exp(-t [e]x) v) at t = 0 is grad p_j(v) . (v x e).
        Eigen::Matrix<double, kSamples, 1> d;
        for (int k = 0; k < kSamples; ++k) d(k) = dot(quartic_gradient(to_mono.col(j), samples[k]), cross(samples[k], e));
        gen[a].col(j) = band4 * d;
      }
    }
    tnorm2 = (gen[0] * q0).squaredNorm();
  }

  double monomial(int j, const Vec3& v) const {
    return ipow(v[0], mono.exp[j][0]) * ipow(v[1], mono.exp[j][1]) * ipow(v[2], mono.exp[j][2]);
  }
  double quartic(const Eigen::Matrix<double, 15, 1>& p, const Vec3& v) const {
    double s = 0;
    for (int j = 0; j < 15; ++j) s += p(j) * monomial(j, v);
    return s;
  }
  Vec3 quartic_gradient(const Eigen::Matrix<double, 15, 1>& p, const Vec3& v) const {
    Vec3 g = {0, 0, 0};
    for (int j = 0; j < 15; ++j)
      for (int a = 0; a < 3; ++a) {
        auto e = mono.exp[j];
        if (e[a] == 0) continue;
        const double c = e[a]--;
        g[a] += p(j) * c * ipow(v[0], e[0]) * ipow(v[1], e[1]) * ipow(v[2], e[2]);
      }
    return g;
  }
  // Band-4 coefficients of sum_i (r_i . v)^4, r_i the columns of r, times `scale`.
  Coeffs raw_frame(const Mat3d& r) const {
    Eigen::Matrix<double, 15, 1> c = Eigen::Matrix<double, 15, 1>::Zero();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 15; ++j)
        c(j) += mono.multinomial[j] * ipow(r[0][i], mono.exp[j][0]) * ipow(r[1][i], mono.exp[j][1]) *
                ipow(r[2][i], mono.exp[j][2]);
    return scale * (of_mono * c);
  }
};

const Tables& tables() {
  static const Tables t;
  return t;
}

}  // namespace

std::array<double, 9> basis(const Vec3& v) {
  const double x = v[0], y = v[1], z = v[2], pi = std::numbers::pi;
  const double x2 = x * x, y2 = y * y, z2 = z * z;
  return {0.75 * std::sqrt(35 / pi) * x * y * (x2 - y2),
          0.75 * std::sqrt(35 / (2 * pi)) * (3 * x2 - y2) * y * z,
          0.75 * std::sqrt(5 / pi) * x * y * (7 * z2 - 1),
          0.75 * std::sqrt(5 / (2 * pi)) * y * z * (7 * z2 - 3),
          3.0 / 16 * std::sqrt(1 / pi) * (35 * z2 * z2 - 30 * z2 + 3),
          0.75 * std::sqrt(5 / (2 * pi)) * x * z * (7 * z2 - 3),
          3.0 / 8 * std::sqrt(5 / pi) * (x2 - y2) * (7 * z2 - 1),
          0.75 * std::sqrt(35 / (2 * pi)) * (x2 - 3 * y2) * x * z,
          3.0 / 16 * std::sqrt(35 / pi) * (x2 * (x2 - 3 * y2) - y2 * (3 * x2 - y2))};
}

const Coeffs& reference() { return tables().q0; }
const Mat9& generator(int axis) { return tables().gen.at(axis); }
double tangent_norm2() { return tables().tnorm2; }

Coeffs frame_coeffs(const Quat& r) { return tables().raw_frame(quat_to_matrix(r)); }

Coeffs rotate(const Quat& r, const Coeffs& q) {
  const Tables& t = tables();
  const Eigen::Matrix<double, 15, 1> p = t.to_mono * q;
  const Mat3d m = quat_to_matrix(r);
  Eigen::Matrix<double, Tables::kSamples, 1> vals;
  for (int k = 0; k < Tables::kSamples; ++k) {
    const Vec3& v = t.samples[k];
    const Vec3 u = {m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2], m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2],
                    m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2]};  // R^T v
    vals(k) = t.quartic(p, u);
  }
  return t.band4 * vals;
}

double frame_distance2(const Quat& r, const Quat& s) {
  const Mat3d a = quat_to_matrix(r), b = quat_to_matrix(s);
  double sum = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double p = b[0][i] * a[0][j] + b[1][i] * a[1][j] + b[2][i] * a[2][j];  // (S^T R)_ij
      sum += p * p * p * p;
    }
  return 5.0 / 3.0 * (3 - sum);
}

AxisFrames axis_frames(const Vec3& n) {
  // About the z axis f_R keeps its m = 0 part and turns its m = +-4 part by 4t, so three angles
  // give the circle exactly: q(0) = fixed + u, q(pi/8) = fixed + w, q(pi/4) = fixed - u.
  static const std::array<Coeffs, 3> ref = [] {
    const Coeffs a = frame_coeffs(axis_angle_quat({0, 0, 1}, 0));
    const Coeffs b = frame_coeffs(axis_angle_quat({0, 0, 1}, std::numbers::pi / 8));
    const Coeffs c = frame_coeffs(axis_angle_quat({0, 0, 1}, std::numbers::pi / 4));
    const Coeffs fixed = (a + c) / 2;
    return std::array<Coeffs, 3>{fixed, (a - c) / 2, b - fixed};
  }();
  AxisFrames out;
  out.base = shortest_arc({0, 0, 1}, n);
  out.fixed = rotate(out.base, ref[0]);
  out.u = rotate(out.base, ref[1]);
  out.w = rotate(out.base, ref[2]);
  return out;
}

Quat axis_frame(const AxisFrames& a, double t) { return quat_mul(a.base, axis_angle_quat({0, 0, 1}, t)); }

double nearest_axis_angle(const AxisFrames& a, const Coeffs& q) { return std::atan2(q.dot(a.w), q.dot(a.u)) / 4; }

Projection project(const Coeffs& q, std::span<const Quat> seeds) {
  const double len = q.norm();
  if (!(len > 0) || !std::isfinite(len)) throw Error("sh::project: zero or non-finite coefficients");
  if (seeds.empty()) throw Error("sh::project: no seed");
  const Coeffs qn = q / len;
  const Coeffs w[3] = {generator(0).transpose() * qn, generator(1).transpose() * qn, generator(2).transpose() * qn};
  const double c = tangent_norm2();
  Projection best;
  best.dot = -2;
  for (const Quat& seed : seeds) {
    Quat r = quat_normalised(seed);
    Coeffs qr = frame_coeffs(r);
    double d = qn.dot(qr);
    int it = 0;
    for (; it < 100; ++it) {
      const Vec3 g = {w[0].dot(qr) / c, w[1].dot(qr) / c, w[2].dot(qr) / c};
      const double gl = norm(g);
      if (gl < 1e-10) break;
      bool ascended = false;
      for (double step = 1; step > 1e-6; step /= 2) {
        const Quat r2 = quat_normalised(quat_mul(axis_angle_quat({g[0] / gl, g[1] / gl, g[2] / gl}, step * gl), r));
        const Coeffs q2 = frame_coeffs(r2);
        const double d2 = qn.dot(q2);
        if (d2 >= d) {
          ascended = d2 > d;
          r = r2, qr = q2, d = d2;
          break;
        }
      }
      if (!ascended) break;
    }
    best.iterations += it;
    if (d > best.dot) best.frame = r, best.dot = d;
  }
  return best;
}

}  // namespace hexable::sh
