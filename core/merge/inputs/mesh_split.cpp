#include "core/merge/inputs/mesh_split.h"

#include <algorithm>
#include <map>
#include <string>

#include "core/mesh/tet_orientation.h"
#include "core/merge/problem/node_paths.h"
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
    if (m.opposite[half_face(t, i)] < 0) {
      const auto f = m.half_face_vertices(half_face(t, i));
      faces.push_back({f[0], f[1], f[2]});
    }
  if (edges.size() >= 2) return {edges[0], edges[1]};
  if (faces.size() >= 2) return {faces[0], faces[1]};
  if (edges.size() == 1 && faces.size() == 1) {
    const auto& f = faces[0];
    const bool contains =
        std::find(f.begin(), f.end(), edges[0][0]) != f.end() && std::find(f.begin(), f.end(), edges[0][1]) != f.end();
    const int ge = find_edge(m, edges[0][0], edges[0][1]);
    if (!contains || !m.edge_boundary[ge]) return {edges[0], faces[0]};
  }
  return {};
}

}  // namespace

int first_split_conflict(const TetMesh& m, const std::vector<int>& index4) {
  for (int t = 0; t < m.num_tets(); ++t)
    if (!conflict(m, index4, t).first.empty()) return t;
  return -1;
}

SplitResult split_for_merging(const SplitInput& in, int max_rounds) {
  SplitResult out;
  out.mesh = in.mesh;
  out.index4 = in.index4;
  out.tet_parent.resize(in.mesh.num_tets());
  for (int t = 0; t < in.mesh.num_tets(); ++t) out.tet_parent[t] = t;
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
      points.push_back(
          {(points[a][0] + points[b][0]) / 2, (points[a][1] + points[b][1]) / 2, (points[a][2] + points[b][2]) / 2});
      std::vector<int> twin_of;
      split_tets_at_edge(tets, a, b, mid, &twin_of);
      for (int t : twin_of) out.tet_parent.push_back(out.tet_parent[t]);
      const auto it = index.find(k);
      if (it != index.end()) {
        index[key(a, mid)] = it->second;
        index[key(mid, b)] = it->second;
        index.erase(it);
      }
      out.split_edges.push_back({a, b, mid});
      ++out.splits;
    }
    // Splits replace a vertex by the midpoint: orientations are kept as listed.
    out.mesh = build_tet_mesh_oriented(std::move(points), std::move(tets), nullptr, TetOrientation::kListed);
    out.index4.assign(out.mesh.num_edges(), 0);
    for (int e = 0; e < out.mesh.num_edges(); ++e) {
      const auto f = index.find(key(out.mesh.edges[e][0], out.mesh.edges[e][1]));
      if (f != index.end()) out.index4[e] = f->second;
    }
  }
  return out;
}

}  // namespace hexable

namespace hexable {

namespace {

bool has_vertex(const TetMesh& m, int t, int v) {
  const auto& tv = m.tets[t];
  return std::find(tv.begin(), tv.end(), v) != tv.end();
}

// Rerouting of node constraints across the splits (see the header).
class Rerouter {
 public:
  Rerouter(const MergeProblem& old, const SplitResult& s, const MergeProblem& now)
      : old_(old), now_(now), parent_(s.tet_parent), children_(old.mesh.num_tets()) {
    for (int t = 0; t < now.mesh.num_tets(); ++t) children_[s.tet_parent[t]].push_back(t);
    for (const auto& x : s.split_edges) mid_[key(x[0], x[1])] = x[2];
  }

  // The far end of the piece at `centre` of the input edge centre-far.
  int piece(int centre, int far) const {
    for (auto it = mid_.find(key(centre, far)); it != mid_.end(); it = mid_.find(key(centre, far))) far = it->second;
    return far;
  }

  NodeConstraint reroute(const NodeConstraint& c, const std::string& name) const {
    NodeConstraint out = c;
    for (int& f : out.far) f = piece(c.centre, f);
    // A sector is determined by its centre, far ends and angle; its tetrahedra must be the ones
    // beside the sector's own boundary triangles, which a split tetrahedron with two boundary
    // faces does not tell apart.
    if (c.kind == NodeKind::sector && out.far.size() == 2)
      return sector_constraint(now_.mesh, c.centre, out.far[0], out.far[1], c.sector_quarters);
    // The j-th edge element belongs to far[j] when the far ends list the edge elements (corners,
    // tangent continuity, sectors, stars); a normal element shares the piece of the edge element
    // before it with the same tetrahedron and path (the [e, n] pairs of sectors).
    const bool far_per_edge =
        static_cast<std::size_t>(std::count_if(c.elements.begin(), c.elements.end(), [](const AxisElement& el) {
          return dir_axis(el.axis) == dir_axis(kEdgeAxis);
        })) == c.far.size();
    for (std::size_t i = 0, j = 0; i < c.elements.size(); ++i)
      if (dir_axis(c.elements[i].axis) == dir_axis(kEdgeAxis))
        out.elements[i].tet = edge_piece(c, c.elements[i].tet, far_per_edge ? c.far[j++] : -1, name);
    for (std::size_t i = 0; i < c.elements.size(); ++i) {
      if (dir_axis(c.elements[i].axis) == dir_axis(kEdgeAxis)) continue;
      int piece = -1;
      for (std::size_t j = i; j-- > 0 && piece < 0;)
        if (dir_axis(c.elements[j].axis) == dir_axis(kEdgeAxis) && c.elements[j].tet == c.elements[i].tet &&
            c.elements[j].path == c.elements[i].path)
          piece = out.elements[j].tet;
      out.elements[i].tet = piece >= 0 ? piece : normal_piece(c.centre, c.elements[i].tet, name);
    }
    out.common_tet = -1;
    for (std::size_t i = 0; i < c.elements.size() && out.common_tet < 0; ++i)
      if (c.elements[i].path.empty() && c.elements[i].tet == c.common_tet) out.common_tet = out.elements[i].tet;
    if (out.common_tet < 0) out.common_tet = any_piece(c.centre, c.common_tet);
    for (std::size_t i = 0; i < c.elements.size(); ++i)
      out.elements[i].path = path(c.elements[i].tet, out.elements[i].tet, c.elements[i].path, out.common_tet, name);
    return out;
  }

 private:
  // The piece of input tetrahedron t holding the singular edge of the element at the centre.
  int edge_piece(const NodeConstraint& c, int t, int far_end, const std::string& name) const {
    const TetMesh& m = old_.mesh;
    std::vector<int> ends;
    for (int k = 0; k < 6; ++k) {
      const auto& e = m.edges[m.tet_edges[t][k]];
      if (old_.index4[m.tet_edges[t][k]] != 0 && (e[0] == c.centre || e[1] == c.centre))
        ends.push_back(e[0] == c.centre ? e[1] : e[0]);
    }
    if (far_end >= 0 && std::find(ends.begin(), ends.end(), far_end) != ends.end()) ends = {far_end};
    if (ends.size() > 1) {
      std::vector<int> named;
      for (int x : ends)
        if (std::find(c.far.begin(), c.far.end(), x) != c.far.end()) named.push_back(x);
      ends = named;
    }
    if (ends.size() != 1)
      throw Error(name + ": " + tet_name(t) + " has no single singular edge at the centre to split");
    const int far = piece(c.centre, ends[0]);
    // Prefer a piece with a boundary face (then containing the edge): boundary edge elements
    // come in pairs with the normal of the same tetrahedron.
    int found = -1;
    for (int x : children_[t])
      if (has_vertex(now_.mesh, x, c.centre) && has_vertex(now_.mesh, x, far) &&
          (found < 0 || (now_.tet_boundary[x] >= 0 && now_.tet_boundary[found] < 0)))
        found = x;
    if (found < 0) throw Error(name + ": no piece of " + tet_name(t) + " holds its edge");
    return found;
  }
  int normal_piece(int centre, int t, const std::string& name) const {
    int best = -1;
    for (int x : children_[t])
      if (now_.tet_boundary[x] >= 0 &&
          (best < 0 || (has_vertex(now_.mesh, x, centre) && !has_vertex(now_.mesh, best, centre))))
        best = x;
    if (best < 0) throw Error(name + ": no piece of " + tet_name(t) + " has its boundary face");
    return best;
  }
  int any_piece(int centre, int t) const {
    for (int x : children_[t])
      if (has_vertex(now_.mesh, x, centre)) return x;
    return children_[t].front();
  }
  // Dual path inside the pieces of input tetrahedron t from piece `from` to a piece that
  // satisfies `goal`, appended to `out`; returns the piece reached.
  template <class Goal>
  int walk(int t, int from, Goal goal, std::vector<int>& out, const std::string& name) const {
    const TetMesh& m = now_.mesh;
    std::map<int, int> via{{from, -1}};
    std::vector<int> queue{from};
    for (std::size_t k = 0; k < queue.size(); ++k) {
      const int x = queue[k];
      if (goal(x)) {
        std::vector<int> steps;
        for (int y = x; via.at(y) >= 0; y = via.at(y) / 4) steps.push_back(via.at(y));
        out.insert(out.end(), steps.rbegin(), steps.rend());
        return x;
      }
      for (int i = 0; i < 4; ++i) {
        const int h = half_face(x, i), o = m.opposite[h];
        if (o < 0 || via.count(o / 4) || parent_[o / 4] != t) continue;
        via[o / 4] = h;
        queue.push_back(o / 4);
      }
    }
    throw Error(name + ": the pieces of " + tet_name(t) + " are not connected");
  }
  // The half-face of piece x into a piece of input tetrahedron t, or -1.
  int crossing(int x, int t) const {
    for (int i = 0; i < 4; ++i) {
      const int o = now_.mesh.opposite[half_face(x, i)];
      if (o >= 0 && parent_[o / 4] == t) return half_face(x, i);
    }
    return -1;
  }
  std::vector<int> path(int t, int from, const std::vector<int>& old_path, int common, const std::string& name) const {
    std::vector<int> out;
    int cur = from;
    for (int h : old_path) {
      const int next = old_.mesh.opposite[h] / 4;
      cur = walk(
          t, cur, [&](int x) { return crossing(x, next) >= 0; }, out, name);
      const int c = crossing(cur, next);
      out.push_back(c);
      cur = now_.mesh.opposite[c] / 4;
      t = next;
    }
    walk(
        t, cur, [&](int x) { return x == common; }, out, name);
    return out;
  }

  static std::pair<int, int> key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

  const MergeProblem& old_;
  const MergeProblem& now_;
  const std::vector<int>& parent_;
  std::vector<std::vector<int>> children_;
  std::map<std::pair<int, int>, int> mid_;
};

}  // namespace

SplitProblem split_problem(const MergeProblem& p) {
  SplitProblem out;
  if (static_cast<int>(p.index4.size()) != p.mesh.num_edges())
    throw Error("merge problem: edge indices do not match the edges");
  validate_paths(p);
  if (first_split_conflict(p.mesh, p.index4) < 0) {
    out.problem = p;
    assign_alignment(out.problem);
    validate(out.problem);
    return out;
  }
  const SplitResult s = split_for_merging({p.mesh, p.index4});
  out.splits = s.splits;
  MergeProblem& q = out.problem;
  q.mesh = s.mesh;
  q.index4 = s.index4;
  assign_alignment(q);
  const Rerouter r(p, s, q);
  for (std::size_t i = 0; i < p.nodes.size(); ++i) {
    const NodeConstraint& c = p.nodes[i];
    q.nodes.push_back(
        r.reroute(c, std::string(node_kind_name(c.kind)) + " " + std::to_string(i) + " at " + vert_name(c.centre)));
  }
  validate(q);
  return out;
}

}  // namespace hexable
