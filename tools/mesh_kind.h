// Errors that point the right way when a command is given the other kind of mesh: a hex mesh
// where a tet mesh is read (field, smooth, repair, check) names hex2tet and hexmesh, a tet mesh
// where a hex mesh is read (hexmesh, hex2tet, merge --from-hex) names field, smooth and merge
// --from-field.
#pragma once
#include <string>

#include "core/field/field_io.h"
#include "core/mesh/hex_mesh_io.h"
#include "core/mesh/tet_mesh_io.h"

namespace hexable::cli {

// read_hex_mesh(path), refusing a file without hexahedra with what it is instead.
HexMeshInput read_hex_mesh_of(const std::string& path, const std::string& command);

// read_field(path) and read_tet_mesh(path), whose errors on a hex mesh say so.
FieldFile read_field_of(const std::string& path, const std::string& command);
TetMeshFile read_tet_mesh_of(const std::string& path, const std::string& command);

}  // namespace hexable::cli
