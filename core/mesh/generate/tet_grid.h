// A tetrahedral box: nx * ny * nz cubes of side h, each cut into the six Freudenthal tetrahedra
// along its main diagonal (the cuts agree across shared faces). Axis-aligned and untagged: the
// test domain of a constant aligned field (every boundary triangle is a feature surface).
#pragma once
#include "core/mesh/tet_mesh.h"

namespace hexable {

TetMesh tet_grid(int nx, int ny, int nz, double h = 1);

}  // namespace hexable
