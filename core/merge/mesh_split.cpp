#include "core/merge/mesh_split.h"

#include <algorithm>
#include <map>

#include "core/mesh/tet_edit.h"
#include "core/util/error.h"

namespace hexable {

namespace {

using Key = std::pair<int, int>;
Key key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

// The vertices of the offending elements of tetrahedron t (two singular edges, two boundary
// faces, or one of each), or empty if t is fine.
std::pair<std::vector<int>, std::vector<int>> conflict(const TetMesh& m, const std::vector<int>& idx, int t) {
  std::vector<std::vector<int>> edges, faces;
  for (int k = 0; k < 6; ++k) {
    const int e = m.tet_edges[t][k];
    if (idx[e] != 0) edges.push_back({m.edges[e][0], m.edges[e][1]});
  }
  for (int i = 0; i < 4; ++i)
    if (m.opposite[4 * t + i] < 0) {
      const auto f = m.half_face_vertices(4 * t + i);
      faces.push_back({f[0], f[1], f[2]});
    }
  if (edges.size() >= 2) return {edges[0], edges[1]};
  if (faces.size() >= 2) return {faces[0], faces[1]};
  if (edges.size() == 1 && faces.size() == 1) {
    const auto& f = faces[0];
    const bool contains = std::find(f.begin(), f.end(), edges[0][0]) != f.end() &&
                          std::find(f.begin(), f.end(), edges[0][1]) != f.end();
    const int ge = find_edge(m, edges[0][0], edges[0][1]);
    if (!contains || !m.edge_boundary[ge]) return {edges[0], faces[0]};
  }
  return {};
}

}  // namespace

SplitResult split_for_merging(const SplitInput& in, int max_rounds) {
  SplitResult out;
  out.mesh = in.mesh;
  out.index4 = in.index4;
  for (int round = 0; round <= max_rounds; ++round) {
    const TetMesh& m = out.mesh;
    std::vector<Key> to_split;
    for (int t = 0; t < m.num_tets(); ++t) {
      const auto [x, y] = conflict(m, out.index4, t);
      if (x.empty()) continue;
      int a = -1, b = -1;
      for (int u : x)
        if (std::find(y.begin(), y.end(), u) == y.end()) a = u;
      for (int u : y)
        if (std::find(x.begin(), x.end(), u) == x.end()) b = u;
      if (a < 0 || b < 0) throw Error(tet_name(t) + ": its constrained elements cannot be separated by an edge split");
      to_split.push_back(key(a, b));
    }
    if (to_split.empty()) return out;
    if (round == max_rounds)
      throw Error("mesh splits: conflicts remain after " + std::to_string(max_rounds) + " rounds");
    std::sort(to_split.begin(), to_split.end());
    to_split.erase(std::unique(to_split.begin(), to_split.end()), to_split.end());
    std::map<Key, int> index;
    for (int e = 0; e < m.num_edges(); ++e)
      if (out.index4[e] != 0) index[key(m.edges[e][0], m.edges[e][1])] = out.index4[e];
    std::vector<Vec3> points = m.points;
    std::vector<std::array<int, 4>> tets = m.tets;
    for (const Key& k : to_split) {
      const int a = k.first, b = k.second, mid = static_cast<int>(points.size());
      points.push_back({(points[a][0] + points[b][0]) / 2, (points[a][1] + points[b][1]) / 2,
                        (points[a][2] + points[b][2]) / 2});
      split_tets_at_edge(tets, a, b, mid);
      const auto it = index.find(k);
      if (it != index.end()) {
        index[key(a, mid)] = it->second;
        index[key(mid, b)] = it->second;
        index.erase(it);
      }
      ++out.splits;
    }
    out.mesh = build_tet_mesh(std::move(points), std::move(tets));
    out.index4.assign(out.mesh.num_edges(), 0);
    for (int e = 0; e < out.mesh.num_edges(); ++e) {
      const auto f = index.find(key(out.mesh.edges[e][0], out.mesh.edges[e][1]));
      if (f != index.end()) out.index4[e] = f->second;
    }
  }
  return out;
}

}  // namespace hexable
