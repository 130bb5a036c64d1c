#include "tests/support/random_merge_input.h"

#include "core/cgal/random_hex_mesh.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/generate/pillow.h"
#include "core/util/error.h"
#include "core/util/random.h"

namespace hexable::test {

std::optional<HexMergeInput> random_hex_merge_input(std::uint64_t seed) {
  Rng rng(seed);
  const bool grid = rng.below(2) == 0;
  HexMesh mesh = grid ? random_grid(rng, 2) : random_tet_split(rng, 5);
  if (rng.below(2) == 0) mesh = random_pillow(mesh, rng, grid ? 3 : 1);
  try {
    return merge_problem_from_hex(mesh);
  } catch (const Error&) {
    return std::nullopt;
  }
}

}  // namespace hexable::test
