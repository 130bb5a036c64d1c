#include "core/merge/problem/node_paths.h"

#include <algorithm>
#include <deque>

#include "core/util/error.h"

namespace hexable {

std::vector<int> reverse_path(const TetMesh& m, const std::vector<int>& path) {
  std::vector<int> r;
  r.reserve(path.size());
  for (auto it = path.rbegin(); it != path.rend(); ++it) r.push_back(m.opposite[*it]);
  return r;
}

std::vector<int> StarTree::path_to_root(int tet) const {
  std::vector<int> path;
  for (;;) {
    const auto it = std::find(tets.begin(), tets.end(), tet);
    if (it == tets.end()) throw Error(tet_name(tet) + " is not in the vertex star");
    const std::size_t i = static_cast<std::size_t>(it - tets.begin());
    if (parent[i] < 0) return path;
    path.push_back(parent[i]);
    tet = parent_tet[i];
  }
}

std::vector<int> singular_star_faces(const TetMesh& m, const std::vector<int>& index4, int v) {
  const std::span<const int> star = vertex_tets(m, v);
  const auto first = star.begin(), last = star.end();
  // Position in the star (vert_tets lists it in increasing order, tet_mesh.h).
  auto index = [&](int t) { return static_cast<std::size_t>(std::lower_bound(first, last, t) - first); };
  std::vector<char> reached(static_cast<std::size_t>(last - first), 0), done(reached.size(), 0);
  std::vector<int> queue, faces;
  for (auto it = first; it != last; ++it)
    for (int e : m.tet_edges[*it])
      if (index4[e] != 0 && (m.edges[e][0] == v || m.edges[e][1] == v)) {
        reached[index(*it)] = 1;
        queue.push_back(*it);
        break;
      }
  // Each face once, from the tetrahedron taken first: a free tetrahedron joins the chart that
  // reaches it first.
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const int t = queue[q];
    done[index(t)] = 1;
    for (int i = 0; i < 4; ++i) {
      const int o = m.opposite[half_face(t, i)];
      if (m.tets[t][i] == v || o < 0) continue;  // the face opposite v does not contain it
      const std::size_t u = index(o / 4);
      if (done[u]) continue;
      faces.push_back(half_face(t, i));
      if (!reached[u]) {
        reached[u] = 1;
        queue.push_back(o / 4);
      }
    }
  }
  return faces;
}

StarTree star_tree(const TetMesh& m, int v, int root, const std::vector<int>& group) {
  // 0-1 breadth-first search: entering a tetrahedron of another aligned group costs 1.
  const std::span<const int> in_star = vertex_tets(m, v);
  std::vector<int> star(in_star.begin(), in_star.end());
  std::sort(star.begin(), star.end());
  const int n = static_cast<int>(star.size());
  auto index = [&](int t) { return static_cast<int>(std::lower_bound(star.begin(), star.end(), t) - star.begin()); };
  auto grp = [&](int t) { return group.empty() ? -1 : group[t]; };
  std::vector<int> dist(n, 1 << 30), par(n, -1), par_tet(n, -1);
  std::vector<char> done(n, 0);
  std::deque<int> q{root};
  dist[index(root)] = 0;
  StarTree s;
  s.root = root;
  while (!q.empty()) {
    const int t = q.front();
    q.pop_front();
    const int ti = index(t);
    if (done[ti]) continue;
    done[ti] = 1;
    s.tets.push_back(t);
    s.parent.push_back(par[ti]);
    s.parent_tet.push_back(par_tet[ti]);
    for (int k = 0; k < 4; ++k) {
      if (m.tets[t][k] == v) continue;  // the face opposite v does not contain it
      const int o = m.opposite[half_face(t, k)];
      if (o < 0) continue;
      const int u = o / 4, ui = index(u);
      const int w = (grp(u) != -1 && grp(u) != grp(t)) ? 1 : 0;
      if (done[ui] || dist[ti] + w >= dist[ui]) continue;
      dist[ui] = dist[ti] + w;
      par[ui] = o;
      par_tet[ui] = t;
      if (w == 0) q.push_front(u);
      else q.push_back(u);
    }
  }
  return s;
}

std::vector<RingTriangle> boundary_ring(const TetMesh& m, int c) {
  std::vector<RingTriangle> all;
  for (int t : vertex_tets(m, c)) {
    for (int i = 0; i < 4; ++i) {
      const int h = half_face(t, i);
      if (m.opposite[h] >= 0 || m.tets[t][i] == c) continue;
      const auto f = m.half_face_vertices(h);
      const int at = static_cast<int>(std::find(f.begin(), f.end(), c) - f.begin());
      all.push_back({h, f[(at + 1) % 3], f[(at + 2) % 3]});
    }
  }
  if (all.empty()) return all;
  std::vector<RingTriangle> ring{all[0]};
  while (ring.size() < all.size()) {
    const int q = ring.back().q;
    const auto it = std::find_if(all.begin(), all.end(), [&](const RingTriangle& r) { return r.p == q; });
    if (it == all.end() || it->half_face == ring[0].half_face)
      throw Error(vert_name(c) + ": the boundary around the vertex is not a disc");
    ring.push_back(*it);
  }
  if (ring.back().q != ring[0].p) throw Error(vert_name(c) + ": the boundary around the vertex is not a disc");
  return ring;
}

SectorWalk sector_walk(const TetMesh& m, int c, int x0, int x1) {
  const std::vector<RingTriangle> ring = boundary_ring(m, c);
  const auto start = std::find_if(ring.begin(), ring.end(), [&](const RingTriangle& r) { return r.p == x0; });
  if (start == ring.end()) throw Error(vert_name(c) + ": " + vert_name(x0) + " is not on its boundary ring");
  SectorWalk w;
  std::size_t i = static_cast<std::size_t>(start - ring.begin());
  w.t0 = ring[i].half_face / 4;
  for (std::size_t steps = 0; steps < ring.size(); ++steps) {
    const RingTriangle& cur = ring[i];
    if (cur.q == x1) {
      w.t1 = cur.half_face / 4;
      return w;
    }
    const int e = find_edge(m, c, cur.q);
    const EdgeFan fan = edge_fan(m, e);
    const int n = fan.size();
    if (fan.tets[0] == cur.half_face / 4) {
      for (int k = 0; k + 1 < n; ++k) w.path.push_back(fan.exits[k]);
    } else {
      for (int k = n - 2; k >= 0; --k) w.path.push_back(m.opposite[fan.exits[k]]);
    }
    i = (i + 1) % ring.size();
  }
  throw Error(vert_name(c) + ": " + vert_name(x1) + " is not on its boundary ring");
}

Dir outgoing(const TetMesh& m, int centre, int far) {
  const int e = find_edge(m, centre, far);
  if (e < 0) throw Error(vert_name(centre) + "-" + vert_name(far) + " is not an edge");
  return m.edges[e][0] == centre ? kEdgeAxis : make_dir(dir_axis(kEdgeAxis), -1);
}

NodeConstraint sector_constraint(const TetMesh& m, int centre, int x0, int x1, int quarters) {
  NodeConstraint c;
  c.kind = NodeKind::sector;
  c.centre = centre;
  c.far = {x0, x1};
  c.sector_quarters = quarters;
  const SectorWalk w = sector_walk(m, centre, x0, x1);
  c.common_tet = w.t1;
  const Dir d0 = outgoing(m, centre, x0), d1 = outgoing(m, centre, x1);
  c.elements = {{w.t0, w.path, d0, Oct::rot(2, -quarters).apply(Dir::PosX)}, {w.t0, w.path, kNormalAxis, Dir::PosZ},
                {w.t1, {}, d1, Dir::PosX}, {w.t1, {}, kNormalAxis, Dir::PosZ}};
  return c;
}

}  // namespace hexable
