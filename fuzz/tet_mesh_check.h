// The checks of the targets that build a tet mesh from a file read as a whole (gmsh, VTK XML):
// the mesh has the file's tetrahedra in file order, each with the positions of its file nodes
// (merging repeated points and orienting by swapping two vertices move no corner), and written
// as VTK and read back it is the same mesh.
#pragma once
#include <algorithm>
#include <array>
#include <sstream>
#include <vector>

#include "core/io/vtk_legacy.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/util/error.h"
#include "fuzz/fuzz_check.h"

namespace hexable::fuzz {

inline void require_file_tets(const TetMesh& m, const std::vector<std::array<double, 3>>& points,
                              const std::vector<std::array<int, 4>>& tets) {
  require(static_cast<std::size_t>(m.num_tets()) == tets.size(), "the mesh's tetrahedra are not the file's");
  for (std::size_t t = 0; t < tets.size(); ++t) {
    std::array<std::array<double, 3>, 4> mesh_corners, file_corners;
    for (int k = 0; k < 4; ++k) {
      mesh_corners[k] = m.points[m.tets[t][k]];
      file_corners[k] = points[tets[t][k]];
    }
    std::sort(mesh_corners.begin(), mesh_corners.end());
    std::sort(file_corners.begin(), file_corners.end());
    require(mesh_corners == file_corners, "a tetrahedron of the mesh is not at its file nodes");
  }
}

inline void require_mesh_reads_back(const TetMesh& m) {
  std::istringstream in(write_tet_mesh_vtk(m));
  TetMesh back;
  try {
    back = tet_mesh_from_vtk(io::read_vtk_legacy(in, "again.vtk"), "again.vtk").mesh;
  } catch (const Error& e) {
    fail("the tet mesh written as VTK does not read back", e.what());
  }
  require(back.points == m.points && back.tets == m.tets, "the tet mesh read back differs from what was written");
}

// Both checks on the mesh that build() returns from the file's points and tetrahedra, unless
// build() rejects the file with hexable::Error.
template <class Build>
void check_built_mesh(Build build, const std::vector<std::array<double, 3>>& points,
                      const std::vector<std::array<int, 4>>& tets) {
  TetMesh m;
  try {
    m = build();
  } catch (const Error&) {
    return;
  }
  require_file_tets(m, points, tets);
  require_mesh_reads_back(m);
}

}  // namespace hexable::fuzz
