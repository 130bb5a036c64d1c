// Tet-mesh files (docs/formats.md, "Tet meshes and octahedral fields"): HexMe legacy VTK with
// feature cells and CellEntityIds (thesis 6.2), MEDIT `.mesh` tetrahedra, OpenVolumeMesh ASCII
// tet meshes. Built on the format-level parsers of core/io/. Frames and matchings (the field
// format, `.qtn`) are read by core/field/field_io.h: the mesh layer knows no fields.
#pragma once
#include <string>
#include <vector>

#include "core/io/medit.h"
#include "core/io/ovm.h"
#include "core/io/vtk_legacy.h"
#include "core/mesh/tet_mesh.h"

namespace hexable {

namespace io {
struct Msh;
}

struct TetMeshFile {
  TetMesh mesh;
  std::vector<std::string> warnings;
};

// By extension: .vtk, .vtu (VTK XML, read into the legacy struct), .mesh, .msh (gmsh), .ovm.
// Errors name the file and line or element.
TetMeshFile read_tet_mesh(const std::string& path);

// VTK: cells of type 10 are the tetrahedra (in file order); types 1, 3, 5 are feature points,
// curve segments and surface triangles tagged by `CellEntityIds` if present; other cell types
// are skipped with one warning. Cell arrays other than CellEntityIds are left to the caller.
TetMeshFile tet_mesh_from_vtk(const io::VtkLegacy& vtk, const std::string& file);
// MEDIT: `Tetrahedra`; `Triangles` on the boundary and `Edges` that are mesh edges become
// surface and curve tags from their references (others are skipped with a warning).
TetMeshFile tet_mesh_from_medit(const io::Medit& medit, const std::string& file);
// OVM: every polyhedron must have 4 triangular half-faces, consistently oriented; the vertex
// order from them (degenerate geometry warned, TetOrientation::kListed).
TetMeshFile tet_mesh_from_ovm(const io::Ovm& ovm, const std::string& file);
// gmsh: tetrahedra (type 4); points, lines and triangles (15, 1, 2) tagged by their physical
// tag (the elementary tag where the entity has none); other types skipped with a warning.
TetMeshFile tet_mesh_from_msh(const io::Msh& msh, const std::string& file);

// The tetrahedra of m as legacy VTK (cell type 10), without features or a field: the mesh that a
// graph JSON file names (docs/formats.md, "Graph JSON").
std::string write_tet_mesh_vtk(const TetMesh& m);

}  // namespace hexable
