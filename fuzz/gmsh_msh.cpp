// Fuzz target: the gmsh .msh reader on arbitrary bytes, then the tet mesh built from it. Either
// both succeed or one throws hexable::Error; nothing else.
#include <cstdint>
#include <sstream>
#include <string>

#include "core/io/gmsh_msh.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const hexable::io::Msh msh = hexable::io::read_msh(in, "fuzz");
    hexable::tet_mesh_from_msh(msh, "fuzz");
  } catch (const hexable::Error&) {
  }
  return 0;
}
