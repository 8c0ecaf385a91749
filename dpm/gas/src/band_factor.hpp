#pragma once
// The Cholesky factor L of a symmetric positive definite band matrix with the 7-point
// pattern of a structured block (couplings at strides 1, sy and w, the half bandwidth), and
// the two triangular solves with it. Used by the band-Cholesky pressure solver
// (band_cholesky.hpp). Internal to sfb_dpm_gas.
#include <array>
#include <vector>

namespace sfb::dpm::detail {

// The block's matrix: diagonal and the (positive) couplings of j with j + 1, j + sy, j + w;
// the matrix entry is minus the coupling. Couplings that lead past the block must be 0. The
// couplings are stored after w zeros, so that index -w .. -1 reads 0 (stencil loops need no
// bounds tests).
struct BandMatrix {
  long n = 0, w = 0, sy = 0;
  std::vector<double> diag;
  std::array<std::vector<double>, 3> coupling_store;  // x, y, z
  const double* coupling(int axis) const { return coupling_store[axis].data() + w; }
  double* coupling(int axis) { return coupling_store[axis].data() + w; }
  void resize(long cells, long half_width, long y_stride);
};

class BandFactor {
 public:
  void factor(const BandMatrix& a);  // N w^2 / 2 multiply-adds
  // z = L^-1 z and z = L^-T z. z holds vector_size(n, w) entries, those past n zero (they stay
  // zero).
  void forward(double* z) const;
  void backward(double* z) const;
  static long vector_size(long n, long w);
  // L(i, j) for j <= i < j + w + 1
  double at(long i, long j) const { return L_[j * slot_ + (i - j)]; }

 private:
  long n_ = 0, w_ = 0, slot_ = 0;
  // Column j at L_ + j slot_: L(j + k, j) for k = 0 .. w, then zeros (also past row n).
  std::vector<double> storage_;
  double* L_ = nullptr;  // storage_'s first cache-line boundary
  // Per block of 8 columns, the inverse of its 8 x 8 triangle of L and that inverse's
  // transpose, each by columns (the solves' substitution within a block as a product).
  std::vector<double> inverse_, inverse_t_;
};

}  // namespace sfb::dpm::detail
