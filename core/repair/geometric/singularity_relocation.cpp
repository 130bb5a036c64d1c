#include "core/repair/geometric/singularity_relocation.h"

#include <algorithm>
#include <limits>

#include "core/repair/geometric/tet_quality.h"
#include "core/repair/geometric/vertex_descent.h"
#include "core/repair/geometric/vertex_freedom.h"

namespace hexable {

namespace {

double star_min_scaled_jacobian(const TetMesh& m, int v, const Vec3& x) {
  double q = 1;
  for (int t : vertex_tets(m, v)) {
    const std::array<Vec3, 4> p = tet_points(m, t, v, x);
    q = std::min(q, scaled_jacobian(p[0], p[1], p[2], p[3]));
  }
  return q;
}

}  // namespace

RelocationReport relocate_singular_vertices(TetMesh& m, const OctField& f, const SignatureTable& table,
                                            const Meshability& now, int sweeps, const RelocationWeights& w,
                                            bool guard_moves) {
  RelocationReport r;
  const GraphGuard guard(f, table, guard_moves);
  const RelocationEnergy energy = relocation_energy(m, f, now, w);
  const std::vector<VertexFreedom> freedom = vertex_freedoms(m);
  for (int v = 0; v < m.num_vertices(); ++v) {
    r.singular_vertices += energy.singular[v];
    r.movable += energy.singular[v] && freedom[v].kind != Freedom::fixed;
  }
  for (const RelocationEnergy::Pair& p : energy.pairs) ++(p.align ? r.align_edges : r.shrink_edges);
  r.curvature_pairs = static_cast<int>(energy.triples.size());
  r.repulsion_vertices = static_cast<int>(energy.repulsion.size());
  r.energy_before = r.energy_after = energy.parts(m);
  for (; r.sweeps < sweeps;) {
    ++r.sweeps;
    int moved = 0;
    for (int v = 0; v < m.num_vertices(); ++v) {
      if (!energy.singular[v] || freedom[v].kind == Freedom::fixed) continue;
      // The floor: no tetrahedron of the star below min_quality in scaled Jacobian, or below the
      // worst it has now when that is lower.
      const double floor = w.min_quality > 0 ? std::min(w.min_quality, star_min_scaled_jacobian(m, v, m.points[v])) : 0;
      const auto local = [&](const Vec3& x) {
        if (w.min_quality > 0 && star_min_scaled_jacobian(m, v, x) < floor) return std::numeric_limits<double>::infinity();
        return energy.local(m, v, x);
      };
      moved += descend_vertex(m, v, freedom[v], local, guard).moved;
    }
    r.moves += moved;
    if (moved == 0) break;
  }
  r.energy_after = energy.parts(m);
  return r;
}

}  // namespace hexable
