// Points and vectors in R^3 as plain arrays, and the few operations the geometry needs.
// Floating point lives here and in the geometric code that uses it, never in the topology.
#pragma once
#include <array>
#include <cmath>

namespace hexable {

using Vec3 = std::array<double, 3>;

inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline double norm(const Vec3& v) { return std::sqrt(dot(v, v)); }
inline Vec3 unit(Vec3 v) {
  const double l = norm(v);
  for (double& x : v) x /= l;
  return v;
}
// det(b - a, c - a, d - a): six times the signed volume of the tetrahedron abcd, positive when
// d lies on the side of abc from which a, b, c turn counter-clockwise.
inline double orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return dot(sub(b, a), cross(sub(c, a), sub(d, a)));
}

}  // namespace hexable
