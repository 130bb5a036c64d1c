#include "core/mesh/tet_edit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/mesh/tet_orientation.h"
#include "core/mesh/feature_tags.h"
#include "core/util/error.h"

namespace hexable {

namespace {

using Pair = std::pair<int, int>;
Pair pair_of(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

// The tetrahedra being edited, with the provenance of each and of its four half-faces.
struct Draft {
  std::vector<Vec3> points;
  std::vector<std::array<int, 4>> tets;
  std::vector<int> source;
  std::vector<std::array<FaceSource, 4>> faces;
  std::vector<int> vertex_tag;
  std::map<Pair, int> edge_tag;  // curve tags by vertex pair
};

Draft draft_of(const TetMesh& m) {
  Draft d{m.points, m.tets, {}, {}, m.tags.vertex, {}};
  d.source.resize(m.num_tets());
  d.faces.resize(m.num_tets());
  for (int t = 0; t < m.num_tets(); ++t) {
    d.source[t] = t;
    for (int i = 0; i < 4; ++i) d.faces[t][i] = {half_face(t, i), -1};
  }
  for (int e = 0; e < m.num_edges(); ++e)
    if (m.tags.edge[e] >= 0) d.edge_tag[pair_of(m.edges[e][0], m.edges[e][1])] = m.tags.edge[e];
  return d;
}

TetEdit rebuild(const TetMesh& m, Draft d) {
  TetEdit out;
  // The edits keep every tetrahedron's orientation, so it is kept as listed and the local face
  // indices of the provenance stay right (a degenerate tetrahedron of the input stays one).
  out.mesh = build_tet_mesh_oriented(std::move(d.points), std::move(d.tets), nullptr, TetOrientation::kListed);
  TetMesh& n = out.mesh;
  out.tet_source = std::move(d.source);
  out.face_source.resize(n.num_half_faces());
  for (int t = 0; t < n.num_tets(); ++t)
    for (int i = 0; i < 4; ++i) {
      const FaceSource s = d.faces[t][i];
      out.face_source[half_face(t, i)] = s;
      n.tags.half_face[half_face(t, i)] = s.half_face >= 0 ? m.tags.half_face[s.half_face] : -1;
    }
  n.tags.vertex = std::move(d.vertex_tag);
  n.tags.vertex.resize(n.num_vertices(), -1);
  for (int e = 0; e < n.num_edges(); ++e) {
    const auto it = d.edge_tag.find(pair_of(n.edges[e][0], n.edges[e][1]));
    if (it != d.edge_tag.end()) n.tags.edge[e] = it->second;
  }
  return out;
}

template <class T>
std::vector<T> sorted_unique(std::vector<T> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

template <class T>
std::size_t common(const std::vector<T>& x, const std::vector<T>& y) {
  std::vector<T> both;
  std::set_intersection(x.begin(), x.end(), y.begin(), y.end(), std::back_inserter(both));
  return both.size();
}

// The link of vertex v as sorted vertex, edge and triangle lists; the boundary is coned to the
// virtual vertex `omega`.
struct Link {
  std::vector<int> vertices;
  std::vector<Pair> edges;
  std::vector<std::array<int, 3>> triangles;
};

Link vertex_link(const TetMesh& m, int v, int omega) {
  Link l;
  for (int t : vertex_tets(m, v)) {
    const int i = static_cast<int>(std::find(m.tets[t].begin(), m.tets[t].end(), v) - m.tets[t].begin());
    auto f = m.half_face_vertices(half_face(t, i));
    for (int x : f) l.vertices.push_back(x);
    for (int j = 0; j < 3; ++j) l.edges.push_back(pair_of(f[j], f[(j + 1) % 3]));
    std::sort(f.begin(), f.end());
    l.triangles.push_back(f);
    for (int j = 0; j < 4; ++j) {
      if (j == i || m.opposite[half_face(t, j)] >= 0) continue;
      // A boundary face (v, x, y): the cone adds omega, (x, omega), (y, omega), (x, y, omega).
      std::array<int, 3> g = {omega, -1, -1};
      int s = 1;
      for (int x : m.half_face_vertices(half_face(t, j)))
        if (x != v) g[s++] = x;
      l.vertices.push_back(omega);
      l.edges.push_back(pair_of(g[1], omega));
      l.edges.push_back(pair_of(g[2], omega));
      std::sort(g.begin(), g.end());
      l.triangles.push_back(g);
    }
  }
  l.vertices = sorted_unique(std::move(l.vertices));
  l.edges = sorted_unique(std::move(l.edges));
  l.triangles = sorted_unique(std::move(l.triangles));
  return l;
}

// |Lk(ab)|: the third vertices of the faces containing e and the opposite edges of its
// tetrahedra, n of each for a fan of n; an open fan adds one vertex, omega, and the edges
// (c, omega) of its two boundary faces.
std::size_t edge_link_vertices(const TetMesh& m, int e) { return m.fan_size(e) + 2 * m.edge_boundary[e]; }
std::size_t edge_link_edges(const TetMesh& m, int e) { return m.fan_size(e) + 2 * m.edge_boundary[e]; }

double longest_edge(const std::array<Vec3, 4>& p) {
  double l = 0;
  for (const auto& e : kTetEdge) l = std::max(l, norm(sub(p[e[1]], p[e[0]])));
  return l;
}

// The three ring vertices of a 3-fan and the two new tetrahedra of its flip, oriented as listed.
struct Flip32 {
  std::array<int, 3> fan{};
  std::array<std::array<int, 4>, 2> tets{};
};

Flip32 flip_of(const TetMesh& m, int e) {
  Flip32 f;
  const int a = m.edges[e][0], b = m.edges[e][1];
  const EdgeFan fan = edge_fan(m, e);
  std::array<int, 3> c{};
  for (int k = 0; k < 3; ++k) {
    f.fan[k] = fan.tets[k];
    // The vertex of the exit face of fan tet k other than a and b is shared with the next one.
    for (int x : m.half_face_vertices(fan.exits[k]))
      if (x != a && x != b) c[k] = x;
  }
  if (tet_signed_volume(m.points[c[0]], m.points[c[1]], m.points[c[2]], m.points[a]) < 0) std::swap(c[1], c[2]);
  f.tets[0] = {c[0], c[1], c[2], a};
  f.tets[1] = {c[0], c[2], c[1], b};
  return f;
}

bool positive(const TetMesh& m, const std::array<int, 4>& t) {
  const std::array<Vec3, 4> p = {m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]};
  const double l = longest_edge(p);
  return tet_signed_volume(p[0], p[1], p[2], p[3]) > 1e-12 * l * l * l;
}

Vec3 centroid(const TetMesh& m, const std::array<int, 4>& t) {
  Vec3 c{};
  for (int v : t)
    for (int i = 0; i < 3; ++i) c[i] += m.points[v][i] / 4;
  return c;
}

}  // namespace

std::string flip_refusal(const TetMesh& m, int e) {
  if (e < 0 || e >= m.num_edges()) return edge_name(e) + " out of range";
  if (m.edge_boundary[e]) return edge_name(e) + " is on the boundary";
  if (m.fan_size(e) != 3) return edge_name(e) + " has " + std::to_string(m.fan_size(e)) + " tetrahedra, not 3";
  if (m.tags.edge[e] >= 0) return edge_name(e) + " is on a feature curve";
  for (int h : edge_fan(m, e).exits)
    if (m.tags.half_face[h] >= 0) return edge_name(e) + " has a face on a feature surface";
  const Flip32 f = flip_of(m, e);
  for (const auto& t : f.tets)
    if (!positive(m, t)) return edge_name(e) + ": a new tetrahedron would be flat or inverted";
  return {};
}

std::array<std::array<int, 4>, 2> flip_3_2_tets(const TetMesh& m, int e) { return flip_of(m, e).tets; }

TetEdit flip_edges_3_2(const TetMesh& m, const std::vector<int>& edges) {
  Draft d = draft_of(m);
  std::vector<char> removed(m.num_tets(), 0);
  for (int e : edges) {
    const std::string why = flip_refusal(m, e);
    if (!why.empty()) throw Error("3-2 flip: " + why);
    const Flip32 f = flip_of(m, e);
    for (int t : f.fan) {
      if (removed[t]) throw Error("3-2 flip: " + edge_name(e) + " shares a tetrahedron with another flip");
      removed[t] = 1;
    }
    const int a = m.edges[e][0], b = m.edges[e][1];
    for (int k = 0; k < 2; ++k) {
      const std::array<int, 4>& nt = f.tets[k];
      const int slot = f.fan[k];
      // Face i of the new tetrahedron (opposite nt[i], i < 3) is the face of the old tetrahedron
      // holding its other three vertices, opposite the other end of e there.
      const int other = k == 0 ? b : a;
      std::array<FaceSource, 4> faces{};
      for (int i = 0; i < 3; ++i)
        for (int t : f.fan) {
          const auto& ot = m.tets[t];
          if (std::find(ot.begin(), ot.end(), nt[i]) != ot.end()) continue;
          const int j = static_cast<int>(std::find(ot.begin(), ot.end(), other) - ot.begin());
          faces[i] = {half_face(t, j), -1};
        }
      int nearest = f.fan[0];
      double best = std::numeric_limits<double>::infinity();
      for (int t : f.fan) {
        const double dist = norm(sub(centroid(m, m.tets[t]), centroid(m, nt)));
        if (dist < best) best = dist, nearest = t;
      }
      d.tets[slot] = nt;
      d.source[slot] = nearest;
      d.faces[slot] = faces;
    }
  }
  // Drop the third tetrahedron of each fan, keeping the order of the others.
  std::size_t w = 0;
  for (std::size_t t = 0; t < d.tets.size(); ++t) {
    const bool third = t < removed.size() && removed[t] && d.tets[t] == m.tets[t];
    if (third) continue;
    d.tets[w] = d.tets[t], d.source[w] = d.source[t], d.faces[w] = d.faces[t];
    ++w;
  }
  d.tets.resize(w), d.source.resize(w), d.faces.resize(w);
  return rebuild(m, std::move(d));
}

void split_tets_at_edge(std::vector<std::array<int, 4>>& tets, int a, int b, int mid, std::vector<int>* twin_of) {
  const std::size_t n = tets.size();
  for (std::size_t t = 0; t < n; ++t) {
    auto& tv = tets[t];
    const auto ia = std::find(tv.begin(), tv.end(), a), ib = std::find(tv.begin(), tv.end(), b);
    if (ia == tv.end() || ib == tv.end()) continue;
    std::array<int, 4> twin = tv;
    twin[ia - tv.begin()] = mid;
    tv[ib - tv.begin()] = mid;
    tets.push_back(twin);
    if (twin_of) twin_of->push_back(static_cast<int>(t));
  }
}

TetEdit split_edges(const TetMesh& m, const std::vector<int>& edges) {
  Draft d = draft_of(m);
  std::vector<int> mids;
  for (int e : edges) {
    if (e < 0 || e >= m.num_edges()) throw Error("edge split: " + edge_name(e) + " out of range");
    const int a = m.edges[e][0], b = m.edges[e][1], mid = static_cast<int>(d.points.size());
    const Vec3 &pa = d.points[a], &pb = d.points[b];
    d.points.push_back({(pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2, (pa[2] + pb[2]) / 2});
    const std::size_t first = d.tets.size();
    std::vector<int> twin_of;
    split_tets_at_edge(d.tets, a, b, mid, &twin_of);
    if (twin_of.empty()) throw Error("edge split: " + edge_name(e) + " was already split");
    for (std::size_t k = 0; k < twin_of.size(); ++k) {
      const int t = twin_of[k], twin = static_cast<int>(first + k);
      d.source.push_back(d.source[t]);
      d.faces.push_back(d.faces[t]);
      // The new inner face {mid, c, d}: opposite a in the slot half, opposite b in the twin.
      for (int i = 0; i < 4; ++i) {
        if (d.tets[t][i] == a) d.faces[t][i] = {};
        if (d.tets[twin][i] == b) d.faces[twin][i] = {};
      }
    }
    const auto it = d.edge_tag.find(pair_of(a, b));
    if (it != d.edge_tag.end()) {
      const int tag = it->second;
      d.edge_tag.erase(it);
      d.edge_tag[pair_of(a, mid)] = tag;
      d.edge_tag[pair_of(mid, b)] = tag;
    }
    mids.push_back(mid);
  }
  TetEdit out = rebuild(m, std::move(d));
  out.new_vertices = std::move(mids);
  return out;
}

std::string collapse_refusal(const TetMesh& m, const Collapse& c) {
  const int e = c.edge;
  if (e < 0 || e >= m.num_edges()) return edge_name(e) + " out of range";
  const int a = c.remove, b = m.edges[e][0] == a ? m.edges[e][1] : m.edges[e][0];
  const std::string what = edge_name(e) + " (" + vert_name(a) + " into " + vert_name(b) + "): ";
  if (m.edges[e][0] != a && m.edges[e][1] != a) return what + vert_name(a) + " is not an end of the edge";
  if (is_feature_point(m, a)) return what + vert_name(a) + " is a feature point";
  if (m.vertex_boundary[a] && !m.edge_boundary[e]) return what + "a boundary vertex would move into the interior";
  // Feature curves and surfaces at a.
  std::vector<int> curve_edges, surface_tags, fan_surface_tags;
  for (int t : vertex_tets(m, a)) {
    for (int x : m.tet_edges[t])
      if ((m.edges[x][0] == a || m.edges[x][1] == a) && on_feature_curve(m, x)) curve_edges.push_back(x);
    for (int i = 0; i < 4; ++i)
      if (m.tets[t][i] != a && on_feature_surface(m, half_face(t, i))) surface_tags.push_back(m.tags.half_face[half_face(t, i)]);
  }
  curve_edges = sorted_unique(std::move(curve_edges));
  if (!curve_edges.empty()) {
    if (!on_feature_curve(m, e)) return what + vert_name(a) + " is on a feature curve and the edge is not";
    if (curve_edges.size() != 2) return what + vert_name(a) + " is an end or a junction of feature curves";
    for (int x : curve_edges)
      if (m.tags.edge[x] != m.tags.edge[e]) return what + vert_name(a) + " is where two feature curves meet";
  }
  const EdgeFan fan = edge_fan(m, e);
  const int n = fan.size();
  for (int k = 0; k < n; ++k) {
    const int x = fan.exits[k];
    if (on_feature_surface(m, x)) fan_surface_tags.push_back(m.tags.half_face[x]);
  }
  if (m.edge_boundary[e]) fan_surface_tags.push_back(m.tags.half_face[m.fan_entry_boundary[e]]);
  surface_tags = sorted_unique(std::move(surface_tags));
  fan_surface_tags = sorted_unique(std::move(fan_surface_tags));
  for (int s : surface_tags)
    if (!std::binary_search(fan_surface_tags.begin(), fan_surface_tags.end(), s))
      return what + vert_name(a) + " is on feature surface " + std::to_string(s) + " and the edge is not";
  // Link condition.
  const int omega = m.num_vertices();
  const Link la = vertex_link(m, a, omega), lb = vertex_link(m, b, omega);
  if (common(la.vertices, lb.vertices) != edge_link_vertices(m, e) ||
      common(la.edges, lb.edges) != edge_link_edges(m, e) ||
      common(la.triangles, lb.triangles) != 0)
    return what + "the link condition fails (the collapse would pinch the mesh)";
  // Merged faces and edges of each tetrahedron of the fan.
  for (int k = 0; k < n; ++k) {
    const int t = fan.tets[k];
    int ha = -1, hb = -1;  // the faces opposite b (containing a) and opposite a
    for (int i = 0; i < 4; ++i) {
      if (m.tets[t][i] == b) ha = half_face(t, i);
      if (m.tets[t][i] == a) hb = half_face(t, i);
    }
    if (m.opposite[ha] < 0 || m.opposite[hb] < 0)
      return what + "merged faces of " + tet_name(t) + " disagree: one is on the boundary";
    if (m.tags.half_face[ha] != m.tags.half_face[hb])
      return what + "merged faces of " + tet_name(t) + " carry different surface tags";
    for (int x : m.tets[t]) {
      if (x == a || x == b) continue;
      const int ea = find_edge(m, a, x), eb = find_edge(m, b, x);
      if (on_feature_curve(m, ea) && on_feature_curve(m, eb))
        return what + "merged edges " + edge_name(ea) + " and " + edge_name(eb) + " are both on feature curves";
    }
  }
  // Orientation of the tetrahedra that stay.
  for (int t : vertex_tets(m, a)) {
    if (std::find(m.tets[t].begin(), m.tets[t].end(), b) != m.tets[t].end()) continue;
    std::array<Vec3, 4> p;
    for (int i = 0; i < 4; ++i) p[i] = m.points[m.tets[t][i] == a ? b : m.tets[t][i]];
    const double l = longest_edge(p);
    if (!(tet_signed_volume(p[0], p[1], p[2], p[3]) > 1e-12 * l * l * l))
      return what + tet_name(t) + " would be inverted or flat";
  }
  return {};
}

std::vector<int> collapse_region(const TetMesh& m, const Collapse& c) {
  std::vector<int> out;
  for (int v : m.edges[c.edge])
    for (int t : vertex_tets(m, v))
      for (int x : m.tets[t]) out.push_back(x);
  return sorted_unique(std::move(out));
}

TetEdit collapse_edges(const TetMesh& m, const std::vector<Collapse>& collapses) {
  std::vector<char> used(m.num_vertices(), 0), deleted(m.num_tets(), 0);
  std::vector<int> target(m.num_vertices());
  for (int v = 0; v < m.num_vertices(); ++v) target[v] = v;
  Draft d = draft_of(m);
  for (const Collapse& c : collapses) {
    const std::string why = collapse_refusal(m, c);
    if (!why.empty()) throw Error("edge collapse: " + why);
    for (int v : collapse_region(m, c)) {
      if (used[v]) throw Error("edge collapse: " + edge_name(c.edge) + " overlaps an earlier collapse at " + vert_name(v));
      used[v] = 1;
    }
    const int a = c.remove, b = m.edges[c.edge][0] == a ? m.edges[c.edge][1] : m.edges[c.edge][0];
    target[a] = b;
    const EdgeFan fan = edge_fan(m, c.edge);
    for (int k = 0; k < m.fan_size(c.edge); ++k) {
      const int t = fan.tets[k];
      deleted[t] = 1;
      int ha = -1, hb = -1;
      for (int i = 0; i < 4; ++i) {
        if (m.tets[t][i] == b) ha = half_face(t, i);
        if (m.tets[t][i] == a) hb = half_face(t, i);
      }
      // The neighbours across the merged faces now face each other through t.
      const int na = m.opposite[ha], nb = m.opposite[hb];
      d.faces[na / 4][na % 4].through = hb;
      d.faces[nb / 4][nb % 4].through = ha;
    }
  }
  Draft out{d.points, {}, {}, {}, d.vertex_tag, {}};
  for (int t = 0; t < m.num_tets(); ++t) {
    if (deleted[t]) continue;
    std::array<int, 4> tv = m.tets[t];
    for (int& x : tv) x = target[x];
    out.tets.push_back(tv);
    out.source.push_back(t);
    out.faces.push_back(d.faces[t]);
  }
  for (const auto& [p, tag] : d.edge_tag) {
    const Pair q = pair_of(target[p.first], target[p.second]);
    if (q.first != q.second) out.edge_tag[q] = tag;  // merged edges: at most one of them is tagged
  }
  for (int v = 0; v < m.num_vertices(); ++v)
    if (target[v] != v) out.vertex_tag[v] = -1;
  return rebuild(m, std::move(out));
}

std::vector<int> vertex_edges(const TetMesh& m, int v) {
  std::vector<int> out;
  for (int t : vertex_tets(m, v))
    for (int e : m.tet_edges[t])
      if (m.edges[e][0] == v || m.edges[e][1] == v) out.push_back(e);
  return sorted_unique(std::move(out));
}

std::vector<int> compact_unused_vertices(TetMesh& m) {
  std::vector<int> map(m.num_vertices(), -1);
  for (const auto& t : m.tets)
    for (int v : t) map[v] = 0;
  std::vector<Vec3> points;
  std::vector<int> vertex_tag;
  for (int v = 0; v < m.num_vertices(); ++v)
    if (map[v] == 0) {
      map[v] = static_cast<int>(points.size());
      points.push_back(m.points[v]);
      vertex_tag.push_back(m.tags.vertex[v]);
    }
  if (static_cast<int>(points.size()) == m.num_vertices()) {
    for (int v = 0; v < m.num_vertices(); ++v) map[v] = v;
    return map;
  }
  std::vector<std::array<int, 4>> tets = m.tets;
  for (auto& t : tets)
    for (int& v : t) v = map[v];
  std::map<Pair, int> edge_tag;
  for (int e = 0; e < m.num_edges(); ++e)
    if (m.tags.edge[e] >= 0) edge_tag[pair_of(map[m.edges[e][0]], map[m.edges[e][1]])] = m.tags.edge[e];
  const std::vector<int> face_tag = m.tags.half_face;
  m = build_tet_mesh_oriented(std::move(points), std::move(tets), nullptr, TetOrientation::kListed);
  m.tags.vertex = std::move(vertex_tag);
  m.tags.half_face = face_tag;  // tetrahedra keep their order and their vertex order
  for (int e = 0; e < m.num_edges(); ++e) {
    const auto it = edge_tag.find(pair_of(m.edges[e][0], m.edges[e][1]));
    if (it != edge_tag.end()) m.tags.edge[e] = it->second;
  }
  return map;
}


namespace {

// The inner octahedron of a red refinement split around one of its three diagonals, a pair of
// opposite midpoints (local edges of kTetEdge with no common vertex): the other four midpoints
// in cyclic order, and per tetrahedron {p, q, ring[k], ring[k+1]} whether to swap its last two
// vertices so that it has its parent's orientation. An affine map keeps orientations, so the
// signs are read once on a reference tetrahedron and hold for every parent, degenerate or not.
struct OctaSplit {
  int p = 0, q = 0;
  std::array<int, 4> ring{};
  std::array<bool, 4> swap{};
};

const std::array<OctaSplit, 3>& octa_splits() {
  static const std::array<OctaSplit, 3> splits = [] {
    const Vec3 v[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    Vec3 mid[6];
    for (int k = 0; k < 6; ++k)
      for (int c = 0; c < 3; ++c) mid[k][c] = (v[kTetEdge[k][0]][c] + v[kTetEdge[k][1]][c]) / 2;
    auto shares = [](int a, int b) {
      for (int x : kTetEdge[a])
        for (int y : kTetEdge[b])
          if (x == y) return true;
      return false;
    };
    const double parent = tet_signed_volume(v[0], v[1], v[2], v[3]);
    std::array<OctaSplit, 3> out;
    for (int d = 0; d < 3; ++d) {
      OctaSplit& o = out[d];
      o.p = d, o.q = 5 - d;  // kTetEdge pairs 01-23, 02-13, 03-12
      std::vector<int> rest;
      for (int k = 0; k < 6; ++k)
        if (k != o.p && k != o.q) rest.push_back(k);
      o.ring[0] = rest[0];
      for (int i = 1; i < 4; ++i)
        for (int k : rest)
          if (shares(o.ring[i - 1], k) && k != o.ring[i - 1] && (i < 2 || k != o.ring[i - 2])) {
            o.ring[i] = k;
            break;
          }
      for (int i = 0; i < 4; ++i)
        o.swap[i] = tet_signed_volume(mid[o.p], mid[o.q], mid[o.ring[i]], mid[o.ring[(i + 1) % 4]]) * parent < 0;
    }
    return out;
  }();
  return splits;
}

}  // namespace

TetEdit refine_tets(const TetMesh& m) {
  const int nv = m.num_vertices();
  Draft d;
  d.points = m.points;
  d.points.reserve(nv + m.num_edges());
  for (const auto& e : m.edges) {
    const Vec3 &a = m.points[e[0]], &b = m.points[e[1]];
    d.points.push_back({(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2});
  }
  d.vertex_tag = m.tags.vertex;
  for (int e = 0; e < m.num_edges(); ++e)
    if (m.tags.edge[e] >= 0) {
      d.edge_tag[pair_of(m.edges[e][0], nv + e)] = m.tags.edge[e];
      d.edge_tag[pair_of(nv + e, m.edges[e][1])] = m.tags.edge[e];
    }
  d.tets.reserve(8 * m.num_tets());
  for (int t = 0; t < m.num_tets(); ++t) {
    // Local vertices 0-3 are the corners, 4 + k the midpoint of local edge k; supports are the
    // corners each lies on, as bit masks: a child face lies in the old face of the three corners
    // its vertices' supports cover, or inside the old tetrahedron when they cover all four.
    int id[10], support[10];
    for (int i = 0; i < 4; ++i) id[i] = m.tets[t][i], support[i] = 1 << i;
    for (int k = 0; k < 6; ++k)
      id[4 + k] = nv + m.tet_edges[t][k], support[4 + k] = (1 << kTetEdge[k][0]) | (1 << kTetEdge[k][1]);
    auto add = [&](std::array<int, 4> local) {
      std::array<int, 4> tet;
      std::array<FaceSource, 4> faces;
      for (int i = 0; i < 4; ++i) {
        tet[i] = id[local[i]];
        int covered = 0;
        for (int j = 0; j < 4; ++j)
          if (j != i) covered |= support[local[j]];
        const int missing = 15 & ~covered;
        faces[i] = {missing ? half_face(t, __builtin_ctz(missing)) : -1, -1};
      }
      d.tets.push_back(tet);
      d.source.push_back(t);
      d.faces.push_back(faces);
    };
    // The corner tetrahedra, images of t by the homotheties of ratio 1/2 at its corners (local
    // edges 0-5: 01, 02, 03, 12, 13, 23).
    add({0, 4, 5, 6});
    add({4, 1, 7, 8});
    add({5, 7, 2, 9});
    add({6, 8, 9, 3});
    // The octahedron around its shortest diagonal (the better-shaped four; ties to the first).
    int best = 0;
    double shortest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      const double l = norm(sub(d.points[id[4 + k]], d.points[id[9 - k]]));
      if (l < shortest) shortest = l, best = k;
    }
    const OctaSplit& o = octa_splits()[best];
    for (int i = 0; i < 4; ++i) {
      std::array<int, 4> local = {4 + o.p, 4 + o.q, 4 + o.ring[i], 4 + o.ring[(i + 1) % 4]};
      if (o.swap[i]) std::swap(local[2], local[3]);
      add(local);
    }
  }
  return rebuild(m, std::move(d));
}

}  // namespace hexable
