#include "core/group/octahedral.h"

#include <algorithm>
#include <cmath>

#include "core/util/error.h"

namespace hexable {
namespace {

struct Generator {
  std::array<int, 3> axis;
  int angle_deg;
  OctClass cls;
};

// The numbering of docs/group.md: identity; rotations about x, y, z by +90, 180, -90;
// +-120 about the four cube diagonals; 180 about the six edge (face-diagonal) axes.
constexpr std::array<Generator, 24> kGenerators = {{
    {{0, 0, 0}, 0, OctClass::identity},
    {{1, 0, 0}, 90, OctClass::face90},     {{1, 0, 0}, 180, OctClass::face180},
    {{-1, 0, 0}, 90, OctClass::face90},    {{0, 1, 0}, 90, OctClass::face90},
    {{0, 1, 0}, 180, OctClass::face180},   {{0, -1, 0}, 90, OctClass::face90},
    {{0, 0, 1}, 90, OctClass::face90},     {{0, 0, 1}, 180, OctClass::face180},
    {{0, 0, -1}, 90, OctClass::face90},
    {{1, 1, 1}, 120, OctClass::vertex120}, {{-1, -1, -1}, 120, OctClass::vertex120},
    {{-1, 1, 1}, 120, OctClass::vertex120}, {{1, -1, -1}, 120, OctClass::vertex120},
    {{1, -1, 1}, 120, OctClass::vertex120}, {{-1, 1, -1}, 120, OctClass::vertex120},
    {{1, 1, -1}, 120, OctClass::vertex120}, {{-1, -1, 1}, 120, OctClass::vertex120},
    {{1, 1, 0}, 180, OctClass::edge180},   {{1, -1, 0}, 180, OctClass::edge180},
    {{1, 0, 1}, 180, OctClass::edge180},   {{1, 0, -1}, 180, OctClass::edge180},
    {{0, 1, 1}, 180, OctClass::edge180},   {{0, 1, -1}, 180, OctClass::edge180},
}};

constexpr double kHalfSqrt2 = 0.70710678118654752440;  // cos 45 = sin 45

constexpr Mat3i cross_matrix(const std::array<int, 3>& n) {
  return {{{0, -n[2], n[1]}, {n[2], 0, -n[0]}, {-n[1], n[0], 0}}};
}

// The tables are computed at compile time, exactly: every matrix entry is an integer and every
// quaternion component is 0, +-1/2, +-sqrt(2)/2 or +-1 (Rodrigues' formula specialised to the
// angles 90, 180 and 120 degrees about integer axes of squared length 1, 2 and 3).
struct Tables {
  std::array<Mat3i, 24> matrix{};
  std::array<Quat, 24> quat{};
  std::array<std::array<std::uint8_t, 24>, 24> product{};
  std::array<std::array<std::int8_t, 24>, 24> lift{};
  std::array<std::uint8_t, 24> inverse{};
  std::array<std::array<std::uint8_t, 6>, 24> action{};

  constexpr Tables() {
    for (int g = 0; g < 24; ++g) {
      const auto& n = kGenerators[g].axis;
      const int len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
      const Mat3i k = cross_matrix(n);
      Mat3i& m = matrix[g];
      Quat& q = quat[g];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          const int id = i == j, nn = n[i] * n[j];
          switch (kGenerators[g].angle_deg) {
            case 0: m[i][j] = id; break;
            case 90: m[i][j] = k[i][j] + nn; break;               // cos 0, sin 1, |n| = 1
            case 180: m[i][j] = 2 * nn / len2 - id; break;       // 2 n n^T / |n|^2 - I
            default: m[i][j] = (k[i][j] + nn - id) / 2; break;   // 120: (-I + [n]x + n n^T)/2
          }
        }
      const double c = kGenerators[g].angle_deg == 0    ? 1.0
                       : kGenerators[g].angle_deg == 90 ? kHalfSqrt2
                       : kGenerators[g].angle_deg == 120 ? 0.5
                                                         : 0.0;  // cos of half the angle
      const int angle = kGenerators[g].angle_deg;
      const double s = angle == 0    ? 0.0
                       : angle == 90 ? kHalfSqrt2
                       : angle == 120 ? 0.5                        // sin 60 / |n| = sqrt 3 / 2 / sqrt 3
                       : len2 == 1    ? 1.0                        // 180 about a frame axis
                                      : kHalfSqrt2;                // 180 about an edge axis, |n| = sqrt 2
      q = {c, s * n[0], s * n[1], s * n[2]};
    }
    // A rotation is determined by the images of +x, +y, +z: composing those images gives
    // products cheaply enough for compile-time evaluation (clang's step limit included).
    std::array<std::int8_t, 216> by_images{};
    for (auto& v : by_images) v = -1;
    for (int a = 0; a < 24; ++a) {
      for (int d = 0; d < 6; ++d) {
        const int axis = d / 2, sign = d % 2 == 0 ? 1 : -1;
        for (int i = 0; i < 3; ++i)
          if (matrix[a][i][axis] != 0)
            action[a][d] = static_cast<std::uint8_t>(make_dir(i, sign * matrix[a][i][axis]));
      }
      by_images[36 * action[a][0] + 6 * action[a][2] + action[a][4]] = static_cast<std::int8_t>(a);
    }
    for (int a = 0; a < 24; ++a)
      for (int b = 0; b < 24; ++b) {
        int images[3];
        for (int k = 0; k < 3; ++k) images[k] = action[a][action[b][2 * k]];
        const int c = by_images[36 * images[0] + 6 * images[1] + images[2]];
        product[a][b] = static_cast<std::uint8_t>(c);
        const Quat qab = quat_mul(quat[a], quat[b]);
        double dot = 0;
        for (int k = 0; k < 4; ++k) dot += qab[k] * quat[c][k];
        lift[a][b] = dot > 0 ? 1 : -1;
        if (c == 0) inverse[a] = static_cast<std::uint8_t>(b);
      }
  }
};

constexpr Tables kTables{};  // constexpr, not just constinit: kOctProduct below copies from it
constexpr const Tables& tables() { return kTables; }

}  // namespace

namespace detail {
constinit const std::array<std::array<std::uint8_t, 24>, 24> kOctProduct = kTables.product;
constinit const std::array<std::uint8_t, 24> kOctInverse = kTables.inverse;
}  // namespace detail

const char* dir_name(Dir d) {
  static const char* names[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
  return names[static_cast<int>(d)];
}

const char* class_name(OctClass c) {
  static const char* names[] = {"identity", "face90", "face180", "vertex120", "edge180"};
  return names[static_cast<int>(c)];
}

void detail::throw_bad_oct_id(int id) {
  throw Error("octahedral element id " + std::to_string(id) + " out of range 0..23");
}

Oct Oct::rot(int axis, int quarter_turns) {
  if (axis < 0 || axis > 2)
    throw Error("rot: frame axis " + std::to_string(axis) + " is not 0 (x), 1 (y) or 2 (z)");
  const int q = ((quarter_turns % 4) + 4) % 4;
  return q == 0 ? Oct() : Oct(static_cast<std::uint8_t>(1 + 3 * axis + (q - 1)));
}

const Mat3i& Oct::matrix() const { return tables().matrix[id_]; }
const Quat& Oct::quaternion() const { return tables().quat[id_]; }
OctClass Oct::cls() const { return kGenerators[id_].cls; }
const std::array<int, 3>& Oct::axis() const { return kGenerators[id_].axis; }
int Oct::angle_deg() const { return kGenerators[id_].angle_deg; }

int Oct::frame_axis() const {
  if (!admissible()) throw Error("frame_axis: " + name() + " is compound, not about a frame axis");
  return id_ == 0 ? -1 : (id_ - 1) / 3;
}

int Oct::quarter_turns() const {
  if (!admissible()) throw Error("quarter_turns: " + name() + " is compound");
  static constexpr int turns[] = {1, 2, -1};
  return id_ == 0 ? 0 : turns[(id_ - 1) % 3];
}

Dir Oct::apply(Dir d) const { return static_cast<Dir>(tables().action[id_][static_cast<int>(d)]); }

int lift_sign(Oct a, Oct b) { return tables().lift[a.id()][b.id()]; }

Oct map_axes(Dir a0, Dir b0) {
  for (int id = 0; id < Oct::order; ++id)
    if (Oct::from_id(id).apply(a0) == b0) return Oct::from_id(id);
  throw Error("internal: no rotation maps the given axis");  // every axis reaches every axis
}

Oct map_axes(Dir a0, Dir b0, Dir a1, Dir b1) {
  for (int id = 0; id < Oct::order; ++id) {
    const Oct g = Oct::from_id(id);
    if (g.apply(a0) == b0 && g.apply(a1) == b1) return g;
  }
  throw Error(std::string("map_axes: no rotation takes ") + dir_name(a0) + ", " + dir_name(a1) + " to " +
              dir_name(b0) + ", " + dir_name(b1));
}

int lift_sign_of_product(std::span<const Oct> factors) {
  // Fold from the right: q(f_i) * (s q(P)) = s * lift(f_i, P) q(f_i P).
  int sign = 1;
  Oct p;
  for (auto it = factors.rbegin(); it != factors.rend(); ++it) {
    sign *= lift_sign(*it, p);
    p = *it * p;
  }
  return sign;
}

Oct closest(const Mat3d& m) {
  for (const auto& row : m)
    for (double v : row)
      if (!std::isfinite(v)) throw Error("closest: matrix has a non-finite entry (NaN or inf)");
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  if (!(det > 0)) throw Error("closest: matrix is not a rotation (determinant <= 0)");
  const auto& t = tables();
  int best = 0;
  double best_score = -INFINITY;
  for (int g = 0; g < 24; ++g) {
    double score = 0;  // trace(g^T m): g has one entry +-1 per row
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (t.matrix[g][i][j] != 0) score += t.matrix[g][i][j] * m[i][j];
    if (score > best_score) best_score = score, best = g;
  }
  return Oct::from_id(best);
}

Oct closest(const Quat& q) {
  double scale = 0;
  for (double v : q) {
    if (!std::isfinite(v)) throw Error("closest: quaternion has a non-finite entry (NaN or inf)");
    scale = std::max(scale, std::abs(v));
  }
  if (scale == 0) throw Error("closest: quaternion is zero, not a rotation");
  const auto& t = tables();
  int best = 0;
  double best_score = -INFINITY;
  for (int g = 0; g < 24; ++g) {
    double dot = 0;  // |<q, q(g)>|, scale-free: the normalisation does not change the argmax
    for (int k = 0; k < 4; ++k) dot += (q[k] / scale) * t.quat[g][k];
    if (std::abs(dot) > best_score) best_score = std::abs(dot), best = g;
  }
  return Oct::from_id(best);
}

}  // namespace hexable
