#include "core/mesh/hex_fixtures.h"

#include <cmath>

#include "core/util/error.h"
#include "core/util/random.h"

namespace hexable {

HexCells hex_grid(int nx, int ny, int nz, double jitter, std::uint64_t seed) {
  if (nx < 1 || ny < 1 || nz < 1) throw Error("hex_grid: sizes must be positive");
  Rng rng(seed);
  HexCells h;
  auto id = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        Vec3 p = {double(i), double(j), double(k)};
        const bool inner = i > 0 && i < nx && j > 0 && j < ny && k > 0 && k < nz;
        if (inner && jitter > 0)
          for (double& x : p) x += rng.uniform(-jitter, jitter);
        h.points.push_back(p);
      }
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        h.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                           id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                           id(i, j + 1, k + 1)});
  return h;
}

HexCells hex_edge_fan(int valence, int layers) {
  if (valence < 3 || valence > 7 || layers < 1)
    throw Error("hex_edge_fan: valence 3..7 and at least one layer");
  HexCells h;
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
