#include "core/merge/boundary_cycles.h"

#include <algorithm>

namespace hexable {

std::vector<BoundaryCycle> boundary_vertex_cycles(const MergeProblem& p) {
  const TetMesh& m = p.mesh;
  std::vector<BoundaryCycle> out;
  std::vector<int> edges;
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (!m.vertex_boundary[v]) continue;
    edges.clear();
    bool regular = true;
    for (int k = m.vert_offset[v]; k < m.vert_offset[v + 1] && regular; ++k)
      for (int e : m.tet_edges[m.vert_tets[k]])
        if (m.edges[e][0] == v || m.edges[e][1] == v) {
          regular = regular && (m.edge_boundary[e] || p.index4[e] == 0);
          if (m.edge_boundary[e]) edges.push_back(e);
        }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    if (!regular || edges.size() < 3) continue;
    // Chain the fans: each boundary tetrahedron at v ends the fans of the two boundary edges of
    // its boundary face at v.
    BoundaryCycle c{v, edges[0], {}};
    std::vector<char> used(edges.size(), 0);
    const int start = m.fan_tets[m.fan_offset[edges[0]]];
    int at = start;
    bool closed = false;
    for (std::size_t n = 0; n < edges.size(); ++n) {
      int next = -1;
      bool forward = true;
      for (std::size_t i = 0; i < edges.size() && next < 0; ++i) {
        const int e = edges[i], off = m.fan_offset[e], sz = m.fan_size(e);
        if (used[i] || (n == 0 && i != 0)) continue;
        if (m.fan_tets[off] == at) next = static_cast<int>(i);
        else if (m.fan_tets[off + sz - 1] == at) next = static_cast<int>(i), forward = false;
      }
      if (next < 0) break;
      used[next] = 1;
      const int e = edges[next], off = m.fan_offset[e], sz = m.fan_size(e);
      if (forward) {
        for (int k = 0; k < sz - 1; ++k) c.steps.push_back(m.fan_exit[off + k]);
        at = m.fan_tets[off + sz - 1];
      } else {
        for (int k = sz - 2; k >= 0; --k) c.steps.push_back(m.opposite[m.fan_exit[off + k]]);
        at = m.fan_tets[off];
      }
      if (at == start) {
        closed = n + 1 == edges.size();
        break;
      }
    }
    if (closed) out.push_back(std::move(c));
  }
  return out;
}

}  // namespace hexable
