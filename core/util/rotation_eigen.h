// Conversions between the plain storage types of core/util/rotation.h and Eigen's, for the code
// that hands rotations to Eigen (polar decomposition, quaternion from matrix). Apart from
// rotation.h so that only the files that use Eigen parse it.
#pragma once
#include <Eigen/Geometry>

#include "core/util/rotation.h"

namespace hexable {

inline Eigen::Quaterniond to_eigen(const Quat& q) { return {q[0], q[1], q[2], q[3]}; }  // (w, x, y, z)
inline Quat from_eigen(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

inline Eigen::Vector3d to_eigen(const Vec3& v) { return {v[0], v[1], v[2]}; }
inline Vec3 from_eigen(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }

inline Eigen::Matrix3d to_eigen(const Mat3d& m) {
  Eigen::Matrix3d e;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) e(i, j) = m[i][j];
  return e;
}
inline Mat3d from_eigen(const Eigen::Matrix3d& e) {
  Mat3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = e(i, j);
  return m;
}

}  // namespace hexable
