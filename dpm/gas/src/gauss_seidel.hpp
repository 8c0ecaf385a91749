#pragma once
// Symmetric Gauss-Seidel for the momentum predictors (docs/gas.md "Linear solvers"). At
// δt_flow = 1e-4 s their matrices are M-matrices dominated by the inertia (ρV/δt) on the
// diagonal, and a forward sweep followed by a backward one follows the convection both ways:
// a few sweeps converge where BiCGSTAB needs ~10 iterations of two products each. It stops
// early when a sweep reduces the residual by less than `slow` (viscous-dominated cases with
// large time steps), and the caller then finishes with a Krylov solver. In one fixed order of
// rows: the same result for any thread count. Internal to sfb_dpm_gas.
#include <algorithm>
#include <array>
#include <span>
#include <vector>

#include "sfb/dpm/gas/grid.hpp"
#include "stencil_matrix.hpp"
#include "team_barrier.hpp"

namespace sfb::dpm::detail {

struct GaussSeidelResult {
  int sweeps = 0;                // symmetric sweeps done
  bool converged = false;        // ||b - A x||_2 <= tolerance ||b||_2
  double relative_residual = 0;  // ||b - A x||_2 / ||b||_2 at the end
};

// The rows of a 7-point matrix of a structured grid of `dims` points (x fastest) as records:
// the coefficients in the matrix's column order (-z, -y, -x, diagonal, +x, +y, +z; zero where
// there is no entry), then 1 / diagonal. One 64-byte record per row, read as one stream; the
// neighbours' fixed offsets replace the sparse column indices. The caller keeps them, so that
// a later product with the same matrix reads them too.
struct StencilRows {
  static constexpr int kRecord = 8;
  std::vector<double> c;              // kRecord per row
  long n = 0, s1 = 0, s2 = 0;         // rows; strides along y and z
  bool y = false;                     // any y couplings (dims[1] > 1)
  void resize(long rows, Int3 dims);  // all coefficients zero
  void build(const StencilMatrix& M, Int3 dims);
  void to_matrix(StencilMatrix& M) const;  // the coefficients into M's pattern
  // Record position of the diagonal (slot 0) or of the neighbour along `axis` on `side`.
  static constexpr int position(int axis, int side) { return 3 + side * (axis + 1); }
};

// v sized for n values with `pad` zeros on either side (a stencil's reach past the first and
// last plane); returns where the first value goes.
inline double* with_zero_pads(std::vector<double>& v, long n, long pad) {
  v.resize(static_cast<std::size_t>(n + 2 * pad));
  std::fill(v.begin(), v.begin() + pad, 0.0);
  std::fill(v.end() - pad, v.end(), 0.0);
  return v.data() + pad;
}

// Symmetric Gauss-Seidel of several systems at once, shared by the threads of the caller's
// parallel region in the grid's lower and upper half, where the assembly and the pressure parts
// have their rows (a row whose data another core wrote last costs ~1.4 times as much). In each
// system the planes below the middle one (block L) and those above it (block U) are swept at
// once while the middle plane M holds still, then M on the first thread: exact Gauss-Seidel
// in the order L, U, M forward and M, U, L backward, so the same bits for any number of
// threads. The systems go through each phase together, one barrier after each. Every thread
// of the team calls it with the same arguments; threads past the second only wait. The x are
// complete after the team's next barrier.
struct TwoBlockWork {                           // a system's shared work space
  std::vector<double> x, delta;                 // with a plane of zeros on either side
  std::array<std::array<double, 3>, 3> sums{};  // per kind of sum: the L, U and M shares
};
struct TwoBlockSystem {
  const StencilRows* rows = nullptr;
  const double* b = nullptr;
  double* x = nullptr;
  TwoBlockWork* work = nullptr;
  GaussSeidelResult result{};
  bool done = false;
};
inline constexpr std::size_t kMaxSystems = 3;  // (one per axis)
void two_block_gauss_seidel(std::span<TwoBlockSystem> systems, double tolerance, int max_sweeps,
                            TeamBarrier& barrier, double slow = 0.5);

// out_r = b_r - A_r x for rows begin <= r < end, each product A_r x summed in column order
// from zero (the bits of the sparse matrix's row-major product). x is padded: x[-s2 .. -1]
// and x[n .. n + s2) are read (times zero coefficients) and must be finite.
void residual_in_column_order(const StencilRows& rows, const double* b, const double* x,
                              double* out, long begin, long end);

}  // namespace sfb::dpm::detail
