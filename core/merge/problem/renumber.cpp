#include "core/merge/problem/renumber.h"

#include <numeric>

#include "core/mesh/tet_orientation.h"
#include "core/util/error.h"
#include "core/util/random.h"

namespace hexable {

namespace {

// The 12 even permutations of four local vertices: new local k holds old local kEven[r][k].
constexpr int kEven[12][4] = {{0, 1, 2, 3}, {1, 2, 0, 3}, {2, 0, 1, 3}, {0, 2, 3, 1}, {2, 3, 0, 1}, {3, 0, 2, 1},
                              {0, 3, 1, 2}, {3, 1, 0, 2}, {1, 0, 3, 2}, {1, 3, 2, 0}, {3, 2, 1, 0}, {2, 1, 3, 0}};

}  // namespace

MergeProblem renumber(const MergeProblem& p, std::uint64_t seed, Renumbering* out) {
  const TetMesh& m = p.mesh;
  const int nt = m.num_tets();
  Rng rng(seed);
  Renumbering map;
  map.tet.resize(nt);
  std::iota(map.tet.begin(), map.tet.end(), 0);
  for (int k = nt - 1; k > 0; --k) std::swap(map.tet[k], map.tet[rng.below(k + 1)]);
  std::vector<std::array<int, 4>> tets(nt);
  map.half_face.resize(m.num_half_faces());
  for (int t = 0; t < nt; ++t) {
    const int* r = kEven[rng.below(12)];
    for (int k = 0; k < 4; ++k) {
      tets[map.tet[t]][k] = m.tets[t][r[k]];
      // Half-face i is opposite local vertex i: it follows its vertex.
      map.half_face[half_face(t, r[k])] = half_face(map.tet[t], k);
    }
  }
  MergeProblem q;
  // An even permutation keeps the orientation: kept as listed, so that a nearly flat tetrahedron
  // is not swapped by the rounding of its volume (the half-face map would then be wrong).
  q.mesh = build_tet_mesh_oriented(m.points, tets, nullptr, TetOrientation::kListed);
  std::vector<int> edge(m.num_edges());
  for (int e = 0; e < m.num_edges(); ++e) edge[e] = find_edge(q.mesh, m.edges[e][0], m.edges[e][1]);
  q.index4.assign(q.mesh.num_edges(), 0);
  for (int e = 0; e < m.num_edges(); ++e) q.index4[edge[e]] = p.index4[e];
  // Tags as validate(TetMesh) sizes them (a mesh built by hand may have none).
  if (m.tags.vertex.size() == m.points.size()) q.mesh.tags.vertex = m.tags.vertex;
  if (m.tags.edge.size() == edge.size())
    for (int e = 0; e < m.num_edges(); ++e) q.mesh.tags.edge[edge[e]] = m.tags.edge[e];
  if (static_cast<int>(m.tags.half_face.size()) == m.num_half_faces())
    for (int h = 0; h < m.num_half_faces(); ++h) q.mesh.tags.half_face[map.half_face[h]] = m.tags.half_face[h];
  if (!p.tet_edge.empty()) {
    q.tet_edge.resize(nt);
    q.tet_boundary.resize(nt);
    for (int t = 0; t < nt; ++t) {
      q.tet_edge[map.tet[t]] = p.tet_edge[t] < 0 ? -1 : edge[p.tet_edge[t]];
      q.tet_boundary[map.tet[t]] = p.tet_boundary[t] < 0 ? -1 : map.half_face[p.tet_boundary[t]];
    }
  }
  q.nodes = p.nodes;
  for (NodeConstraint& c : q.nodes) {
    c.common_tet = map.tet[c.common_tet];
    for (AxisElement& el : c.elements) {
      el.tet = map.tet[el.tet];
      for (int& h : el.path) h = map.half_face[h];
    }
  }
  if (out) *out = std::move(map);
  return q;
}

std::vector<Oct> renumbered(const std::vector<Oct>& in, const Renumbering& map) {
  std::vector<Oct> out(in.size());
  for (std::size_t h = 0; h < in.size(); ++h) out[map.half_face[h]] = in[h];
  return out;
}

std::vector<Oct> numbered_back(const std::vector<Oct>& in, const Renumbering& map) {
  std::vector<Oct> out(in.size());
  for (std::size_t h = 0; h < in.size(); ++h) out[h] = in[map.half_face[h]];
  return out;
}

}  // namespace hexable
