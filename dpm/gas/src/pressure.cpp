// The pressure correction (docs/gas.md "Pressure correction"). With u = u~ - d (p'_hi - p'_lo),
// d = eps_f A / a_C and a_C = a_P - sum a_nb = ((eps rho)^n / dt + beta) V (+ wall friction):
// SIMPLEC's consistent coefficient, drag included, so heavy drag makes d small instead of the
// step unstable, and rho = rho* + psi p' (3.3, psi = M / RT), the
// continuity equation 3.1 of cell c
//   (eps^{n+1} (rho* + psi p') - (eps rho)^n) V / dt + sum_faces (F* - c_f dp') = 0,
//   c_f = eps_f rho*_f A d,
// is a symmetric M-matrix system for p': diagonal eps psi V / dt + sum c_f, off-diagonal -c_f,
// Dirichlet p' = 0 on the outlet plane. The corrected face fluxes F = F* - c_f dp' are the
// ones stored, so the cells' mass balance holds to the solver's tolerance.
#include <algorithm>
#include <cmath>

#include "sfb/core/error.hpp"
#include "solver_impl.hpp"

namespace sfb::dpm {

double GasSolver::Impl::assemble_pressure() {
  const StaggeredGrid& g = grid;
  const double V = g.cell_volume(), dt = opt.time_step, psi = gas.compressibility();
  double* val = pressure.values();
  const Int3 n = g.counts();
  std::array<long, 3> fs0{1, n[0] + 1, static_cast<long>(n[0] + 1) * n[1]};
  std::array<long, 3> fs1{1, n[0], static_cast<long>(n[0]) * (n[1] + 1)};
  std::array<long, 3> fs2{1, n[0], static_cast<long>(n[0]) * n[1]};
  const std::array<std::array<long, 3>, 3> fs{fs0, fs1, fs2};  // face-array strides per axis
  const long nc = static_cast<long>(g.cells());
  // One parallel region: the faces' fluxes and couplings, then (after the barrier) the cells'
  // rows from them.
  detail::TeamBarrier barrier;
#pragma omp parallel if (nc > kParallelMin)
  {
    for (int a = 0; a < 3; ++a) {
      if (wall_axis[a]) continue;  // F and coef stay 0
      const double A = g.face_area(a);
      const long nf = static_cast<long>(g.faces(a));
      auto& F = s.mass_flux[a];
      const auto& u = s.velocity[a];
#pragma omp for schedule(static) nowait
      for (long f = 0; f < nf; ++f) {
        const double erho = eps_face[a][f] * rho_face[a][f];
        F[f] = erho * u[f] * A;
        coef[a][f] = is_unknown(face_kind[a][f]) ? erho * A * eps_face[a][f] * A / a_c[a][f] : 0.0;
      }
    }
    barrier.wait();
#pragma omp for schedule(static) nowait  // (the region's end waits)
    for (long k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const long c = i + static_cast<long>(n[0]) * (j + static_cast<long>(n[1]) * k);
          const auto& sl = pressure.slot[c];
          double diag = s.porosity[c] * psi * V / dt;
          double residual = (s.porosity[c] * s.density[c] - mass_old[c]) * V / dt;
          double row_sum = 0;  // of A: diag - the neighbours' couplings
          for (int a = 0; a < 3; ++a) {
            if (wall_axis[a]) continue;                      // no flux, no coupling
            const long f = i + fs[a][1] * j + fs[a][2] * k;  // low face; high face f + fs[a][a]
            const long fh = f + fs[a][a];
            residual += s.mass_flux[a][fh] - s.mass_flux[a][f];
            diag += coef[a][f] + coef[a][fh];
            const int plo = sl[detail::neighbour_slot(a, -1)],
                      phi = sl[detail::neighbour_slot(a, 1)];
            if (plo >= 0) val[plo] = -coef[a][f];
            if (phi >= 0) val[phi] = -coef[a][fh];
            row_sum -= (plo >= 0 ? coef[a][f] : 0.0) + (phi >= 0 ? coef[a][fh] : 0.0);
          }
          row_sum += diag;
          val[sl[0]] = diag;
          pressure_row_sum[c] = row_sum;
          pressure_rhs[c] = -residual;
        }
  }
  // Tolerance scale: the mass throughflow, or the gas mass per step if nothing flows.
  double through = 0, mass = 0;
  for_each_bottom_and_top_face([&](std::size_t f) {
    const FaceKind k = face_kind[2][f];
    if (k == FaceKind::inflow || k == FaceKind::outlet) through += std::abs(s.mass_flux[2][f]);
  });
  if (through > 0) return through;
  for (std::size_t c = 0; c < g.cells(); ++c) mass += s.porosity[c] * s.density[c] * V;
  return mass / dt;
}

int GasSolver::Impl::solve_pressure(int corrector, double scale) {
  double tolerance = opt.pressure_tolerance * scale;  // on sum |mass residual|
  if (corrector < opt.correctors)                     // only feeds the next corrector
    tolerance = std::max(tolerance, opt.corrector_reduction * pressure_rhs.lpNorm<1>());
  pressure_correction.setZero();
  detail::SolveStats st = pressure_solver->solve(pressure_rhs, pressure_correction, tolerance,
                                                 opt.pressure_max_iterations);
  int kept_iterations = 0;
  if (!(st.converged && pressure_correction.allFinite()) && s.preconditioner_age > 0) {
    // A kept preconditioner failed (the matrix changed much): once more with a fresh one.
    prepare_preconditioner();
    pressure_correction.setZero();
    kept_iterations = st.iterations;
    st = pressure_solver->solve(pressure_rhs, pressure_correction, tolerance,
                                opt.pressure_max_iterations);
  }
  if (corrector == 1) {  // a kept preconditioner that has lost its edge is prepared anew
    if (s.preconditioner_age == 0)
      s.preconditioner_iterations = st.iterations;
    else if (st.iterations > s.preconditioner_iterations + kStaleIterations)
      s.preconditioner_age = opt.preconditioner_reuse;  // prepared for the next corrector
  }
  st.iterations += kept_iterations;
  if (!st.converged || !pressure_correction.allFinite()) {
    const Eigen::VectorXd r = pressure_rhs - pressure.A * pressure_correction;
    Eigen::Index worst = 0;
    const double largest = r.cwiseAbs().maxCoeff(&worst);
    throw RuntimeError(
        "gas: pressure correction " + std::to_string(corrector) + " did not converge in " + when() +
        " after " + std::to_string(st.iterations) + " iterations: mass residual " +
        number_text(r.lpNorm<1>(), 3) + " kg s-1 (tolerance " + number_text(tolerance, 3) +
        "); largest " + number_text(largest, 3) + " kg s-1 in " +
        where_cell(grid.cell_coords(static_cast<std::size_t>(worst))));
  }
  close_global_balance();
  return st.iterations;
}

// Anew when there is none, when it has served preconditioner_reuse steps, or when the first
// corrector found it stale (then for the step's later correctors already).
void GasSolver::Impl::ready_preconditioner(int corrector) {
  const bool fresh = corrector == 1 ? s.preconditioner_matrix.empty() ||
                                          s.preconditioner_age + 1 >= opt.preconditioner_reuse
                                    : s.preconditioner_age >= opt.preconditioner_reuse;
  if (fresh) {
    prepare_preconditioner();
    return;
  }
  if (corrector == 1) ++s.preconditioner_age;
  pressure_solver->update(pressure);
}

// Prepared from the matrix's current values, which are kept (when it may serve later steps)
// so that a restart can prepare the same one.
void GasSolver::Impl::prepare_preconditioner() {
  pressure_solver->prepare(pressure);
  s.preconditioner_age = 0;
  if (opt.preconditioner_reuse > 1) {
    const double* v = pressure.values();
    s.preconditioner_matrix.assign(v, v + pressure.A.nonZeros());
  }
}

// The cells' residuals r = b - A p' sum to the step's global mass error. A uniform shift dp of
// p' changes that sum by -dp sum_c (A 1)_c (the gas's compressibility and the outlet faces),
// so dp = sum r / sum (A 1) closes the global balance to round-off whatever the solver's
// tolerance; each cell's residual moves by dp (A 1)_c, together by at most |sum r|.
// sum_c (A p')_c = sum_c (A 1)_c p'_c since A is symmetric.
void GasSolver::Impl::close_global_balance() {
  double sum_r = 0, sum_w = 0;
  const long nc = static_cast<long>(grid.cells());
  for (long c = 0; c < nc; ++c) {
    sum_r += pressure_rhs[c] - pressure_row_sum[c] * pressure_correction[c];
    sum_w += pressure_row_sum[c];
  }
  if (!(sum_w > 0)) return;  // no outlet and incompressible: nothing to shift against
  pressure_correction.array() += sum_r / sum_w;
}

void GasSolver::Impl::apply_pressure_correction() {
  const StaggeredGrid& g = grid;
  const double psi = gas.compressibility();
  const long nc = static_cast<long>(g.cells());
  const double* pc = pressure_correction.data();
  // One parallel region: the cells' and the faces' updates only read the correction.
#pragma omp parallel if (nc > kParallelMin)
  {
#pragma omp for schedule(static) nowait
    for (long c = 0; c < nc; ++c) {
      s.pressure[c] += pc[c];
      if (gas.compressible) s.density[c] = psi * s.pressure[c];
    }
    for (int a = 0; a < 3; ++a) {
      if (!has_unknowns[a]) continue;
      const double A = g.face_area(a);
      for_each_unknown_face(a, [&](long f, long lo, long hi) {
        const double dp = (hi < 0 ? 0.0 : pc[hi]) - pc[lo];
        s.velocity[a][f] -= eps_face[a][f] * A / a_c[a][f] * dp;
        s.mass_flux[a][f] -= coef[a][f] * dp;
      });
    }
  }
}

}  // namespace sfb::dpm
