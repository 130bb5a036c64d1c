#include "core/cgal/random_hex_mesh.h"

#include "core/cgal/delaunay.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/generate/pillow.h"
#include "core/mesh/generate/tet_split.h"

namespace hexable {

HexMesh random_tet_split(Rng& rng, int num_points) {
  std::vector<std::array<double, 3>> points(num_points);
  for (auto& p : points) p = {rng.uniform(), rng.uniform(), rng.uniform()};
  return split_tets_into_hexes(points, delaunay_tetrahedra(points));
}

RandomHexMesh random_hex_mesh(Rng& rng) {
  RandomHexMesh r;
  const int recipe = rng.below(5);
  if (recipe <= 2) {
    r.mesh = random_grid(rng, 5);
    r.recipe = "grid of " + std::to_string(r.mesh.hexes.size()) + " cells";
  } else {
    const int n = 5 + rng.below(20);
    r.mesh = random_tet_split(rng, n);
    r.recipe = "split of the Delaunay mesh of " + std::to_string(n) + " points";
  }
  // Recipes 0-2: a grid pillowed 0, 1 or 2 times; 3-4: a tet split pillowed 0 or 1 times.
  constexpr int kPillows[5] = {0, 1, 2, 0, 1};
  for (int i = 0; i < kPillows[recipe]; ++i) {
    const std::size_t before = r.mesh.hexes.size();
    r.mesh = random_pillow(r.mesh, rng, 12);
    r.recipe += ", pillow (" + std::to_string(r.mesh.hexes.size() - before) + " new cells)";
  }
  return r;
}

}  // namespace hexable
