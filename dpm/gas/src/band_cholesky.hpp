#pragma once
// Conjugate gradient preconditioned by the exact Cholesky factor of the step's first pressure
// matrix (docs/gas.md "Linear solvers"). In the grid's natural order the 7-point matrix is a
// band of half width w = nx ny (one z-plane), and so is its factor: N w^2 / 2 multiply-adds,
// each solve 2 N w. For a narrow grid (the pseudo-2D bed, w = 30) that is cheaper than the
// multigrid's iterations, and it is exact whatever the coefficients (heavy drag, porosity
// jumps, thin cells): the first corrector converges in one iteration, a later one (its matrix
// differs through the densities) in a few.
//
// One dissection for two threads: the middle z-plane is the separator S, the planes below it
// form block A (in natural order), the planes above it block B (from the top down, so that
// both blocks end next to S). CG runs on the vectors in that order, each block's part on its
// own thread (the separator's on the first), in one parallel region. A and B are factored and
// solved independently; S's Schur complement S - W_A^T W_A - W_B^T W_B (W = L^-1 times the
// coupling to S, nonzero only in a block's last plane) is a dense w x w matrix. Sums add the
// parts' sums in a fixed order: the same bits for any thread count. Internal to sfb_dpm_gas.
#include <Eigen/Dense>

#include <array>
#include <vector>

#include "band_factor.hpp"
#include "pressure_solvers.hpp"

namespace sfb::dpm::detail {

class BandCholeskyCg final : public PressureLinearSolver {
 public:
  explicit BandCholeskyCg(Int3 cells);
  void prepare(const StencilMatrix& M) override;
  void update(const StencilMatrix& M) override;
  SolveStats solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
                   int max_iterations) override;

 private:
  // A block's matrix, factor and CG vectors, all in the block's own order.
  struct Block {
    std::vector<long> cells;           // the grid's index of each of the block's cells
    BandMatrix a;                      // the current matrix
    std::vector<double> to_separator;  // couplings of the last plane's cells to S (w)
    BandFactor factor;
    Eigen::MatrixXd W;  // L^-1 (coupling to S): its rows of the last plane
    // p and z: w zeros, then the cells and zeros up to the factor's vector size.
    std::vector<double> x, b, r, q, p_store, z_store;
    double* p() { return p_store.data() + pad; }
    double* z() { return z_store.data() + pad; }
    long pad = 0;
  };
  struct Separator {
    std::vector<long> cells;
    std::vector<double> diag, cx, cy;  // its own couplings, within the plane
    Eigen::LLT<Eigen::MatrixXd> schur;
    Eigen::VectorXd x, b, r, q, p, z;
  };

  // CG's vectors of a part (0, 1: a block; 2: S) and the grid's index of each of its cells.
  struct Vectors {
    const long* cells;
    double *x, *b, *r, *q, *p, *z;
    long n;
  };
  Vectors vectors(int part);
  void copy_matrix(const StencilMatrix& M, int part);  // part 0, 1: a block; 2: S
  void factor(int block);                              // its factor and W
  void factor_separator();
  // Calls f(part) for this thread's parts: all on one thread; else block t on thread t and
  // S on thread 0 (threads past the second have none).
  template <class F>
  void each_part(F&& f);
  static int team_size();
  double apply(int part);  // q = A p on the part, returning its share of p . q
  // The preconditioner's three stages (z = (L L^T)^-1 r), between which all threads wait.
  void forward(int block);
  void separator_solve();
  void backward(int block);

  long n_, w_, sy_;
  bool separated_;
  std::array<Block, 2> block_;
  Separator sep_;
  // The threads' partial sums (blocks, S), one array per kind of sum, so a thread writing
  // the next sum of one kind never meets another still reading the last (a barrier lies
  // between any two sums of a kind).
  std::array<std::array<double, 3>, 3> parts_{};
  const StencilMatrix* pending_ = nullptr;  // values for the next solve to copy (update)
};

}  // namespace sfb::dpm::detail
