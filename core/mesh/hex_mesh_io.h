// Reading and writing hex meshes: MEDIT `.mesh` (section Hexahedra), legacy VTK `.vtk` (cell
// types 12 and 11, the latter in voxel corner order) and OpenVolumeMesh ASCII `.ovm`, on top of
// the format-level readers of core/io/. The conventions are in docs/formats.md.
#pragma once
#include <string>
#include <vector>

#include "core/io/medit.h"
#include "core/io/ovm.h"
#include "core/io/vtk_legacy.h"
#include "core/mesh/hex_mesh.h"

namespace hexable {

struct HexMeshInput {
  HexMesh mesh;
  std::vector<std::string> warnings;  // e.g. skipped cells, 8-vertex cells labelled as tetrahedra
};

// By extension: .mesh, .vtk, .ovm. Throws hexable::Error for other extensions and bad input.
HexMeshInput read_hex_mesh(const std::string& path);

// VTK: type 12 cells as they are, type 11 (voxel) reordered, 8-vertex cells of type 10 read as
// hexahedra with one warning naming the first such cell and the count; other cells skipped with
// one warning. A type 11/12 cell without 8 vertices is an error naming its line.
HexMeshInput hex_mesh_from_vtk(const io::VtkLegacy& vtk, const std::string& file_name);
HexMeshInput hex_mesh_from_medit(const io::Medit& medit, const std::string& file_name);
// OVM: every polyhedron must be 6 quad half-faces closing up to a hexahedron; other polyhedra
// are errors naming the cell and its line. Half-faces are read as pointing out of their cell;
// if the mesh then has a negative total volume they pointed in, and every cell is relabelled.
HexMeshInput hex_mesh_from_ovm(const io::Ovm& ovm, const std::string& file_name);

// The file text for `path`, by its extension (.vtk, .mesh, .ovm); hexable::Error otherwise.
std::string hex_mesh_file_text(const HexMesh& mesh, const std::string& path);

io::VtkLegacy hex_mesh_to_vtk(const HexMesh& mesh);
io::Medit hex_mesh_to_medit(const HexMesh& mesh);
io::Ovm hex_mesh_to_ovm(const HexMesh& mesh);  // throws like build_topology()

}  // namespace hexable
