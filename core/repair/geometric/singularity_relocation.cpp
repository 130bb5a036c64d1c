#include "core/repair/geometric/singularity_relocation.h"

#include "core/repair/geometric/vertex_descent.h"
#include "core/repair/geometric/vertex_freedom.h"

namespace hexable {

RelocationReport relocate_singular_vertices(TetMesh& m, const OctField& f, const SignatureTable& table,
                                            const Meshability& now, int sweeps, const RelocationWeights& w) {
  RelocationReport r;
  const GraphGuard guard(f, table);
  const RelocationEnergy energy = relocation_energy(m, f, now, w);
  const std::vector<VertexFreedom> freedom = vertex_freedoms(m);
  for (int v = 0; v < m.num_vertices(); ++v) {
    r.singular_vertices += energy.singular[v];
    r.movable += energy.singular[v] && freedom[v].kind != Freedom::fixed;
  }
  for (const RelocationEnergy::Pair& p : energy.pairs) ++(p.align ? r.align_edges : r.shrink_edges);
  r.curvature_pairs = static_cast<int>(energy.triples.size());
  r.energy_before = r.energy_after = energy.parts(m);
  for (; r.sweeps < sweeps;) {
    ++r.sweeps;
    int moved = 0;
    for (int v = 0; v < m.num_vertices(); ++v) {
      if (!energy.singular[v] || freedom[v].kind == Freedom::fixed) continue;
      moved += descend_vertex(m, v, freedom[v], [&](const Vec3& x) { return energy.local(m, v, x); }, guard).moved;
    }
    r.moves += moved;
    if (moved == 0) break;
  }
  r.energy_after = energy.parts(m);
  return r;
}

}  // namespace hexable
