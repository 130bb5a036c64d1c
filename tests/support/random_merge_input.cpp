#include "tests/support/random_merge_input.h"

#include "core/cgal/random_hex_mesh.h"
#include "core/field/field_io.h"
#include "core/merge/inputs/from_field.h"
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

std::vector<NamedMergeInput> field_and_hex_inputs(std::uint64_t seeds) {
  std::vector<NamedMergeInput> out;
  const FieldFile file = read_field(std::string(HEXABLE_DATA_DIR) + "/fields/s06b_dodecahedron_repaired.vtk");
  FieldMergeInput f = merge_problem_from_field(file.mesh, file.field("s06b"), "s06b");
  out.push_back({"s06b", std::move(f.problem), std::move(f.reference)});
  for (std::uint64_t seed = 1; seed <= seeds; ++seed)
    if (std::optional<HexMergeInput> in = random_hex_merge_input(seed))
      out.push_back({"seed " + std::to_string(seed), std::move(in->problem), std::move(in->reference)});
  return out;
}

}  // namespace hexable::test
