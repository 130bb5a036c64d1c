#include "core/mesh/generate/edge_fan.h"

#include <cmath>

#include "core/util/error.h"

namespace hexable {

HexMesh hex_edge_fan(int valence, int layers) {
  if (valence < 3 || valence > 7 || layers < 1)
    throw Error("hex_edge_fan: valence 3..7 and at least one layer");
  HexMesh h;
  // Per level: the centre, `valence` spoke ends at radius 1 and outer corners between them,
  // placed where the perpendiculars at the spoke ends meet (right angles at the spokes).
  const int per_level = 1 + 2 * valence;
  for (int z = 0; z <= layers; ++z) {
    h.points.push_back({0, 0, double(z)});
    for (int k = 0; k < valence; ++k) {
      const double a = 2 * M_PI * k / valence, b = a + M_PI / valence;
      const double r = 1 / std::cos(M_PI / valence);
      h.points.push_back({std::cos(a), std::sin(a), double(z)});
      h.points.push_back({r * std::cos(b), r * std::sin(b), double(z)});
    }
  }
  auto spoke = [&](int z, int k) { return z * per_level + 1 + 2 * (k % valence); };
  auto corner = [&](int z, int k) { return z * per_level + 2 + 2 * (k % valence); };
  for (int z = 0; z < layers; ++z)
    for (int k = 0; k < valence; ++k) {
      const int c0 = z * per_level, c1 = (z + 1) * per_level;
      h.hexes.push_back({c0, spoke(z, k), corner(z, k), spoke(z, k + 1), c1, spoke(z + 1, k),
                         corner(z + 1, k), spoke(z + 1, k + 1)});
    }
  return h;
}

}  // namespace hexable
