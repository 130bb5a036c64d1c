#include "core/repair/geometric/vertex_descent.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/mesh/tet_edit.h"
#include "core/repair/geometric/tet_quality.h"

namespace hexable {

bool star_positive(const TetMesh& m, int v, const Vec3& x) {
  for (int t : vertex_tets(m, v)) {
    const std::array<Vec3, 4> p = tet_points(m, t, v, x);
    double l = 0;
    for (const auto& e : kTetEdge) l = std::max(l, norm(sub(p[e[0]], p[e[1]])));
    if (!(orient3d(p[0], p[1], p[2], p[3]) > 6e-12 * l * l * l)) return false;
  }
  return true;
}

DescentStep descend_vertex(TetMesh& m, int v, const VertexFreedom& freedom, const LocalEnergy& energy,
                           const GraphGuard& guard) {
  DescentStep s;
  const Vec3 p = m.points[v];
  s.energy_before = s.energy_after = energy(p);
  if (freedom.kind == Freedom::fixed || !std::isfinite(s.energy_before)) return s;
  double shortest = std::numeric_limits<double>::infinity();
  for (int e : vertex_edges(m, v)) shortest = std::min(shortest, norm(sub(m.points[m.edges[e][0]], m.points[m.edges[e][1]])));
  if (!(shortest > 0) || !std::isfinite(shortest)) return s;
  const double h = 1e-6 * shortest;
  Vec3 g{};
  for (int k = 0; k < 3; ++k) {
    Vec3 plus = p, minus = p;
    plus[k] += h, minus[k] -= h;
    const double ep = energy(plus), em = energy(minus);
    if (!std::isfinite(ep) || !std::isfinite(em)) return s;
    g[k] = (ep - em) / (2 * h);
  }
  const Vec3 d = allowed_displacement(freedom, {-g[0], -g[1], -g[2]});
  const double slope = norm(d);
  if (!(slope > 0)) return s;
  double step = 0.25 * shortest / slope;
  for (int k = 0; k < 30; ++k, step *= 0.5) {
    const Vec3 x = {p[0] + step * d[0], p[1] + step * d[1], p[2] + step * d[2]};
    if (!allowed_position(m, freedom, p, x) || !star_positive(m, v, x)) continue;
    const double e = energy(x);
    // Armijo, and more than rounding: the energies are positive sums of many terms.
    if (!(e < s.energy_before - 1e-4 * step * slope * slope) || !(e < s.energy_before * (1 - 1e-12))) continue;
    if (!guard.keeps(m, v, x)) return s;  // shorter steps would mostly fail the same way, at a cost
    m.points[v] = x;
    s.moved = true;
    s.energy_after = e;
    return s;
  }
  return s;
}

}  // namespace hexable
