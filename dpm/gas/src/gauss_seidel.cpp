#include "gauss_seidel.hpp"

#include <cmath>

namespace sfb::dpm::detail {

namespace {

// x_r += (b_r - A_r x) / a_rr: the row's full product (no branch on the diagonal).
inline void relax(const int* outer, const int* inner, const double* val, const double* inv_diag,
                  const double* b, double* x, int r) {
  double s = b[r];
  for (int p = outer[r]; p < outer[r + 1]; ++p) s -= val[p] * x[inner[p]];
  x[r] += s * inv_diag[r];
}

double residual_squared(const SparseMatrix& A, const double* b, const double* x) {
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* val = A.valuePtr();
  double sum = 0;
  for (int r = 0; r < A.rows(); ++r) {
    double s = b[r];
    for (int p = outer[r]; p < outer[r + 1]; ++p) s -= val[p] * x[inner[p]];
    sum += s * s;
  }
  return sum;
}

}  // namespace

GaussSeidelResult symmetric_gauss_seidel(const StencilMatrix& M, const double* b, double* x,
                                         double tolerance, int max_sweeps, double slow) {
  const SparseMatrix& A = M.A;
  const int n = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* val = A.valuePtr();
  thread_local std::vector<double> inv_diag;
  inv_diag.resize(static_cast<std::size_t>(n));
  double b2 = 0;
  for (int r = 0; r < n; ++r) {
    inv_diag[r] = 1 / val[M.slot[r][0]];
    b2 += b[r] * b[r];
  }
  GaussSeidelResult res;
  const double limit = tolerance * tolerance * b2;
  double r2 = residual_squared(A, b, x);
  while (true) {
    res.relative_residual = b2 > 0 ? std::sqrt(r2 / b2) : std::sqrt(r2);
    if (r2 <= limit) {
      res.converged = true;
      return res;
    }
    if (res.sweeps >= max_sweeps) return res;
    for (int r = 0; r < n; ++r) relax(outer, inner, val, inv_diag.data(), b, x, r);
    for (int r = n - 1; r >= 0; --r) relax(outer, inner, val, inv_diag.data(), b, x, r);
    ++res.sweeps;
    const double r2_new = residual_squared(A, b, x);
    const bool too_slow = !(r2_new <= slow * slow * r2);  // or not finite
    r2 = r2_new;
    if (too_slow && r2 > limit) {  // leave it to the caller
      res.relative_residual = b2 > 0 ? std::sqrt(r2 / b2) : std::sqrt(r2);
      return res;
    }
  }
}

}  // namespace sfb::dpm::detail
