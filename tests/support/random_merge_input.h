// Small seeded random chart-merging inputs from hex meshes, for the merge tests: a grid of at most
// 2^3 cells or the tet split of 5 Delaunay points, pillowed 0-1 times (the recipes of
// core/cgal/random_hex_mesh.h), with the hex reference solution.
#pragma once
#include <cstdint>
#include <optional>

#include "core/merge/from_hex.h"

namespace hexable::test {

// nullopt if the split rejects the mesh's geometry.
std::optional<HexMergeInput> random_hex_merge_input(std::uint64_t seed);

}  // namespace hexable::test
