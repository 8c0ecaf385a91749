// The band-Cholesky CG of the pressure correction (dpm/gas/src/band_cholesky.hpp) against a
// direct sparse solve, on grids with and without the separator plane, one-cell-deep and 3-D,
// one cell wide (nx = 1) and one plane (nz = 1), with cell counts that are not whole groups
// of the factor's kernels: the step's own matrix
// in one iteration, a changed matrix (a later corrector) in a few, a singular matrix (no
// outlet, incompressible gas), and the same bits on one thread and two.
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <random>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "band_cholesky.hpp"

using namespace sfb::dpm;
using namespace sfb::dpm::detail;

namespace {

// A 7-point matrix on an n[0] x n[1] x n[2] grid: couplings in [0.1, 1] (z ones scaled by
// `z_scale`, for thin cells), the diagonal their sum plus `shift` times it (0: singular).
StencilMatrix random_matrix(Int3 n, double shift, unsigned seed, double z_scale = 1) {
  const long cells = static_cast<long>(n[0]) * n[1] * n[2];
  const std::array<long, 3> stride{1, n[0], static_cast<long>(n[0]) * n[1]};
  auto coords = [&](long c) {
    return Int3{static_cast<int>(c % n[0]), static_cast<int>(c / n[0] % n[1]),
                static_cast<int>(c / stride[2])};
  };
  StencilMatrix M;
  M.build(static_cast<int>(cells), [&](int r, int a, int s) {
    Int3 ijk = coords(r);
    ijk[a] += s;
    if (ijk[a] < 0 || ijk[a] >= n[a]) return -1;
    return static_cast<int>(r + s * stride[a]);
  });
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.1, 1.0);
  std::vector<std::array<double, 3>> up(cells);  // coupling of c and c + stride_a
  for (long c = 0; c < cells; ++c)
    for (int a = 0; a < 3; ++a) up[c][a] = u(rng) * (a == 2 ? z_scale : 1.0);
  double* val = M.values();
  for (long c = 0; c < cells; ++c) {
    double sum = 0;
    for (int a = 0; a < 3; ++a) {
      const int hi = M.slot[c][neighbour_slot(a, 1)], lo = M.slot[c][neighbour_slot(a, -1)];
      if (hi >= 0) val[hi] = -up[c][a], sum += up[c][a];
      if (lo >= 0) val[lo] = -up[c - stride[a]][a], sum += up[c - stride[a]][a];
    }
    val[M.slot[c][0]] = sum * (1 + shift);
  }
  return M;
}

Eigen::VectorXd random_rhs(long cells, unsigned seed, bool zero_sum) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd b(cells);
  for (long c = 0; c < cells; ++c) b[c] = u(rng);
  if (zero_sum) b.array() -= b.mean();
  return b;
}

// A later corrector's matrix: row and column c scaled by s_c in [0.995, 1.005] (changes of up
// to 1 %, as the densities between correctors), still symmetric positive definite.
void perturb(StencilMatrix& M, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.995, 1.005);
  std::vector<double> s(M.A.rows());
  for (double& v : s) v = u(rng);
  for (int r = 0; r < M.A.rows(); ++r)
    for (int p = M.A.outerIndexPtr()[r]; p < M.A.outerIndexPtr()[r + 1]; ++p)
      M.values()[p] *= s[r] * s[M.A.innerIndexPtr()[p]];
}

struct Solved {
  SolveStats stats;
  Eigen::VectorXd x;
  double residual = 0;  // sum |b - A x|
};

// Solves M x = b from x = 0 to sum |r| <= rel_tol sum |b|, which it must meet.
Solved solve(BandCholeskyCg& cg, const StencilMatrix& M, const Eigen::VectorXd& b, double rel_tol) {
  Solved s;
  const double tol = rel_tol * b.lpNorm<1>();
  s.x = Eigen::VectorXd::Zero(b.size());
  s.stats = cg.solve(b, s.x, tol, 200);
  s.residual = (b - M.A * s.x).lpNorm<1>();
  EXPECT_TRUE(s.stats.converged);
  EXPECT_LE(s.residual, tol);
  return s;
}

// The same with a solver prepared for M.
Solved solve_prepared(Int3 n, const StencilMatrix& M, const Eigen::VectorXd& b, double rel_tol) {
  BandCholeskyCg cg(n);
  cg.prepare(M);
  return solve(cg, M, b, rel_tol);
}

}  // namespace

TEST(BandCholesky, SolvesTheStepsMatrixInOneIteration) {
  for (const Int3 n :
       {Int3{30, 1, 200}, Int3{7, 1, 2}, Int3{5, 1, 3}, Int3{13, 1, 17}, Int3{6, 3, 9},
        Int3{4, 5, 4}, Int3{1, 4, 9}, Int3{9, 1, 1}, Int3{6, 6, 120}}) {
    SCOPED_TRACE(testing::Message() << n[0] << " x " << n[1] << " x " << n[2]);
    const StencilMatrix M = random_matrix(n, 0.01, 1);
    const long cells = M.A.rows();
    const Eigen::VectorXd b = random_rhs(cells, 2, false);
    const Solved s = solve_prepared(n, M, b, 1e-12);
    EXPECT_LE(s.stats.iterations, 1);
    Eigen::SimplicialLDLT<SparseMatrix> direct(M.A);
    const Eigen::VectorXd exact = direct.solve(b);
    EXPECT_LT((s.x - exact).cwiseAbs().maxCoeff(), 1e-10 * exact.cwiseAbs().maxCoeff());
  }
}

TEST(BandCholesky, ChangedMatrixConvergesWithTheStepsFactor) {
  // A later corrector: the values change by up to 1 % (the densities), the factor stays.
  const Int3 n{30, 1, 200};
  StencilMatrix M = random_matrix(n, 0.01, 3);
  BandCholeskyCg cg(n);
  cg.prepare(M);
  perturb(M, 4);
  cg.update(M);
  const Solved solved = solve(cg, M, random_rhs(M.A.rows(), 5, false), 1e-12);
  std::printf("changed matrix: %d iterations\n", solved.stats.iterations);
  EXPECT_LE(solved.stats.iterations, 10);
}

TEST(BandCholesky, SingularMatrixStillConverges) {
  // No outlet and an incompressible gas: only the constant is in the null space, and the
  // right-hand side (the cells' mass residuals of a closed box) sums to zero.
  for (const Int3 n : {Int3{30, 1, 200}, Int3{6, 3, 9}}) {
    const StencilMatrix M = random_matrix(n, 0.0, 6);
    const Solved s = solve_prepared(n, M, random_rhs(M.A.rows(), 7, true), 1e-10);
    std::printf("singular %d x %d x %d: %d iterations\n", n[0], n[1], n[2], s.stats.iterations);
  }
}

TEST(BandCholesky, ThinCellsConverge) {
  // Cells 20x thinner than wide: the z couplings 400x the x ones.
  const Int3 n{30, 1, 60};
  const StencilMatrix M = random_matrix(n, 1e-4, 8, 400);
  const Solved s = solve_prepared(n, M, random_rhs(M.A.rows(), 9, false), 1e-12);
  EXPECT_LE(s.stats.iterations, 2);
}

#ifdef _OPENMP
TEST(BandCholesky, SameBitsOnOneThreadAndTwo) {
  // Grids above the threads' threshold, one cell deep and 3-D; a later corrector's matrix.
  const int before = omp_get_max_threads();
  for (const Int3 n : {Int3{30, 1, 200}, Int3{6, 6, 120}}) {
    SCOPED_TRACE(testing::Message() << n[0] << " x " << n[1] << " x " << n[2]);
    const StencilMatrix first = random_matrix(n, 0.01, 10);
    StencilMatrix later = first;
    perturb(later, 12);
    const Eigen::VectorXd b = random_rhs(first.A.rows(), 11, false);
    Eigen::VectorXd x[2];
    for (int threads = 1; threads <= 2; ++threads) {
      omp_set_num_threads(threads);
      BandCholeskyCg cg(n);
      cg.prepare(first);
      cg.update(later);
      const Solved s = solve(cg, later, b, 1e-13);
      EXPECT_GT(s.stats.iterations, 1);
      x[threads - 1] = s.x;
    }
    for (Eigen::Index c = 0; c < b.size(); ++c) ASSERT_EQ(x[0][c], x[1][c]) << "cell " << c;
  }
  omp_set_num_threads(before);
}
#endif
