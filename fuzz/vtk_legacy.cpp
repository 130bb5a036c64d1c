// Fuzz target: the legacy VTK reader on arbitrary bytes. Either it throws hexable::Error, or
// writing what it read and reading that back gives the title (an empty one is written as
// "hexable", docs/formats.md), every point, every cell (type and vertex ids) and every cell and
// point data array (name, components, values) unchanged, and the same text again.
#include <cstdint>
#include <sstream>
#include <string>

#include "core/io/vtk_legacy.h"
#include "core/util/error.h"
#include "fuzz/fuzz_check.h"

namespace {

bool same_arrays(const std::vector<hexable::io::VtkArray>& a, const std::vector<hexable::io::VtkArray>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name || a[i].components != b[i].components ||
        !hexable::fuzz::same_reals(a[i].values, b[i].values))
      return false;
  return true;
}

bool same_grid(const hexable::io::VtkLegacy& a, const hexable::io::VtkLegacy& b) {
  return (a.title.empty() ? "hexable" : a.title) == b.title && hexable::fuzz::same_reals(a.points, b.points) && a.cell_offsets == b.cell_offsets &&
         a.cell_vertices == b.cell_vertices && a.cell_types == b.cell_types && same_arrays(a.cell_data, b.cell_data) &&
         same_arrays(a.point_data, b.point_data);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hexable;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const io::VtkLegacy parsed = io::read_vtk_legacy(in, "fuzz");
    const std::string text = io::write_vtk_legacy(parsed);
    std::istringstream again(text);
    const io::VtkLegacy back = io::read_vtk_legacy(again, "fuzz-rewritten");
    fuzz::require(same_grid(parsed, back), "VTK read back differs from what was written");
    fuzz::require(io::write_vtk_legacy(back) == text, "VTK written twice differs");
  } catch (const Error&) {
  }
  return 0;
}
