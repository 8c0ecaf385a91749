#pragma once
// The linear solvers of the pressure-correction equation (symmetric positive definite):
// conjugate gradient preconditioned by our multigrid (multigrid.hpp) or by the exact band
// Cholesky factor (band_cholesky.hpp, for narrow grids), or Eigen's conjugate gradient with
// an incomplete-Cholesky or a diagonal preconditioner (for comparison). The preconditioner is
// computed once per flow step and reused by every corrector of the step (the matrix changes
// only through the density between correctors). Internal to sfb_dpm_gas.
#include <Eigen/IterativeLinearSolvers>

#include <memory>

#include "sfb/dpm/gas/solver.hpp"
#include "stencil_matrix.hpp"

namespace sfb::dpm::detail {

struct SolveStats {
  int iterations = 0;
  bool converged = true;
};

class PressureLinearSolver {
 public:
  virtual ~PressureLinearSolver() = default;
  // Recomputes the preconditioner for the matrix's current values.
  virtual void prepare(const StencilMatrix& M) = 0;
  // The matrix's values changed since `prepare` (a later corrector of the step): the next
  // solve must use them, while the preconditioner may stay as prepared. M must live until
  // that solve (the band solver reads it there).
  virtual void update(const StencilMatrix& M) = 0;
  // Solves A x = b from the guess in x until sum |b - A x| <= tolerance (the cells' mass
  // residual, kg s-1).
  virtual SolveStats solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
                           int max_iterations) = 0;
};

std::unique_ptr<PressureLinearSolver> make_pressure_solver(PressureSolverKind kind, Int3 cells);

}  // namespace sfb::dpm::detail
