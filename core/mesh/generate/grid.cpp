#include "core/mesh/generate/grid.h"

#include "core/util/error.h"

namespace hexable {

HexMesh structured_grid(int nx, int ny, int nz) {
  if (nx < 1 || ny < 1 || nz < 1) throw Error("structured_grid: every dimension needs at least one cell");
  HexMesh m;
  const auto id = [&](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) m.points.push_back({double(i), double(j), double(k)});
  m.hexes.reserve(static_cast<std::size_t>(nx) * ny * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        m.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                           id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)});
  return m;
}

HexMesh jittered_grid(int nx, int ny, int nz, double jitter, std::uint64_t seed) {
  HexMesh m = structured_grid(nx, ny, nz);
  if (!(jitter > 0)) return m;
  Rng rng(seed);
  int id = 0;
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i, ++id)
        if (i > 0 && i < nx && j > 0 && j < ny && k > 0 && k < nz)
          for (double& x : m.points[id]) x += rng.uniform(-jitter, jitter);
  return m;
}

HexMesh random_grid(Rng& rng, int max_cells) {
  const int nx = 1 + rng.below(max_cells), ny = 1 + rng.below(max_cells), nz = 1 + rng.below(max_cells);
  return structured_grid(nx, ny, nz);
}

}  // namespace hexable
