// The momentum predictor (docs/gas.md "Momentum"): for each face velocity u_a the implicit
// equation of 3.2 on the staggered control volume around the face, in advective form
//   (eps rho)^n (u - u^n) V / dt + sum_k [max(inflow flux, 0) + D_k] (u - u_k)
//     = -eps_f (p_hi - p_lo) A_a + eps_f rho_f g_a V - beta u V + beta v_p V
//       + (TVD deferred correction) + (explicit part of the viscous stress 3.4),
// i.e. a_P u_P - sum a_nb u_nb = b with a_P - sum a_nb = ((eps rho)^n / dt + beta) V > 0: an
// M-matrix for any time step and any beta. The outlet face's control volume is the half cell
// between the top cell centre and the outlet plane.
#include <algorithm>
#include <cmath>

#include "gauss_seidel.hpp"
#include "sfb/core/error.hpp"
#include "solver_impl.hpp"

namespace sfb::dpm {

namespace {

bool tangential_dirichlet(CellKind k) {
  return k == CellKind::wall || k == CellKind::inflow;
}

}  // namespace

void GasSolver::Impl::assemble_momentum(int a, const GasSources& src) {
  const StaggeredGrid& g = grid;
  const Int3 n = g.counts();
  const Int3 fd = g.face_dims(a);
  // Strides: fs[b][d] of the face array of axis b along d, cs[d] of the cells.
  std::array<std::array<long, 3>, 3> fs;
  for (int b = 0; b < 3; ++b) {
    const Int3 d = g.face_dims(b);
    fs[b] = {1, d[0], static_cast<long>(d[0]) * d[1]};
  }
  const std::array<long, 3> cs{1, n[0], static_cast<long>(n[0]) * n[1]};
  auto face_of = [&](int b, const Int3& c) { return c[0] + fs[b][1] * c[1] + fs[b][2] * c[2]; };
  const double dt = opt.time_step;
  const double mu = gas.viscosity;
  const double lambda_eff = gas.bulk_viscosity - 2.0 / 3.0 * mu;
  const double V = g.cell_volume(), Aa = g.face_area(a);
  const std::array<double, 3> area{g.face_area(0), g.face_area(1), g.face_area(2)};
  const std::array<double, 3> inv_h{1 / g.h(0), 1 / g.h(1), 1 / g.h(2)};
  detail::StencilMatrix& M = momentum[a];
  double* val = M.values();
  const auto& u = s.velocity;
  const auto& F = s.mass_flux;
  const double* eps = s.porosity.data();
  const double* p = s.pressure.data();
  Eigen::VectorXd& rhs = momentum_rhs[a];
  const long nf = static_cast<long>(g.faces(a));

  // The explicit normal stress at a cell centre: mu du_a/dx_a + (lambda - 2/3 mu) div u (the
  // implicit part supplies the other mu du_a/dx_a).
  auto normal_explicit = [&](const Int3& c) {
    double div = 0, dudx = 0;
    for (int d = 0; d < 3; ++d) {
      const long fc = face_of(d, c);
      const double du = (u[d][fc + fs[d][d]] - u[d][fc]) * inv_h[d];
      div += du;
      if (d == a) dudx = du;
    }
    return mu * dudx + lambda_eff * div;
  };

#pragma omp parallel for schedule(static) if (nf > kParallelMin)
  for (long k = 0; k < fd[2]; ++k)
    for (int j = 0; j < fd[1]; ++j)
      for (int i = 0; i < fd[0]; ++i) {
        const Int3 P{i, j, static_cast<int>(k)};
        const long f = i + fs[a][1] * j + fs[a][2] * k;
        const auto& sl = M.slot[f];
        const FaceKind kind = face_kind[a][f];
        if (!is_unknown(kind)) {
          // Prescribed: a diagonal row scaled like the others (the gas's inertia), so it
          // weighs no more than they do in the solver's residual norm.
          const double scale = erho_face_old[a][f] * V / dt;
          val[sl[0]] = scale;
          rhs[f] = scale * u[a][f];
          continue;
        }
        const bool outlet = kind == FaceKind::outlet;
        const double cv = outlet ? 0.5 : 1.0;  // half control volume on the outlet plane
        const Int3 lo = shifted(P, a, -1);
        const Int3 hi = outlet ? lo : P;  // the cells on either side (the top cell twice)
        const long clo = lo[0] + cs[1] * lo[1] + cs[2] * lo[2];
        const long chi = outlet ? clo : clo + cs[a];
        const double vol = V * cv;
        const double inertia = erho_face_old[a][f] * vol / dt;
        double ap = inertia + src.drag_coefficient[a][f] * vol;
        double neighbours = 0;  // sum of a_nb
        double b = inertia * u[a][f] + src.drag_source[a][f] * vol +
                   eps_face[a][f] * rho_face[a][f] * opt.gravity[a] * vol;
        const double p_hi = outlet ? boundaries.outlet_pressure : p[chi];
        b -= eps_face[a][f] * (p_hi - p[clo]) * Aa;

        for (int bd = 0; bd < 3; ++bd) {
          const long fhb = face_of(bd, hi), flb = face_of(bd, lo);
          for (int side = -1; side <= 1; side += 2) {
            const bool inside = side > 0 ? P[bd] + 1 < fd[bd] : P[bd] > 0;
            const long N = f + side * fs[a][bd];
            double G, eps_k, face_area;  // mass flux (+bd direction), porosity, area of CV face
            bool beyond_cells = true;    // the cells beyond this CV face along bd exist
            if (bd == a) {
              face_area = Aa;
              if (side > 0) {
                G = outlet ? F[a][f] : 0.5 * (F[a][f] + F[a][N]);
                eps_k = eps[chi];
              } else {
                G = 0.5 * (F[a][N] + F[a][f]);
                eps_k = eps[clo];
              }
            } else {
              face_area = area[bd] * cv;
              const long add = side > 0 ? fs[bd][bd] : 0;
              G = 0.5 * (F[bd][fhb + add] + F[bd][flb + add]) * cv;
              beyond_cells = side > 0 ? hi[bd] + 1 < n[bd] : hi[bd] > 0;
              const long off = beyond_cells ? side * cs[bd] : 0;  // ghosts copy their neighbour
              eps_k = 0.25 * (eps[chi] + eps[clo] + eps[chi + off] + eps[clo + off]);
            }
            const double D = eps_k * mu * face_area * inv_h[bd];
            const double inflow = std::max(-side * G, 0.0);
            if (inside) {
              const double anb = D + inflow;
              val[sl[detail::neighbour_slot(bd, side)]] = -anb;
              ap += anb;
              neighbours += anb;
              if (opt.convection != ConvectionScheme::upwind) {
                // Deferred correction: the TVD face value minus the upwind one, from u^n.
                const long L = side > 0 ? f : N, R = side > 0 ? N : f;
                const int coord_L = side > 0 ? P[bd] : P[bd] - 1;
                const long U = G >= 0 ? L : R, Dn = G >= 0 ? R : L;
                const bool has_uu = G >= 0 ? coord_L > 0 : coord_L + 2 < fd[bd];
                if (has_uu) {
                  const long UU = G >= 0 ? L - fs[a][bd] : R + fs[a][bd];
                  const double uU = u[a][U];
                  b -= side * G * 0.5 *
                       limited_difference(opt.convection, uU - u[a][UU], u[a][Dn] - uU);
                }
              }
            } else if (bd != a) {
              // Tangential velocity beyond a boundary: 0 on no-slip walls and inflow (ghost
              // value -u_P, the incoming gas carries none); free-slip, outlet: zero gradient.
              const CellKind k1 = flags.kind(shifted(hi, bd, side));
              const CellKind k2 = flags.kind(shifted(lo, bd, side));
              if (tangential_dirichlet(k1) || tangential_dirichlet(k2)) ap += 2 * D + inflow;
            }
            // bd == a beyond the array: above the outlet plane, zero gradient.

            if (!outlet && bd != a && mu > 0) {
              // Explicit part of the shear stress: mu du_bd/dx_a on this CV face (an edge).
              if (!beyond_cells && flags.kind(shifted(hi, bd, side)) == CellKind::outlet)
                continue;  // stress-free outlet
              const long add = side > 0 ? fs[bd][bd] : 0;
              const double dvdx = (u[bd][fhb + add] - u[bd][flb + add]) * inv_h[a];
              b += side * eps_k * mu * dvdx * area[bd];
            }
          }
        }
        if (!outlet && mu > 0)  // explicit normal stress
          b += (eps[chi] * normal_explicit(hi) - eps[clo] * normal_explicit(lo)) * Aa;
        val[sl[0]] = ap;
        a_c[a][f] = ap - neighbours;
        rhs[f] = b;
      }
}

// Symmetric Gauss-Seidel first (gauss_seidel.hpp); if it converges slowly, BiCGSTAB with
// the Jacobi preconditioner finishes from where it stopped.
int GasSolver::Impl::solve_momentum(int a) {
  double* x = s.velocity[a].data();
  const int max_sweeps = std::min(kGaussSeidelSweeps, opt.momentum_max_iterations);
  const detail::GaussSeidelResult gs = detail::symmetric_gauss_seidel(
      momentum[a], momentum_rhs[a].data(), x, opt.momentum_tolerance, max_sweeps);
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
