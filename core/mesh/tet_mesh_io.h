// Tet-mesh and field files (docs/formats.md, "Tet meshes and octahedral fields"): HexMe legacy
// VTK with feature cells and CellEntityIds (thesis 6.2), MEDIT `.mesh` tetrahedra, OpenVolumeMesh
// ASCII tet meshes, the field format (legacy VTK with a 4-component `frame` cell array) and
// AlgoHex-style `.qtn` frames. Built on the format-level parsers of core/io/.
#pragma once
#include <iosfwd>
#include <string>
#include <vector>

#include "core/group/octahedral.h"
#include "core/io/medit.h"
#include "core/io/ovm.h"
#include "core/io/vtk_legacy.h"
#include "core/mesh/tet_mesh.h"

namespace hexable {

struct TetMeshFile {
  TetMesh mesh;
  std::vector<Quat> frames;  // per tetrahedron, normalised; empty if the file has none
  std::vector<std::string> warnings;
};

// By extension: .vtk, .mesh, .ovm. Errors name the file and line or element.
TetMeshFile read_tet_mesh(const std::string& path);

// VTK: cells of type 10 are the tetrahedra (in file order); types 1, 3, 5 are feature points,
// curve segments and surface triangles tagged by `CellEntityIds` if present; other cell types
// are skipped with one warning. A cell array `frame` with 4 components (SCALARS or FIELD)
// gives the frames of the tetrahedra; values on other cells are ignored.
TetMeshFile tet_mesh_from_vtk(const io::VtkLegacy& vtk, const std::string& file);
// MEDIT: `Tetrahedra`; `Triangles` on the boundary and `Edges` that are mesh edges become
// surface and curve tags from their references (others are skipped with a warning).
TetMeshFile tet_mesh_from_medit(const io::Medit& medit, const std::string& file);
// OVM: every polyhedron must have 4 triangular half-faces; vertex order from geometry.
TetMeshFile tet_mesh_from_ovm(const io::Ovm& ovm, const std::string& file);

// `.qtn`: one line "w x y z" per cell; `expected` lines exactly (the tet count).
std::vector<Quat> read_qtn(std::istream& in, const std::string& file, int expected);
std::vector<Quat> read_qtn(const std::string& path, int expected);
std::string write_qtn(const std::vector<Quat>& frames);

// The field format: legacy VTK 2.0 ASCII with the tetrahedra and `SCALARS frame double 4`.
std::string write_field_vtk(const TetMesh& m, const std::vector<Quat>& frames);

// Normalises frames read from `file`; NaN, infinite or zero quaternions are errors naming the
// file and the tetrahedron (and its cell, if `cells` maps tets to file cells).
void normalise_file_frames(std::vector<Quat>& frames, const std::string& file,
                           const std::vector<int>& cells, std::vector<std::string>& warnings);

}  // namespace hexable
