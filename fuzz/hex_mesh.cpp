// Fuzz target: a whole hex mesh from arbitrary bytes. The first byte picks the format (legacy
// VTK, MEDIT, OVM), the rest is the file; whatever parses is analysed (topology, links,
// singularity graph, eq. 2.3/2.4). Either that works or hexable::Error is thrown.
#include <cstdint>
#include <sstream>
#include <string>

#include "core/mesh/hex_analysis.h"
#include "core/mesh/hex_mesh_io.h"
#include "core/util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  try {
    hexable::HexMeshInput mesh;
    switch (data[0] % 3) {
      case 0: mesh = hexable::hex_mesh_from_vtk(hexable::io::read_vtk_legacy(in, "fuzz.vtk"), "fuzz.vtk"); break;
      case 1: mesh = hexable::hex_mesh_from_medit(hexable::io::read_medit(in, "fuzz.mesh"), "fuzz.mesh"); break;
      default: mesh = hexable::hex_mesh_from_ovm(hexable::io::read_ovm(in, "fuzz.ovm"), "fuzz.ovm"); break;
    }
    const auto a = hexable::analyze_hex_mesh(mesh.mesh);
    if (a.topo.num_used_vertices() < 8) __builtin_trap();
  } catch (const hexable::Error&) {
  }
  return 0;
}
