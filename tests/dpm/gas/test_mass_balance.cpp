// Verification: inflow = outflow + d(mass)/dt, per step, with the stored face fluxes. The
// pressure equation is solved to 1e-12 of the throughflow here, so the balance must close to
// 1e-11 of the step's inflow (round-off level of the sums); compressible (3.3) and
// incompressible gas, a ramped spout and a porosity field that changes every step.
#include <gtest/gtest.h>

#include <cmath>

#include "gas_cases.hpp"
#include "spout_case.hpp"

using namespace sfb::dpm;

namespace {

struct Balance {
  double worst_step = 0;   // max |balance_error| / mass_in over the steps
  double total = 0;        // |mass(t_end) - mass(0) - sum(in - out)| / sum(in)
  double mass_change = 0;  // |mass(t_end) - mass(0)| / sum(in): that the test is not trivial
};

Balance run(bool compressible) {
  const StaggeredGrid grid({12, 1, 30}, {0.01, 0.015, 0.01});
  GasBoundaries bc;
  bc.walls[int(Side::y_min)] = bc.walls[int(Side::y_max)] = Slip::free_slip;
  InflowSection left{"left", 0.0, 0.05, 0.0, 0.015, 1.5, {}};
  InflowSection right{"right", 0.07, 0.12, 0.0, 0.015, 1.0, {}};
  InflowSection spout{"spout", 0.05, 0.07, 0.0, 0.015, 40.0, Ramp{5.0, 0.0, 0.004}};
  bc.inflow = {left, spout, right};
  GasSolverOptions opt;
  opt.pressure_tolerance = 1e-12;
  GasSolver gas(grid, bc, test::air(compressible), opt);
  GasSources src = GasSources::empty(grid);
  const double m0 = gas.gas_mass();
  Balance b;
  double in = 0, net = 0;
  for (int n = 0; n < 60; ++n) {
    // A band of particles rising through the bed: the porosity changes every step.
    for (std::size_t c = 0; c < grid.cells(); ++c) {
      const double z = grid.cell_centre(grid.cell_coords(c))[2];
      src.porosity[c] = 1 - 0.5 * std::exp(-std::pow((z - 0.05 - 0.5 * gas.time()) / 0.03, 2));
    }
    const StepReport r = gas.step(src);
    b.worst_step = std::max(b.worst_step, std::abs(r.balance_error) / r.mass_in);
    in += r.mass_in;
    net += r.mass_in - r.mass_out;
  }
  b.total = std::abs(gas.gas_mass() - m0 - net) / in;
  b.mass_change = std::abs(gas.gas_mass() - m0) / in;
  return b;
}

}  // namespace

TEST(MassBalance, CompressibleClosesPerStep) {
  const Balance b = run(true);
  std::printf("compressible: worst step %.2e, total %.2e, mass change / inflow %.2e\n",
              b.worst_step, b.total, b.mass_change);
  EXPECT_LT(b.worst_step, 1e-11);
  EXPECT_LT(b.total, 1e-11);
  EXPECT_GT(b.mass_change, 1e-3);  // the gas mass did change
}

TEST(MassBalance, IncompressibleClosesPerStep) {
  const Balance b = run(false);
  std::printf("incompressible: worst step %.2e, total %.2e, mass change / inflow %.2e\n",
              b.worst_step, b.total, b.mass_change);
  EXPECT_LT(b.worst_step, 1e-11);
  EXPECT_LT(b.total, 1e-11);
  EXPECT_GT(b.mass_change, 1e-3);  // through the changing porosity
}

// Each cell's continuity (3.1) with the stored fluxes holds to the solver's tolerance: the sum
// over cells of |(eps rho)^{n+1} - (eps rho)^n) V / dt + sum of the fluxes out| is at most
// pressure_tolerance times the throughflow, twice that to allow for the global-balance shift
// (which moves the residuals by at most their sum). A compressible spout with the default
// tolerance and two correctors: the second corrector's matrix differs from the first's (the
// densities changed), so a solver that iterated on the first one's would miss this by ~100x.
TEST(MassBalance, EveryCellClosesToTheSolverTolerance) {
  for (auto kind : {PressureSolverKind::cg_multigrid, PressureSolverKind::cg_incomplete_cholesky,
                    PressureSolverKind::cg_band_cholesky}) {
    const StaggeredGrid grid({30, 1, 60}, {0.005, 0.015, 0.005});
    GasBoundaries bc = test::spout_bed(40, 1.5, 0.015, true);
    bc.inflow.back().ramp = Ramp{1.5, 0.0, 0.003};
    GasSolverOptions opt;
    opt.pressure_solver = kind;
    GasSolver gas(grid, bc, test::air(true), opt);
    const GasSources src = GasSources::empty(grid);
    const double V = grid.cell_volume(), dt = opt.time_step;
    const Int3 n = grid.counts();
    double worst = 0;
    for (int step = 0; step < 40; ++step) {
      const GasState before = gas.state();
      const StepReport r = gas.step(src);
      const GasState& s = gas.state();
      double sum = 0;
      for (int k = 0; k < n[2]; ++k)
        for (int i = 0; i < n[0]; ++i) {
          const std::size_t c = grid.cell(i, 0, k);
          double res =
              (s.porosity[c] * s.density[c] - before.porosity[c] * before.density[c]) * V / dt;
          for (int a = 0; a < 3; ++a) {
            const Int3 lo{i, 0, k};
            res +=
                s.mass_flux[a][grid.face(a, shifted(lo, a, 1))] - s.mass_flux[a][grid.face(a, lo)];
          }
          sum += std::abs(res);
        }
      const double through = (r.mass_in + r.mass_out) / dt;
      worst = std::max(worst, sum / (opt.pressure_tolerance * through));
    }
    std::printf("%s: worst step's sum |cell residual| = %.2f x tolerance\n",
                pressure_solver_name(kind), worst);
    EXPECT_LT(worst, 2.0) << pressure_solver_name(kind);
  }
}
