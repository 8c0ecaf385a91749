#include "band_factor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

// The kernels' 8-double vectors pass between always-inline helpers only, never across a
// call, so GCC's note that their ABI differs with and without AVX-512 does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace sfb::dpm::detail {

void BandMatrix::resize(long cells, long half_width, long y_stride) {
  n = cells;
  w = half_width;
  sy = y_stride;
  diag.assign(cells, 0.0);
  for (auto& c : coupling_store) c.assign(cells + w, 0.0);
}

namespace {

// Right-looking band Cholesky in place, by panels of kPanel columns. Column j's slot holds
// L(j + k, j) for k = 0 .. w and then zeros, so that an update may run on in whole groups of
// kGroup entries; slots are cache-line aligned. A panel's columns are finished one by one
// (pivot, scaling by 1 / L(j, j), and the update of the panel's later columns), then every
// later column they reach loses their four contributions in one pass: one load and store of
// the column's group for four products (the loop's overhead per product was the bottleneck
// of the column-by-column update). The updates go group by group of rows, so each loop over
// the target columns has the same length in every panel (a length that changed with the
// target cost a mispredicted branch). A pivot that is not positive (a singular matrix: no
// outlet and an incompressible gas) or below 1e-12 of the diagonal is replaced by the
// diagonal (or 1 where that is not positive), which keeps L L^T positive definite: still a
// preconditioner.
constexpr long kGroup = 8;  // one AVX-512 vector, two AVX2 ones
constexpr long kPanel = 4;  // divides kGroup: a padded size is whole panels
using Group = double __attribute__((vector_size(kGroup * sizeof(double))));
long padded(long n) {
  return (n + kGroup - 1) / kGroup * kGroup;
}

inline __attribute__((always_inline)) Group load(const double* p) {
  Group g;
  std::memcpy(&g, p, sizeof g);
  return g;
}

__attribute__((target_clones("avx512f", "avx2", "default"))) void factor_columns(
    const BandMatrix& a, long slot, double* L) {
  const long n = padded(a.n), w = a.w;
  auto fill = [&](long j) {  // column j's entries of the matrix into its slot
    double* c = L + j * slot;
    std::fill(c, c + slot, 0.0);
    if (j >= a.n) {  // padding: an identity row
      c[0] = 1;
      return;
    }
    c[0] = a.diag[j];
    c[1] -= a.coupling(0)[j];
    c[a.sy] -= a.coupling(1)[j];
    c[w] -= a.coupling(2)[j];
  };
  auto finish = [&](long j) {  // all earlier columns' updates are in
    double* c = L + j * slot;
    const double own = j < a.n && a.diag[j] > 0 ? a.diag[j] : 1.0;  // (padding: 1)
    const double pivot = c[0] > 1e-12 * own ? c[0] : own;
    const double inv = 1 / std::sqrt(pivot);
    c[0] = pivot * inv;
    for (long k = 1; k <= w; ++k) c[k] *= inv;
  };
  for (long j = 0; j < std::min(n, w); ++j) fill(j);
  for (long j = 0; j < n; j += kPanel) {
    for (long q = 0; q < kPanel; ++q)  // the columns this panel reaches first
      if (j + w + q < n) fill(j + w + q);
    for (long q = 0; q < kPanel; ++q) {
      finish(j + q);
      const double* c = L + (j + q) * slot;
      for (long m = 0; m < w; m += kGroup)
        for (long k = 1; k <= std::min(kPanel - 1 - q, w - m); ++k) {
          double* t = L + (j + q + k) * slot + m;
          *reinterpret_cast<Group*>(t) -= c[k] * load(c + k + m);
        }
    }
    // Target column j + kPanel + k gets L(target + row, j + q) L(target, j + q) from each q.
    const double* c0 = L + j * slot;
    const double* c1 = c0 + slot;
    const double* c2 = c1 + slot;
    const double* c3 = c2 + slot;
    for (long m = 0; m < w; m += kGroup) {
      const long k_end = std::min(w - 1 - m, n - 1 - j - kPanel);  // rows left in the group
      double* t = L + (j + kPanel) * slot + m;
      for (long k = 0; k <= k_end; ++k, t += slot) {
        const long o = kPanel + k;  // the target's offset in column j
        Group acc = *reinterpret_cast<Group*>(t);
        acc -= c0[o] * load(c0 + o + m);
        acc -= c1[o - 1] * load(c1 + o - 1 + m);
        acc -= c2[o - 2] * load(c2 + o - 2 + m);
        acc -= c3[o - 3] * load(c3 + o - 3 + m);
        *reinterpret_cast<Group*>(t) = acc;
      }
    }
  }
}

// The solves go by blocks of kGroup columns: the block's own triangle first, then what it
// gives to or takes from the rows below it as kGroup-wide products, so the long chain of
// dependence of a column-by-column solve is broken into independent work. The triangle T (the
// block's kGroup x kGroup part of L) is applied as the product with its inverse, kept from
// the factorisation: eight products added in a tree, where substitution row by row was a
// chain of eight dependent steps through memory that took ~40 % of the solves' time. Blocks
// are whole: the factor is padded to a multiple of kGroup columns with identity rows.

// v = sum_p x[p] M[:, p], M a block's kGroup x kGroup matrix by columns, summed as
// ((0 + 1) + (2 + 3)) + ((4 + 5) + (6 + 7)).
inline __attribute__((always_inline)) Group product(const double* M, const Group& x) {
  Group t[kGroup];
  for (long p = 0; p < kGroup; ++p) t[p] = x[p] * load(M + kGroup * p);
  return ((t[0] + t[1]) + (t[2] + t[3])) + ((t[4] + t[5]) + (t[6] + t[7]));
}

// L y = z: the block's y = T^-1 z, then the rows below lose L(rows, block) y (a product of
// the block's columns with y, accumulated in registers group by group).
__attribute__((target_clones("avx512f", "avx2", "default"))) void forward_blocks(
    const double* L, long slot, const double* inverse, long n, long w, double* z) {
  const long below = (w + kGroup - 1) / kGroup;  // groups of rows a block reaches below it
  for (long j0 = 0; j0 < n; j0 += kGroup) {
    const Group y = product(inverse + kGroup * j0, load(z + j0));
    std::memcpy(z + j0, &y, sizeof y);
    for (long g = 0; g < below; ++g) {
      double* row = z + j0 + kGroup * (g + 1);
      Group acc = load(row);
      for (long q = 0; q < kGroup; ++q)
        acc -= y[q] * load(L + (j0 + q) * slot + kGroup * (g + 1) - q);
      std::memcpy(row, &acc, sizeof acc);
    }
  }
}

// The sums of each of the eight vectors' entries, as one vector, each in the order
// ((0 + 1) + (2 + 3)) + ((4 + 5) + (6 + 7)): three rounds of pairing by shuffles instead of
// seven scalar additions per vector.
using Index = long __attribute__((vector_size(kGroup * sizeof(long))));
inline __attribute__((always_inline)) Group pair(Group a, Group b, Index even, Index odd) {
  return __builtin_shuffle(a, b, even) + __builtin_shuffle(a, b, odd);
}

inline __attribute__((always_inline)) Group horizontal_sums(const Group (&v)[kGroup]) {
  const Index e1{0, 8, 2, 10, 4, 12, 6, 14}, o1{1, 9, 3, 11, 5, 13, 7, 15};
  const Index e2{0, 1, 8, 9, 4, 5, 12, 13}, o2{2, 3, 10, 11, 6, 7, 14, 15};
  const Index e3{0, 1, 2, 3, 8, 9, 10, 11}, o3{4, 5, 6, 7, 12, 13, 14, 15};
  const Group p01 = pair(v[0], v[1], e1, o1), p23 = pair(v[2], v[3], e1, o1);
  const Group p45 = pair(v[4], v[5], e1, o1), p67 = pair(v[6], v[7], e1, o1);
  return pair(pair(p01, p23, e2, o2), pair(p45, p67, e2, o2), e3, o3);
}

// L^T z = y: each column of the block takes its dot product with the z below the block
// (kGroup partial sums, added by horizontal_sums), then the block's z = T^-T (y - those).
__attribute__((target_clones("avx512f", "avx2", "default"))) void backward_blocks(
    const double* L, long slot, const double* inverse_t, long n, long w, double* z) {
  const long below = (w + kGroup - 1) / kGroup;
  for (long j0 = n - kGroup; j0 >= 0; j0 -= kGroup) {
    Group acc[kGroup];
    for (long q = 0; q < kGroup; ++q) {
      acc[q] = Group{};
      for (long g = 0; g < below; ++g)
        acc[q] +=
            load(L + (j0 + q) * slot + kGroup * (g + 1) - q) * load(z + j0 + kGroup * (g + 1));
    }
    const Group x = product(inverse_t + kGroup * j0, load(z + j0) - horizontal_sums(acc));
    std::memcpy(z + j0, &x, sizeof x);
  }
}

// Each block's T^-1 (by columns, at inverse + kGroup j0) and T^-T (at inverse_t + kGroup j0),
// by substitution on the unit vectors.
void invert_blocks(const double* L, long slot, long n, double* inverse, double* inverse_t) {
  for (long j0 = 0; j0 < n; j0 += kGroup) {
    auto T = [&](long q, long p) { return L[(j0 + p) * slot + (q - p)]; };  // q >= p
    double* inv = inverse + kGroup * j0;
    for (long p = 0; p < kGroup; ++p) {  // column p of T^-1: T x = e_p
      double* x = inv + kGroup * p;
      for (long q = 0; q < kGroup; ++q) {
        double s = q == p ? 1.0 : 0.0;
        for (long r = 0; r < q; ++r) s -= T(q, r) * x[r];
        x[q] = s / T(q, q);
      }
    }
    double* inv_t = inverse_t + kGroup * j0;
    for (long p = 0; p < kGroup; ++p)
      for (long q = 0; q < kGroup; ++q) inv_t[kGroup * p + q] = inv[kGroup * q + p];
  }
}

}  // namespace

void BandFactor::factor(const BandMatrix& a) {
  n_ = a.n;
  w_ = a.w;
  // A slot: w + 1 entries, then zeros for the overrun of whole groups and panels, in whole
  // cache lines. The panel update reads entries up to w + kPanel - 1 + kGroup - 1, the
  // solves up to padded(w) + kGroup - 1.
  slot_ = padded(std::max(w_ + kPanel + kGroup, padded(w_) + kGroup));
  static_assert(kPanel == 4 && kGroup % kPanel == 0);  // the panel update is written for 4
  const long columns = padded(n_);
  storage_.resize(columns * slot_ + 8);
  L_ = storage_.data();
  while (reinterpret_cast<std::uintptr_t>(L_) % 64) ++L_;
  factor_columns(a, slot_, L_);
  inverse_.resize(columns * kGroup);
  inverse_t_.resize(columns * kGroup);
  invert_blocks(L_, slot_, columns, inverse_.data(), inverse_t_.data());
}

long BandFactor::vector_size(long n, long w) {
  return padded(n) + padded(w) + kGroup;
}

void BandFactor::forward(double* z) const {
  forward_blocks(L_, slot_, inverse_.data(), padded(n_), w_, z);
}

void BandFactor::backward(double* z) const {
  backward_blocks(L_, slot_, inverse_t_.data(), padded(n_), w_, z);
}

}  // namespace sfb::dpm::detail
