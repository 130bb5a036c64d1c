#include "core/mesh/generate/distort.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace hexable {

HexMesh jittered(HexMesh mesh, Rng& rng, double amount) {
  constexpr double kNone = std::numeric_limits<double>::infinity();
  std::vector<double> shortest(mesh.points.size(), kNone);
  for (const auto& h : mesh.hexes)
    for (const auto& e : hex_local::kEdges) {
      const auto &a = mesh.points[h[e[0]]], &b = mesh.points[h[e[1]]];
      const double l = std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
      for (int v : {h[e[0]], h[e[1]]}) shortest[v] = std::min(shortest[v], l);
    }
  // Ids in order, so the result depends on the seed only.
  for (std::size_t v = 0; v < mesh.points.size(); ++v) {
    if (shortest[v] == kNone) continue;
    for (double& x : mesh.points[v]) x += rng.uniform(-amount, amount) * shortest[v];
  }
  return mesh;
}

HexMesh twisted(HexMesh mesh, double angle) {
  if (mesh.points.empty()) return mesh;
  std::array<double, 3> lo = mesh.points[0], hi = mesh.points[0];
  for (const auto& p : mesh.points)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  const double cx = (lo[0] + hi[0]) / 2, cy = (lo[1] + hi[1]) / 2, height = hi[2] - lo[2];
  for (auto& p : mesh.points) {
    const double a = height > 0 ? angle * (p[2] - lo[2]) / height : 0;
    const double x = p[0] - cx, y = p[1] - cy;
    p[0] = cx + std::cos(a) * x - std::sin(a) * y;
    p[1] = cy + std::sin(a) * x + std::cos(a) * y;
  }
  return mesh;
}

}  // namespace hexable
