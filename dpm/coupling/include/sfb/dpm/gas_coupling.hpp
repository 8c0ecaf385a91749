#pragma once
// Two-way coupling of particles and gas for one flow step (thesis 3.2, 3.4): the porosity
// (3.48), the drag coefficient V beta / eps_p of every particle from its interpolated gas
// velocity and porosity (3.49), and the reaction force distributed to the MAC faces (3.5), all
// through one mapping kernel. Because the particle's gas velocity is interpolated with the same
// weights that distribute its reaction, the force the gas loses is the force the particles
// gain, to round-off.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "sfb/dpm/drag.hpp"
#include "sfb/dpm/gas/solver.hpp"
#include "sfb/dpm/gas/sources.hpp"
#include "sfb/dpm/mapping.hpp"
#include "sfb/dpm/particle_state.hpp"

namespace sfb::dpm {

struct CouplingResult {
  std::vector<Vec3> drag;  // N, drag force on each particle, V beta/eps_p (u_f - v_p) (3.13)
  Vec3 total;              // N, sum of drag: what the gas loses
  std::vector<double> coefficient;  // kg s-1, V beta / eps_p of each particle
  std::vector<double> reynolds;     // Re_p of each particle (3.9)
  // Particles outside the closure's fitted range this step (GasCoupling::count_outside):
  // by solids fraction, by Re_p, by either.
  std::int64_t outside_eps_p = 0, outside_re = 0, outside = 0;
  // The particles' stencils on the cells and the three face lattices, for forces().
  ParticleStencils stencils;
  // map()'s work arrays, kept between flow steps (no allocation, no fresh pages per step).
  struct Work {
    std::vector<double> diameter, volume;
    // Per axis, on the interior faces: the gas velocity, beta, beta v_p (and the two
    // interleaved, as distributed); per particle: its beta V and beta V v_p to distribute.
    std::array<std::vector<double>, 3> u, beta, beta_v, beta_pair, reaction;
  } work;
};

// The gas forces on each particle over a flow step (3.13): drag and -V grad p.
struct GasForces {
  std::vector<Vec3> drag, pressure;  // N
  Vec3 total_drag;                   // N: what the gas lost to the particles
};

class GasCoupling {
 public:
  GasCoupling(const Mapping& mapping, const StaggeredGrid& grid, DragLaw drag, double viscosity);

  // Fills `sources` (porosity; beta and beta v_p on the interior faces) from the particles
  // and the gas state, and returns each particle's drag force.
  CouplingResult map(const ParticleState& p, const GasState& gas, GasSources& sources) const;
  // The same into `out`, whose buffers are reused (the run loop's form: no allocation per step).
  void map(const ParticleState& p, const GasState& gas, GasSources& sources,
           CouplingResult& out) const;

  // After the gas step: drag c_i (u_f(x_i) - v_i) with the coefficients c_i of map(), the ones
  // the gas took implicitly, so the gas loses exactly what the particles gain; and the
  // pressure-gradient force -V_i grad p, grad p on the faces interpolated with the same weights.
  // The particles must not have moved since map().
  GasForces forces(const ParticleState& p, const GasState& gas, const CouplingResult& mapped) const;

  // From now on, map() counts the particles outside `range` (CouplingResult::outside*).
  void count_outside(const FittedRange& range) { range_ = range; }

 private:
  // A gas face array (n + 1 along its axis) as the mapping's interior faces (n - 1), and back
  // (boundary faces 0).
  void interior(int axis, const std::vector<double>& faces, std::vector<double>& out) const;
  void faces(int axis, const std::vector<double>& interior, std::vector<double>& out) const;
  const Mapping& mapping_;
  const StaggeredGrid& grid_;
  DragLaw drag_;
  double viscosity_;
  std::optional<FittedRange> range_;
};

}  // namespace sfb::dpm
