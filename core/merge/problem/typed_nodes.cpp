#include "core/merge/problem/typed_nodes.h"

#include <algorithm>
#include <deque>
#include <map>

#include "core/merge/problem/node_paths.h"
#include "core/topology/type_match.h"
#include "core/util/error.h"

namespace hexable {

namespace {

Dir neg(Dir d) { return make_dir(dir_axis(d), -dir_sign(d)); }

// A singular tet edge at the node.
struct StarEdge {
  int e, far;
  bool boundary;
  int index4;
  Vec3 dir;  // unit, from the node outward
  Dir axis;  // its outward direction in the charts of its tube (5.1.2)
  int tube;  // a tetrahedron of its fan
};

std::vector<StarEdge> star_edges(const MergeProblem& p, int v) {
  const TetMesh& m = p.mesh;
  std::vector<StarEdge> out;
  for (int t : vertex_tets(m, v)) {
    for (int e : m.tet_edges[t]) {
      if (p.index4[e] == 0 || (m.edges[e][0] != v && m.edges[e][1] != v)) continue;
      if (std::any_of(out.begin(), out.end(), [&](const StarEdge& s) { return s.e == e; })) continue;
      const int far = m.edges[e][0] == v ? m.edges[e][1] : m.edges[e][0];
      out.push_back({e, far, static_cast<bool>(m.edge_boundary[e]), p.index4[e], unit(sub(m.points[far], m.points[v])),
                     m.edges[e][0] == v ? kEdgeAxis : neg(kEdgeAxis), edge_fan(m, e).tets[0]});
    }
  }
  std::sort(out.begin(), out.end(), [](const StarEdge& a, const StarEdge& b) { return a.far < b.far; });
  return out;
}

double det(const Vec3& a, const Vec3& b, const Vec3& c) { return dot(a, cross(b, c)); }

std::vector<VisibleEdge> visible(const std::vector<StarEdge>& se) {
  std::vector<VisibleEdge> out;
  for (const StarEdge& s : se) out.push_back({s.far, s.boundary, s.index4, s.dir});
  return out;
}

// The far ends of the boundary singular edges in the order of boundary_ring (counter-clockwise
// about the outward normal).
std::vector<int> ring_singular_fars(const TetMesh& m, int v, const std::vector<StarEdge>& edges) {
  std::vector<int> out;
  for (const RingTriangle& r : boundary_ring(m, v))
    for (const StarEdge& s : edges)
      if (s.boundary && s.far == r.p) out.push_back(s.far);
  return out;
}

// Directions of the link vertices in one chart, developed over a breadth-first tree of the
// type's triangles: a triangle (a, b, c) is a hex corner with right-handed edges (the link
// orientation of core/mesh/vertex_links.h), and across the link edge (a, b) the neighbouring
// hexahedron's third edge is -c. The normal is that of the first boundary quad, -(third edge).
struct Development {
  std::vector<Dir> dir;
  Dir normal = Dir::PosZ;
};

Development develop(const VertexTypeEntry& t) {
  const auto& tri = t.triangles;
  std::map<std::pair<int, int>, int> owner;
  for (int i = 0; i < static_cast<int>(tri.size()); ++i)
    for (int k = 0; k < 3; ++k) owner[{tri[i][k], tri[i][(k + 1) % 3]}] = i;
  std::vector<std::array<Dir, 3>> chart(tri.size());
  std::vector<char> seen(tri.size(), 0);
  Development d;
  d.dir.assign(t.valence.size(), Dir::PosX);
  std::vector<char> has(t.valence.size(), 0);
  chart[0] = {Dir::PosX, Dir::PosY, Dir::PosZ};
  seen[0] = 1;
  std::deque<int> q{0};
  while (!q.empty()) {
    const int i = q.front();
    q.pop_front();
    for (int k = 0; k < 3; ++k) {
      if (!has[tri[i][k]]) d.dir[tri[i][k]] = chart[i][k], has[tri[i][k]] = 1;
      const int a = tri[i][k], b = tri[i][(k + 1) % 3];
      const auto it = owner.find({b, a});
      if (it == owner.end() || seen[it->second]) continue;
      const int j = it->second;
      for (int l = 0; l < 3; ++l)
        chart[j][l] = tri[j][l] == a ? chart[i][k] : tri[j][l] == b ? chart[i][(k + 1) % 3] : neg(chart[i][(k + 2) % 3]);
      seen[j] = 1;
      q.push_back(j);
    }
  }
  if (!t.boundary.empty()) {
    const int i = owner.at({t.boundary[0], t.boundary[1 % t.boundary.size()]});
    for (int l = 0; l < 3; ++l)
      if (tri[i][l] != t.boundary[0] && tri[i][l] != t.boundary[1 % t.boundary.size()]) d.normal = neg(chart[i][l]);
  }
  return d;
}

bool all_singular(const std::array<int, 3>& tr, const std::vector<int>& slot) {
  return slot[tr[0]] >= 0 && slot[tr[1]] >= 0 && slot[tr[2]] >= 0;
}

// The sector counter-clockwise from boundary edge a to b, k quarter turns (eq. 5.9), in the
// canonical targets of docs/formats.md: normal +z, b +x, a rot(z, -k) (+x).
NodeConstraint sector(const TetMesh& m, int v, const StarEdge& a, const StarEdge& b, int k) {
  const SectorWalk w = sector_walk(m, v, a.far, b.far);
  return {.kind = NodeKind::sector,
          .centre = v,
          .far = {a.far, b.far},
          .common_tet = w.t1,
          .sector_quarters = k,
          .elements = {{w.t0, w.path, a.axis, Oct::rot(2, -k).apply(Dir::PosX)},
                       {w.t0, w.path, kNormalAxis, Dir::PosZ},
                       {w.t1, {}, b.axis, Dir::PosX},
                       {w.t1, {}, kNormalAxis, Dir::PosZ}}};
}

// Two axes whose angle the type fixes: edge a (common chart: its tube) and edge b or the normal.
NodeConstraint pair(const MergeProblem& p, int v, const StarEdge& a, Dir ta, const StarEdge* b, Dir tb,
                    const std::string& where) {
  const TetMesh& m = p.mesh;
  const StarTree tree = star_tree(m, v, a.tube);
  AxisElement ea{a.tube, {}, a.axis, ta};
  if (b) {
    const bool tangent = ta == neg(tb);
    if (tangent) ea.target = Dir::PosX;
    return {.kind = tangent ? NodeKind::tangent : NodeKind::star, .centre = v, .far = {a.far, b->far},
            .common_tet = a.tube, .elements = {ea, {b->tube, tree.path_to_root(b->tube), b->axis, tangent ? Dir::NegX : tb}}};
  }
  for (int t : tree.tets)
    if (p.tet_boundary[t] >= 0 && m.tets[t][p.tet_boundary[t] % 4] != v)
      return {.kind = NodeKind::normal, .centre = v, .far = {a.far}, .common_tet = a.tube,
              .elements = {ea, {t, tree.path_to_root(t), kNormalAxis, tb}}};
  throw Error(where + ": " + vert_name(v) + " has no boundary face in its star");
}

// Corner (eq. 5.8) of the star edges a, b, c (right-handed): the common tetrahedron is the star
// tetrahedron deepest inside the spherical triangle of their directions, the dual paths run
// through star tetrahedra whose centroids lie in that triangle.
NodeConstraint corner(const MergeProblem& p, int v, const StarEdge* sx[3], const std::string& where) {
  const TetMesh& m = p.mesh;
  auto inside = [&](int t) {
    Vec3 w{0, 0, 0};
    for (int x : m.tets[t])
      for (int k = 0; k < 3; ++k) w[k] += (m.points[x][k] - m.points[v][k]) / 4;
    const double n = norm(w);
    return std::min({det(sx[0]->dir, sx[1]->dir, w), det(sx[1]->dir, sx[2]->dir, w), det(sx[2]->dir, sx[0]->dir, w)}) / n;
  };
  int common = -1;
  double best = 0;
  for (int t : vertex_tets(m, v)) {
    const double s = inside(t);
    if (s >= 0 && (common < 0 || s > best)) common = t, best = s;
  }
  const std::string name = where + ": corner (" + vert_name(sx[0]->far) + ", " + vert_name(sx[1]->far) + ", " +
                           vert_name(sx[2]->far) + ") at " + vert_name(v);
  if (common < 0) throw Error(name + ": no tetrahedron of the star lies inside it");
  std::map<int, std::pair<int, int>> parent{{common, {-1, -1}}};  // tet -> (half-face to parent, parent)
  std::deque<int> q{common};
  while (!q.empty()) {
    const int t = q.front();
    q.pop_front();
    for (int k = 0; k < 4; ++k) {
      const int o = m.opposite[half_face(t, k)];
      if (m.tets[t][k] == v || o < 0 || parent.count(o / 4) || inside(o / 4) < 0) continue;
      parent[o / 4] = {o, t};
      q.push_back(o / 4);
    }
  }
  std::vector<AxisElement> els;
  const Dir target[3] = {Dir::PosX, Dir::PosY, Dir::PosZ};
  for (int i = 0; i < 3; ++i) {
    std::vector<int> best_path;
    int from = -1;
    for (int ft : edge_fan(m, sx[i]->e).tets) {
      if (!parent.count(ft)) continue;
      std::vector<int> path;
      for (int t = ft; t != common; t = parent[t].second) path.push_back(parent[t].first);
      if (from < 0 || path.size() < best_path.size()) from = ft, best_path = path;
    }
    if (from < 0)
      throw Error(name + ": the tetrahedra inside it do not reach " + edge_name(sx[i]->e) +
                  "; the geometry around the node does not show the corner");
    els.push_back({from, best_path, sx[i]->axis, target[i]});
  }
  return {.kind = NodeKind::corner, .centre = v, .far = {sx[0]->far, sx[1]->far, sx[2]->far}, .common_tet = common,
          .elements = els};
}

}  // namespace

void add_type_constraints(MergeProblem& p, int v, const VertexTypeEntry& type, const std::string& where) {
  const TetMesh& m = p.mesh;
  const bool boundary = m.vertex_boundary[v];
  const std::string at = where + ": " + vert_name(v) + " (type " + type.id + ")";
  if (boundary != !type.boundary.empty())
    throw Error(at + ": is " + (boundary ? "a boundary" : "an interior") + " vertex but the type is " +
                (boundary ? "interior" : "boundary"));
  const std::vector<SingularLinkVertex> ls = singular_link_vertices(type);
  const std::vector<StarEdge> se = star_edges(p, v);
  const std::vector<VisibleEdge> seen = visible(se);
  if (class_key(ls) != class_key(seen))
    throw Error(at + ": its singular edges are " + class_string(class_key(seen)) + ", the type's are " +
                class_string(class_key(ls)));
  const VisibleRing ring{boundary ? ring_singular_fars(m, v, se) : std::vector<int>{}, {}, -1};
  TypeMatcher matcher(type, ls, seen, ring);
  if (!matcher.run())
    throw Error(at + (matcher.gave_up()
                          ? ": the search over assignments of its singular edges to the type's gave up"
                          : ": no assignment of its singular edges to the type's fits the geometry (the type's "
                            "all-singular triangles must be empty, positively oriented spherical triangles of edge "
                            "directions, and the boundary order must agree)"));
  const std::vector<int>& match = matcher.match();
  const std::vector<int>& slot = matcher.slot();
  auto edge_of = [&](int x) { return &se[match[slot[x]]]; };

  if (boundary) {
    std::vector<int> pos(type.valence.size(), -1);
    const int L = static_cast<int>(type.boundary.size());
    for (int i = 0; i < L; ++i) pos[type.boundary[i]] = i;
    std::vector<int> bs;  // boundary singular link vertices in type order
    for (int x : type.boundary)
      if (slot[x] >= 0) bs.push_back(x);
    for (std::size_t i = 0; i < bs.size(); ++i) {
      // Counter-clockwise from a to b is clockwise in the type's order: from b forward to a.
      const int xa = bs[i], xb = bs[(i + bs.size() - 1) % bs.size()];
      const int k = (pos[xa] - pos[xb] + L) % L;
      p.nodes.push_back(sector(m, v, *edge_of(xa), *edge_of(xb), k == 0 ? L : k));
    }
  }
  for (const auto& tr : type.triangles) {
    if (!all_singular(tr, slot)) continue;
    if (ls[slot[tr[0]]].boundary && ls[slot[tr[1]]].boundary && ls[slot[tr[2]]].boundary) continue;
    const StarEdge* sx[3] = {edge_of(tr[0]), edge_of(tr[1]), edge_of(tr[2])};
    p.nodes.push_back(corner(p, v, sx, where));
  }
  std::vector<int> inner;
  for (const SingularLinkVertex& s : ls)
    if (!s.boundary) inner.push_back(s.x);
  const Development dev = (inner.size() == 2 && !boundary) || (inner.size() == 1 && boundary) ? develop(type)
                                                                                              : Development{};
  if (inner.size() == 2 && !boundary)
    p.nodes.push_back(pair(p, v, *edge_of(inner[0]), dev.dir[inner[0]], edge_of(inner[1]), dev.dir[inner[1]], where));
  if (inner.size() == 1 && boundary)
    p.nodes.push_back(pair(p, v, *edge_of(inner[0]), dev.dir[inner[0]], nullptr, dev.normal, where));
}

bool is_arc_point_type(const VertexTypeEntry& type) {
  const std::vector<SingularLinkVertex> ls = singular_link_vertices(type);
  if (ls.size() != 2 || ls[0].index4 != ls[1].index4) return false;
  if (type.boundary.empty()) return true;
  if (!ls[0].boundary || !ls[1].boundary || type.boundary.size() != 4) return false;
  const auto pos = [&](int x) { return std::find(type.boundary.begin(), type.boundary.end(), x) - type.boundary.begin(); };
  return (pos(ls[1].x) - pos(ls[0].x) + 4) % 4 == 2;
}

void add_arc_point_constraints(MergeProblem& p, int v, const std::string& where) {
  const TetMesh& m = p.mesh;
  const std::vector<StarEdge> se = star_edges(p, v);
  if (se.empty()) return;
  const int inner = static_cast<int>(std::count_if(se.begin(), se.end(), [](const StarEdge& s) { return !s.boundary; }));
  const bool same = se.size() == 2 && se[0].index4 == se[1].index4;
  if (!m.vertex_boundary[v] && same) {
    p.nodes.push_back(pair(p, v, se[0], Dir::PosX, &se[1], Dir::NegX, where));
    return;
  }
  if (m.vertex_boundary[v] && same && inner == 0) {
    const std::vector<int> ring = ring_singular_fars(m, v, se);
    const StarEdge& a = se[0].far == ring[0] ? se[0] : se[1];
    const StarEdge& b = &a == &se[0] ? se[1] : se[0];
    p.nodes.push_back(sector(m, v, a, b, 2));
    p.nodes.push_back(sector(m, v, b, a, 2));
    return;
  }
  throw Error(where + ": " + vert_name(v) + " has singular edges " + class_string(class_key(visible(se))) +
              " but no nodes entry; give its vertex type");
}

}  // namespace hexable
