#include "core/mesh/generate/tet_grid.h"

#include <algorithm>
#include <string>

#include "core/util/error.h"

namespace hexable {

TetMesh tet_grid(int nx, int ny, int nz, double h) {
  if (nx < 1 || ny < 1 || nz < 1) throw Error("tet grid: sizes must be positive");
  auto id = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
  std::vector<Vec3> points;
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) points.push_back({i * h, j * h, k * h});
  std::vector<std::array<int, 4>> tets;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        std::array<int, 3> axes = {0, 1, 2};
        do {  // one tetrahedron per order of the three unit steps from corner 000 to 111
          std::array<int, 3> c = {i, j, k};
          std::array<int, 4> t{};
          t[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[axes[s]];
            t[s + 1] = id(c[0], c[1], c[2]);
          }
          tets.push_back(t);
        } while (std::next_permutation(axes.begin(), axes.end()));
      }
  std::vector<std::string> reoriented;  // half of the six are negatively ordered; reordering is expected
  return build_tet_mesh(std::move(points), std::move(tets), &reoriented);
}

}  // namespace hexable
