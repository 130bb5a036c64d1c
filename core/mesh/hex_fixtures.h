// Small hex meshes built in code (VTK vertex order), for tests and claims of the field layer
// before and besides the hex-mesh generators: structured grids with jitter, and the fan of
// `valence` hexahedra around one interior edge (thesis 2.1, Fig. 2.2), stacked in layers.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/mesh/tet_mesh.h"

namespace hexable {

struct HexCells {
  std::vector<Vec3> points;
  std::vector<std::array<int, 8>> hexes;
};

// nx*ny*nz unit cubes; interior vertices moved by up to `jitter` (fraction of the spacing) in
// each coordinate, seeded.
HexCells hex_grid(int nx, int ny, int nz, double jitter = 0, std::uint64_t seed = 1);

// `valence` (3 .. 7) hexahedra around the z axis, `layers` layers high: the central vertical
// edges are interior edges of that valence, the outer vertical edges boundary edges of valence 1.
HexCells hex_edge_fan(int valence, int layers = 1);

}  // namespace hexable
