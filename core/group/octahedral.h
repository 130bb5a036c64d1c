// The chiral octahedral group O: the 24 rotations of the cube (thesis 4.2). Elements are small
// integers 0..23 with precomputed product, inverse and quaternion-lift tables. The numbering
// (docs/group.md) puts the identity at 0 and the 9 face rotations at 1..9, so that an element
// is admissible (identity or rotation about a frame axis, thesis 7.2.2) exactly when id < 10.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <string>

#include "core/util/rotation.h"

namespace hexable {

using Mat3i = std::array<std::array<int, 3>, 3>;

// The six axis directions of a frame, as +x, -x, +y, -y, +z, -z.
enum class Dir : std::uint8_t { PosX, NegX, PosY, NegY, PosZ, NegZ };
inline constexpr int dir_axis(Dir d) { return static_cast<int>(d) / 2; }
inline constexpr int dir_sign(Dir d) { return static_cast<int>(d) % 2 == 0 ? 1 : -1; }
inline constexpr Dir make_dir(int axis, int sign) { return static_cast<Dir>(2 * axis + (sign < 0)); }
const char* dir_name(Dir d);  // "+x", "-x", ...

// Conjugacy classes with their sizes 1, 6, 3, 8, 6.
enum class OctClass : std::uint8_t { identity, face90, face180, vertex120, edge180 };
const char* class_name(OctClass c);

class Oct {
 public:
  static constexpr int order = 24;

  constexpr Oct() = default;
  static Oct from_id(int id);  // throws hexable::Error unless 0 <= id < 24
  static constexpr Oct identity() { return Oct(); }
  // Rotation about frame axis 0/1/2 (x/y/z) by quarter_turns * 90 degrees, right-handed.
  static Oct rot(int axis, int quarter_turns);

  constexpr int id() const { return id_; }
  std::string name() const { return "g" + std::to_string(id_); }

  const Mat3i& matrix() const;     // signed permutation matrix, det +1
  const Quat& quaternion() const;  // unit, w > 0, or w == 0 and first non-zero of x,y,z > 0

  Oct operator*(Oct rhs) const;  // matrix product: (a*b).matrix() == a.matrix() * b.matrix()
  Oct inverse() const;           // both inline below: holonomies multiply in the inner loops

  OctClass cls() const;
  bool admissible() const { return id_ < 10; }
  bool is_identity() const { return id_ == 0; }

  // Rotation axis (integer direction, not normalised; [0,0,0] for the identity) and angle in
  // degrees in [0, 180]. The axis is oriented so that the rotation is right-handed by the
  // angle; for 180-degree rotations, whose axis sign is free, its first non-zero entry is > 0.
  const std::array<int, 3>& axis() const;
  int angle_deg() const;

  // For admissible elements: the frame axis (0, 1, 2; -1 for the identity) and the signed
  // number of quarter turns (-1, 1 or 2; 0 for the identity) with rot(frame_axis, q) == *this.
  // Throws hexable::Error for compound elements.
  int frame_axis() const;
  int quarter_turns() const;

  Dir apply(Dir d) const;  // image of an axis direction under the rotation

  friend constexpr bool operator==(Oct a, Oct b) { return a.id_ == b.id_; }
  friend constexpr auto operator<=>(Oct a, Oct b) { return a.id_ <=> b.id_; }

 private:
  explicit constexpr Oct(std::uint8_t id) : id_(id) {}
  std::uint8_t id_ = 0;
};

namespace detail {
// The product and inverse tables of octahedral.cpp, constant-initialised there (constinit), so
// they are usable from any static initialiser.
extern const std::array<std::array<std::uint8_t, 24>, 24> kOctProduct;
extern const std::array<std::uint8_t, 24> kOctInverse;

[[noreturn]] void throw_bad_oct_id(int id);
}  // namespace detail

// Inline: the chart-merging search builds elements from ids in its inner loops.
inline Oct Oct::from_id(int id) {
  if (id < 0 || id >= order) detail::throw_bad_oct_id(id);
  return Oct(static_cast<std::uint8_t>(id));
}

inline Oct Oct::operator*(Oct rhs) const { return Oct(detail::kOctProduct[id_][rhs.id_]); }
inline Oct Oct::inverse() const { return Oct(detail::kOctInverse[id_]); }

// Quaternion double cover (thesis 5.1.4): the chosen lifts q(g) satisfy
// q(a) q(b) = lift_sign(a, b) * q(a*b), lift_sign in {+1, -1}.
int lift_sign(Oct a, Oct b);
// For factors f0, f1, ..., fn-1: the sign s with q(f0) q(f1) ... q(fn-1) = s * q(f0 f1 ... fn-1).
// Around a cycle whose product is the identity, s = -1 says that the lifted quaternions do not
// close up, which is what frame optimisation must correct.
int lift_sign_of_product(std::span<const Oct> factors);

// The element taking axis a0 to b0 (and a1 to b1): a chart change that puts given frame axes
// where a convention wants them (thesis 5.1.2). With one pair, the smallest such id; a1 must be
// orthogonal to a0 and b1 to b0 (else hexable::Error).
Oct map_axes(Dir a0, Dir b0);
Oct map_axes(Dir a0, Dir b0, Dir a1, Dir b1);

// The element closest to an arbitrary rotation (used to derive matchings from frames).
// Matrix: maximises trace(g^T M), the Frobenius-nearest element; for a rotation matrix this is
// also the element at smallest rotation angle. Quaternion: maximises |<q, q(g)>| after
// normalisation. Ties go to the smallest id. Throws hexable::Error for non-finite entries, a
// zero quaternion, or a matrix with det <= 0 (not a rotation).
Oct closest(const Mat3d& m);
Oct closest(const Quat& q);

}  // namespace hexable
