#include "core/param/alignment_space.h"

#include <Eigen/Dense>
#include <vector>

#include "core/param/jacobian_energy.h"

namespace hexable {

namespace {

// The alignment rows of each tetrahedron (every alignment row lies on one tetrahedron's 9
// unknowns), as dense r x 9 blocks.
std::vector<Eigen::MatrixXd> alignment_rows(const StarSystem& s) {
  const int n = static_cast<int>(s.tets.size());
  std::vector<std::vector<Eigen::Matrix<double, 1, 9>>> rows(n);
  for (const StarConstraintGroup& g : s.groups) {
    if (g.kind == StarConstraint::integrability) continue;
    for (int r = g.first_row; r < g.first_row + g.rows; ++r) {
      Eigen::Matrix<double, 1, 9> row = Eigen::Matrix<double, 1, 9>::Zero();
      int tet = -1;
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(s.c, r); it; ++it) {
        tet = static_cast<int>(it.col() / 9);
        row[it.col() % 9] = it.value();
      }
      if (tet >= 0) rows[tet].push_back(row);
    }
  }
  std::vector<Eigen::MatrixXd> out(n);
  for (int i = 0; i < n; ++i) {
    out[i].resize(static_cast<int>(rows[i].size()), 9);
    for (std::size_t k = 0; k < rows[i].size(); ++k) out[i].row(static_cast<int>(k)) = rows[i][k];
  }
  return out;
}

}  // namespace

AlignmentSpace hard_alignment(const StarSystem& s, Eigen::VectorXd& x, double min_det) {
  const int n = static_cast<int>(s.tets.size());
  const std::vector<Eigen::MatrixXd> a = alignment_rows(s);
  AlignmentSpace out;
  std::vector<Eigen::Triplet<double>> t;
  int col = 0;
  for (int i = 0; i < n; ++i) {
    Eigen::MatrixXd null = Eigen::MatrixXd::Identity(9, 9);
    if (a[i].rows() > 0) {
      // Rank and null space from the SVD of A_i; singular values below 1e-9 (rows are unit
      // scale) count as dependent rows, as two faces in one plane give.
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a[i], Eigen::ComputeFullV);
      int rank = 0;
      for (int k = 0; k < svd.singularValues().size(); ++k) rank += svd.singularValues()[k] > 1e-9;
      const Eigen::MatrixXd v = svd.matrixV();
      Eigen::VectorXd xi = x.segment<9>(9 * i);
      const Eigen::MatrixXd range = v.leftCols(rank);
      xi -= range * (range.transpose() * xi);
      if (rank < 9 && unflatten(Vec9(xi)).determinant() > min_det) {
        x.segment<9>(9 * i) = xi;
        null = v.rightCols(9 - rank);
        ++out.hard_tets;
      } else {
        ++out.soft_tets;
      }
    }
    for (int c = 0; c < null.cols(); ++c)
      for (int r = 0; r < 9; ++r)
        if (null(r, c) != 0) t.emplace_back(9 * i + r, col + c, null(r, c));
    col += static_cast<int>(null.cols());
  }
  out.basis.resize(9 * n, col);
  out.basis.setFromTriplets(t.begin(), t.end());
  return out;
}

}  // namespace hexable
