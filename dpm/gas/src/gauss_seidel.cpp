#include "gauss_seidel.hpp"

#include <algorithm>
#include <cmath>

namespace sfb::dpm::detail {

namespace {

constexpr int kRecord = StencilRows::kRecord;

struct Rows {
  const double* c;  // kRecord per row
  long s1, s2;      // strides along y and z (s1: the rows of one line along x)
};

// b_r - A_r x. The term of the neighbour updated just before r comes last (x[r - 1] in the
// forward sweep, x[r + 1] in the backward one): the chain from one update to the next is then
// one product and one difference instead of five differences. The y terms are compiled out
// for one-deep grids (their coefficients are all zero).
template <bool Y, int Dir>
inline double row_residual(const Rows& m, const double* b, const double* x, long r) {
  const double* c = m.c + kRecord * r;
  double s = b[r];
  s -= c[0] * x[r - m.s2];
  if constexpr (Y) s -= c[1] * x[r - m.s1];
  s -= c[3] * x[r];
  if constexpr (Y) s -= c[5] * x[r + m.s1];
  s -= c[6] * x[r + m.s2];
  if constexpr (Dir > 0) {
    s -= c[4] * x[r + 1];
    s -= c[2] * x[r - 1];
  } else {
    s -= c[2] * x[r - 1];
    s -= c[4] * x[r + 1];
  }
  return s;
}

template <bool Y>
double residual_squared(const Rows& m, const double* b, const double* x, long n) {
  double sum = 0;
  for (long r = 0; r < n; ++r) {
    const double s = row_residual<Y, 1>(m, b, x, r);
    sum += s * s;
  }
  return sum;
}

// Lines along x interleaved in a sweep: line q of a group of kLines is at position t - q
// when line 0 is at t. A row's updated neighbours across lines (-y, -z in the forward sweep)
// are at its own position on earlier lines, which are ahead, and its old ones on later lines,
// which are behind: the same updates in the same order of dependence as row by row, so the
// same bits, with kLines independent chains for the processor to overlap.
constexpr int kLines = 4;

// x_r += d_r = (b_r - A_r x) / a_rr over all rows, forward (Dir = 1) or backward (Dir = -1);
// the backward sweep keeps each d_r in `delta`.
template <bool Y, int Dir>
void sweep(const Rows& m, const double* b, double* x, double* delta, long n) {
  auto update = [&](long r) {
    const double d = row_residual<Y, Dir>(m, b, x, r) * m.c[kRecord * r + 7];
    x[r] += d;
    if constexpr (Dir < 0) delta[r] = d;
  };
  const long len = m.s1, lines = n / len;
  long done = 0;  // lines swept, from the start (forward) or the end (backward)
  for (; done + kLines <= lines; done += kLines)
    for (long t = 0; t < len + kLines - 1; ++t)
      for (int q = 0; q < kLines; ++q) {
        const long i = t - q;
        if (i < 0 || i >= len) continue;
        if constexpr (Dir > 0)
          update((done + q) * len + i);
        else
          update((lines - 1 - done - q) * len + (len - 1 - i));
      }
  for (; done < lines; ++done)
    for (long i = 0; i < len; ++i) {
      if constexpr (Dir > 0)
        update(done * len + i);
      else
        update((lines - 1 - done) * len + (len - 1 - i));
    }
}

// ||b - A x||^2 after a backward sweep, from its updates d: row r's residual was zero when r
// was updated (to round-off), then its neighbours below (r - 1, r - s1, r - s2) moved by
// their d, so it is -(c_-x d_{r-1} + c_-y d_{r-s1} + c_-z d_{r-s2}). Three terms instead of
// seven, and no further pass over x.
template <bool Y>
double residual_squared_after(const Rows& m, const double* delta, long n) {
  double sum = 0;
  for (long r = 0; r < n; ++r) {
    const double* c = m.c + kRecord * r;
    double s = c[0] * delta[r - m.s2] + c[2] * delta[r - 1];
    if constexpr (Y) s += c[1] * delta[r - m.s1];
    sum += s * s;
  }
  return sum;
}

// A symmetric sweep; returns ||b - A x||^2 after it.
template <bool Y>
double symmetric_sweep(const Rows& m, const double* b, double* x, double* delta, long n) {
  sweep<Y, 1>(m, b, x, nullptr, n);
  sweep<Y, -1>(m, b, x, delta, n);
  return residual_squared_after<Y>(m, delta, n);
}

template <bool Y>
GaussSeidelResult solve(const Rows& m, const double* b, double* x, double* delta, long n,
                        double tolerance, int max_sweeps, double slow) {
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
    double r2_new = symmetric_sweep<Y>(m, b, x, delta, n);
    ++res.sweeps;
    // The estimate leaves out each row's own round-off (~eps a_rr |x_r|), which matters only
    // near a tolerance that small: convergence is confirmed with the full residual.
    if (r2_new <= limit) r2_new = residual_squared<Y>(m, b, x, n);
    const bool too_slow = !(r2_new <= slow * slow * r2);  // or not finite
    r2 = r2_new;
    if (too_slow && r2 > limit) {  // leave it to the caller
      res.relative_residual = b2 > 0 ? std::sqrt(r2 / b2) : std::sqrt(r2);
      return res;
    }
  }
}

}  // namespace

namespace {
constexpr int kColumnOrder[7] = {5, 3, 1, 0, 2, 4, 6};  // record position -> slot
}

void StencilRows::resize(long rows, Int3 dims) {
  n = rows;
  s1 = dims[0];
  s2 = static_cast<long>(dims[0]) * dims[1];
  y = dims[1] > 1;
  c.assign(static_cast<std::size_t>(kRecord * n), 0.0);
}

void StencilRows::to_matrix(StencilMatrix& M) const {
  double* val = M.A.valuePtr();
  for (long r = 0; r < n; ++r) {
    const auto& sl = M.slot[static_cast<std::size_t>(r)];
    for (int k = 0; k < 7; ++k)
      if (sl[kColumnOrder[k]] >= 0) val[sl[kColumnOrder[k]]] = c[kRecord * r + k];
  }
}

void StencilRows::build(const StencilMatrix& M, Int3 dims) {
  resize(static_cast<long>(M.A.rows()), dims);
  const double* val = M.A.valuePtr();
  for (long r = 0; r < n; ++r) {
    double* row = c.data() + kRecord * r;
    const auto& sl = M.slot[static_cast<std::size_t>(r)];
    for (int k = 0; k < 7; ++k) {
      const int p = sl[kColumnOrder[k]];
      row[k] = p >= 0 ? val[p] : 0.0;
    }
    row[7] = 1 / row[3];
  }
}

GaussSeidelResult symmetric_gauss_seidel(const StencilRows& rows, const double* b, double* x,
                                         double tolerance, int max_sweeps, double slow) {
  const long n = rows.n, s2 = rows.s2;
  // x and the updates with a plane of zeros on either side (so no bounds tests).
  thread_local std::vector<double> padded, padded_delta;
  double* xp = with_zero_pads(padded, n, s2);
  std::copy(x, x + n, xp);
  double* delta = with_zero_pads(padded_delta, n, s2);
  const Rows m{rows.c.data(), rows.s1, s2};
  const GaussSeidelResult res = rows.y
                                    ? solve<true>(m, b, xp, delta, n, tolerance, max_sweeps, slow)
                                    : solve<false>(m, b, xp, delta, n, tolerance, max_sweeps, slow);
  std::copy(xp, xp + n, x);
  return res;
}

GaussSeidelResult symmetric_gauss_seidel(const StencilMatrix& M, Int3 dims, const double* b,
                                         double* x, double tolerance, int max_sweeps, double slow) {
  StencilRows rows;
  rows.build(M, dims);
  return symmetric_gauss_seidel(rows, b, x, tolerance, max_sweeps, slow);
}

namespace {

template <bool Y>
void column_order_residual(const StencilRows& rows, const double* b, const double* x, double* out,
                           long begin, long end) {
  const long s1 = rows.s1, s2 = rows.s2;
  for (long r = begin; r < end; ++r) {
    const double* c = rows.c.data() + kRecord * r;
    double Ax = 0;
    Ax += c[0] * x[r - s2];
    if constexpr (Y) Ax += c[1] * x[r - s1];
    Ax += c[2] * x[r - 1];
    Ax += c[3] * x[r];
    Ax += c[4] * x[r + 1];
    if constexpr (Y) Ax += c[5] * x[r + s1];
    Ax += c[6] * x[r + s2];
    out[r] = b[r] - Ax;
  }
}

}  // namespace

// A missing entry's zero coefficient adds a zero: the same sum as the sparse product's.
void residual_in_column_order(const StencilRows& rows, const double* b, const double* x,
                              double* out, long begin, long end) {
  if (rows.y)
    column_order_residual<true>(rows, b, x, out, begin, end);
  else
    column_order_residual<false>(rows, b, x, out, begin, end);
}

}  // namespace sfb::dpm::detail
