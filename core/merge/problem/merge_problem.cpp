#include "core/merge/problem/merge_problem.h"

#include <algorithm>
#include <bit>

#include "core/util/error.h"

namespace hexable {

const char* node_kind_name(NodeKind k) {
  switch (k) {
    case NodeKind::tangent: return "tangent continuity";
    case NodeKind::corner: return "corner";
    case NodeKind::sector: return "sector";
    case NodeKind::normal: return "normal";
    case NodeKind::star: return "star";
  }
  return "?";
}

std::uint32_t oct_bit(Oct g) { return 1u << g.id(); }
int popcount24(std::uint32_t mask) { return std::popcount(mask); }

std::uint32_t stabilizer_mask(Dir d) {
  std::uint32_t m = 0;
  for (int q = 0; q < 4; ++q) m |= oct_bit(Oct::rot(dir_axis(d), q));
  return m;
}

bool tet_has(const TetMesh& m, int t, int v) {
  const auto& tv = m.tets[t];
  return std::find(tv.begin(), tv.end(), v) != tv.end();
}

void assign_alignment(MergeProblem& p) {
  const TetMesh& m = p.mesh;
  if (static_cast<int>(p.index4.size()) != m.num_edges())
    throw Error("merge problem: " + std::to_string(p.index4.size()) + " edge indices for " +
                std::to_string(m.num_edges()) + " edges");
  p.tet_edge.assign(m.num_tets(), -1);
  p.tet_boundary.assign(m.num_tets(), -1);
  for (int t = 0; t < m.num_tets(); ++t) {
    for (int k = 0; k < 6; ++k) {
      const int e = m.tet_edges[t][k];
      if (p.index4[e] == 0) continue;
      if (p.tet_edge[t] >= 0)
        throw Error(tet_name(t) + ": adjacent to two singular edges (" + edge_name(p.tet_edge[t]) + ", " +
                    edge_name(e) + "); split the mesh first (thesis 5.1)");
      p.tet_edge[t] = e;
    }
    for (int i = 0; i < 4; ++i) {
      if (m.opposite[half_face(t, i)] >= 0) continue;
      if (p.tet_boundary[t] >= 0)
        throw Error(tet_name(t) + ": has two boundary faces; split the mesh first (thesis 5.1)");
      p.tet_boundary[t] = half_face(t, i);
    }
    const int e = p.tet_edge[t], h = p.tet_boundary[t];
    if (e >= 0 && h >= 0) {
      if (!m.edge_boundary[e])
        throw Error(tet_name(t) + ": interior singular edge " + edge_name(e) +
                    " at a tetrahedron with a boundary face; split the mesh first (thesis 5.1)");
      const int opp = m.tets[t][h % 4];
      if (m.edges[e][0] == opp || m.edges[e][1] == opp)
        throw Error(tet_name(t) + ": its boundary face does not contain its singular edge " + edge_name(e) +
                    "; split the mesh first (thesis 5.1)");
    }
  }
}

Oct alignment_gauge(const MergeProblem& p, int t, Dir edge_dir, Dir normal) {
  const bool edge = p.tet_edge[t] >= 0, face = p.tet_boundary[t] >= 0;
  if (edge && face) {
    if (dir_axis(edge_dir) == dir_axis(normal))
      throw Error(tet_name(t) + ": the axis of " + edge_name(p.tet_edge[t]) + " is the normal axis of its boundary face");
    return map_axes(edge_dir, kEdgeAxis, normal, kNormalAxis);
  }
  if (edge) return map_axes(edge_dir, kEdgeAxis);
  if (face) return map_axes(normal, kNormalAxis);
  return Oct::identity();
}

std::uint32_t edge_allowed(const MergeProblem& p, int e) {
  const int q = p.index4[e];
  if (q != 0) return oct_bit(Oct::rot(dir_axis(kEdgeAxis), ((q % 4) + 4) % 4));
  if (p.mesh.edge_boundary[e]) return stabilizer_mask(kNormalAxis);
  return oct_bit(Oct::identity());
}

std::uint32_t face_allowed(const MergeProblem& p, int h) {
  const int o = p.mesh.opposite[h];
  if (o < 0) return oct_bit(Oct::identity());
  const int a = p.tet_edge[h / 4], b = p.tet_edge[o / 4];
  if (a >= 0 && a == b) return stabilizer_mask(kEdgeAxis);
  return (1u << 24) - 1;
}

Oct path_transport(const std::vector<Oct>& matching, const std::vector<int>& path) {
  Oct r;
  for (int h : path) r = matching[h] * r;
  return r;
}

int path_end(const TetMesh& m, int tet, const std::vector<int>& path) {
  for (int h : path) {
    if (h < 0 || h >= m.num_half_faces() || h / 4 != tet)
      throw Error("dual path: " + half_face_name(h) + " is not a half-face of " + tet_name(tet));
    if (m.opposite[h] < 0) throw Error("dual path: " + half_face_name(h) + " is a boundary face");
    tet = m.opposite[h] / 4;
  }
  return tet;
}

bool node_satisfied(const NodeConstraint& c, const std::vector<Oct>& matching) {
  std::vector<Dir> moved;
  moved.reserve(c.elements.size());
  for (const AxisElement& el : c.elements) moved.push_back(path_transport(matching, el.path).apply(el.axis));
  for (int id = 0; id < Oct::order; ++id) {
    const Oct g = Oct::from_id(id);
    bool ok = true;
    for (std::size_t i = 0; ok && i < moved.size(); ++i) ok = g.apply(c.elements[i].target) == moved[i];
    if (ok) return true;
  }
  return false;
}

std::vector<Violation> check_matchings(const MergeProblem& p, const std::vector<Oct>& matching) {
  const TetMesh& m = p.mesh;
  std::vector<Violation> out;
  if (static_cast<int>(matching.size()) != m.num_half_faces()) {
    out.push_back({ViolationKind::matching_count, -1,
                   std::to_string(matching.size()) + " matchings for " + std::to_string(m.num_half_faces()) + " half-faces"});
    return out;
  }
  for (int h = 0; h < m.num_half_faces(); ++h) {
    const int o = m.opposite[h];
    if (o < 0) continue;
    if (o > h && matching[o] != matching[h].inverse())
      out.push_back({ViolationKind::inverse_pair, h, "matchings are not inverse"});
    if (!(face_allowed(p, h) & oct_bit(matching[h])))
      out.push_back({ViolationKind::face_axis, h,
                     "matching " + matching[h].name() + " does not fix the axis of " + edge_name(p.tet_edge[h / 4]) + " (C2)"});
  }
  for (int e = 0; e < m.num_edges(); ++e) {
    const EdgeFan fan = edge_fan(m, e);
    const int n = fan.size();
    Oct r;
    for (int k = 0; k < (m.edge_boundary[e] ? n - 1 : n); ++k) r = matching[fan.exits[k]] * r;
    if (!(edge_allowed(p, e) & oct_bit(r)))
      out.push_back({ViolationKind::edge_holonomy, e,
                     "fan product " + r.name() + " for index " + std::to_string(p.index4[e]) + "/4 (eq. 5.6)"});
  }
  for (std::size_t i = 0; i < p.nodes.size(); ++i)
    if (!node_satisfied(p.nodes[i], matching))
      out.push_back({ViolationKind::node, static_cast<int>(i),
                     "axes do not match in " + tet_name(p.nodes[i].common_tet) + " (eqs. 5.7-5.9)"});
  return out;
}

std::string first_violation(const MergeProblem& p, const std::vector<Violation>& v) {
  return v.empty() ? std::string() : violation_where(p, v[0]) + ": " + v[0].detail;
}

std::string violation_where(const MergeProblem& p, const Violation& v) {
  switch (v.kind) {
    case ViolationKind::matching_count:
      return "matchings";
    case ViolationKind::inverse_pair:
      return "pair " + half_face_name(v.element) + "/" + half_face_name(p.mesh.opposite[v.element]);
    case ViolationKind::face_axis:
      return "face " + half_face_name(v.element);
    case ViolationKind::edge_holonomy:
      return "edge " + edge_name(v.element);
    case ViolationKind::node:
      break;
  }
  const NodeConstraint& c = p.nodes[v.element];
  return std::string(node_kind_name(c.kind)) + " at " + vert_name(c.centre);
}

void validate_paths(const MergeProblem& p) {
  const TetMesh& m = p.mesh;
  for (std::size_t i = 0; i < p.nodes.size(); ++i) {
    const NodeConstraint& c = p.nodes[i];
    const std::string name =
        std::string(node_kind_name(c.kind)) + " " + std::to_string(i) + " at " + vert_name(c.centre);
    if (c.centre < 0 || c.centre >= m.num_vertices()) throw Error(name + ": centre out of range");
    if (c.common_tet < 0 || c.common_tet >= m.num_tets()) throw Error(name + ": common tetrahedron out of range");
    for (int f : c.far)
      if (f < 0 || f >= m.num_vertices()) throw Error(name + ": far end out of range");
    for (const AxisElement& el : c.elements) {
      if (el.tet < 0 || el.tet >= m.num_tets()) throw Error(name + ": " + tet_name(el.tet) + " out of range");
      int end = -1;
      try {
        end = path_end(m, el.tet, el.path);
      } catch (const Error& err) {
        throw Error(name + ": " + err.what());
      }
      if (end != c.common_tet)
        throw Error(name + ": the path from " + tet_name(el.tet) + " ends at " + tet_name(end) + ", not at " +
                    tet_name(c.common_tet));
    }
  }
}

void validate(const MergeProblem& p) {
  const TetMesh& m = p.mesh;
  if (static_cast<int>(p.tet_edge.size()) != m.num_tets() || static_cast<int>(p.tet_boundary.size()) != m.num_tets())
    throw Error("merge problem: alignment not assigned");
  validate_paths(p);
  for (std::size_t i = 0; i < p.nodes.size(); ++i) {
    const NodeConstraint& c = p.nodes[i];
    for (const AxisElement& el : c.elements) {
      const bool edge_ok = dir_axis(el.axis) == dir_axis(kEdgeAxis) && p.tet_edge[el.tet] >= 0 &&
                           tet_has(m, el.tet, c.centre);
      const bool normal_ok = el.axis == kNormalAxis && p.tet_boundary[el.tet] >= 0;
      if (!edge_ok && !normal_ok)
        throw Error(std::string(node_kind_name(c.kind)) + " " + std::to_string(i) + " at " + vert_name(c.centre) +
                    ": " + tet_name(el.tet) + " does not align axis " + dir_name(el.axis));
    }
  }
}

}  // namespace hexable
