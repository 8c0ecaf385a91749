#pragma once
// The soft-sphere particle phase (thesis 3.3.2, 3.5): linear spring–dashpot contacts with
// tangential history between spheres and with the box walls, advanced by velocity Verlet in
// sub-steps dt_soft = t_contact / N (eq. 3.51) over a flow step, with the external forces
// (gravity, gas) held constant over the flow step.
#include <cstdint>
#include <string>
#include <vector>

#include "sfb/dpm/box_walls.hpp"
#include "sfb/dpm/collision_model.hpp"
#include "sfb/dpm/contact_table.hpp"
#include "sfb/dpm/neighbor_list.hpp"
#include "sfb/dpm/particle_records.hpp"
#include "sfb/dpm/particle_state.hpp"

namespace sfb::dpm {

struct SoftSphereSettings {
  int steps_per_contact = 20;          // N of dt_soft = t_contact / N; at least kMinStepsPerContact
  double time_step = 0;                // > 0: use this dt_soft instead (refused if too large)
  double skin = 0.5e-3;                // m, Verlet skin of the neighbour list
  double max_overlap_fraction = 0.25;  // of the smaller radius: beyond it the run stops
  Vec3 gravity{0, 0, -9.81};
  // false for collisions = "none": walls only, no neighbour search, no pair contacts.
  bool pair_contacts = true;
};

inline constexpr int kMinStepsPerContact = 10;

struct SoftSphereCounters {
  std::uint64_t steps = 0, rebuilds = 0, pair_evaluations = 0;
};

class SoftSphereSolver final : public ParticleCollisions {
 public:
  // `species_material[s]` is the material of species s in `table`.
  SoftSphereSolver(ParticleState& particles, const BoxWalls& box, const ContactTable& table,
                   std::vector<int> species_material, const SoftSphereSettings& settings);

  double time_step() const { return dt_; }
  double contact_time() const { return t_contact_; }  // shortest, over all contact classes
  std::string describe() const override;  // the start-up report: contact time, dt_soft, N

  // External forces: gravity m g plus what the caller adds to external_force afterwards.
  void set_gravity_forces() override;
  // One velocity-Verlet sub-step of dt_soft.
  void step();
  // Sub-steps to the end of a flow step of `duration` (the last one shortened to fit).
  void advance(double duration) override;
  void set_clock(const RunClock& clock) override { clock_ = clock; }

  double kinetic_energy() const override;  // translational + rotational, J
  // Elastic energy stored in the normal and tangential springs of the current contacts, J.
  double spring_energy() const;
  int contacts() const;  // pairs in contact after the last force evaluation
  const SoftSphereCounters& counters() const { return counters_; }
  const NeighborList& neighbors() const { return neighbors_; }
  // The Verlet skin from the next sub-step on (a cost, not a model choice: the pairs in contact
  // are the same; bench_coupled --skin times it from one developed state).
  void set_skin(double skin) { neighbors_.set_skin(skin); }
  std::size_t bytes_per_particle() const;
  // Keeps only the particles in slots `kept` (ascending), with their wall and pair histories:
  // the ones that left through an open face are removed between flow steps.
  void remove_particles(const std::vector<std::int32_t>& kept);

  // The solver's own state (the particles' is theirs): with it a restart continues bit for bit.
  struct Snapshot {
    NeighborList::Snapshot neighbors;
    std::vector<ContactHistory> wall_history;
    SoftSphereCounters counters;
    bool forces_valid = false;
    std::vector<double> radius_at_build;
  };
  Snapshot snapshot() const {
    return {neighbors_.snapshot(), wall_history_, counters_, forces_valid_, radius_at_build_};
  }
  void restore(Snapshot s);

 private:
  void sub_step(bool close);
  double kick_and_drift(double dt, double closing_kick);
  void forces_and_kick(double dt, double half_kick);
  void rebuild_neighbors();
  // A particle beyond a wall (or not finite) stops the run; beyond open faces only, it has
  // left the bed and moves on until the caller removes it.
  void check_outside() const;
  struct WorstOverlap;
  [[noreturn]] void report_overlap(const WorstOverlap& worst) const;
  void flag_wall_contacts();

  ParticleState& p_;
  std::vector<double> radius_at_build_;  // radii when the neighbour list was built
  double growth_ = 0;                    // m, the largest growth since then
  BoxWalls box_;
  const ContactTable& table_;
  std::vector<int> species_material_;
  std::vector<std::int32_t> species_class_;
  SoftSphereSettings settings_;
  NeighborList neighbors_;
  std::vector<ContactHistory> wall_history_;      // 6 per particle
  std::vector<std::uint8_t> wall_touching_;       // bit w set: the history of wall w is live
  std::vector<std::int32_t> species_wall_class_;  // [6 * species + wall]: contact class or -1
  // Per particle, this sub-step: centre and radius; velocity and r omega (particle_records.hpp).
  std::vector<SphereRecord> spheres_;
  std::vector<MotionRecord> motion_;
  double dt_ = 0, t_contact_ = 0;
  SoftSphereCounters counters_;
  RunClock clock_;
  double into_step_ = 0;  // s, after the flow step's start (step() alone: after the clock's)
  bool forces_valid_ = false;
  // s, a closing half kick left to the next sub-step: 0 between flow steps, unless a sub-step
  // stopped with an error after computing its forces.
  double pending_kick_ = 0;
  // Per slab, filled by the force loop: the worst overlap seen and the contacts counted.
  struct WorstOverlap {
    double fraction = 0;
    std::int32_t a = -1, b = -1;  // particles; b < 0: wall -1 - b
  };
  std::vector<WorstOverlap> slab_worst_;
  std::vector<int> slab_contacts_;
  int last_contacts_ = 0;
};

}  // namespace sfb::dpm
