// "Read back unchanged" for the legacy VTK struct, shared by the targets whose input ends up in
// it (legacy VTK, VTK XML): the title, every point, every cell (type and vertex ids) and every
// cell and point data array (name, components, values; NaN as NaN), and the round trip through
// the legacy writer and reader. The input lines are not compared: a file written anew has its own.
#pragma once
#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "core/io/vtk_legacy.h"
#include "core/util/error.h"
#include "fuzz/fuzz_check.h"

namespace hexable::fuzz {

inline bool same_arrays(const std::vector<io::VtkArray>& a, const std::vector<io::VtkArray>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name || a[i].components != b[i].components || !same_reals(a[i].values, b[i].values))
      return false;
  return true;
}

// b has a's title, or `empty_title` where a's is empty.
inline bool same_grid(const io::VtkLegacy& a, const io::VtkLegacy& b, const std::string& empty_title = "") {
  return (a.title.empty() ? empty_title : a.title) == b.title && same_reals(a.points, b.points) &&
         a.cell_offsets == b.cell_offsets && a.cell_vertices == b.cell_vertices && a.cell_types == b.cell_types &&
         same_arrays(a.cell_data, b.cell_data) && same_arrays(a.point_data, b.point_data);
}

// v with its data arrays in the order the legacy writer puts them: those of 1 to 4 components
// (SCALARS) in their order, then the others (one FIELD block) in theirs (docs/formats.md).
inline io::VtkLegacy in_written_order(io::VtkLegacy v) {
  for (auto* arrays : {&v.point_data, &v.cell_data})
    std::stable_partition(arrays->begin(), arrays->end(), [](const io::VtkArray& a) { return a.components <= 4; });
  return v;
}

// v written as legacy VTK reads back as v (same_grid, `empty_title` for an empty title; its arrays
// in the writer's order) and the text is stable; a v the writer refuses (hexable::Error) is left
// alone, a written text that does not read back fails.
inline void require_legacy_round_trip(const io::VtkLegacy& v, const std::string& empty_title = "") {
  std::string text;
  try {
    text = io::write_vtk_legacy(v);
  } catch (const Error&) {
    return;
  }
  std::istringstream again(text);
  try {
    const io::VtkLegacy back = io::read_vtk_legacy(again, "fuzz-legacy");
    require(same_grid(in_written_order(v), back, empty_title), "the legacy VTK read back differs from what was written");
    require(io::write_vtk_legacy(back) == text, "the legacy VTK written twice differs");
  } catch (const Error& e) {
    fail("the legacy VTK written does not read back", e.what());
  }
}

}  // namespace hexable::fuzz
