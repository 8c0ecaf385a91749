// The momentum predictors' symmetric Gauss-Seidel (dpm/gas/src/gauss_seidel.cpp, internal):
// its interleaved lines give the bits of a plain row-by-row sweep, the residual it reports
// from the backward sweep's updates is the true one, and it converges to the direct solution.
#include <gtest/gtest.h>

#include <Eigen/SparseLU>

#include <cmath>
#include <random>

#include "gauss_seidel.hpp"

using namespace sfb::dpm;
using sfb::dpm::detail::StencilMatrix;

namespace {

// A diagonally dominant 7-point matrix on `dims` (x fastest) with random couplings.
StencilMatrix random_stencil(Int3 dims, unsigned seed) {
  StencilMatrix M;
  const int n = dims[0] * dims[1] * dims[2];
  M.build(n, [&](int row, int axis, int side) -> int {
    Int3 c{row % dims[0], (row / dims[0]) % dims[1], row / (dims[0] * dims[1])};
    c[axis] += side;
    if (c[axis] < 0 || c[axis] >= dims[axis]) return -1;
    return c[0] + dims[0] * (c[1] + dims[1] * c[2]);
  });
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.1, 1.0);
  double* val = M.values();
  for (int r = 0; r < n; ++r) {
    double off = 0;
    for (int s = 1; s < 7; ++s)
      if (M.slot[r][s] >= 0) off += -(val[M.slot[r][s]] = -u(rng));
    val[M.slot[r][0]] = off * u(rng) + 1.0 + off;  // convection-like: rows not symmetric
  }
  return M;
}

// Row by row in the kernel's order of terms: the neighbour updated last comes last.
void reference_sweep(const StencilMatrix& M, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                     Int3 dims, int dir) {
  const long n = x.size(), s1 = dims[0], s2 = long(dims[0]) * dims[1];
  auto coef = [&](long r, int slot) {
    const int p = M.slot[r][slot];
    return p >= 0 ? M.A.valuePtr()[p] : 0.0;
  };
  auto at = [&](long r) { return r >= 0 && r < n ? x[r] : 0.0; };
  for (long k = 0; k < n; ++k) {
    const long r = dir > 0 ? k : n - 1 - k;
    double s = b[r];
    s -= coef(r, 5) * at(r - s2);
    s -= coef(r, 3) * at(r - s1);
    s -= coef(r, 0) * at(r);
    s -= coef(r, 4) * at(r + s1);
    s -= coef(r, 6) * at(r + s2);
    if (dir > 0) {
      s -= coef(r, 2) * at(r + 1);
      s -= coef(r, 1) * at(r - 1);
    } else {
      s -= coef(r, 1) * at(r - 1);
      s -= coef(r, 2) * at(r + 1);
    }
    x[r] += s * (1 / coef(r, 0));
  }
}

}  // namespace

class GaussSeidel : public ::testing::TestWithParam<Int3> {};

TEST_P(GaussSeidel, InterleavedLinesGiveTheBitsOfRowByRow) {
  const Int3 dims = GetParam();
  const StencilMatrix M = random_stencil(dims, 7);
  const long n = M.A.rows();
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  Eigen::VectorXd b(n), x0(n);
  for (long r = 0; r < n; ++r) b[r] = g(rng), x0[r] = g(rng);
  Eigen::VectorXd x = x0, ref = x0;
  for (int sweep = 1; sweep <= 3; ++sweep) {
    const auto res = detail::symmetric_gauss_seidel(M, dims, b.data(), x.data(), 0.0, 1, 0.0);
    EXPECT_EQ(res.sweeps, 1);
    reference_sweep(M, b, ref, dims, 1);
    reference_sweep(M, b, ref, dims, -1);
    for (long r = 0; r < n; ++r) ASSERT_EQ(x[r], ref[r]) << "sweep " << sweep << ", row " << r;
    // The residual from the backward sweep's updates is the true one (to round-off).
    const double truth = (b - M.A * x).norm() / b.norm();
    EXPECT_NEAR(res.relative_residual, truth, 1e-12 * truth + 1e-15);
  }
}

TEST_P(GaussSeidel, ConvergesToTheDirectSolution) {
  const Int3 dims = GetParam();
  const StencilMatrix M = random_stencil(dims, 11);
  const long n = M.A.rows();
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1, 2), x = Eigen::VectorXd::Zero(n);
  const auto res = detail::symmetric_gauss_seidel(M, dims, b.data(), x.data(), 1e-12, 200);
  EXPECT_TRUE(res.converged);
  EXPECT_LE(res.relative_residual, 1e-12);
  Eigen::SparseMatrix<double> A = M.A;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
  const Eigen::VectorXd direct = lu.solve(b);
  EXPECT_LE((x - direct).norm(), 1e-10 * direct.norm());
}

// Lines not a multiple of the interleaving (4), one-deep and 3-D grids, one line, one plane,
// lines of one row.
INSTANTIATE_TEST_SUITE_P(Grids, GaussSeidel,
                         ::testing::Values(Int3{6, 1, 9}, Int3{5, 3, 7}, Int3{4, 4, 4},
                                           Int3{7, 1, 1}, Int3{3, 2, 2}, Int3{5, 6, 1},
                                           Int3{1, 5, 3}));
