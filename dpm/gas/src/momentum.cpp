// The momentum predictor's solve and the corrector's momentum sweep (docs/gas.md "Momentum";
// the equations are assembled in momentum_assembly.cpp).
#include <algorithm>
#include <cmath>

#include "gauss_seidel.hpp"
#include "sfb/core/error.hpp"
#include "solver_impl.hpp"

namespace sfb::dpm {

// Symmetric Gauss-Seidel first (gauss_seidel.hpp); if it converges slowly, BiCGSTAB with
// the Jacobi preconditioner finishes from where it stopped.
int GasSolver::Impl::solve_momentum(int a) {
  double* x = s.velocity[a].data();
  const int max_sweeps = std::min(kGaussSeidelSweeps, opt.momentum_max_iterations);
  const detail::GaussSeidelResult gs =
      detail::symmetric_gauss_seidel(momentum[a], grid.face_dims(a), momentum_rhs[a].data(), x,
                                     opt.momentum_tolerance, max_sweeps);
  if (gs.converged && std::isfinite(gs.relative_residual)) return gs.sweeps;
  MomentumKrylov& k = momentum_solver[a];
  k.compute(momentum[a].A);
  k.setTolerance(opt.momentum_tolerance);
  k.setMaxIterations(opt.momentum_max_iterations);
  Eigen::Map<Eigen::VectorXd> u(x, static_cast<long>(s.velocity[a].size()));
  const Eigen::VectorXd guess = u;
  u = k.solveWithGuess(momentum_rhs[a], guess);
  if (k.info() != Eigen::Success || !u.allFinite()) {
    const Eigen::VectorXd r = momentum_rhs[a] - momentum[a].A * u;
    Eigen::Index worst = 0;
    r.cwiseAbs().maxCoeff(&worst);
    static const char* names[3] = {"x", "y", "z"};
    throw RuntimeError("gas: " + std::string(names[a]) +
                       "-momentum predictor did not converge in " + when() + " after " +
                       std::to_string(gs.sweeps) + " Gauss-Seidel sweeps and " +
                       std::to_string(k.iterations()) + " iterations (relative residual " +
                       std::to_string(k.error()) + ", tolerance " +
                       std::to_string(opt.momentum_tolerance) + "); largest residual at " +
                       where_face(a, grid.face_coords(a, static_cast<std::size_t>(worst))));
  }
  return gs.sweeps + static_cast<int>(k.iterations());
}

// A further corrector starts from one Jacobi sweep of the momentum equation with the pressure
// corrected so far: u += (b(p) - A u) / a_P, where b(p) = b(p^n) - eps_f A (dp_hi - dp_lo) and
// dp = p - p^n. A fixed point of the step then satisfies the momentum equation exactly, and
// the sweep is stable for any ratio of neighbour to diagonal coefficients (a_P >= sum a_nb).
void GasSolver::Impl::momentum_sweep(int a) {
  const StaggeredGrid& g = grid;
  Eigen::Map<Eigen::VectorXd> u(s.velocity[a].data(), static_cast<long>(s.velocity[a].size()));
  sweep_residual[a] = momentum_rhs[a] - momentum[a].A * u;
  const double A = g.face_area(a);
  const double* val = momentum[a].A.valuePtr();
  const long nf = static_cast<long>(u.size());
#pragma omp parallel for schedule(static) if (nf > kParallelMin)
  for (long fl = 0; fl < nf; ++fl) {
    const std::size_t f = static_cast<std::size_t>(fl);
    const FaceKind k = face_kind[a][f];
    if (!is_unknown(k)) continue;
    const Int3 P = g.face_coords(a, f);
    const std::size_t lo = g.cell(shifted(P, a, -1));
    const double dp_hi =
        k == FaceKind::outlet ? 0.0 : s.pressure[g.cell(P)] - step_pressure[g.cell(P)];
    const double dp = dp_hi - (s.pressure[lo] - step_pressure[lo]);
    u[fl] += (sweep_residual[a][fl] - eps_face[a][f] * A * dp) / val[momentum[a].slot[f][0]];
  }
}

}  // namespace sfb::dpm
