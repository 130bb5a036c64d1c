// What frames for fixed matchings must satisfy besides the matchings (thesis 5.1.4): per
// tetrahedron at most two aligned axes (a boundary or feature normal, a singular or feature edge;
// the splits of 5.1 leave no more), and per interior edge the lifted holonomy the frames wind
// around it. The holonomy of the matchings fixes the rotation about an edge only up to full
// turns; its quaternion lift fixes it mod 720 degrees, so choosing the lift (cos pi S, sin pi S a)
// of the index S (a: the edge's axis in the chart of its first fan tetrahedron) is what keeps a
// regular edge (S = 0, lift +1) from getting a full turn (lift -1).
#pragma once
#include <cmath>
#include <optional>
#include <span>
#include <vector>

#include "core/util/rotation.h"

namespace hexable {

struct TetAlignment {
  AxisConstraint axes[2] = {{0, {1, 0, 0}}, {1, {0, 1, 0}}};
  int count = 0;
  std::span<const AxisConstraint> span() const { return {axes, static_cast<std::size_t>(count)}; }
};

struct FrameConstraints {
  std::vector<TetAlignment> tets;  // per tetrahedron
  // Per edge: the lifted holonomy of an interior edge in the chart of fan_tets[fan_offset[e]]
  // (the product of the lifts around the fan, first factor rightmost); nullopt for boundary
  // edges, and for compound edges, whose lift takes the positive first component (5.1.4).
  std::vector<std::optional<Quat>> holonomy;
};

// The lift of a rotation by 2 pi S about the unit axis a: (cos pi S, sin pi S a), S = index4 / 4.
inline Quat index_lift(int index4, const Vec3& a) {
  const double ang = M_PI / 4 * index4, s = std::sin(ang);
  return {std::cos(ang), s * a[0], s * a[1], s * a[2]};
}

}  // namespace hexable
