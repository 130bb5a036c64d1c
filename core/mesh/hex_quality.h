// Per-hexahedron quality as HexaLab shows it (M. Bracci, M. Tarini, N. Pietroni, M. Livesu,
// P. Cignoni, "HexaLab.net: an online viewer for hexahedral meshes", Computer-Aided Design 110,
// 2019; the scaled Jacobian of P. Knupp, "Achieving finite element mesh quality via optimization
// of the Jacobian matrix norm and associated quantities", IJNME 48, 2000): at each of the 8
// corners the determinant of the three unit edge vectors to its neighbours (in the right-handed
// order of hex_local::kCornerNeighbors), and the minimum over the corners. 1 for a cube, <= 0
// for a hexahedron inverted at a corner.
#pragma once
#include <vector>

#include "core/io/vtk_legacy.h"
#include "core/mesh/hex_mesh.h"

namespace hexable {

// In [-1, 1]; -1 for a corner with a zero-length edge (no frame there).
double scaled_jacobian(const HexMesh& mesh, int h);
std::vector<double> scaled_jacobians(const HexMesh& mesh);

// The hexahedra as legacy VTK (type 12) with cell data `scaled_jacobian` and `id` (the
// hexahedron's number, h12 -> 12), for ParaView (docs/visualizing.md).
io::VtkLegacy hex_quality_vtk(const HexMesh& mesh);

}  // namespace hexable
