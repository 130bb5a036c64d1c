#include "core/param/seamless/cut_space.h"

#include <Eigen/Dense>
#include <array>
#include <bit>
#include <numeric>

#include "core/mesh/dual_tree.h"
#include "core/mesh/feature_tags.h"
#include "core/mesh/tet_orientation.h"
#include "core/param/seamless/seamless_system.h"
#include "core/util/rotation_eigen.h"
#include "core/util/union_find.h"

namespace hexable {

namespace {

// The gauge g_t of every tetrahedron and the tree faces (both half-faces marked).
void gauge_tree(const TetMesh& m, const OctField& f, std::vector<Oct>& g, std::vector<char>& tree,
                std::vector<int>& roots) {
  g.assign(m.num_tets(), Oct::identity());
  tree.assign(m.num_half_faces(), 0);
  walk_dual_tree(m, [&](int t) { roots.push_back(t); }, [&](int i, int h, int j) {
    tree[h] = tree[m.opposite[h]] = 1;
    g[j] = g[i] * f.matching[h].inverse();
  });
}

// The matching of half-face h in the gauged charts: g_j R_h g_i^-1.
Oct gauged(const TetMesh& m, const OctField& f, const std::vector<Oct>& g, int h) {
  return g[m.half_face_tet(m.opposite[h])] * f.matching[h] * g[m.half_face_tet(h)].inverse();
}

// The three edges of half-face h: those of its tetrahedron without the opposite vertex.
std::array<int, 3> face_edges(const TetMesh& m, int h) {
  const int t = m.half_face_tet(h), k = h % 4;
  std::array<int, 3> out{};
  int n = 0;
  for (int e = 0; e < 6; ++e)
    if (kTetEdge[e][0] != k && kTetEdge[e][1] != k) out[n++] = m.tet_edges[t][e];
  return out;
}

// Cut flags (on the lower half-face of each interior face) after the shrink of cut_space.h.
std::vector<char> shrunk_cut(const TetMesh& m, const OctField& f, const std::vector<Oct>& g,
                             const std::vector<char>& tree) {
  std::vector<char> cut(m.num_half_faces(), 0);
  const int edges = static_cast<int>(m.edges.size());
  std::vector<int> count(edges, 0);
  for (int h = 0; h < m.num_half_faces(); ++h) {
    const int o = m.opposite[h];
    if (o < h || tree[h]) continue;
    cut[h] = 1;
    for (int e : face_edges(m, h)) ++count[e];
  }
  std::vector<int> queue;
  for (int e = 0; e < edges; ++e)
    if (count[e] == 1 && !m.edge_boundary[e]) queue.push_back(e);
  while (!queue.empty()) {
    const int e = queue.back();
    queue.pop_back();
    if (count[e] != 1 || m.edge_boundary[e]) continue;
    int lone = -1;
    for (int h : edge_fan(m, e).exits) {
      const int lower = std::min(h, m.opposite[h]);
      if (cut[lower]) lone = lower;
    }
    if (lone < 0 || !gauged(m, f, g, lone).is_identity()) continue;
    cut[lone] = 0;
    for (int e2 : face_edges(m, lone))
      if (--count[e2] == 1 && !m.edge_boundary[e2]) queue.push_back(e2);
  }
  return cut;
}

int slot_of(const TetMesh& m, int t, int v) {
  return static_cast<int>(std::find(m.tets[t].begin(), m.tets[t].end(), v) - m.tets[t].begin());
}

// The gauged coordinate of chart axis k of tetrahedron t: g_t e_k = +-e_a.
int gauged_axis(const std::vector<Oct>& g, int t, int k) {
  const Eigen::Matrix3d r = matching_matrix(g[t]);
  for (int a = 0; a < 3; ++a)
    if (r(a, k) != 0) return a;
  return k;
}

// The alignment rows of seamless_system.h made hard: a boundary or feature face in the plane
// u_a = const has the coordinate a of its three corner classes merged; a feature-curve edge
// along axis k, the two other coordinates of its end classes. Returns the column of each
// (class, coordinate) after the merges, and sets `columns`.
std::vector<int> merged_columns(const TetMesh& m, const OctField& f, const std::vector<Oct>& g,
                                const std::vector<int>& cls, int classes, int& columns) {
  std::vector<int> parent(3 * static_cast<std::size_t>(classes));
  std::iota(parent.begin(), parent.end(), 0);
  auto join = [&](int t, int slot_a, int slot_b, int axis) {
    const int a = find_root(parent, 3 * cls[4 * t + slot_a] + axis);
    parent[a] = find_root(parent, 3 * cls[4 * t + slot_b] + axis);
  };
  for (int h = 0; h < m.num_half_faces(); ++h) {
    const int o = m.opposite[h], t = m.half_face_tet(h);
    if (o >= 0 && (o < h || !on_feature_surface(m, h))) continue;
    const int a = gauged_axis(g, t, chart_axis(f, t, m.half_face_normal(h)));
    const int k = h % 4, s0 = (k + 1) % 4;
    for (int s1 : {(k + 2) % 4, (k + 3) % 4}) join(t, s0, s1, a);
  }
  for (int e = 0; e < static_cast<int>(m.edges.size()); ++e) {
    if (!on_feature_curve(m, e)) continue;
    const int t = edge_fan(m, e).tets.front();
    const int k = chart_axis(f, t, sub(m.points[m.edges[e][1]], m.points[m.edges[e][0]]));
    for (int c = 0; c < 3; ++c)
      if (c != k) join(t, slot_of(m, t, m.edges[e][0]), slot_of(m, t, m.edges[e][1]), gauged_axis(g, t, c));
  }
  std::vector<int> col(parent.size(), -1);
  columns = 0;
  for (std::size_t c = 0; c < parent.size(); ++c) {
    const int r = find_root(parent, static_cast<int>(c));
    if (col[r] < 0) col[r] = columns++;
    col[c] = col[r];
  }
  return col;
}

// Whether det U vanishes for every u, U the corner differences of a tetrahedron (row a: u_k[a] -
// u_0[a], k = 1..3) when coordinate a of corner k is column cols[a][k]. Row a ranges over the
// span of the indicator differences of its blocks of equal columns; the rows use disjoint
// columns, so some u makes U invertible iff every set S of rows spans at least |S| dimensions
// together (Rado's theorem for the three subspaces).
bool forced_flat(const std::array<std::array<int, 4>, 3>& cols) {
  std::array<std::vector<Eigen::Vector3d>, 3> span;
  for (int a = 0; a < 3; ++a)
    for (int k = 0; k < 4; ++k) {
      Eigen::Vector3d v;
      for (int c = 1; c < 4; ++c) v[c - 1] = (cols[a][c] == cols[a][k]) - (cols[a][0] == cols[a][k]);
      span[a].push_back(v);
    }
  for (int set = 1; set < 8; ++set) {
    std::vector<Eigen::Vector3d> gen;
    for (int a = 0; a < 3; ++a)
      if (set >> a & 1) gen.insert(gen.end(), span[a].begin(), span[a].end());
    Eigen::MatrixXd g(3, static_cast<int>(gen.size()));
    for (std::size_t k = 0; k < gen.size(); ++k) g.col(static_cast<int>(k)) = gen[k];
    // Small integer entries: the rank is exact.
    if (Eigen::FullPivLU<Eigen::MatrixXd>(g).rank() < std::popcount(static_cast<unsigned>(set))) return true;
  }
  return false;
}

}  // namespace

CutSpace cut_space(const TetMesh& m, const OctField& f) {
  CutSpace s;
  const int n = m.num_tets();
  for (int t = 0; t < n; ++t)
    if (is_degenerate_tet(m.points, m.tets[t])) return s;
  std::vector<Oct> g;
  std::vector<char> tree;
  std::vector<int> roots;
  gauge_tree(m, f, g, tree, roots);
  const std::vector<char> cut = shrunk_cut(m, f, g, tree);
  s.cut.assign(m.num_half_faces(), 0);
  std::vector<int> parent(4 * static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  for (int h = 0; h < m.num_half_faces(); ++h) {
    const int o = m.opposite[h];
    if (o < h) continue;
    if (cut[h]) {
      ++s.cut_faces;
      s.cut[h] = s.cut[o] = 1;
      continue;
    }
    ++s.glued_faces;
    const int i = m.half_face_tet(h), j = m.half_face_tet(o);
    for (int k = 0; k < 4; ++k) {
      if (k == h % 4) continue;
      const int a = find_root(parent, 4 * i + k), b = find_root(parent, 4 * j + slot_of(m, j, m.tets[i][k]));
      parent[a] = b;
    }
  }
  std::vector<int> cls(parent.size(), -1);
  for (std::size_t c = 0; c < parent.size(); ++c) {
    const int r = find_root(parent, static_cast<int>(c));
    if (cls[r] < 0) cls[r] = s.classes++;
    cls[c] = cls[r];
  }
  int columns = 0;
  const std::vector<int> col = merged_columns(m, f, g, cls, s.classes, columns);
  for (int t : roots)
    for (int a = 0; a < 3; ++a) s.pinned.push_back(col[3 * cls[4 * t] + a]);
  for (int t = 0; t < n; ++t) {
    std::array<std::array<int, 4>, 3> cols{};
    for (int a = 0; a < 3; ++a)
      for (int k = 0; k < 4; ++k) cols[a][k] = col[3 * cls[4 * t + k] + a];
    if (forced_flat(cols)) s.flat_tets.push_back(t);
  }
  // J_t(r, c) = sum_a gT(r, a) sum_k (u_k - u_0)[a] Einv(k - 1, c).
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(108 * static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t) {
    const auto& v = m.tets[t];
    Eigen::Matrix3d e;
    for (int k = 0; k < 3; ++k) e.col(k) = to_eigen(sub(m.points[v[k + 1]], m.points[v[0]]));
    const Eigen::Matrix3d einv = e.inverse();
    const Eigen::Matrix3d gt = matching_matrix(g[t]).transpose();
    for (int r = 0; r < 3; ++r)
      for (int a = 0; a < 3; ++a) {
        if (gt(r, a) == 0) continue;
        for (int c = 0; c < 3; ++c) {
          const int row = 9 * t + 3 * r + c;
          double first = 0;
          for (int k = 0; k < 3; ++k) {
            trip.emplace_back(row, col[3 * cls[4 * t + k + 1] + a], gt(r, a) * einv(k, c));
            first -= einv(k, c);
          }
          trip.emplace_back(row, col[3 * cls[4 * t] + a], gt(r, a) * first);
        }
      }
  }
  s.basis.resize(9 * n, columns);
  s.basis.setFromTriplets(trip.begin(), trip.end());
  return s;
}

}  // namespace hexable
