#include "core/repair/geometric/graph_guard.h"

#include "core/field/edge_type.h"
#include "core/mesh/tet_edit.h"
#include "core/repair/check/local_check.h"

namespace hexable {

namespace {

bool same_reading(const EdgeType& x, const EdgeType& y) {
  return x.kind == y.kind && x.index4 == y.index4 && x.valence == y.valence && x.axis == y.axis &&
         x.holonomy == y.holonomy;
}

}  // namespace

bool GraphGuard::keeps(TetMesh& m, int v, const Vec3& x) const {
  if (!enabled_) return true;
  const std::vector<int> edges = vertex_edges(m, v);
  std::vector<EdgeType> before;
  std::vector<int> nodes;
  bool singular_v = false;
  for (int e : edges) {
    before.push_back(edge_type(m, f_, e));
    if (before.back().kind == EdgeKind::regular) continue;
    singular_v = true;
    nodes.push_back(m.edges[e][0] == v ? m.edges[e][1] : m.edges[e][0]);
  }
  if (singular_v) nodes.push_back(v);
  const LocalCounts c0 = nodes.empty() ? LocalCounts{} : local_counts(m, f_, nodes, table_);
  const Vec3 p = m.points[v];
  m.points[v] = x;
  bool ok = true;
  for (std::size_t k = 0; ok && k < edges.size(); ++k) ok = same_reading(before[k], edge_type(m, f_, edges[k]));
  if (ok && !nodes.empty()) {
    const LocalCounts c1 = local_counts(m, f_, nodes, table_);
    ok = c1.non_meshable == c0.non_meshable && c1.zipper == c0.zipper;
  }
  m.points[v] = p;
  return ok;
}

}  // namespace hexable
