#pragma once
// Symmetric Gauss-Seidel for the momentum predictors (docs/gas.md "Linear solvers"). At
// δt_flow = 1e-4 s their matrices are M-matrices dominated by the inertia (ρV/δt) on the
// diagonal, and a forward sweep followed by a backward one follows the convection both ways:
// a few sweeps converge where BiCGSTAB needs ~10 iterations of two products each. It stops
// early when a sweep reduces the residual by less than `slow` (viscous-dominated cases with
// large time steps), and the caller then finishes with a Krylov solver. Serial and in one
// fixed order: the same result for any thread count. Internal to sfb_dpm_gas.
#include "sfb/dpm/gas/grid.hpp"
#include "stencil_matrix.hpp"

namespace sfb::dpm::detail {

struct GaussSeidelResult {
  int sweeps = 0;                // symmetric sweeps done
  bool converged = false;        // ||b - A x||_2 <= tolerance ||b||_2
  double relative_residual = 0;  // ||b - A x||_2 / ||b||_2 at the end
};

// M is the 7-point matrix of a structured grid of `dims` points (x fastest).
GaussSeidelResult symmetric_gauss_seidel(const StencilMatrix& M, Int3 dims, const double* b,
                                         double* x, double tolerance, int max_sweeps,
                                         double slow = 0.5);

}  // namespace sfb::dpm::detail
