#include "core/merge/inputs/from_hex.h"

#include <algorithm>
#include <map>

#include "core/field/oct_field.h"
#include "core/merge/problem/node_paths.h"
#include "core/mesh/hex_to_tet.h"
#include "core/mesh/hex_singularity_graph.h"
#include "core/util/error.h"

namespace hexable {

namespace {

// VTK corner coordinates and the outward normal of each face of hex_local::kFaces.
constexpr int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                               {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
constexpr Dir kFaceNormal[6] = {Dir::NegZ, Dir::PosZ, Dir::NegY, Dir::PosX, Dir::PosY, Dir::NegX};

Dir local_dir(int ia, int ib) {
  for (int k = 0; k < 3; ++k)
    if (kCorner[ib][k] != kCorner[ia][k]) return make_dir(k, kCorner[ib][k] - kCorner[ia][k]);
  return Dir::PosX;
}

int local_index(const std::array<int, 8>& hex, int v) {
  return static_cast<int>(std::find(hex.begin(), hex.end(), v) - hex.begin());
}

// The element g with g(a0) = b0 and g(a1) = b1 (a0, a1 orthogonal), or with g(a0) = b0 only.
bool orthogonal(Dir a, Dir b) { return dir_axis(a) != dir_axis(b); }
Dir neg(Dir d) { return make_dir(dir_axis(d), -dir_sign(d)); }
Dir cross_dir(Dir a, Dir b) {
  const int i = dir_axis(a), j = dir_axis(b), k = 3 - i - j;
  const int perm = ((j - i + 3) % 3 == 1) ? 1 : -1;
  return make_dir(k, perm * dir_sign(a) * dir_sign(b));
}

}  // namespace

void add_node_constraints(MergeProblem& p, int v, const std::vector<Oct>& solution) {
  const TetMesh& m = p.mesh;
  struct Elem {
    AxisElement el;
    int far;
    bool boundary;
  };
  std::vector<Elem> elems;
  std::vector<int> seen;
  int normal_tet = -1;
  for (int t : vertex_tets(m, v)) {
    if (normal_tet < 0 && p.tet_boundary[t] >= 0 && m.tets[t][p.tet_boundary[t] % 4] != v) normal_tet = t;
    for (int j = 0; j < 6; ++j) {
      const int e = m.tet_edges[t][j];
      if (p.index4[e] == 0 || (m.edges[e][0] != v && m.edges[e][1] != v)) continue;
      if (std::find(seen.begin(), seen.end(), e) != seen.end()) continue;
      seen.push_back(e);
      const int first = edge_fan(m, e).tets[0];
      const Dir out = m.edges[e][0] == v ? kEdgeAxis : neg(kEdgeAxis);
      elems.push_back({{first, {}, out, out}, m.edges[e][0] == v ? m.edges[e][1] : m.edges[e][0],
                       static_cast<bool>(m.edge_boundary[e])});
    }
  }
  if (elems.empty()) return;
  std::sort(elems.begin(), elems.end(), [](const Elem& a, const Elem& b) { return a.far < b.far; });
  auto transported = [&](const AxisElement& el) { return path_transport(solution, el.path).apply(el.axis); };
  const bool on_boundary = m.vertex_boundary[v];
  int interior = 0;
  for (const Elem& x : elems) interior += !x.boundary;

  // Sectors between consecutive boundary singular edges, counter-clockwise (eq. 5.9).
  if (on_boundary) {
    std::vector<int> ring_far;
    for (const RingTriangle& r : boundary_ring(m, v))
      for (const Elem& x : elems)
        if (x.boundary && x.far == r.p) ring_far.push_back(x.far);
    for (std::size_t i = 0; i < ring_far.size(); ++i) {
      const int x0 = ring_far[i], x1 = ring_far[(i + 1) % ring_far.size()];
      const SectorWalk w = sector_walk(m, v, x0, x1);
      const Dir d0 = find_edge(m, v, x0) >= 0 && m.edges[find_edge(m, v, x0)][0] == v ? kEdgeAxis : neg(kEdgeAxis);
      const Dir d1 = m.edges[find_edge(m, v, x1)][0] == v ? kEdgeAxis : neg(kEdgeAxis);
      NodeConstraint c;
      c.kind = NodeKind::sector;
      c.centre = v;
      c.far = {x0, x1};
      c.common_tet = w.t1;
      const Oct r = path_transport(solution, w.path);
      // In the chart of t1: the normal is +v; turn the transported edge d0 onto d1 about it.
      int k = 0;
      while (k < 4 && Oct::rot(dir_axis(kNormalAxis), k).apply(r.apply(d0)) != d1) ++k;
      if (k == 4 || r.apply(kNormalAxis) != kNormalAxis)
        throw Error(vert_name(v) + ": the sector " + vert_name(x0) + " -> " + vert_name(x1) +
                    " is not boundary aligned in the reference");
      c.sector_quarters = k == 0 ? 4 : k;
      // Canonical targets (docs/formats.md): normal +z, d1 +x, d0 = rot(z, -k) (+x).
      const Oct g = Oct::rot(2, -c.sector_quarters);
      c.elements = {{w.t0, w.path, d0, g.apply(Dir::PosX)}, {w.t0, w.path, kNormalAxis, Dir::PosZ},
                    {w.t1, {}, d1, Dir::PosX}, {w.t1, {}, kNormalAxis, Dir::PosZ}};
      p.nodes.push_back(std::move(c));
    }
    if (interior == 0) return;
  }

  // The rest in one chart: a tree of the star rooted at the first element.
  const int root = on_boundary && normal_tet >= 0 ? normal_tet : elems[0].el.tet;
  std::vector<int> group(m.num_tets(), -1);
  for (int t : vertex_tets(m, v)) {
    group[t] = p.tet_edge[t] >= 0 ? p.tet_edge[t] : p.tet_boundary[t] >= 0 ? m.num_edges() + t : -1;
  }
  const StarTree tree = star_tree(m, v, root, group);
  std::vector<AxisElement> axes;
  std::vector<int> far;
  for (Elem& x : elems) {
    if (on_boundary && x.boundary) continue;
    x.el.path = tree.path_to_root(x.el.tet);
    x.el.target = transported(x.el);
    axes.push_back(x.el);
    far.push_back(x.far);
  }
  auto add = [&](NodeKind kind, std::vector<AxisElement> els, std::vector<int> fars) {
    NodeConstraint c;
    c.kind = kind;
    c.centre = v;
    c.far = std::move(fars);
    c.common_tet = root;
    c.elements = std::move(els);
    p.nodes.push_back(std::move(c));
  };
  if (on_boundary) {
    AxisElement n{root, {}, kNormalAxis, kNormalAxis};
    if (p.tet_boundary[root] < 0) throw Error(vert_name(v) + ": no boundary tetrahedron in its star");
    axes.push_back(n);
    add(NodeKind::star, axes, far);
    return;
  }
  if (axes.size() == 2 && axes[0].target == neg(axes[1].target)) {
    axes[0].target = Dir::PosX;
    axes[1].target = Dir::NegX;
    add(NodeKind::tangent, axes, far);
    return;
  }
  // Corners: a right-handed base triple, then one corner per further edge with two base edges
  // orthogonal to it (which pins its direction given the base).
  int b[3] = {0, -1, -1};
  for (int i = 1; i < static_cast<int>(axes.size()) && b[1] < 0; ++i)
    if (orthogonal(axes[i].target, axes[0].target)) b[1] = i;
  for (int i = 1; b[1] >= 0 && i < static_cast<int>(axes.size()) && b[2] < 0; ++i)
    if (orthogonal(axes[i].target, axes[0].target) && orthogonal(axes[i].target, axes[b[1]].target)) b[2] = i;
  if (b[2] < 0) {
    add(NodeKind::star, axes, far);
    return;
  }
  auto corner = [&](int i, int j, int k) {
    if (cross_dir(axes[i].target, axes[j].target) != axes[k].target) std::swap(j, k);
    std::vector<AxisElement> els = {axes[i], axes[j], axes[k]};
    els[0].target = Dir::PosX;
    els[1].target = Dir::PosY;
    els[2].target = Dir::PosZ;
    add(NodeKind::corner, els, {far[i], far[j], far[k]});
  };
  corner(b[0], b[1], b[2]);
  for (int l = 0; l < static_cast<int>(axes.size()); ++l) {
    if (l == b[0] || l == b[1] || l == b[2]) continue;
    std::vector<int> orth;
    for (int x : b)
      if (orthogonal(axes[l].target, axes[x].target)) orth.push_back(x);
    corner(l, orth[0], orth[1]);
  }
}

HexMergeInput merge_problem_from_hex(const HexMesh& hex) {
  const HexTopology topo = build_topology(hex);
  HexSplit split = split_hexes(hex.points, hex.hexes);
  HexMergeInput in;
  MergeProblem& p = in.problem;
  p.mesh = std::move(split.mesh);
  in.tet_hex = split.tet_hex;
  const TetMesh& m = p.mesh;
  const int nv = static_cast<int>(hex.points.size());
  std::map<std::pair<int, int>, int> hex_edge;
  for (int e = 0; e < topo.num_edges(); ++e) hex_edge[{topo.edge_vertices[e][0], topo.edge_vertices[e][1]}] = e;
  p.index4.assign(m.num_edges(), 0);
  for (int e = 0; e < m.num_edges(); ++e) {
    const int a = m.edges[e][0], b = m.edges[e][1];
    if (a >= nv || b >= nv) continue;
    const auto it = hex_edge.find({std::min(a, b), std::max(a, b)});
    if (it != hex_edge.end()) p.index4[e] = edge_index4(topo, it->second);
  }
  assign_alignment(p);

  // Hex charts: every tetrahedron t = 24 h + 4 f + i of the split lies on face f of hexahedron h.
  std::vector<Oct> gauge(m.num_tets());
  for (int t = 0; t < m.num_tets(); ++t) {
    const auto& hx = hex.hexes[split.tet_hex[t]];
    const int f = (t % 24) / 4;
    Dir edge_dir = kEdgeAxis;
    if (p.tet_edge[t] >= 0) {
      const int e = p.tet_edge[t];
      edge_dir = local_dir(local_index(hx, m.edges[e][0]), local_index(hx, m.edges[e][1]));
    }
    gauge[t] = alignment_gauge(p, t, edge_dir, kFaceNormal[f]);
  }
  // The hex matchings of the split (thesis 4.3), in the gauge of 5.1.2.
  OctField hex_field = change_gauge(m, {std::move(split.frames), std::move(split.matching)}, gauge);
  in.reference = std::move(hex_field.matching);
  in.hex_frames = std::move(hex_field.frames);
  for (int v = 0; v < nv; ++v) add_node_constraints(p, v, in.reference);
  validate(p);
  return in;
}

}  // namespace hexable
