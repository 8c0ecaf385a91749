#include "pressure_solvers.hpp"

#include <cmath>

#include "multigrid.hpp"

namespace sfb::dpm::detail {

namespace {

template <class Preconditioner>
class EigenCg final : public PressureLinearSolver {
 public:
  void prepare(const StencilMatrix& M) override {
    if (!analysed_) cg_.analyzePattern(M.A);
    analysed_ = true;
    cg_.factorize(M.A);
  }
  // Eigen's solver refers to M.A, whose values are rewritten in place: nothing to copy.
  void update(const StencilMatrix&) override {}
  SolveStats solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
                   int max_iterations) override {
    // Eigen stops on the relative 2-norm: sum |r| <= sqrt(N) ||r||_2 makes this bound enough.
    const double norm = b.norm(), bound = tolerance / std::sqrt(static_cast<double>(b.size()));
    if (norm <= bound) {
      x.setZero();
      return {0, true};
    }
    cg_.setTolerance(bound / norm);
    cg_.setMaxIterations(max_iterations);
    x = cg_.solveWithGuess(b, x);
    return {static_cast<int>(cg_.iterations()), cg_.info() == Eigen::Success};
  }

 private:
  Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower | Eigen::Upper, Preconditioner> cg_;
  bool analysed_ = false;
};

}  // namespace

std::unique_ptr<PressureLinearSolver> make_pressure_solver(PressureSolverKind kind, Int3 cells) {
  switch (kind) {
    case PressureSolverKind::cg_multigrid:
      return std::make_unique<MultigridCg>(cells);
    case PressureSolverKind::cg_incomplete_cholesky:
      return std::make_unique<
          EigenCg<Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::NaturalOrdering<int>>>>();
    case PressureSolverKind::cg_jacobi:
      return std::make_unique<EigenCg<Eigen::DiagonalPreconditioner<double>>>();
  }
  return nullptr;
}

}  // namespace sfb::dpm::detail
