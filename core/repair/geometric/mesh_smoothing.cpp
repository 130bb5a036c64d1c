#include "core/repair/geometric/mesh_smoothing.h"

#include <limits>

#include "core/mesh/tet_edit.h"
#include "core/repair/geometric/tet_quality.h"
#include "core/repair/geometric/vertex_descent.h"
#include "core/repair/geometric/vertex_freedom.h"

namespace hexable {

std::vector<char> singular_region(const TetMesh& m, const std::vector<EdgeType>& types, int rings) {
  std::vector<char> in(m.num_vertices(), rings < 0);
  if (rings < 0) return in;
  for (int e = 0; e < m.num_edges(); ++e)
    if (types[e].kind != EdgeKind::regular) in[m.edges[e][0]] = in[m.edges[e][1]] = 1;
  for (int r = 0; r < rings; ++r) {
    std::vector<char> next = in;
    for (int e = 0; e < m.num_edges(); ++e)
      if (in[m.edges[e][0]] || in[m.edges[e][1]]) next[m.edges[e][0]] = next[m.edges[e][1]] = 1;
    in = std::move(next);
  }
  return in;
}

namespace {

double star_distortion(const TetMesh& m, int v, const Vec3& x) {
  double sum = 0;
  for (int t : vertex_tets(m, v)) {
    const std::array<Vec3, 4> p = tet_points(m, t, v, x);
    sum += shape_distortion(p[0], p[1], p[2], p[3]);
  }
  return sum;
}

double region_distortion(const TetMesh& m, const std::vector<char>& region) {
  std::vector<char> counted(m.num_tets(), 0);
  double sum = 0;
  for (int v = 0; v < m.num_vertices(); ++v)
    if (region[v])
      for (int t : vertex_tets(m, v)) {
        if (counted[t]) continue;
        counted[t] = 1;
        const std::array<Vec3, 4> p = tet_points(m, t);
        sum += shape_distortion(p[0], p[1], p[2], p[3]);
      }
  return sum;
}

}  // namespace

SmoothingReport smooth_tet_mesh(TetMesh& m, const OctField& f, const SignatureTable& table,
                                const std::vector<char>& region, int sweeps, bool guard_moves) {
  SmoothingReport r;
  const GraphGuard guard(f, table, guard_moves);
  const std::vector<VertexFreedom> freedom = vertex_freedoms(m);
  for (int v = 0; v < m.num_vertices(); ++v) r.movable += region[v] && freedom[v].kind != Freedom::fixed;
  r.energy_before = r.energy_after = region_distortion(m, region);
  for (; r.sweeps < sweeps;) {
    ++r.sweeps;
    int moved = 0;
    for (int v = 0; v < m.num_vertices(); ++v) {
      if (!region[v] || freedom[v].kind == Freedom::fixed) continue;
      moved += descend_vertex(m, v, freedom[v], [&](const Vec3& x) { return star_distortion(m, v, x); }, guard).moved;
    }
    r.moves += moved;
    if (moved == 0) break;
  }
  r.energy_after = region_distortion(m, region);
  return r;
}

}  // namespace hexable
