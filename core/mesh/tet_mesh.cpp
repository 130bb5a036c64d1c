#include "core/mesh/tet_mesh.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

#include "core/mesh/tet_orientation.h"
#include "core/util/error.h"

namespace hexable {

namespace {

bool even_permutation(const std::array<int, 4>& p) {
  int inversions = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) inversions += p[i] > p[j];
  return inversions % 2 == 0;
}

// For tetrahedron `tet` and its edge {a, b} directed a -> b: the local vertices c, d with
// (a, b, c, d) an even permutation, so that the fan turns counter-clockwise about a -> b from
// face (a, b, c) to face (a, b, d); the fan leaves through the half-face opposite c.
std::array<int, 2> fan_sides(const std::array<int, 4>& tet, int a, int b) {
  int la = -1, lb = -1;
  for (int i = 0; i < 4; ++i) {
    if (tet[i] == a) la = i;
    if (tet[i] == b) lb = i;
  }
  int c = -1, d = -1;
  for (int i = 0; i < 4; ++i)
    if (i != la && i != lb) (c < 0 ? c : d) = i;
  if (!even_permutation({la, lb, c, d})) std::swap(c, d);
  return {c, d};
}

void check_ids(const TetMesh& m) {
  const int nv = m.num_vertices();
  for (int t = 0; t < m.num_tets(); ++t) {
    const auto& tet = m.tets[t];
    for (int i = 0; i < 4; ++i) {
      if (tet[i] < 0 || tet[i] >= nv)
        throw Error(tet_name(t) + ": vertex id " + std::to_string(tet[i]) + " out of range (" +
                    std::to_string(nv) + " vertices)");
      for (int j = 0; j < i; ++j)
        if (tet[i] == tet[j])
          throw Error(tet_name(t) + ": repeated vertex " + vert_name(tet[i]));
      for (double x : m.points[tet[i]])
        if (!std::isfinite(x))
          throw Error(tet_name(t) + ": a vertex has non-finite coordinates");
    }
  }
}

void check_duplicates(const TetMesh& m) {
  std::vector<std::pair<std::array<int, 4>, int>> keys(m.num_tets());
  for (int t = 0; t < m.num_tets(); ++t) {
    keys[t] = {m.tets[t], t};
    std::sort(keys[t].first.begin(), keys[t].first.end());
  }
  std::sort(keys.begin(), keys.end());
  for (std::size_t i = 1; i < keys.size(); ++i)
    if (keys[i].first == keys[i - 1].first)
      throw Error(tet_name(keys[i].second) + ": duplicate of " + tet_name(keys[i - 1].second));
}

void build_opposites(TetMesh& m) {
  struct Key {
    std::array<int, 3> v;
    int h;
  };
  std::vector<Key> keys(m.num_half_faces());
  for (int h = 0; h < m.num_half_faces(); ++h) {
    keys[h] = {m.half_face_vertices(h), h};
    std::sort(keys[h].v.begin(), keys[h].v.end());
  }
  std::sort(keys.begin(), keys.end(),
            [](const Key& a, const Key& b) { return a.v != b.v ? a.v < b.v : a.h < b.h; });
  m.opposite.assign(m.num_half_faces(), -1);
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i;
    while (j < keys.size() && keys[j].v == keys[i].v) ++j;
    const auto& v = keys[i].v;
    auto face_name = [&] {
      return "face (" + vert_name(v[0]) + " " + vert_name(v[1]) + " " + vert_name(v[2]) + ")";
    };
    if (j - i > 2)
      throw Error("non-manifold " + face_name() + ": shared by " + tet_name(keys[i].h / 4) + ", " +
                  tet_name(keys[i + 1].h / 4) + " and " + tet_name(keys[i + 2].h / 4));
    if (j - i == 2) {
      const int h0 = keys[i].h, h1 = keys[i + 1].h;
      // Two positively oriented tetrahedra on opposite sides see the face with opposite
      // orientations; the same orientation means that they overlap.
      auto a = m.half_face_vertices(h0), b = m.half_face_vertices(h1);
      std::rotate(b.begin(), std::find(b.begin(), b.end(), a[0]), b.end());
      if (b[1] == a[1])
        throw Error(face_name() + ": " + tet_name(h0 / 4) + " and " + tet_name(h1 / 4) +
                    " lie on the same side of it (overlapping tetrahedra)");
      m.opposite[h0] = h1;
      m.opposite[h1] = h0;
    }
    i = j;
  }
}

void build_vertex_stars(TetMesh& m) {
  const int nv = m.num_vertices();
  m.vert_offset.assign(nv + 1, 0);
  for (const auto& tet : m.tets)
    for (int v : tet) ++m.vert_offset[v + 1];
  std::partial_sum(m.vert_offset.begin(), m.vert_offset.end(), m.vert_offset.begin());
  m.vert_tets.resize(m.vert_offset[nv]);
  std::vector<int> fill(m.vert_offset.begin(), m.vert_offset.end() - 1);
  for (int t = 0; t < m.num_tets(); ++t)
    for (int v : m.tets[t]) m.vert_tets[fill[v]++] = t;
}

void build_edges(TetMesh& m) {
  // Edges from vertex stars: for each vertex a the sorted distinct neighbours b > a, so edges
  // come out sorted by (a, b) and tet_edges is found by binary search.
  const int nv = m.num_vertices();
  std::vector<int> edge_start(nv + 1, 0), nbr;
  std::vector<int> all_b;
  for (int a = 0; a < nv; ++a) {
    nbr.clear();
    for (int t : vertex_tets(m, a))
      for (int b : m.tets[t])
        if (b > a) nbr.push_back(b);
    std::sort(nbr.begin(), nbr.end());
    nbr.erase(std::unique(nbr.begin(), nbr.end()), nbr.end());
    edge_start[a + 1] = edge_start[a] + static_cast<int>(nbr.size());
    all_b.insert(all_b.end(), nbr.begin(), nbr.end());
  }
  m.edges.resize(all_b.size());
  for (int a = 0; a < nv; ++a)
    for (int e = edge_start[a]; e < edge_start[a + 1]; ++e) m.edges[e] = {a, all_b[e]};
  m.tet_edges.resize(m.num_tets());
  std::vector<int> count(m.edges.size() + 1, 0);
  for (int t = 0; t < m.num_tets(); ++t)
    for (int k = 0; k < 6; ++k) {
      int a = m.tets[t][kTetEdge[k][0]], b = m.tets[t][kTetEdge[k][1]];
      if (a > b) std::swap(a, b);
      const auto first = all_b.begin() + edge_start[a], last = all_b.begin() + edge_start[a + 1];
      const int e = static_cast<int>(std::lower_bound(first, last, b) - all_b.begin());
      m.tet_edges[t][k] = e;
      ++count[e + 1];
    }
  m.fan_offset.assign(count.begin(), count.end());
  std::partial_sum(m.fan_offset.begin(), m.fan_offset.end(), m.fan_offset.begin());
}

// Orders each edge's tetrahedra into its fan by walking across the faces containing the edge.
void build_fans(TetMesh& m) {
  const int ne = m.num_edges();
  std::vector<int> any_tet(ne, -1);
  for (int t = m.num_tets() - 1; t >= 0; --t)
    for (int k = 0; k < 6; ++k) any_tet[m.tet_edges[t][k]] = t;  // smallest incident tet
  m.fan_tets.assign(m.fan_offset[ne], -1);
  m.fan_exit.assign(m.fan_offset[ne], -1);
  m.edge_boundary.assign(ne, 0);
  m.fan_entry_boundary.assign(ne, -1);
  for (int e = 0; e < ne; ++e) {
    const int a = m.edges[e][0], b = m.edges[e][1], n = m.fan_size(e);
    // Walk backwards (through the entry faces) to the boundary, or once around.
    int start = any_tet[e];
    for (int steps = 0;; ++steps) {
      const int entry = half_face(start, fan_sides(m.tets[start], a, b)[1]);
      const int prev = m.opposite[entry];
      if (prev < 0) {
        m.edge_boundary[e] = 1;
        m.fan_entry_boundary[e] = entry;
        break;
      }
      if (prev / 4 == any_tet[e] || steps > n) break;
      start = prev / 4;
    }
    if (!m.edge_boundary[e]) start = any_tet[e];
    int t = start, k = 0;
    for (;;) {
      if (k == n)
        throw Error(edge_name(e) + " (" + vert_name(a) + " " + vert_name(b) +
                    "): its tetrahedra do not form one fan (non-manifold edge)");
      const int exit = half_face(t, fan_sides(m.tets[t], a, b)[0]);
      m.fan_tets[m.fan_offset[e] + k] = t;
      m.fan_exit[m.fan_offset[e] + k] = exit;
      ++k;
      const int next = m.opposite[exit];
      if (next < 0 || next / 4 == start) break;
      t = next / 4;
    }
    if (k != n)
      throw Error(edge_name(e) + " (" + vert_name(a) + " " + vert_name(b) + "): " +
                  std::to_string(n) + " tetrahedra but a fan of " + std::to_string(k) +
                  " (non-manifold edge)");
  }
  m.vertex_boundary.assign(m.num_vertices(), 0);
  for (int h = 0; h < m.num_half_faces(); ++h)
    if (m.opposite[h] < 0)
      for (int v : m.half_face_vertices(h)) m.vertex_boundary[v] = 1;
}

}  // namespace

double tet_signed_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return orient3d(a, b, c, d) / 6.0;
}

std::array<int, 3> TetMesh::half_face_vertices(int h) const {
  const auto& t = tets[h / 4];
  const auto& f = kTetFace[h % 4];
  return {t[f[0]], t[f[1]], t[f[2]]};
}

Vec3 TetMesh::half_face_normal(int h) const {
  const auto f = half_face_vertices(h);
  const Vec3 &a = points[f[0]], &b = points[f[1]], &c = points[f[2]];
  return unit(cross(sub(b, a), sub(c, a)));
}

TetMesh build_tet_mesh(std::vector<Vec3> points, std::vector<std::array<int, 4>> tets,
                       std::vector<std::string>* warnings) {
  return build_tet_mesh_oriented(std::move(points), std::move(tets), warnings, TetOrientation::kGeometry);
}

TetMesh build_tet_mesh_oriented(std::vector<Vec3> points, std::vector<std::array<int, 4>> tets,
                                std::vector<std::string>* warnings, TetOrientation how) {
  TetMesh m;
  m.points = std::move(points);
  m.tets = std::move(tets);
  if (m.tets.empty()) throw Error("empty tet mesh: no tetrahedra");
  check_ids(m);
  orient_tets(m.points, m.tets, how, warnings);
  check_duplicates(m);
  build_opposites(m);
  build_vertex_stars(m);
  build_edges(m);
  build_fans(m);
  m.tags.vertex.assign(m.num_vertices(), -1);
  m.tags.edge.assign(m.num_edges(), -1);
  m.tags.half_face.assign(m.num_half_faces(), -1);
  return m;
}

int find_edge(const TetMesh& m, int a, int b) {
  if (a > b) std::swap(a, b);
  if (a < 0 || b >= m.num_vertices()) return -1;
  for (int t : vertex_tets(m, a)) {
    for (int i = 0; i < 6; ++i) {
      const int e = m.tet_edges[t][i];
      if (m.edges[e][0] == a && m.edges[e][1] == b) return e;
    }
  }
  return -1;
}

int find_face(const TetMesh& m, int a, int b, int c) {
  if (a < 0 || a >= m.num_vertices()) return -1;
  std::array<int, 3> want = {a, b, c};
  std::sort(want.begin(), want.end());
  for (int t : vertex_tets(m, a))
    for (int i = 0; i < 4; ++i) {
      const int h = half_face(t, i);
      auto f = m.half_face_vertices(h);
      std::sort(f.begin(), f.end());
      if (f == want) return m.opposite[h] >= 0 ? std::min(h, m.opposite[h]) : h;
    }
  return -1;
}

int find_boundary_face(const TetMesh& m, int a, int b, int c) {
  const int h = find_face(m, a, b, c);
  return h >= 0 && m.opposite[h] < 0 ? h : -1;
}

void validate(const TetMesh& m) {
  auto fail = [](const std::string& s) { throw Error("invalid tet mesh: " + s); };
  if (static_cast<int>(m.opposite.size()) != m.num_half_faces()) fail("opposite array size");
  for (int h = 0; h < m.num_half_faces(); ++h) {
    const int o = m.opposite[h];
    if (o < 0) continue;
    if (o >= m.num_half_faces() || m.opposite[o] != h || o / 4 == h / 4)
      fail(half_face_name(h) + ": opposite " + half_face_name(o) + " is not mutual");
    auto a = m.half_face_vertices(h), b = m.half_face_vertices(o);
    std::reverse(b.begin(), b.end());
    std::rotate(b.begin(), std::find(b.begin(), b.end(), a[0]), b.end());
    if (a != b) fail(half_face_name(h) + " and " + half_face_name(o) + " are not the same face reversed");
  }
  if (static_cast<int>(m.fan_offset.size()) != m.num_edges() + 1) fail("fan offsets size");
  for (int e = 0; e < m.num_edges(); ++e) {
    const int a = m.edges[e][0], b = m.edges[e][1];
    if (!(a < b)) fail(edge_name(e) + ": endpoints not increasing");
    const EdgeFan fan = edge_fan(m, e);
    const int n = fan.size();
    for (int k = 0; k < n; ++k) {
      const int t = fan.tets[k], x = fan.exits[k];
      const auto& tv = m.tets[t];
      if (std::count(tv.begin(), tv.end(), a) != 1 || std::count(tv.begin(), tv.end(), b) != 1)
        fail(edge_name(e) + ": fan " + tet_name(t) + " does not contain the edge");
      if (x / 4 != t) fail(edge_name(e) + ": fan exit " + half_face_name(x) + " not of " + tet_name(t));
      const int next = m.opposite[x];
      const bool last = k + 1 == n;
      if (last && m.edge_boundary[e] != (next < 0))
        fail(edge_name(e) + ": boundary flag disagrees with its fan");
      if (next >= 0 && next / 4 != fan.tets[last ? 0 : k + 1])
        fail(edge_name(e) + ": fan is not connected after " + tet_name(t));
    }
  }
  if (static_cast<int>(m.vert_offset.size()) != m.num_vertices() + 1) fail("vertex star offsets size");
  for (int v = 0; v < m.num_vertices(); ++v) {
    const std::span<const int> star = vertex_tets(m, v);
    for (int t : star)
      if (std::count(m.tets[t].begin(), m.tets[t].end(), v) != 1) fail(vert_name(v) + ": star lists " + tet_name(t));
    if (std::adjacent_find(star.begin(), star.end(), std::greater_equal<int>()) != star.end())
      fail(vert_name(v) + ": star not in increasing order");
  }
  if (static_cast<int>(m.tags.vertex.size()) != m.num_vertices() ||
      static_cast<int>(m.tags.edge.size()) != m.num_edges() ||
      static_cast<int>(m.tags.half_face.size()) != m.num_half_faces())
    fail("feature tag arrays are not sized to the mesh");
  for (int h = 0; h < m.num_half_faces(); ++h)
    if (m.opposite[h] >= 0 && m.tags.half_face[h] != m.tags.half_face[m.opposite[h]])
      fail(half_face_name(h) + ": surface tag differs from its opposite's");
}

}  // namespace hexable
