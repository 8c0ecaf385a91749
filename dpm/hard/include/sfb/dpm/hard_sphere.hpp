#pragma once
// The event-driven hard-sphere particle phase (thesis 3.3.1, 3.5.1). Over one flow step the
// particles fly on straight lines between instantaneous binary collisions (3.16–3.28) with each
// other and with the box walls. The external forces (gravity, gas) held over the flow step act
// as two half kicks at its boundaries, v += F dt_flow / 2m at the start and at the end: the
// thesis's accelerations applied at flow-step boundaries, split so that free flight under a
// constant force is exact (docs/hard-sphere.md compares this with one full kick).
//
// The search (3.5.1): every particle has two next events — a collision with a partner from the
// cells around its own (3.55), and reaching a face of its cell (hard_cells.hpp) or a wall — and
// the earlier is in an event queue (event_queue.hpp). Particles are moved lazily: each keeps the
// time it was last moved to, and only the particles of an event are moved. After an event only the
// affected predictions are redone: its particles' own at once, and those of the particles that had
// one of them as their next partner when their turn comes (each prediction remembers its partner's
// collision count, and a changed count sends the particle back to predict again). This is the
// thesis's update of "only the collision times affected by the collision", done lazily: a
// stale prediction is never later than its particle's true next event with an unchanged
// partner, and the changed partner predicted anew covers the pair. A particle keeps its
// earliest partner beside its face, so a cell change, which leaves its course as it was, looks
// only at the partners in the layer of cells that came within reach. At the end of the flow
// step the caller is handed every particle's position on its straight line; the particles
// themselves are moved to the present only every few flow steps (the solver's clock runs on).
//
// Safeguards (thesis 3.3: lasting contacts become countless tiny collisions):
// - TC model (Luding & McNamara 1998): a collision involving a particle that already collided
//   less than `tc` ago is elastic and frictionless, so a cluster cannot collapse inelastically
//   (infinitely many collisions in finite time).
// - An event budget per flow step: beyond it the run stops with a diagnostic naming the region
//   where the collisions pile up and advising the soft-sphere model.
// - A pair or a particle and a wall found touching or overlapping while approaching (floating
//   point round-off) collide at once, so nothing tunnels through a sphere or a wall.
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sfb/dpm/box_walls.hpp"
#include "sfb/dpm/collision_model.hpp"
#include "sfb/dpm/contact_table.hpp"
#include "sfb/dpm/event_queue.hpp"
#include "sfb/dpm/hard_cells.hpp"
#include "sfb/dpm/hard_flight.hpp"
#include "sfb/dpm/particle_state.hpp"

namespace sfb::dpm {

struct HardSphereSettings {
  Vec3 gravity{0, 0, -9.81};
  // Skin, m: the cells of the partner search are at least the largest diameter (with a round-off
  // margin) plus this wide, coarser in a dilute gas (hard_cells.hpp). A cost parameter only:
  // wider cells mean more partners per prediction and fewer cell changes
  // (docs/accuracy-vs-cost.md). Eq. 3.54's v_max bound is not needed.
  double skin = 0;
  // TC-model time, s: a particle's collision less than tc after its previous one is elastic
  // and frictionless. 0 switches the safeguard off.
  double tc = 1e-6;
  // Event budget: at most this many collisions per particle in one flow step, and never fewer
  // than min_collision_budget in all.
  double collisions_per_particle = 100;
  std::uint64_t min_collision_budget = 100000;
  // After every collision, check the colliding particles against their partners and the walls
  // for overlap (a RuntimeError beyond kOverlapTolerance). For tests; costs a second scan.
  bool check_overlaps = false;
};

inline constexpr double kOverlapTolerance = 1e-10;  // of the smaller radius: round-off

struct HardSphereCounters {
  std::uint64_t flow_steps = 0;
  std::uint64_t collisions = 0;          // particle-particle
  std::uint64_t wall_collisions = 0;     // particle-wall
  std::uint64_t elastic_collisions = 0;  // of both kinds, made elastic by the TC safeguard
  std::uint64_t sticking_collisions = 0;
  std::uint64_t cell_crossings = 0;    // particles that went into another cell
  std::uint64_t predictions = 0;       // pair collision times evaluated (3.55)
  std::uint64_t stale_events = 0;      // predictions found outdated when their turn came
  std::uint64_t full_predictions = 0;  // flow steps that had to predict every particle anew
};

// One collision, for observers (tests, diagnostics).
struct CollisionEvent {
  double time;          // s since the start of the flow step
  std::int32_t a, b;    // particle slots; b < 0: wall -1 - b (x-, x+, y-, y+, z-, z+)
  Vec3 point;           // contact point, m
  double impact_speed;  // -v_ab,0 . n_ab, m/s
  bool elastic;         // made elastic by the TC safeguard
  bool sticking;        // 3.27's sticking branch
};

class HardSphereSolver final : public ParticleCollisions {
 public:
  // `species_material[s]` is the material of species s in `table` (whose e_n, mu, beta0 are
  // used; its spring stiffness is not).
  HardSphereSolver(ParticleState& particles, const BoxWalls& box, const ContactTable& table,
                   std::vector<int> species_material, const HardSphereSettings& settings);

  std::string describe() const override;
  // External forces: gravity m g plus what the caller adds to external_force afterwards.
  void set_gravity_forces() override;
  // Events to the end of a flow step of `duration` (see the top of this file). The particle
  // state is written only at the end, so a step that stops with an error leaves the state of
  // its start. Slots may be re-sorted by cell at the start of a step (`id` stays).
  void advance(double duration) override;
  void set_clock(const RunClock& clock) override { clock_ = clock; }
  double kinetic_energy() const override;  // translational + rotational, J

  const HardSphereCounters& counters() const { return counters_; }
  Vec3 wall_impulse() const { return wall_impulse_; }  // total given by the walls, N s
  double cell_width() const;                           // m, the narrowest of the search's cells
  // The largest overlap of any pair or particle and wall, as a fraction of the smaller radius
  // (0 if none), in the caller's current state (found on cells of its own).
  double worst_overlap() const;
  void set_observer(std::function<void(const CollisionEvent&)> observer) {
    observer_ = std::move(observer);
  }
  std::size_t bytes_per_particle() const;

 private:
  void check_start() const;
  double min_cell_width() const;
  double width_for(double r_max) const;
  void setup();
  bool take_state();
  bool same_body(std::size_t i) const;
  std::size_t first_changed(bool& forceless) const;
  struct Next {  // an event found: s from now and with whom (a slot or a code)
    double s;
    std::int32_t with;
  };
  Next face_or_wall(std::int32_t i, Vec3 x) const;
  void set_event(std::int32_t i, Next face, Next partner);
  void find_event(std::int32_t i);                 // event_[i], not queued
  void find_all_events();                          // at the start of a step
  void predict(std::int32_t i);                    // and queued
  void predict_entered(std::int32_t i, int face);  // after a crossing, and queued
  // Where particle i is at time t on its straight line.
  Vec3 position_at(std::size_t i, double t) const { return f_[i].x + (t - f_[i].t) * f_[i].v; }
  Vec3 position_now(std::int32_t i) const { return position_at(static_cast<std::size_t>(i), now_); }
  // Where particle i is at the start of the flow step: what the caller is handed, and what it
  // is compared with.
  Vec3 caller_position(std::size_t i) const { return position_at(i, step_start_); }
  void move_to_now(std::int32_t i) {
    f_[i].x = position_now(i);
    f_[i].t = now_;
  }
  void collide_pair(std::int32_t a, std::int32_t b);
  void collide_wall(std::int32_t a, int wall);
  void cross_cell(std::int32_t a, int face);
  void touch(std::size_t i);
  void count_collision(std::int32_t a, std::int32_t b, double impact, bool elastic);
  void check_overlaps_of(std::int32_t a) const;
  void start_step(double duration);
  void finish_step(double duration);
  void rebase();
  [[noreturn]] void report_pile_up(std::uint64_t budget) const;
  // `into`: seconds after the step's start that x and v are at.
  [[noreturn]] void report_bad_particle(std::size_t i, Vec3 x, Vec3 v, const char* what,
                                        double into = 0) const;

  ParticleState& p_;
  BoxWalls box_;
  std::vector<int> species_material_;
  HardSphereSettings settings_;
  int n_species_ = 0;
  std::vector<ContactMaterial> pair_material_;  // [species a * n_species + species b]
  std::vector<ContactMaterial> wall_material_;  // [species * 6 + wall]

  // A particle's next events (3.5.1, on the solver's clock): reaching the face of its cell (or a
  // wall) ahead, and the
  // earliest collision with a partner among the cells around (none before partner_horizon_ if
  // partner < 0), with the partner's collision count then. The earlier of the two is queued;
  // a tie goes to the face.
  struct Event {
    double face_time;     // s
    double partner_time;  // s
    std::int32_t face;    // a face or wall code (see the .cpp), or none
    std::int32_t partner;
    std::uint32_t partner_version;
    std::uint32_t predicted_at;  // flow step of the last prediction from all partners, mod 2^32
    bool partner_first() const { return partner_time < face_time; }
    double time() const { return partner_first() ? partner_time : face_time; }
  };
  // What a collision reads and writes of a particle besides its flight and spin.
  struct Body {
    double inv_mass, inv_inertia;   // kg-1, (kg m2)-1, copied from the ParticleState
    double last_collision;          // s, the solver's clock (TC safeguard)
    double step_impact;             // sum of impact speeds this flow step, m/s
    std::uint32_t version;          // collisions so far, mod 2^32
    std::uint32_t step_collisions;  // this flow step
    std::int32_t species;
  };

  std::vector<Flight> f_;
  std::vector<Event> event_;
  std::vector<Body> body_;
  std::vector<std::int32_t> step_touched_;     // the particles that collided this step
  std::vector<Vec3> omega_backup_;             // and their spins at its start
  std::vector<double> last_collision_backup_;  // and their TC clocks
  std::uint64_t step_elastic_ = 0;
  EventQueue queue_;
  std::vector<double> pair_best_;  // scratch of find_all_events()
  std::vector<std::int32_t> pair_with_;
  CellLists cells_;
  // The solver's clock, s: set to zero at a setup and every few flow steps (rebase), so the
  // flights, events and TC times need no shift at every step.
  double step_start_ = 0;  // the current flow step's start
  double now_ = 0;
  std::uint32_t steps_since_rebase_ = 0;
  // Partner collisions are looked for up to this time: the end of a flow step that ends with a
  // kick (every prediction is made anew after it), else forever.
  double partner_horizon_ = INFINITY;
  RunClock clock_;  // for messages
  bool ready_ = false, predictions_valid_ = false;
  bool forceless_ = false;  // this step no particle has an external force (first_changed)
  std::uint64_t crossings_at_setup_ = 0;
  std::uint64_t step_collision_count_ = 0;
  HardSphereCounters counters_;
  Vec3 wall_impulse_{};
  std::function<void(const CollisionEvent&)> observer_;
};

}  // namespace sfb::dpm
