// Seeded random hex meshes with singularities for properties and claims (thesis 2.1): grids,
// pillowed grids, tet-to-hex splits of the Delaunay tetrahedralisation of random points, and
// compositions (pillowed splits, pillows of pillows). Lives in core/cgal/ because the split needs
// CGAL's Delaunay triangulation.
#pragma once
#include <string>

#include "core/mesh/hex_mesh.h"
#include "core/util/random.h"

namespace hexable {

// The split into 4 hexahedra per tet of the Delaunay tetrahedralisation of n random points in
// the unit cube.
HexMesh random_tet_split(Rng& rng, int num_points);

struct RandomHexMesh {
  HexMesh mesh;
  std::string recipe;  // e.g. "grid 3x2x4, pillow 5 cells" (for failure messages)
};

// One of: grid, pillowed grid, twice pillowed grid, tet split, pillowed tet split; all small
// (at most a few thousand hexahedra).
RandomHexMesh random_hex_mesh(Rng& rng);

}  // namespace hexable
