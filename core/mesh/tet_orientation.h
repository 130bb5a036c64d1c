// How a tet mesh's tetrahedra get their orientation. The connectivity (half-faces with their
// opposites, fans) needs every tetrahedron listed so that neighbours see their common face with
// opposite orientations (a combinatorial fact); the sign of the volume is geometry. Files can
// disagree with their own geometry on slivers: coordinates printed with 6 digits make a flat or
// slightly inverted tetrahedron of a valid mesh, which its own tools read (docs/formats.md,
// "Degenerate tetrahedra"). Such tetrahedra are kept and warned about, never refused.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/mesh/tet_mesh.h"
#include "core/util/vec3.h"

namespace hexable {

enum class TetOrientation {
  kGeometry,  // by the sign of the volume; a zero-volume tetrahedron is an error (generated meshes)
  kFaces,     // by the volume where it is clear (|vol| > 1e-3 l^3, l the longest edge), the others
              // from their neighbours across shared faces (VTK, MEDIT, gmsh files)
  kListed,    // as listed (OpenVolumeMesh half-faces define it)
};

// Volumes at most this times the cube of the longest edge count as zero (exactly coplanar
// input on a grid has |vol| ~ rounding error).
inline constexpr double kZeroRelativeVolume = 1e-14;

// Orients `tets` in place (two vertices swapped where needed). Warnings (no file name): the
// count of reordered tetrahedra with the first, and the count of tetrahedra left with zero or
// negative volume with the first three and their volumes. Ids must be valid.
void orient_tets(const std::vector<Vec3>& points, std::vector<std::array<int, 4>>& tets, TetOrientation how,
                 std::vector<std::string>* warnings);

// build_tet_mesh() with the orientation `how` (build_tet_mesh() itself is kGeometry). With
// kFaces and kListed the mesh is consistently oriented but may hold tetrahedra of zero or
// negative volume, named in the warnings; validate() checks combinatorics only.
TetMesh build_tet_mesh_oriented(std::vector<Vec3> points, std::vector<std::array<int, 4>> tets,
                                std::vector<std::string>* warnings, TetOrientation how);

// Whether t has zero or negative volume (at most kZeroRelativeVolume times its longest edge cubed).
bool is_degenerate_tet(const std::vector<Vec3>& points, const std::array<int, 4>& t);
// The tetrahedra of zero or negative volume, in order.
std::vector<int> degenerate_tets(const std::vector<Vec3>& points, const std::vector<std::array<int, 4>>& tets);

}  // namespace hexable
