#include "core/param/star_system.h"

#include <algorithm>
#include <cmath>

#include "core/mesh/feature_tags.h"
#include "core/util/rotation_eigen.h"
#include "core/util/wedge_angle.h"

namespace hexable {

const char* star_constraint_name(StarConstraint c) {
  switch (c) {
    case StarConstraint::integrability: return "integrability";
    case StarConstraint::boundary_face: return "boundary_face";
    case StarConstraint::feature_face: return "feature_face";
    case StarConstraint::feature_curve: return "feature_curve";
  }
  return "?";
}

Eigen::Matrix3d oct_matrix(Oct g) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = g.matrix()[i][j];
  return r;
}

int star_local_index(const StarSystem& s, int t) {
  return static_cast<int>(std::lower_bound(s.tets.begin(), s.tets.end(), t) - s.tets.begin());
}

namespace {

// An orthonormal basis of the plane of the half-face h (through v).
std::array<Eigen::Vector3d, 2> face_basis(const TetMesh& m, int h, int v) {
  const auto fv = m.half_face_vertices(h);
  std::array<Eigen::Vector3d, 2> e;
  int k = 0;
  for (int w : fv)
    if (w != v && k < 2) e[k++] = to_eigen(sub(m.points[w], m.points[v]));
  const Eigen::Vector3d b1 = e[0].normalized();
  const Eigen::Vector3d b2 = (e[1] - e[1].dot(b1) * b1).normalized();
  return {b1, b2};
}

// Builds the rows of the constraint matrix as triplets, with their groups.
class RowBuilder {
 public:
  explicit RowBuilder(StarSystem& s) : s_(s) {}
  // Row: sum_c b_c (J_j)(r, c) - sum_{s,c} R(r, s) b_c (J_i)(s, c), for r = 0..2 (integrability).
  void integrability(int i, int j, const Eigen::Matrix3d& r, const Eigen::Vector3d& b) {
    for (int row = 0; row < 3; ++row) {
      for (int c = 0; c < 3; ++c) {
        add(9 * j + 3 * row + c, b[c]);
        for (int k = 0; k < 3; ++k) add(9 * i + 3 * k + c, -r(row, k) * b[c]);
      }
      ++rows_;
    }
  }
  // Row: (J_i b)_axis = 0 (alignment).
  void aligned(int i, int axis, const Eigen::Vector3d& b) {
    for (int c = 0; c < 3; ++c) add(9 * i + 3 * axis + c, b[c]);
    ++rows_;
  }
  // Smoothness: the 9 rows of J_j - R J_i, accumulated into L as D^T D.
  void smooth(int i, int j, const Eigen::Matrix3d& r) {
    Eigen::Matrix<double, 9, 18> d = Eigen::Matrix<double, 9, 18>::Zero();
    for (int row = 0; row < 3; ++row)
      for (int c = 0; c < 3; ++c) {
        d(3 * row + c, 9 + 3 * row + c) = 1;
        for (int k = 0; k < 3; ++k) d(3 * row + c, 3 * k + c) = -r(row, k);
      }
    const Eigen::Matrix<double, 18, 18> l = d.transpose() * d;
    const int base[2] = {9 * i, 9 * j};
    for (int a = 0; a < 18; ++a)
      for (int b = 0; b < 18; ++b)
        if (l(a, b) != 0) l_.emplace_back(base[a / 9] + a % 9, base[b / 9] + b % 9, l(a, b));
    ++faces_;
  }
  void close_group(StarConstraint kind, int element) {
    s_.groups.push_back({kind, element, first_, rows_ - first_});
    first_ = rows_;
  }
  void finish(int cols) {
    s_.c.resize(rows_, cols);
    s_.c.setFromTriplets(t_.begin(), t_.end());
    s_.smoothness.resize(cols, cols);
    s_.smoothness.setFromTriplets(l_.begin(), l_.end());
    if (faces_ > 0) s_.smoothness /= faces_;
  }

 private:
  void add(int col, double value) {
    if (value != 0) t_.emplace_back(rows_, col, value);
  }
  StarSystem& s_;
  std::vector<Eigen::Triplet<double>> t_, l_;
  int rows_ = 0, first_ = 0, faces_ = 0;
};

void add_face_constraints(const TetMesh& m, const OctField& f, StarSystem& s, RowBuilder& rows) {
  const int v = s.vertex;
  for (int i = 0; i < static_cast<int>(s.tets.size()); ++i) {
    const int t = s.tets[i];
    const Eigen::Matrix3d frame_t = to_eigen(quat_to_matrix(f.frames[t])).transpose();  // J_i at the start
    for (int k = 0; k < 4; ++k) {
      if (k == s.vertex_slot[i]) continue;  // the face opposite v is not in the star's interior
      const int h = half_face(t, k), o = m.opposite[h];
      const auto b = face_basis(m, h, v);
      if (o < 0 || on_feature_surface(m, h)) {
        if (o >= 0 && o < h) continue;  // a feature face is aligned from its lower half-face
        const Dir normal = closest_dir(from_eigen(Eigen::Vector3d(frame_t * to_eigen(m.half_face_normal(h)))));
        const int axis = dir_axis(normal);
        s.sides.push_back({i, k, axis, dir_sign(normal), h});
        for (const auto& e : b) rows.aligned(i, axis, e);
        rows.close_group(o < 0 ? StarConstraint::boundary_face : StarConstraint::feature_face, h);
      }
      if (o < 0 || o < h) continue;
      const Eigen::Matrix3d r = oct_matrix(f.matching[h]);
      for (const auto& e : b) rows.integrability(i, star_local_index(s, m.half_face_tet(o)), r, e);
      rows.smooth(i, star_local_index(s, m.half_face_tet(o)), r);
      rows.close_group(StarConstraint::integrability, h);
    }
  }
}

void add_edges(const TetMesh& m, const OctField& f, const std::vector<EdgeType>& types, StarSystem& s,
               RowBuilder& rows) {
  const int v = s.vertex;
  std::vector<int> seen;
  for (int i = 0; i < static_cast<int>(s.tets.size()); ++i)
    for (int k = 0; k < 6; ++k) {
      const int e = m.tet_edges[s.tets[i]][k];
      if ((m.edges[e][0] == v || m.edges[e][1] == v) && std::find(seen.begin(), seen.end(), e) == seen.end())
        seen.push_back(e);
    }
  std::sort(seen.begin(), seen.end());
  for (int e : seen) {
    StarEdge se{e, m.edges[e][0] == v ? m.edges[e][1] : m.edges[e][0], m.edge_boundary[e] != 0,
                types[e].kind, types[e].valence, {}};
    for (int t : edge_fan(m, e).tets) se.fan.push_back(star_local_index(s, t));
    if (on_feature_curve(m, e)) {
      // The curve edge on the frame axis nearest it, in the first tetrahedron of its fan.
      const int i = se.fan.front();
      const Eigen::Matrix3d frame_t = to_eigen(quat_to_matrix(f.frames[s.tets[i]])).transpose();
      const Eigen::Vector3d d = to_eigen(sub(m.points[se.other], m.points[v])).normalized();
      const int axis = dir_axis(closest_dir(from_eigen(Eigen::Vector3d(frame_t * d))));
      for (int a = 0; a < 3; ++a)
        if (a != axis) rows.aligned(i, a, d);
      rows.close_group(StarConstraint::feature_curve, e);
    }
    s.edges.push_back(std::move(se));
  }
}

}  // namespace

StarSystem build_star_system(const TetMesh& m, const OctField& f, const std::vector<EdgeType>& types, int v) {
  StarSystem s;
  s.vertex = v;
  s.boundary = m.vertex_boundary[v] != 0;
  const std::span<const int> star = vertex_tets(m, v);
  s.tets.assign(star.begin(), star.end());
  const int n = static_cast<int>(s.tets.size());
  s.initial.resize(9 * n);
  double total = 0;
  for (int i = 0; i < n; ++i) {
    const auto& tv = m.tets[s.tets[i]];
    s.tet_vertices.push_back(tv);
    Eigen::Matrix<double, 3, 4> off;
    for (int k = 0; k < 4; ++k) off.col(k) = to_eigen(sub(m.points[tv[k]], m.points[v]));
    s.offset.push_back(off);
    s.vertex_slot.push_back(static_cast<int>(std::find(tv.begin(), tv.end(), v) - tv.begin()));
    const double vol = tet_signed_volume(m.points[tv[0]], m.points[tv[1]], m.points[tv[2]], m.points[tv[3]]);
    s.weight.push_back(vol);
    total += vol;
    const Eigen::Matrix3d j = to_eigen(quat_to_matrix(f.frames[s.tets[i]])).transpose();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) s.initial[9 * i + 3 * r + c] = j(r, c);
  }
  for (double& w : s.weight) w /= total;
  RowBuilder rows(s);
  add_face_constraints(m, f, s, rows);
  add_edges(m, f, types, s, rows);
  rows.finish(9 * n);
  return s;
}

double image_edge_angle(const StarSystem& s, const Eigen::VectorXd& x, int k) {
  const StarEdge& se = s.edges[k];
  double angle = 0;
  for (int i : se.fan) {
    Eigen::Matrix3d j;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) j(r, c) = x[9 * i + 3 * r + c];
    // The tetrahedron's vertices other than v (at the origin): the edge's other end, and the two others.
    Vec3 a = {0, 0, 0}, w[2];
    int n = 0;
    for (int slot = 0; slot < 4; ++slot) {
      if (slot == s.vertex_slot[i]) continue;
      const Eigen::Vector3d p = j * s.offset[i].col(slot);
      if (s.tet_vertices[i][slot] == se.other) a = from_eigen(p);
      else w[n++] = from_eigen(p);
    }
    angle += wedge_angle({0, 0, 0}, a, w[0], w[1]);
  }
  return angle;
}

}  // namespace hexable
