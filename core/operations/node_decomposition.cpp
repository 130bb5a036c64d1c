#include "core/operations/node_decomposition.h"

#include <algorithm>
#include <map>
#include <queue>

#include "core/operations/arc_zip.h"
#include "core/operations/local_check.h"

namespace hexable {

namespace {

bool feature_edge(const TetMesh& m, int e) { return !m.tags.edge.empty() && m.tags.edge[e] >= 0; }
bool feature_face(const TetMesh& m, int h) { return !m.tags.half_face.empty() && m.tags.half_face[h] >= 0; }

struct Star {
  std::map<int, int> edge_to;                 // link vertex w -> edge (v, w)
  std::map<int, std::vector<int>> neighbours;  // link graph
};

Star star_of(const TetMesh& m, int v) {
  Star s;
  for (int k = m.vert_offset[v]; k < m.vert_offset[v + 1]; ++k) {
    const int t = m.vert_tets[k];
    std::vector<int> others;
    for (int x : m.tets[t])
      if (x != v) others.push_back(x);
    for (int i = 0; i < 3; ++i) {
      const int x = others[i], y = others[(i + 1) % 3];
      s.neighbours[x].push_back(y);
      s.neighbours[y].push_back(x);
    }
    for (int i = 0; i < 6; ++i) {
      const int a = m.tets[t][kTetEdge[i][0]], b = m.tets[t][kTetEdge[i][1]];
      if (a == v || b == v) s.edge_to[a == v ? b : a] = m.tet_edges[t][i];
    }
  }
  for (auto& [w, nb] : s.neighbours) {
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
  }
  return s;
}

// Shortest link path from a to b through allowed inner vertices (not in `banned`).
std::vector<int> link_path(const Star& s, int a, int b, const std::vector<char>& inner_ok_by_rank,
                           const std::map<int, int>& rank, const std::vector<int>& banned) {
  std::map<int, int> prev;
  std::queue<int> q;
  prev[a] = a;
  q.push(a);
  while (!q.empty()) {
    const int x = q.front();
    q.pop();
    if (x == b) break;
    for (int y : s.neighbours.at(x)) {
      if (prev.count(y)) continue;
      if (y != b && (!inner_ok_by_rank[rank.at(y)] || std::count(banned.begin(), banned.end(), y))) continue;
      prev[y] = x;
      q.push(y);
    }
  }
  if (!prev.count(b)) return {};
  std::vector<int> path = {b};
  while (path.back() != a) path.push_back(prev[path.back()]);
  std::reverse(path.begin(), path.end());
  return path;
}

int edge_defects(const TetMesh& m, const OctField& f, const std::vector<int>& edges) {
  int d = 0;
  for (int e : edges) d += edge_defect(m, f, e, edge_type(m, f, e)) != EdgeDefect::none;
  return d;
}

}  // namespace

RepairOutcome detach_singular_arc(const TetMesh& m, OctField& f, int v, const SignatureTable& table,
                                  int max_candidates) {
  RepairOutcome out;
  const Star s = star_of(m, v);
  std::map<int, int> rank;
  std::vector<char> inner_ok;
  std::vector<int> singular;
  for (const auto& [w, e] : s.edge_to) {
    rank[w] = static_cast<int>(inner_ok.size());
    const EdgeType t = edge_type(m, f, e);
    inner_ok.push_back(t.kind == EdgeKind::regular && !feature_edge(m, e));
    if (t.kind == EdgeKind::admissible && !feature_edge(m, e) && !m.edge_boundary[e]) singular.push_back(w);
  }
  if (singular.size() < 2) {
    out.reason = vert_name(v) + ": fewer than two interior singular edges off feature curves";
    return out;
  }
  int tried = 0;
  for (int a : singular)
    for (int b : singular) {
      if (a == b) continue;
      std::vector<int> banned;
      for (int attempt = 0; attempt < 2 && tried < max_candidates; ++attempt) {
        const std::vector<int> path = link_path(s, a, b, inner_ok, rank, banned);
        if (path.size() < 2) break;
        banned.assign(path.begin() + 1, path.end() - 1);
        std::vector<int> disk;
        bool ok = true;
        for (std::size_t i = 0; i + 1 < path.size() && ok; ++i) {
          const int h = oriented_half_face(m, v, path[i], path[i + 1]);
          ok = h >= 0 && !feature_face(m, h);
          disk.push_back(h);
        }
        if (!ok) continue;
        ++tried;
        // Only v and the path vertices end changed edges, so only they can change class.
        std::vector<int> verts = {v};
        verts.insert(verts.end(), path.begin(), path.end());
        const int before_vertices = local_non_meshable_vertices(m, f, verts, table);
        const std::vector<int> boundary = disk_boundary_edges(m, disk);
        const int edges_before = edge_defects(m, f, boundary);
        std::vector<Oct> saved;
        for (int h : disk) saved.push_back(f.matching[h]);
        const TwistOutcome z = zip_arc(m, f, disk, s.edge_to.at(a));
        if (!z.ok) continue;
        if (edge_defects(m, f, boundary) <= edges_before &&
            local_non_meshable_vertices(m, f, verts, table) < before_vertices) {
          out.repaired = true;
          out.changed_edges = z.changed_edges;
          return out;
        }
        for (std::size_t i = 0; i < disk.size(); ++i) {
          f.matching[disk[i]] = saved[i];
          f.matching[m.opposite[disk[i]]] = saved[i].inverse();
        }
      }
    }
  out.reason = vert_name(v) + ": " + std::to_string(tried) +
               " arc detachments tried, none lowers the non-meshable vertices of its one-ring";
  return out;
}

}  // namespace hexable
