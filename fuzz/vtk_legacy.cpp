// Fuzz target: the legacy VTK reader on arbitrary bytes. Either it throws hexable::Error, or
// writing what it read and reading that back gives the title (an empty one is written as
// "hexable", docs/formats.md), every point, every cell (type and vertex ids) and every cell and
// point data array (name, components, values) unchanged, and the same text again; a written
// text that does not read back is a failure too.
#include <cstdint>
#include <sstream>
#include <string>

#include "core/io/vtk_legacy.h"
#include "core/util/error.h"
#include "fuzz/vtk_compare.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hexable;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  io::VtkLegacy parsed;
  try {
    parsed = io::read_vtk_legacy(in, "fuzz");
  } catch (const Error&) {
    return 0;
  }
  fuzz::require_legacy_round_trip(parsed, "hexable");
  return 0;
}
