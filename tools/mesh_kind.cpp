#include "tools/mesh_kind.h"

#include <iostream>

#include "core/util/error.h"

namespace hexable::cli {
namespace {

// The hexahedra of `path` read as a hex mesh, 0 when it is none.
std::size_t hexahedra_in(const std::string& path) {
  try {
    return read_hex_mesh(path).mesh.hexes.size();
  } catch (const Error&) {
    return 0;
  }
}

// The tetrahedra of `path` read as a tet mesh, 0 when it is none.
int tetrahedra_in(const std::string& path) {
  try {
    return read_tet_mesh(path).mesh.num_tets();
  } catch (const Error&) {
    return 0;
  }
}

// Runs `read`; an error on a file that is a hex mesh gains the commands that read one.
template <class Read>
auto with_hex_hint(const std::string& path, const std::string& command, Read read) {
  try {
    return read();
  } catch (const Error& e) {
    const std::size_t hexes = hexahedra_in(path);
    if (hexes == 0) throw;
    throw Error(std::string(e.what()) + "\n  " + path + " is a hex mesh (" + std::to_string(hexes) + " hexahedra); `" +
                command + "` reads tet meshes: `hexable hex2tet " + path +
                " -o tets.vtk` writes its hex-induced field on 24 tetrahedra per hexahedron, `hexable hexmesh " + path +
                "` analyses it");
  }
}

}  // namespace

HexMeshInput read_hex_mesh_of(const std::string& path, const std::string& command) {
  HexMeshInput in = read_hex_mesh(path);
  if (!in.mesh.hexes.empty()) return in;
  for (const auto& w : in.warnings) std::cerr << "hexable: warning: " << w << "\n";  // the cells skipped
  const int tets = tetrahedra_in(path);
  if (tets == 0) throw Error(path + ": the mesh has no hexahedra");
  throw Error(path + ": the mesh has no hexahedra; it is a tet mesh (" + std::to_string(tets) + " tetrahedra) and `" +
              command + "` reads hex meshes: `hexable field " + path + " --random 1` or `hexable smooth " + path +
              " -o field.vtk` put a field on it, `hexable merge FIELD --from-field` merges a field file");
}

FieldFile read_field_of(const std::string& path, const std::string& command) {
  return with_hex_hint(path, command, [&] { return read_field(path); });
}

TetMeshFile read_tet_mesh_of(const std::string& path, const std::string& command) {
  return with_hex_hint(path, command, [&] { return read_tet_mesh(path); });
}

}  // namespace hexable::cli
