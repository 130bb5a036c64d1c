// Fuzz target: the VTK XML .vtu reader on arbitrary bytes; what it reads must be written and read
// back as legacy VTK; then the tet mesh built from it. Anything else than hexable::Error fails.
#include <cstdint>
#include <sstream>
#include <string>

#include "core/io/vtk_xml.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const hexable::io::VtkLegacy v = hexable::io::parse_vtu(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
    std::istringstream again(hexable::io::write_vtk_legacy(v));
    if (hexable::io::read_vtk_legacy(again, "fuzz-rewritten").num_cells() != v.num_cells()) __builtin_trap();
    hexable::tet_mesh_from_vtk(v, "fuzz");
  } catch (const hexable::Error&) {
  }
  return 0;
}
