// Small seeded random chart-merging inputs from hex meshes, for the merge tests: a grid of at most
// 2^3 cells or the tet split of 5 Delaunay points, pillowed 0-1 times (the recipes of
// core/cgal/random_hex_mesh.h), with the hex reference solution.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/merge/inputs/from_hex.h"

namespace hexable::test {

// nullopt if the split rejects the mesh's geometry.
std::optional<HexMergeInput> random_hex_merge_input(std::uint64_t seed);

struct NamedMergeInput {
  std::string name;            // "s06b", "seed 7"
  MergeProblem problem;
  std::vector<Oct> reference;  // a solution of the problem's own constraints
};
// The repaired HexMe field s06b (repaired by `full` in the evaluation run, copied into
// data/fields) with its own matchings, then the random hex inputs of seeds 1..seeds.
std::vector<NamedMergeInput> field_and_hex_inputs(std::uint64_t seeds);

}  // namespace hexable::test
