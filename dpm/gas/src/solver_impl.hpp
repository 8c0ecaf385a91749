#pragma once
// The gas solver's state and the parts of one flow step (momentum.cpp, pressure.cpp,
// solver.cpp). Internal to sfb_dpm_gas.
#include <Eigen/IterativeLinearSolvers>

#include <algorithm>
#include <string>

#include "gauss_seidel.hpp"
#include "parallel.hpp"
#include "pressure_solvers.hpp"
#include "sfb/dpm/gas/solver.hpp"
#include "stencil_matrix.hpp"
#include "team_barrier.hpp"

namespace sfb::dpm {

// What a face is: an unknown of the momentum equations (interior or on the outlet plane) or
// a boundary face with a prescribed normal velocity (wall: 0; inflow: U_s / eps).
enum class FaceKind : std::uint8_t { interior, outlet, wall, inflow };
inline bool is_unknown(FaceKind k) {
  return k == FaceKind::interior || k == FaceKind::outlet;
}

using detail::kParallelMin;

// Symmetric Gauss-Seidel sweeps of a momentum predictor before BiCGSTAB takes over.
inline constexpr int kGaussSeidelSweeps = 30;

using MomentumKrylov = Eigen::BiCGSTAB<detail::SparseMatrix, Eigen::DiagonalPreconditioner<double>>;

struct GasSolver::Impl {
  Impl(const StaggeredGrid& g, const GasBoundaries& b, const GasProperties& p,
       const GasSolverOptions& o);

  StaggeredGrid grid;
  GasBoundaries boundaries;
  GasProperties gas;
  GasSolverOptions opt;
  CellFlags flags;
  std::array<std::vector<FaceKind>, 3> face_kind;
  std::array<std::vector<int>, 3> face_section;  // inflow section of an inflow face, else -1
  std::array<std::vector<std::size_t>, 3> prescribed_faces;  // the wall and inflow faces
  std::vector<std::size_t> inflow_faces;                     // z-faces (the bottom's)
  // Per unknown face, what lies beyond each side s = 2 axis + (side > 0) of its control volume
  // where that is a boundary: bit s a no-slip wall or inflow (tangential velocity 0), bit 6 + s
  // the outlet (stress-free). Fixed by the boundaries; read by the momentum assembly.
  std::array<std::vector<std::uint16_t>, 3> momentum_boundary;
  // [a][b]: the control volume faces along b of axis a's rows add nothing to them, since the
  // grid is one cell deep along b between free-slip walls (the pseudo-2D bed's y).
  std::array<std::array<bool, 3>, 3> momentum_side_inert{};
  std::array<bool, 3> has_unknowns{};
  // Every face of the axis is a wall (one cell deep between walls: the pseudo-2D bed's y), so
  // its velocities, mass fluxes and pressure couplings stay 0 and are not computed per step.
  std::array<bool, 3> wall_axis{};

  GasState s;
  std::vector<double> mass_old;  // (eps rho)^n per cell, kg m-3
  double time = 0;
  std::int64_t steps = 0;

  // Per step work arrays, per axis and face.
  std::array<std::vector<double>, 3> eps_face, rho_face, erho_face_old, a_c, coef;
  std::array<std::vector<double>, 3> sweep_residual;
  // u^k of the corrector's momentum sweep with a plane of zeros on either side.
  std::array<std::vector<double>, 3> sweep_velocity;
  std::vector<double> step_pressure;  // p^n, at the start of the step
  std::vector<double> normal_stress;  // explicit normal stress per cell (momentum assembly)
  // The momentum matrices as the assembly writes them, records per row; the sparse pattern
  // gets their values only for the Krylov fallback (solve_momentum).
  std::array<detail::StencilRows, 3> momentum_rows;
  std::array<detail::StencilMatrix, 3> momentum;
  std::array<Eigen::VectorXd, 3> momentum_rhs;
  // The Gauss-Seidel's work space per axis (padded u and updates, the threads' partial sums).
  std::array<detail::TwoBlockWork, 3> momentum_gs_work;
  std::array<MomentumKrylov, 3> momentum_solver;
  detail::StencilMatrix pressure;
  Eigen::VectorXd pressure_rhs, pressure_correction;
  std::vector<double> pressure_row_sum;  // sum over each row of the pressure matrix
  std::unique_ptr<detail::PressureLinearSolver> pressure_solver;
  // The corrector's preconditioner: kept (from an earlier step or corrector) or prepared anew
  // (GasSolverOptions::preconditioner_reuse; its memory is in s).
  void ready_preconditioner(int corrector);
  void prepare_preconditioner();

  // Porosity of a cell index clamped into the grid (ghosts copy their neighbour).
  Int3 clamp_cell(Int3 c) const {
    for (int a = 0; a < 3; ++a) c[a] = std::clamp(c[a], 0, grid.n(a) - 1);
    return c;
  }
  double eps_at(const Int3& c) const { return s.porosity[grid.cell(clamp_cell(c))]; }

  void classify_faces();
  void classify_momentum_boundaries();  // momentum_boundary, after classify_faces
  void build_patterns();
  void set_boundary_velocities(double t);  // walls 0, inflow U_s / eps at time t
  // The inflow faces' only: nothing else writes a wall face's velocity, so it stays 0.
  void set_inflow_velocities(double t);
  // eps_face (current porosity), rho_face (current density); with the step's new porosity
  // also erho_face_old = their product ((eps rho)^n), and then eps_face from the new one.
  void interpolate_to_faces(const std::vector<double>* new_porosity = nullptr);
  void hydrostatic_rest();
  void update_mass_fluxes();  // eps_f rho_f u A on every face

  void assemble_momentum(int axis, const GasSources& src);
  std::array<int, 3> solve_momentum();  // every axis; returns the iterations per axis
  int finish_momentum(int axis, const detail::GaussSeidelResult& gs);  // the Krylov fallback
  void momentum_sweeps();      // every axis, before a further corrector
  double assemble_pressure();  // returns the mass-flow scale of the tolerance, kg s-1
  int solve_pressure(int corrector, double scale);
  void close_global_balance();
  void apply_pressure_correction();
  void check_state() const;

  // f(face, low cell, high cell or -1 beyond the outlet) for every unknown face of axis a,
  // as an orphaned `omp for`: its rows are shared between the threads of an enclosing parallel
  // region (no barrier at its end: the callers' axes and loops are independent, and the
  // region's end waits), and run on the calling thread outside one.
  template <class F>
  void for_each_unknown_face(int a, F&& f) const {
    const Int3 fd = grid.face_dims(a), n = grid.counts();
    const long cs = a == 0 ? 1 : a == 1 ? n[0] : static_cast<long>(n[0]) * n[1];
#pragma omp for schedule(static) nowait
    for (long k = 0; k < fd[2]; ++k)
      for (int j = 0; j < fd[1]; ++j)
        for (int i = 0; i < fd[0]; ++i) {
          const long face = i + static_cast<long>(fd[0]) * (j + static_cast<long>(fd[1]) * k);
          const FaceKind kind = face_kind[a][face];
          if (!is_unknown(kind)) continue;
          Int3 lo{i, j, static_cast<int>(k)};
          --lo[a];
          const long clo =
              lo[0] + static_cast<long>(n[0]) * (lo[1] + static_cast<long>(n[1]) * lo[2]);
          f(face, clo, kind == FaceKind::outlet ? -1L : clo + cs);
        }
  }

  // f(face) for the z-faces of the bottom and the top plane, where the inflow and outlet
  // faces are (in that order).
  template <class F>
  void for_each_bottom_and_top_face(F&& f) const {
    const std::size_t plane = static_cast<std::size_t>(grid.n(0)) * grid.n(1);
    const std::size_t top = grid.faces(2) - plane;
    for (std::size_t face = 0; face < plane; ++face) f(face);
    for (std::size_t face = top; face < grid.faces(2); ++face) f(face);
  }

  std::string where_cell(const Int3& c) const;
  std::string where_face(int axis, const Int3& f) const;
  std::string when() const;  // "step N (t = ... s)" of the step being computed
};

}  // namespace sfb::dpm
