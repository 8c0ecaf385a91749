#pragma once
// Conjugate gradient preconditioned by one V-cycle of a multigrid of our own for the 7-point
// pressure-correction matrix on the structured grid (docs/gas.md "Linear solvers"). Coarse
// levels aggregate 2 cells along every axis whose coupling is strong (semi-coarsening, so
// cells much thinner than tall coarsen across first); the coarse operator is the Galerkin
// product with piecewise-constant prolongation, again a 7-point stencil, so variable
// coefficients (heavy drag) carry over exactly. Smoother: red-black Gauss-Seidel sweeps before
// and as many in reverse colour order after the coarse correction (symmetric), one on the
// finest level and two on the coarse ones;
// the coarsest level is solved by dense Cholesky. All of it works on the stencil arrays
// (no sparse-matrix products) and reuses its storage from step to step: no allocation once
// the levels exist. Internal to sfb_dpm_gas.
#include <Eigen/Dense>

#include <array>
#include <vector>

#include "parallel.hpp"
#include "pressure_solvers.hpp"

namespace sfb::dpm::detail {

struct SolveTeam;  // how the threads share a loop of the solve (multigrid.cpp)

class MultigridCg final : public PressureLinearSolver {
 public:
  explicit MultigridCg(Int3 cells) : fine_cells_(cells) {}
  void prepare(const StencilMatrix& M) override;
  void update(const StencilMatrix& M) override;
  SolveStats solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
                   int max_iterations) override;
  int levels() const { return levels_; }

 private:
  struct Level {
    Int3 n{};
    std::size_t cells = 0;
    std::array<int, 3> coarsen{};  // aggregate 2 along this axis for the next level
    std::vector<double> diag, inv_diag, b, r;
    std::vector<int> parent;  // the coarse cell each cell aggregates into
    // x and the couplings (of c and c + e_a, positive) padded with `pad` zeros on both sides,
    // so the stencil loops need no bounds tests (a coupling across a boundary is 0).
    std::size_t pad = 0;
    std::vector<double> xp;
    std::array<std::vector<double>, 3> offp;
    double* x() { return xp.data() + pad; }
    const double* off(int a) const { return offp[a].data() + pad; }
    double* off(int a) { return offp[a].data() + pad; }
    std::size_t index(int i, int j, int k) const {
      return static_cast<std::size_t>(i) +
             static_cast<std::size_t>(n[0]) * (j + std::size_t(n[1]) * k);
    }
    void resize(Int3 dims);  // keeps the storage when the size is unchanged
  };
  void copy_finest(const StencilMatrix& M);
  void choose_coarsening(Level& fine) const;
  void build_coarse(Level& fine, Level& coarse);  // and fine.parent
  void vcycle(int l, SolveTeam& team);

  Int3 fine_cells_;
  std::vector<Level> store_;  // levels 0 .. levels_ - 1 in use
  int levels_ = 0;
  Eigen::MatrixXd dense_;
  Eigen::LLT<Eigen::MatrixXd> coarsest_;
  Eigen::VectorXd coarse_b_;
  std::vector<double> r_, pp_, q_;  // CG vectors; pp_ padded like a level's x
  // The threads' partial sums, two buffers used in turn (SolveTeam::sum).
  std::array<std::array<double, kSumBlocks>, 2> parts_{};
};

}  // namespace sfb::dpm::detail
