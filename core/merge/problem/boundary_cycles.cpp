#include "core/merge/problem/boundary_cycles.h"

#include <algorithm>

namespace hexable {

std::vector<BoundaryCycle> boundary_vertex_cycles(const MergeProblem& p) {
  const TetMesh& m = p.mesh;
  std::vector<BoundaryCycle> out;
  std::vector<int> edges, singular;
  // Vertices with a node constraint putting an edge's axis on the normal's (eqs. 5.7-5.9).
  std::vector<char> normal_node(m.num_vertices(), 0);
  for (const NodeConstraint& c : p.nodes)
    for (const AxisElement& n : c.elements)
      for (const AxisElement& a : c.elements)
        if (n.axis == kNormalAxis && a.axis != kNormalAxis && dir_axis(a.target) == dir_axis(n.target))
          normal_node[c.centre] = 1;
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (!m.vertex_boundary[v]) continue;
    edges.clear();
    singular.clear();
    bool singular_boundary = false;
    for (int t : vertex_tets(m, v))
      for (int e : m.tet_edges[t])
        if (m.edges[e][0] == v || m.edges[e][1] == v) {
          if (m.edge_boundary[e]) {
            edges.push_back(e);
            singular_boundary = singular_boundary || p.index4[e] != 0;
          } else if (p.index4[e] != 0) {
            singular.push_back(e);
          }
        }
    for (std::vector<int>* l : {&edges, &singular}) {
      std::sort(l->begin(), l->end());
      l->erase(std::unique(l->begin(), l->end()), l->end());
    }
    if (edges.size() < 3) continue;
    std::uint32_t allowed = oct_bit(Oct::identity());
    if (singular.size() == 1 && !singular_boundary && normal_node[v]) {
      const int k = p.index4[singular[0]];
      allowed = oct_bit(Oct::rot(dir_axis(kNormalAxis), k)) | oct_bit(Oct::rot(dir_axis(kNormalAxis), -k));
    } else if (!singular.empty()) {
      continue;
    }
    // Chain the fans: each boundary tetrahedron at v ends the fans of the two boundary edges of
    // its boundary face at v.
    BoundaryCycle c{v, edges[0], {}, allowed};
    std::vector<char> used(edges.size(), 0);
    const int start = edge_fan(m, edges[0]).tets[0];
    int at = start;
    bool closed = false;
    for (std::size_t n = 0; n < edges.size(); ++n) {
      int next = -1;
      bool forward = true;
      for (std::size_t i = 0; i < edges.size() && next < 0; ++i) {
        const EdgeFan fan = edge_fan(m, edges[i]);
        if (used[i] || (n == 0 && i != 0)) continue;
        if (fan.tets.front() == at) next = static_cast<int>(i);
        else if (fan.tets.back() == at) next = static_cast<int>(i), forward = false;
      }
      if (next < 0) break;
      used[next] = 1;
      const EdgeFan fan = edge_fan(m, edges[next]);
      const int sz = fan.size();
      if (forward) {
        for (int k = 0; k < sz - 1; ++k) c.steps.push_back(fan.exits[k]);
        at = fan.tets.back();
      } else {
        for (int k = sz - 2; k >= 0; --k) c.steps.push_back(m.opposite[fan.exits[k]]);
        at = fan.tets.front();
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
