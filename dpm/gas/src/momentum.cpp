// The momentum predictor's solve and the corrector's momentum sweep (docs/gas.md "Momentum";
// the equations are assembled in momentum_assembly.cpp).
#include <algorithm>
#include <cmath>

#include "gauss_seidel.hpp"
#include "sfb/core/error.hpp"
#include "solver_impl.hpp"

namespace sfb::dpm {

// Symmetric Gauss-Seidel first, every axis on the threads in the grid's lower and upper half
// (gauss_seidel.hpp); for an axis where it converges slowly, BiCGSTAB with the Jacobi
// preconditioner finishes from where it stopped.
std::array<int, 3> GasSolver::Impl::solve_momentum() {
  const int max_sweeps = std::min(kGaussSeidelSweeps, opt.momentum_max_iterations);
  std::array<detail::GaussSeidelResult, 3> gs{};
  long largest = 0;
  for (int a = 0; a < 3; ++a)
    if (has_unknowns[a]) largest = std::max(largest, momentum_rows[a].n);
  detail::TeamBarrier barrier;
#pragma omp parallel if (largest > kParallelMin)
  {
    std::array<detail::TwoBlockSystem, 3> systems;
    std::size_t k = 0;
    for (int a = 0; a < 3; ++a)
      if (has_unknowns[a])
        systems[k++] = {&momentum_rows[a], momentum_rhs[a].data(), s.velocity[a].data(),
                        &momentum_gs_work[a]};
    detail::two_block_gauss_seidel(std::span(systems.data(), k), opt.momentum_tolerance, max_sweeps,
                                   barrier);
#pragma omp master
    for (std::size_t i = 0, a = 0; a < 3; ++a)
      if (has_unknowns[a]) gs[a] = systems[i++].result;  // (every thread has the same)
  }
  std::array<int, 3> iterations{};
  for (int a = 0; a < 3; ++a)
    if (has_unknowns[a]) iterations[a] = finish_momentum(a, gs[a]);
  return iterations;
}

int GasSolver::Impl::finish_momentum(int a, const detail::GaussSeidelResult& gs) {
  if (gs.converged && std::isfinite(gs.relative_residual)) return gs.sweeps;
  double* x = s.velocity[a].data();
  MomentumKrylov& k = momentum_solver[a];
  momentum_rows[a].to_matrix(momentum[a]);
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
                       number_text(k.error(), 3) + ", tolerance " +
                       number_text(opt.momentum_tolerance, 3) + "); largest residual at " +
                       where_face(a, grid.face_coords(a, static_cast<std::size_t>(worst))));
  }
  return gs.sweeps + static_cast<int>(k.iterations());
}

// A further corrector starts from one Jacobi sweep of the momentum equation with the pressure
// corrected so far: u += (b(p) - A u) / a_P, where b(p) = b(p^n) - eps_f A (dp_hi - dp_lo) and
// dp = p - p^n. A fixed point of the step then satisfies the momentum equation exactly, and
// the sweep is stable for any ratio of neighbour to diagonal coefficients (a_P >= sum a_nb).
// The residuals of all faces come from the old u (kept in sweep_residual), so the faces can be
// shared between the threads in any way; each row's product sums its entries in column order
// from zero (the bits of Eigen's row-major product), from the step's records (momentum_rows).
void GasSolver::Impl::momentum_sweeps() {
  const StaggeredGrid& g = grid;
  constexpr int kRecord = detail::StencilRows::kRecord;
  constexpr int kDiagonal = detail::StencilRows::position(0, 0);
  std::array<double*, 3> old_u{};
  long largest = 0;
  for (int a = 0; a < 3; ++a) {
    if (!has_unknowns[a]) continue;
    const detail::StencilRows& rows = momentum_rows[a];
    sweep_residual[a].resize(rows.n);
    old_u[a] = detail::with_zero_pads(sweep_velocity[a], rows.n, rows.s2);
    largest = std::max(largest, rows.n);
  }
  const double* p = s.pressure.data();
  const double* pn = step_pressure.data();
  // One parallel region for all axes (the axes' equations are independent): the old
  // velocities, then the residuals from them, then the updates.
  detail::TeamBarrier barrier;
#pragma omp parallel if (largest > kParallelMin)
  {
    for (int a = 0; a < 3; ++a) {
      if (!has_unknowns[a]) continue;
      const double* u = s.velocity[a].data();
#pragma omp for schedule(static) nowait
      for (long f = 0; f < momentum_rows[a].n; ++f) old_u[a][f] = u[f];
    }
    barrier.wait();
    for (int a = 0; a < 3; ++a) {
      if (!has_unknowns[a]) continue;
      const detail::StencilRows& rows = momentum_rows[a];
      const long nf = rows.n;
#pragma omp for schedule(static) nowait
      for (long f0 = 0; f0 < nf; f0 += 256)  // one call per 256 rows (the kernel's own loop)
        detail::residual_in_column_order(rows, momentum_rhs[a].data(), old_u[a],
                                         sweep_residual[a].data(), f0, std::min(nf, f0 + 256));
    }
    barrier.wait();
    for (int a = 0; a < 3; ++a) {
      if (!has_unknowns[a]) continue;
      const double A = g.face_area(a);
      const double* res = sweep_residual[a].data();
      const double* c = momentum_rows[a].c.data();
      double* u = s.velocity[a].data();
      for_each_unknown_face(a, [&](long f, long lo, long hi) {
        const double dp = (hi < 0 ? 0.0 : p[hi] - pn[hi]) - (p[lo] - pn[lo]);
        u[f] += (res[f] - eps_face[a][f] * A * dp) / c[kRecord * f + kDiagonal];
      });
    }
  }
}

}  // namespace sfb::dpm
