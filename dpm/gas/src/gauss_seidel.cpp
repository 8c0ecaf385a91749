#include "gauss_seidel.hpp"

#include <algorithm>
#include <cmath>

namespace sfb::dpm::detail {

namespace {

// A row in stencil form: the coefficients in the matrix's column order (-z, -y, -x, diagonal,
// +x, +y, +z; zero where there is no entry), then 1 / diagonal. One 64-byte record per row,
// read as one stream; the neighbours' fixed offsets replace the sparse column indices.
constexpr int kRecord = 8;

struct Rows {
  const double* c;  // kRecord per row
  long s1, s2;      // strides along y and z
};

// b_r - A_r x, summed in column order (the bits of the compressed row's product). The y
// terms are compiled out for one-deep grids (their coefficients are all zero).
template <bool Y>
inline double row_residual(const Rows& m, const double* b, const double* x, long r) {
  const double* c = m.c + kRecord * r;
  double s = b[r];
  s -= c[0] * x[r - m.s2];
  if constexpr (Y) s -= c[1] * x[r - m.s1];
  s -= c[2] * x[r - 1];
  s -= c[3] * x[r];
  s -= c[4] * x[r + 1];
  if constexpr (Y) s -= c[5] * x[r + m.s1];
  s -= c[6] * x[r + m.s2];
  return s;
}

template <bool Y>
double residual_squared(const Rows& m, const double* b, const double* x, long n) {
  double sum = 0;
  for (long r = 0; r < n; ++r) {
    const double s = row_residual<Y>(m, b, x, r);
    sum += s * s;
  }
  return sum;
}

// x_r += (b_r - A_r x) / a_rr, forward then backward.
template <bool Y>
void symmetric_sweep(const Rows& m, const double* b, double* x, long n) {
  for (long r = 0; r < n; ++r) x[r] += row_residual<Y>(m, b, x, r) * m.c[kRecord * r + 7];
  for (long r = n - 1; r >= 0; --r) x[r] += row_residual<Y>(m, b, x, r) * m.c[kRecord * r + 7];
}

template <bool Y>
GaussSeidelResult solve(const Rows& m, const double* b, double* x, long n, double tolerance,
                        int max_sweeps, double slow) {
  double b2 = 0;
  for (long r = 0; r < n; ++r) b2 += b[r] * b[r];
  GaussSeidelResult res;
  const double limit = tolerance * tolerance * b2;
  double r2 = residual_squared<Y>(m, b, x, n);
  while (true) {
    res.relative_residual = b2 > 0 ? std::sqrt(r2 / b2) : std::sqrt(r2);
    if (r2 <= limit) {
      res.converged = true;
      return res;
    }
    if (res.sweeps >= max_sweeps) return res;
    symmetric_sweep<Y>(m, b, x, n);
    ++res.sweeps;
    const double r2_new = residual_squared<Y>(m, b, x, n);
    const bool too_slow = !(r2_new <= slow * slow * r2);  // or not finite
    r2 = r2_new;
    if (too_slow && r2 > limit) {  // leave it to the caller
      res.relative_residual = b2 > 0 ? std::sqrt(r2 / b2) : std::sqrt(r2);
      return res;
    }
  }
}

}  // namespace

GaussSeidelResult symmetric_gauss_seidel(const StencilMatrix& M, Int3 dims, const double* b,
                                         double* x, double tolerance, int max_sweeps, double slow) {
  const long n = static_cast<long>(M.A.rows());
  const long s1 = dims[0], s2 = static_cast<long>(dims[0]) * dims[1];
  const double* val = M.A.valuePtr();
  // The rows as records, x with a plane of zeros on either side (so no bounds tests).
  thread_local std::vector<double> rows, padded;
  rows.resize(static_cast<std::size_t>(kRecord * n));
  padded.resize(static_cast<std::size_t>(n + 2 * s2));
  std::fill(padded.begin(), padded.begin() + s2, 0.0);
  std::fill(padded.end() - s2, padded.end(), 0.0);
  static constexpr int kColumnOrder[7] = {5, 3, 1, 0, 2, 4, 6};  // record position -> slot
  for (long r = 0; r < n; ++r) {
    double* c = rows.data() + kRecord * r;
    const auto& sl = M.slot[static_cast<std::size_t>(r)];
    for (int k = 0; k < 7; ++k) {
      const int p = sl[kColumnOrder[k]];
      c[k] = p >= 0 ? val[p] : 0.0;
    }
    c[7] = 1 / c[3];
  }
  double* xp = padded.data() + s2;
  std::copy(x, x + n, xp);
  const Rows m{rows.data(), s1, s2};
  const GaussSeidelResult res = dims[1] > 1
                                    ? solve<true>(m, b, xp, n, tolerance, max_sweeps, slow)
                                    : solve<false>(m, b, xp, n, tolerance, max_sweeps, slow);
  std::copy(xp, xp + n, x);
  return res;
}

}  // namespace sfb::dpm::detail
