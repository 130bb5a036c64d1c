#include "core/field/frames/winding_targets.h"

#include <cmath>
#include <deque>

#include "core/field/frames/frame_constraints.h"

namespace hexable {

namespace {

// The axis of admissible interior edge e in the chart of its first fan tetrahedron: EdgeType
// gives it in the chart of axis_tet, carried forward around the fan from there.
Dir first_fan_axis(const TetMesh& m, const OctField& f, int e, const EdgeType& type) {
  const EdgeFan fan = edge_fan(m, e);
  int k = 0;
  while (fan.tets[k] != type.axis_tet) ++k;
  Dir d = type.axis;
  for (; k < fan.size(); ++k) d = f.matching[fan.exits[k]].apply(d);
  return d;
}

struct EdgeWinding {
  Quat own = kQuatIdentity;  // the product of the lifts signed by the frames
  Quat target = kQuatIdentity;
  bool free = false;
};

EdgeWinding edge_winding(const TetMesh& m, const OctField& f, int e, const EdgeType& ty) {
  const EdgeFan fan = edge_fan(m, e);
  EdgeWinding w;
  Quat table = kQuatIdentity;
  bool agree = true;
  for (int k = 0; k < fan.size(); ++k) {
    const int h = fan.exits[k], o = m.opposite[h];
    const Quat& l = f.matching[h].quaternion();
    const double s = quat_dot(quat_mul(f.frames[h / 4], quat_conj(l)), f.frames[o / 4]) < 0 ? -1 : 1;
    table = quat_mul(l, table);
    w.own = quat_mul(quat_scale(l, s), w.own);
    agree = agree && derived_matching(f.frames[h / 4], f.frames[o / 4]) == f.matching[h];
  }
  if (ty.holonomy.is_identity()) return w;  // target +1
  if (agree) {
    w.target = w.own;
    return w;
  }
  w.free = true;
  if (ty.kind == EdgeKind::admissible && std::abs(table[0]) < 1e-9)
    w.target = index_lift(-2, dir_vector(first_fan_axis(m, f, e, ty)));
  else
    w.target = table[0] < 0 ? quat_scale(table, -1) : table;
  return w;
}

}  // namespace

WindingTargets winding_targets(const TetMesh& m, const OctField& f, const std::vector<EdgeType>& types) {
  WindingTargets out;
  out.holonomy.assign(m.num_edges(), std::nullopt);
  std::vector<char> odd(m.num_vertices(), 0), free(m.num_edges(), 0);
  std::vector<std::vector<int>> free_at(m.num_vertices());
  for (int e = 0; e < m.num_edges(); ++e) {
    if (m.edge_boundary[e]) continue;
    const EdgeWinding w = edge_winding(m, f, e, types[e]);
    out.holonomy[e] = w.target;
    if (quat_dot(w.own, w.target) < 0)
      for (int v : m.edges[e]) odd[v] ^= 1;
    if (!w.free) continue;
    free[e] = 1;
    ++out.free_edges;
    for (int v : m.edges[e]) free_at[v].push_back(e);
  }
  // T-join: each odd interior vertex, in order, to the nearest odd or boundary vertex by free edges.
  for (int s = 0; s < m.num_vertices(); ++s) {
    if (!odd[s] || m.vertex_boundary[s]) continue;
    std::vector<int> via(m.num_vertices(), -2);  // the edge a vertex was reached by (-1: start)
    std::deque<int> queue{s};
    via[s] = -1;
    int end = -1;
    while (!queue.empty() && end < 0) {
      const int v = queue.front();
      queue.pop_front();
      for (int e : free_at[v]) {
        const int w = m.edges[e][0] == v ? m.edges[e][1] : m.edges[e][0];
        if (via[w] != -2) continue;
        via[w] = e;
        if (odd[w] || m.vertex_boundary[w]) {
          end = w;
          break;
        }
        queue.push_back(w);
      }
    }
    if (end < 0) {
      out.unpaired_vertices.push_back(s);
      continue;
    }
    odd[s] = 0;
    odd[end] = 0;
    for (int v = end; via[v] >= 0;) {
      const int e = via[v];
      out.holonomy[e] = quat_scale(*out.holonomy[e], -1);
      ++out.flipped_edges;
      v = m.edges[e][0] == v ? m.edges[e][1] : m.edges[e][0];
    }
  }
  return out;
}

}  // namespace hexable
