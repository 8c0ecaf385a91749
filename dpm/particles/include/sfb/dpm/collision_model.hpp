#pragma once
// What the run loop needs from a particle-collision model, whichever the scene chose
// (`collisions = "hard" | "soft" | "none"`, DESIGN.md §3): advance the particles over one flow
// step with the external forces (gravity, gas) in ParticleState::external_force held constant,
// report the particle kinetic energy, describe itself for the start-up report, and name the
// run's flow step and time in its messages (set_clock).
#include <string>

#include "sfb/dpm/run_clock.hpp"

namespace sfb::dpm {

class ParticleCollisions {
 public:
  virtual ~ParticleCollisions() = default;
  // Sets every particle's external force to its weight m g; the caller adds the gas forces.
  virtual void set_gravity_forces() = 0;
  // Advances every particle to the end of a flow step of `duration` seconds (> 0).
  virtual void advance(double duration) = 0;
  // Translational plus rotational kinetic energy of all particles, J.
  virtual double kinetic_energy() const = 0;
  // One line for the start-up report: the model, its parameters and the derived time scales.
  virtual std::string describe() const = 0;
  // The run's flow step and time for the messages of the next advance (run_clock.hpp).
  virtual void set_clock(const RunClock& clock) = 0;
};

}  // namespace sfb::dpm
