#include "core/mesh/hex_quality.h"

#include <algorithm>
#include <cmath>

#include "core/mesh/hex_mesh_io.h"

namespace hexable {

double scaled_jacobian(const HexMesh& mesh, int h) {
  const auto& hex = mesh.hexes[h];
  double worst = 1;
  for (int c = 0; c < 8; ++c) {
    const auto& o = mesh.points[hex[c]];
    double d[3][3];
    for (int i = 0; i < 3; ++i) {
      const auto& p = mesh.points[hex[hex_local::kCornerNeighbors[c][i]]];
      double len = 0;
      for (int k = 0; k < 3; ++k) d[i][k] = p[k] - o[k], len += d[i][k] * d[i][k];
      len = std::sqrt(len);
      if (!(len > 0)) return -1;
      for (double& x : d[i]) x /= len;
    }
    const double det = d[0][0] * (d[1][1] * d[2][2] - d[1][2] * d[2][1]) -
                       d[0][1] * (d[1][0] * d[2][2] - d[1][2] * d[2][0]) + d[0][2] * (d[1][0] * d[2][1] - d[1][1] * d[2][0]);
    worst = std::min(worst, det);
  }
  return worst;
}

std::vector<double> scaled_jacobians(const HexMesh& mesh) {
  std::vector<double> q(mesh.hexes.size());
  for (std::size_t h = 0; h < q.size(); ++h) q[h] = scaled_jacobian(mesh, static_cast<int>(h));
  return q;
}

io::VtkLegacy hex_quality_vtk(const HexMesh& mesh) {
  io::VtkLegacy vtk = hex_mesh_to_vtk(mesh);
  vtk.title = "hexable hex mesh with per-cell scaled Jacobian";
  io::VtkArray q{"scaled_jacobian", 1, scaled_jacobians(mesh)}, id{"id", 1, {}};
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) id.values.push_back(static_cast<double>(h));
  vtk.cell_data.push_back(std::move(q));
  vtk.cell_data.push_back(std::move(id));
  return vtk;
}

}  // namespace hexable
