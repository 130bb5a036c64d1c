#include "core/mesh/generate/tet_split.h"

#include <algorithm>
#include <map>

#include "core/util/error.h"
#include "core/util/vec3.h"

namespace hexable {

namespace {


// For corner i of a positively oriented tet 0123, the other corners (j, k, l) in an order of the
// same orientation (an even permutation of 0123).
constexpr int kCornerFrame[4][3] = {{1, 2, 3}, {0, 3, 2}, {3, 0, 1}, {2, 1, 0}};

}  // namespace

HexMesh split_tets_into_hexes(const std::vector<std::array<double, 3>>& points, const std::vector<std::array<int, 4>>& tets) {
  HexMesh m;
  m.points = points;
  const int np = static_cast<int>(points.size());
  std::map<std::array<int, 3>, int> made;  // sorted vertex tuple (padded with -1) -> new point
  const auto centre = [&](std::array<int, 3> ids) {
    std::sort(ids.begin(), ids.end());
    auto [it, added] = made.try_emplace(ids, static_cast<int>(m.points.size()));
    if (added) {
      std::array<double, 3> p{};
      int n = 0;
      for (const int v : ids)
        if (v >= 0) {
          ++n;
          for (int k = 0; k < 3; ++k) p[k] += points[v][k];
        }
      for (auto& x : p) x /= n;
      m.points.push_back(p);
    }
    return it->second;
  };
  for (int t = 0; t < static_cast<int>(tets.size()); ++t) {
    auto tet = tets[t];
    for (const int v : tet)
      if (v < 0 || v >= np) throw Error("t" + std::to_string(t) + ": vertex id " + std::to_string(v) + " is out of range");
    const double o = orient3d(points[tet[0]], points[tet[1]], points[tet[2]], points[tet[3]]);
    if (!(o != 0)) throw Error("t" + std::to_string(t) + ": degenerate tetrahedron");
    if (o < 0) std::swap(tet[2], tet[3]);
    const int cell = static_cast<int>(m.points.size());
    m.points.push_back({});
    for (const int v : tet)
      for (int k = 0; k < 3; ++k) m.points[cell][k] += points[v][k] / 4;
    for (int i = 0; i < 4; ++i) {
      const int a = tet[i], j = tet[kCornerFrame[i][0]], k = tet[kCornerFrame[i][1]], l = tet[kCornerFrame[i][2]];
      const int mij = centre({a, j, -1}), mik = centre({a, k, -1}), mil = centre({a, l, -1});
      const int fijk = centre({a, j, k}), fijl = centre({a, j, l}), fikl = centre({a, k, l});
      m.hexes.push_back({a, mij, fijk, mik, mil, fijl, cell, fikl});
    }
  }
  return m;
}

}  // namespace hexable
