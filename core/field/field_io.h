// Field files (docs/formats.md, "The field format"): a tet mesh with one frame per tetrahedron
// and, when the file has them, the matchings R_ij of every half-face (thesis 4.2, eq. 4.6). The
// matchings carry the topology: a repair changes them, not only the frames, so a field that
// survives a file needs both. Read by every command that takes a field; written by the one
// writer below (repair -o, merge -o, hex2tet, field --field-out). AlgoHex-style `.qtn` frames
// too. The mesh part is core/mesh/tet_mesh_io.h.
#pragma once
#include <iosfwd>
#include <string>
#include <vector>

#include "core/field/oct_field.h"
#include "core/io/vtk_legacy.h"
#include "core/mesh/tet_mesh.h"

namespace hexable {

struct FieldFile {
  TetMesh mesh;
  std::vector<Quat> frames;   // per tetrahedron, normalised; empty if the file has none
  std::vector<Oct> matching;  // per half-face, from the `matching` array; empty if the file has none
  // Interior faces whose matching differs from closest() of the frames (derived_matching); 0
  // when the file has no matchings. Reported as a warning: the file's matchings stand.
  int frame_disagreements = 0;
  std::vector<std::string> warnings;

  // The field: the file's matchings when present (authoritative), else derived from the frames.
  // Throws hexable::Error naming the file when it has no frames.
  OctField field(const std::string& file) const;
};

// By extension (.vtk, .mesh, .ovm; read_tet_mesh); only VTK files carry frames and matchings.
FieldFile read_field(const std::string& path);

// The mesh as tet_mesh_from_vtk() reads it, the 4-component cell array `frame` (SCALARS or
// FIELD) and the 4-component cell array `matching` (group ids of half-faces 4t+0..4t+3, each
// opposite the cell's own vertex 0..3). Values on cells that are not tetrahedra are ignored.
// Errors name the file, cell, tetrahedron and half-face: a wrong component count, a `matching`
// without `frame`, ids that are not integers in 0..23 (NaN included), a non-identity matching on
// a boundary half-face, and R_ji != R_ij^-1.
FieldFile field_from_vtk(const io::VtkLegacy& vtk, const std::string& file);

// Legacy VTK 2.0 ASCII: points, the tetrahedra (type 10), then the feature cells of m.tags
// (types 1, 3, 5), cell arrays `frame` (w x y z, 17 digits) and `matching`, and `CellEntityIds`
// when there are feature cells (0 on tetrahedra). Throws if the field does not fit the mesh.
std::string write_field_vtk(const TetMesh& m, const OctField& f);

// Normalises frames read from `file`; NaN, infinite or zero quaternions are errors naming the
// file and the tetrahedron (and its cell, if `cells` maps tets to file cells).
void normalise_file_frames(std::vector<Quat>& frames, const std::string& file,
                           const std::vector<int>& cells, std::vector<std::string>& warnings);

// `.qtn`: one line "w x y z" per cell; `expected` lines exactly (the tet count).
std::vector<Quat> read_qtn(std::istream& in, const std::string& file, int expected);
std::vector<Quat> read_qtn(const std::string& path, int expected);
std::string write_qtn(const std::vector<Quat>& frames);

}  // namespace hexable
