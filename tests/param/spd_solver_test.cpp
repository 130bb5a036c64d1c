// The CHOLMOD solver of the seamless map (core/param/seamless/spd_solver.h): it solves an SPD
// system, answers false on an indefinite one, and prints nothing: CHOLMOD's own messages go to
// stdout, where they would corrupt a `--json` report (the evaluation once read "CHOLMOD error:
// out of memory" there).
#include "core/param/seamless/spd_solver.h"

#include <gtest/gtest.h>

#include <vector>

namespace {

Eigen::SparseMatrix<double> tridiagonal(int n, double diagonal) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, diagonal);
    if (i + 1 < n) t.emplace_back(i + 1, i, -1.0), t.emplace_back(i, i + 1, -1.0);
  }
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

}  // namespace

TEST(SpdSolver, SolvesAnSpdSystemAndRefusesAnIndefiniteOneSilently) {
  testing::internal::CaptureStdout();
  hexable::SpdSolver s;
  const Eigen::SparseMatrix<double> spd = tridiagonal(50, 4), indefinite = tridiagonal(50, 0.5);
  s.analyze(spd);
  ASSERT_TRUE(s.factorize(spd));
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(50, 1, 2);
  EXPECT_LT((spd * s.solve(b) - b).norm(), 1e-12);
  EXPECT_FALSE(s.factorize(indefinite));
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
}
