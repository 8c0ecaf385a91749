#include "sfb/dpm/hard_sphere.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "sfb/core/error.hpp"
#include "sfb/dpm/hard_collision.hpp"

namespace sfb::dpm {
namespace {

// Event::face codes: walls -1..-6, the faces of the particle's cell -7..-12 (2 axis + up, as
// for walls), then no event (also Event::partner's code for no partner).
constexpr std::int32_t kNoEvent = -13;
constexpr std::int32_t wall_code(int wall) {
  return -1 - wall;
}
constexpr std::int32_t face_code(int face) {
  return -7 - face;
}

// The cells are wider than the largest diameter by a margin above the round-off by which a
// particle's position may stray from its cell: 1e-9 of the diameter, or 1e-12 of the box's
// largest coordinate (~4,500 ulp there; the moves to the present drift by at most
// kRefreshSteps / kRebaseSteps ulp), whichever is more.
constexpr double kCellMargin = 1e-9, kCoordinateMargin = 1e-12;

// The TC safeguard's collision: elastic and frictionless.
constexpr ContactMaterial kElastic{1.0, 0.0, 0.0};

// The particles are re-sorted by cell at the start of a flow step once they have changed cells
// this many times each since the last sort, which keeps the data of a cell's neighbours close
// in memory.
constexpr double kCrossingsPerSort = 4;

// The solver's clock runs on over flow steps and is set back to zero every kRebaseSteps of them
// (`rebase`), when every particle is moved to the present: small times, and few moves. Each
// move rounds a position, the same way move after move, while a prediction made long ago
// assumed the exact straight line: a particle that flew kRefreshSteps flow steps without an
// event is predicted again, which bounds the drift to kRefreshSteps / kRebaseSteps ulp of its
// position.
constexpr std::uint32_t kRebaseSteps = 32;
constexpr std::uint32_t kRefreshSteps = 100;

bool finite(Vec3 a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

// The caller's state is compared with the solver's bit for bit: a change of sign of a zero is
// a change too, and a NaN never equals anything the solver holds. 0 where a and b agree.
std::uint64_t bit_difference(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) ^ std::bit_cast<std::uint64_t>(b);
}

bool same(double a, double b) {
  return bit_difference(a, b) == 0;
}

bool same(Vec3 a, Vec3 b) {
  return same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z);
}

}  // namespace

HardSphereSolver::HardSphereSolver(ParticleState& particles, const BoxWalls& box,
                                   const ContactTable& table, std::vector<int> species_material,
                                   const HardSphereSettings& settings)
    : p_(particles),
      box_(box),
      species_material_(std::move(species_material)),
      settings_(settings) {
  if (!(settings_.skin >= 0)) throw InputError("", "skin", "expected a skin >= 0 m");
  if (!(settings_.tc >= 0)) throw InputError("", "tc", "expected a TC-model time >= 0 s");
  if (!(settings_.collisions_per_particle > 0))
    throw InputError("", "collisions_per_particle", "expected a positive event budget");
  n_species_ = static_cast<int>(species_material_.size());
  const auto ns = static_cast<std::size_t>(n_species_);
  pair_material_.resize(ns * ns);
  wall_material_.resize(ns * 6);
  for (std::size_t a = 0; a < ns; ++a) {
    for (std::size_t b = 0; b < ns; ++b)
      pair_material_[a * ns + b] = table.contact(species_material_[a], species_material_[b]);
    for (std::size_t w = 0; w < 6; ++w)
      wall_material_[a * 6 + w] = table.contact(species_material_[a], box_.walls[w].material);
  }
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (p_.species[i] < 0 || p_.species[i] >= n_species_)
      throw InputError("", "particle " + std::to_string(p_.id[i]), "species out of range");
    if (!box_.contains(p_.position[i]))
      throw InputError("", "particle " + std::to_string(p_.id[i]), "starts outside the box");
  }
  check_start();
  set_gravity_forces();
}

// Hard spheres cannot start overlapping each other or a wall (beyond round-off): such a pair
// would collide again and again at the same instant.
void HardSphereSolver::check_start() const {
  const std::size_t n = p_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 x = p_.position[i];
    const double r = p_.radius[i];
    for (int w = 0; w < 6; ++w) {
      const int axis = w / 2;
      const double gap = w % 2 ? box_.upper[axis] - x[axis] : x[axis] - box_.lower[axis];
      if (box_.walls[static_cast<std::size_t>(w)].present && r - gap > kOverlapTolerance * r)
        throw InputError("", "particle " + std::to_string(p_.id[i]),
                         "a start clear of the walls; it overlaps wall " + std::to_string(w) +
                             " (x-, x+, y-, y+, z-, z+ = 0..5) by " +
                             format_number("%.3g", 100 * (r - gap) / r) + " % of its radius");
    }
  }
  CellLists cells;
  cells.build(p_.position, CellGrid::cover(box_, min_cell_width(), n));
  for (std::size_t i = 0; i < n; ++i) {
    std::int32_t count = 0;
    const std::int32_t* around = cells.around(static_cast<std::int32_t>(i), count);
    for (const std::int32_t* k = around; k != around + count; ++k) {
      const auto j = static_cast<std::size_t>(*k);
      if (j <= i) continue;
      const double small = std::min(p_.radius[i], p_.radius[j]);
      const double o = p_.radius[i] + p_.radius[j] - norm(p_.position[i] - p_.position[j]);
      if (o > kOverlapTolerance * small)
        throw InputError(
            "", "particles " + std::to_string(p_.id[i]) + " and " + std::to_string(p_.id[j]),
            "hard spheres that start apart; they overlap by " +
                format_number("%.3g", 100 * o / small) + " % of the smaller radius at " + "(" +
                format_number("%.5g", p_.position[i].x) + ", " +
                format_number("%.5g", p_.position[i].y) + ", " +
                format_number("%.5g", p_.position[i].z) + ") m");
    }
  }
}

std::string HardSphereSolver::describe() const {
  return "hard spheres: " + std::to_string(p_.size()) +
         " particles, event driven (thesis 3.5.1), search cells >= " +
         format_number("%.3g", min_cell_width()) + " m wide (skin " +
         format_number("%.3g", settings_.skin) + " m)" +
         ", TC safeguard tc = " + format_number("%.3g", settings_.tc) + " s, event budget " +
         format_number("%.3g", settings_.collisions_per_particle) +
         " collisions per particle per flow step";
}

void HardSphereSolver::set_gravity_forces() {
  for (std::size_t i = 0; i < p_.size(); ++i) p_.external_force[i] = p_.mass[i] * settings_.gravity;
}

// The largest diameter with its margin, plus the skin (1 mm without spheres).
double HardSphereSolver::min_cell_width() const {
  double r_max = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) r_max = std::max(r_max, p_.radius[i]);
  return width_for(r_max);
}

// The cells' least width for spheres of radius up to r_max.
double HardSphereSolver::width_for(double r_max) const {
  double coordinate = 0;
  for (int axis = 0; axis < 3; ++axis)
    coordinate = std::max({coordinate, std::abs(box_.lower[axis]), std::abs(box_.upper[axis])});
  const double margin = std::max(kCellMargin * 2 * r_max, kCoordinateMargin * coordinate);
  return r_max > 0 ? 2 * r_max + margin + settings_.skin : 1e-3;
}

double HardSphereSolver::cell_width() const {
  const Vec3 w = cells_.grid().width;
  return std::min({w.x, w.y, w.z});
}

// Sorts the particles by cell, builds the cells and sizes every per-particle array.
void HardSphereSolver::setup() {
  const std::size_t n = p_.size();
  // Sort by cell of the search's grid (x slowest), keeping each cell's order.
  const CellGrid grid = CellGrid::cover(box_, min_cell_width(), n);
  std::vector<std::int32_t> key(n);
  for (std::size_t i = 0; i < n; ++i) key[i] = grid.cell_of(p_.position[i]);
  std::vector<std::int32_t> start(grid.cells() + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++start[static_cast<std::size_t>(key[i]) + 1];
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  std::vector<std::int32_t> order(n);
  for (std::size_t i = 0; i < n; ++i)
    order[static_cast<std::size_t>(start[static_cast<std::size_t>(key[i])]++)] =
        static_cast<std::int32_t>(i);
  p_.permute(order);
  std::vector<double> last(n, -INFINITY);  // the TC clock survives a re-sort
  for (std::size_t i = 0; i < n && body_.size() == n; ++i)
    last[i] = body_[static_cast<std::size_t>(order[i])].last_collision - step_start_;
  step_start_ = now_ = 0;  // the clock starts at zero
  steps_since_rebase_ = 0;

  f_.resize(n);
  for (std::size_t i = 0; i < n; ++i) f_[i] = {p_.position[i], 0.0, p_.velocity[i], p_.radius[i]};
  cells_.build(p_.position, grid);
  event_.assign(n, {INFINITY, INFINITY, kNoEvent, kNoEvent, 0, 0});
  body_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    body_[i] = {p_.inv_mass[i], p_.inv_inertia[i], last[i], 0.0, 0, 0, p_.species[i]};
  step_touched_.clear();
  omega_backup_.clear();
  last_collision_backup_.clear();

  queue_.reset(n);
  crossings_at_setup_ = counters_.cell_crossings;
  ready_ = true;
  predictions_valid_ = false;
}

// Takes the caller's particle state at the start of a flow step: a full setup on the first
// step, after particles were added or removed, when one grew beyond what the cells allow, and
// when many have changed cells since the last setup (kCrossingsPerSort); otherwise the
// particles the caller changed are taken in place (the moved ones join the cells they are in
// now), and any change means new predictions.
bool HardSphereSolver::take_state() {
  const std::size_t n = p_.size();
  auto check = [&](std::size_t i) {
    const Vec3 x = p_.position[i], v = p_.velocity[i];
    if (!finite(x)) report_bad_particle(i, x, v, "has a non-finite position");
    if (!finite(v)) report_bad_particle(i, x, v, "has a non-finite velocity");
    if (!box_.contains(x)) report_bad_particle(i, x, v, "is outside the box");
    if (p_.species[i] < 0 || p_.species[i] >= n_species_)
      report_bad_particle(i, x, v, "has a species out of range");
  };
  bool rebuild = !ready_ || f_.size() != n ||
                 static_cast<double>(counters_.cell_crossings - crossings_at_setup_) >
                     kCrossingsPerSort * static_cast<double>(n);
  forceless_ = false;
  // The first particle the caller changed since the last step.
  const std::size_t first = rebuild ? n : first_changed(forceless_);
  if (rebuild) {
    for (std::size_t i = 0; i < n; ++i) check(i);
    setup();
    return true;
  }
  std::vector<std::int32_t> moved_by_caller;
  for (std::size_t i = first; i < n; ++i) {
    const bool reshaped = !same_body(i);  // grown by droplets, say: taken in place if it fits
    rebuild = rebuild || (reshaped && !(width_for(p_.radius[i]) <= cell_width()));
    const bool moved = !same(p_.position[i], caller_position(i));
    if (!moved && !reshaped && same(p_.velocity[i], f_[i].v)) continue;
    check(i);
    f_[i] = {p_.position[i], step_start_, p_.velocity[i], p_.radius[i]};
    Body& b = body_[i];
    b.inv_mass = p_.inv_mass[i];
    b.inv_inertia = p_.inv_inertia[i];
    b.species = p_.species[i];
    if (moved) {
      cells_.move(static_cast<std::int32_t>(i), f_[i].x);
      moved_by_caller.push_back(static_cast<std::int32_t>(i));
    }
  }
  for (const std::int32_t i : moved_by_caller) check_overlaps_of(i);
  if (rebuild) setup();
  return first < n;
}

// Whether the caller left particle i's radius, masses and species as the solver has them.
bool HardSphereSolver::same_body(std::size_t i) const {
  return same(p_.radius[i], f_[i].r) && same(p_.inv_mass[i], body_[i].inv_mass) &&
         same(p_.inv_inertia[i], body_[i].inv_inertia) && p_.species[i] == body_[i].species;
}

// The first particle whose state differs from the solver's copy, or n. Most steps nothing
// changed, and every particle is compared: bit for bit (so a NaN counts as a change), in
// blocks without branches, and only a block that differs is searched. When none differs, also
// whether no particle has an external force (a -0 is none), so that the kicks can be skipped.
std::size_t HardSphereSolver::first_changed(bool& forceless) const {
  constexpr std::size_t kBlock = 64;
  const std::size_t n = p_.size();
  auto difference = [&](std::size_t i) {  // 0 if particle i is as the solver has it
    const Vec3 x = p_.position[i], v = p_.velocity[i], y = caller_position(i);
    const Flight& f = f_[i];
    const Body& b = body_[i];
    return bit_difference(x.x, y.x) | bit_difference(x.y, y.y) | bit_difference(x.z, y.z) |
           bit_difference(v.x, f.v.x) | bit_difference(v.y, f.v.y) | bit_difference(v.z, f.v.z) |
           bit_difference(p_.radius[i], f.r) | bit_difference(p_.inv_mass[i], b.inv_mass) |
           bit_difference(p_.inv_inertia[i], b.inv_inertia) |
           static_cast<std::uint64_t>(p_.species[i] ^ b.species);
  };
  auto force = [&](std::size_t i) {  // 0 if particle i has no external force
    const Vec3 F = p_.external_force[i];
    return (std::bit_cast<std::uint64_t>(F.x) | std::bit_cast<std::uint64_t>(F.y) |
            std::bit_cast<std::uint64_t>(F.z))
           << 1;  // the signs dropped
  };
  std::uint64_t forces = 0;
  forceless = false;
  for (std::size_t start = 0; start < n; start += kBlock) {
    const std::size_t end = std::min(n, start + kBlock);
    std::uint64_t any = 0;
    for (std::size_t i = start; i < end; ++i) {
      any |= difference(i);
      forces |= force(i);
    }
    if (any)
      for (std::size_t i = start; i < end; ++i)
        if (difference(i)) return i;
  }
  forceless = forces == 0;
  return n;
}

// The earliest of the face of particle i's cell ahead on each axis (or, where its cell is the
// last one, the wall there), from now, with i at x: {s, code}, or {inf, kNoEvent}. A wall lies
// beyond the contact with the face of an inner cell, so only the last cells look at walls.
HardSphereSolver::Next HardSphereSolver::face_or_wall(std::int32_t i, Vec3 x) const {
  const Flight& a = f_[static_cast<std::size_t>(i)];
  Next next{INFINITY, kNoEvent};
  const CellGrid& grid = cells_.grid();
  for (int axis = 0; axis < 3; ++axis) {  // selects, not branches, for the usual inner cells
    const double v = a.v[axis];
    const int up = v > 0, ahead = cells_.index(i, axis) + up;  // the face ahead
    double s;
    std::int32_t code;
    if (ahead > 0 && ahead < grid.n[axis]) {  // not the box's edge: to the next cell
      const double to_face = (cells_.face(axis, ahead) - x[axis]) / v;
      s = v != 0 ? (to_face > 0 ? to_face : 0.0) : INFINITY;  // on it or past: now (+0)
      code = face_code(2 * axis + up);
    } else {  // the wall ahead
      if (v == 0) continue;
      const int wall = 2 * axis + up;
      if (!box_.walls[static_cast<std::size_t>(wall)].present) continue;
      const double gap = up ? box_.upper[axis] - a.r - x[axis] : x[axis] - a.r - box_.lower[axis];
      s = gap > 0 ? gap / std::abs(v) : 0;  // touching or beyond: now
      code = wall_code(wall);
    }
    next.with = s < next.s ? code : next.with;
    next.s = std::min(s, next.s);
  }
  return next;
}

// Particle i's events from now, its face (or wall) and its earliest partner, predicted from
// all the partners around.
void HardSphereSolver::set_event(std::int32_t i, Next face, Next partner) {
  event_[static_cast<std::size_t>(i)] = {
      now_ + face.s,
      now_ + partner.s,
      face.with,
      partner.with,
      partner.with >= 0 ? body_[static_cast<std::size_t>(partner.with)].version : 0,
      static_cast<std::uint32_t>(counters_.flow_steps)};
}

// Particle i's next events from now: its face or wall, and the earliest of its partners among
// the cells around (eq. 3.55).
void HardSphereSolver::find_event(std::int32_t i) {
  const Flight& a = f_[static_cast<std::size_t>(i)];
  const Vec3 x = position_now(i);
  std::int32_t count = 0;
  const std::int32_t* const first = cells_.around(i, count);
  const PartnerCollision partner = earliest_partner_collision(
      {x, now_, a.v, a.r}, f_.data(), first, (count + 3) & ~3, now_, partner_horizon_ - now_);
  counters_.predictions += static_cast<std::uint64_t>(count - 1);  // i is among them
  set_event(i, face_or_wall(i, x),
            partner.with >= 0 ? Next{partner.s, partner.with} : Next{INFINITY, kNoEvent});
}

// After particle i went through `face`: its course is unchanged, so its earliest partner so far
// stands, and only the partners in the cells that came within reach can come before it.
void HardSphereSolver::predict_entered(std::int32_t i, int face) {
  const Flight& a = f_[static_cast<std::size_t>(i)];
  const Vec3 x = position_now(i);
  Event& e = event_[static_cast<std::size_t>(i)];
  const Next ahead = face_or_wall(i, x);
  e.face_time = now_ + ahead.s;
  e.face = ahead.with;
  std::int32_t count = 0;
  const std::int32_t* const first = cells_.entered(i, face, count);
  const double before = std::min(e.partner_time, partner_horizon_) - now_;
  const PartnerCollision partner = earliest_partner_collision({x, now_, a.v, a.r}, f_.data(), first,
                                                              (count + 3) & ~3, now_, before);
  counters_.predictions += static_cast<std::uint64_t>(count);
  if (partner.with >= 0 && now_ + partner.s < e.partner_time) {
    e.partner_time = now_ + partner.s;
    e.partner = partner.with;
    e.partner_version = body_[static_cast<std::size_t>(partner.with)].version;
  }
  queue_.set(i, e.time());
}

// Every particle's next event at the start of a flow step, each pair's time (3.55) computed once
// for both its particles: the faces and walls first, then the pairs over half the stencil, cell
// by cell. Every particle has been moved to now_, so a pair's time is the same bits from
// either side (r and v only change sign): the events are those of find_event for each particle,
// except that of two partners met at exactly the same time the other one may be kept.
void HardSphereSolver::find_all_events() {
  const std::size_t n = f_.size();
  pair_best_.assign(n, partner_horizon_ - now_);
  pair_with_.assign(n, kNoEvent);
  cells_.for_each_half_stencil([&](std::int32_t* list, std::int32_t own, std::int32_t count) {
    for (std::int32_t k = 0; k < own; ++k) {
      const std::int32_t i = list[k];
      for (int p = 0; p < 4; ++p) list[count + p] = i;  // the padding
      const std::int32_t later = count - k - 1;         // the partners after i
      lower_pair_collisions(f_[static_cast<std::size_t>(i)], i, f_.data(), list + k + 1,
                            (later + 3) & ~3, now_, pair_best_.data(), pair_with_.data());
      counters_.predictions += static_cast<std::uint64_t>(later);
    }
  });
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::int32_t>(i);
    set_event(k, face_or_wall(k, f_[i].x),
              pair_with_[i] >= 0 ? Next{pair_best_[i], pair_with_[i]} : Next{INFINITY, kNoEvent});
  }
}

void HardSphereSolver::predict(std::int32_t i) {
  find_event(i);
  queue_.set(i, event_[static_cast<std::size_t>(i)].time());
}

// The first collision of a particle in this flow step: it joins the step's colliders, and its
// spin (updated in place) is saved so that a step stopped by an error leaves its start state.
void HardSphereSolver::touch(std::size_t i) {
  if (body_[i].step_collisions > 0) return;
  step_touched_.push_back(static_cast<std::int32_t>(i));
  omega_backup_.push_back(p_.omega[i]);
  last_collision_backup_.push_back(body_[i].last_collision);
}

void HardSphereSolver::count_collision(std::int32_t a, std::int32_t b, double impact,
                                       bool elastic) {
  ++step_collision_count_;
  for (const std::int32_t s : {a, b}) {
    if (s < 0) continue;
    const auto u = static_cast<std::size_t>(s);
    Body& b = body_[u];
    ++b.step_collisions;
    b.step_impact += impact;
    b.last_collision = now_;
  }
  if (elastic) {
    ++counters_.elastic_collisions;
    ++step_elastic_;
  }
}

void HardSphereSolver::collide_pair(std::int32_t a, std::int32_t b) {
  move_to_now(a);
  move_to_now(b);
  Flight& fa = f_[a];
  Flight& fb = f_[b];
  const Vec3 d = fa.x - fb.x;
  if (!(dot(d, fa.v - fb.v) < 0)) {  // no longer approaching (round-off at grazing): re-predict
    predict(a);
    predict(b);
    return;
  }
  const Vec3 n = (1.0 / norm(d)) * d;  // (3.16)
  const auto ia = static_cast<std::size_t>(a), ib = static_cast<std::size_t>(b);
  Body& ba = body_[ia];
  Body& bb = body_[ib];
  const bool elastic = settings_.tc > 0 && (now_ - ba.last_collision < settings_.tc ||
                                            now_ - bb.last_collision < settings_.tc);
  const ContactMaterial& m =
      elastic ? kElastic
              : pair_material_[static_cast<std::size_t>(ba.species * n_species_ + bb.species)];
  touch(ia);
  touch(ib);
  Vec3* w = p_.omega.data();
  const Vec3 v0 = contact_velocity(fa.v, fb.v, w[ia], w[ib], fa.r, fb.r, n);  // (3.17)
  const Impulse imp = collision_impulse(m, reduced_mass(ba.inv_mass, bb.inv_mass), n, v0);
  const KickedSphere ka = impulse_response(imp.J, n, ba.inv_mass, ba.inv_inertia, fa.r);
  const KickedSphere kb = impulse_response(-imp.J, -n, bb.inv_mass, bb.inv_inertia, fb.r);
  // (3.19, 3.20)
  fa.v += ka.dv;
  w[ia] += ka.dw;
  fb.v += kb.dv;
  w[ib] += kb.dw;
  const double impact = -dot(v0, n);
  ++counters_.collisions;
  counters_.sticking_collisions += imp.sticking && !elastic;
  count_collision(a, b, impact, elastic);
  if (observer_)
    observer_({now_ - step_start_, a, b, fb.x + fb.r * n, impact, elastic, imp.sticking});
  if (settings_.check_overlaps) {
    check_overlaps_of(a);
    check_overlaps_of(b);
  }
  ++ba.version;
  ++bb.version;
  predict(a);
  predict(b);
}

void HardSphereSolver::collide_wall(std::int32_t a, int wall) {
  move_to_now(a);
  Flight& fa = f_[a];
  const int axis = wall / 2;
  Vec3 n{};
  n[axis] = wall % 2 ? -1.0 : 1.0;  // from the wall into the box (3.16 with b the wall)
  const auto ia = static_cast<std::size_t>(a);
  if (!(dot(fa.v, n) < 0)) {
    predict(a);
    return;
  }
  Body& ba = body_[ia];
  const bool elastic = settings_.tc > 0 && now_ - ba.last_collision < settings_.tc;
  const ContactMaterial& m = elastic ? kElastic
                                     : wall_material_[static_cast<std::size_t>(ba.species) * 6 +
                                                      static_cast<std::size_t>(wall)];
  touch(ia);
  const Vec3 v0 = contact_velocity(fa.v, {}, p_.omega[ia], {}, fa.r, 0, n);
  const Impulse imp = collision_impulse(m, reduced_mass(ba.inv_mass, 0), n, v0);  // m_ab = m_a
  const KickedSphere k = impulse_response(imp.J, n, ba.inv_mass, ba.inv_inertia, fa.r);
  fa.v += k.dv;
  p_.omega[ia] += k.dw;
  wall_impulse_ += imp.J;
  const double impact = -dot(v0, n);
  ++counters_.wall_collisions;
  counters_.sticking_collisions += imp.sticking && !elastic;
  count_collision(a, -1, impact, elastic);
  if (observer_)
    observer_(
        {now_ - step_start_, a, wall_code(wall), fa.x - fa.r * n, impact, elastic, imp.sticking});
  if (settings_.check_overlaps) check_overlaps_of(a);
  ++ba.version;
  predict(a);
}

// The particle's course is unchanged, so every other prediction stays true; it joins the cell
// beyond and looks for partners among the cells that came within reach.
void HardSphereSolver::cross_cell(std::int32_t a, int face) {
  ++counters_.cell_crossings;
  cells_.cross(a, face);
  predict_entered(a, face);
}

void HardSphereSolver::advance(double duration) {
  if (!(duration > 0 && std::isfinite(duration)))
    throw InputError("", "flow step",
                     "expected a positive duration, found " + format_number("%g", duration));
  for (const std::int32_t i : step_touched_) {  // only the last step's colliders
    if (static_cast<std::size_t>(i) >= body_.size()) continue;
    body_[static_cast<std::size_t>(i)].step_collisions = 0;
    body_[static_cast<std::size_t>(i)].step_impact = 0;
  }
  step_touched_.clear();
  omega_backup_.clear();
  last_collision_backup_.clear();
  step_collision_count_ = 0;
  step_elastic_ = 0;
  try {
    start_step(duration);
    const std::uint64_t budget =
        std::max<std::uint64_t>(settings_.min_collision_budget,
                                static_cast<std::uint64_t>(settings_.collisions_per_particle *
                                                           static_cast<double>(p_.size())));
    while (!queue_.empty()) {
      const std::int32_t a = queue_.first();
      now_ = queue_.first_time();
      const Event& e = event_[static_cast<std::size_t>(a)];
      const std::int32_t with = e.partner_first() ? e.partner : e.face;
      if (with >= 0 && e.partner_version != body_[static_cast<std::size_t>(with)].version) {
        ++counters_.stale_events;  // the partner changed course since: predict again
        predict(a);
      } else if (with >= 0) {
        collide_pair(a, with);
      } else if (with <= face_code(0)) {
        cross_cell(a, face_code(0) - with);
      } else {
        collide_wall(a, -1 - with);
      }
      if (step_collision_count_ > budget) report_pile_up(budget);
    }
    finish_step(duration);
  } catch (...) {
    for (std::size_t k = step_touched_.size(); k-- > 0;) {  // spins and TC clocks of its start
      const auto i = static_cast<std::size_t>(step_touched_[k]);
      p_.omega[i] = omega_backup_[k];
      body_[i].last_collision = last_collision_backup_[k];
    }
    ready_ = false;  // the solver's own state is mid-step: start afresh if called again
    throw;
  }
}

// The caller's state, the first half kick (see the top of hard_sphere.hpp) and the predictions
// the step needs: all of them after a kick or a change, else only the stale-by-age ones.
void HardSphereSolver::start_step(double duration) {
  const std::size_t n = p_.size();
  if (take_state()) predictions_valid_ = false;
  now_ = step_start_;
  bool kicked = false;
  // Unless the step has no change and no force (forceless_), every prediction is made anew
  // below, from every particle at the present: this pass moves them there.
  for (std::size_t i = 0; i < n && !forceless_; ++i) {
    move_to_now(static_cast<std::int32_t>(i));
    const Vec3 F = p_.external_force[i];
    if (F.x == 0 && F.y == 0 && F.z == 0) continue;
    if (!finite(F)) report_bad_particle(i, f_[i].x, f_[i].v, "has a non-finite external force");
    f_[i].v += (0.5 * duration * body_[i].inv_mass) * F;
    kicked = true;
  }
  // A kick at the end of the step too (the same forces): no prediction outlives the step.
  partner_horizon_ = kicked ? now_ + duration : INFINITY;
  // The events found first, then queued all at once (a heap built in one pass, not N inserts).
  // The pair sweep takes every particle at the present.
  const bool all = kicked || !predictions_valid_;
  if (all) {
    for (std::size_t i = 0; i < n && forceless_; ++i) move_to_now(static_cast<std::int32_t>(i));
    find_all_events();
  }
  queue_.fill(n, now_, now_ + duration, [&](std::size_t i) {
    if (!all &&
        static_cast<std::uint32_t>(counters_.flow_steps) - event_[i].predicted_at >= kRefreshSteps)
      find_event(static_cast<std::int32_t>(i));
    return event_[i].time();
  });
  if (all) ++counters_.full_predictions;
  predictions_valid_ = true;
}

// The clock on to the end of the step, the second half kick and the state back to the caller:
// positions on the flights' straight lines, velocities of the particles that collided or were
// kicked (the others' are as the caller has them). With a wall missing, nothing is written
// back unless no particle has left.
void HardSphereSolver::finish_step(double duration) {
  const std::size_t n = p_.size();
  const bool open =
      !std::all_of(box_.walls.begin(), box_.walls.end(), [](const Wall& w) { return w.present; });
  for (std::size_t i = 0; i < n && open; ++i) {  // only through a missing wall
    const Vec3 x = position_at(i, step_start_ + duration);
    if (!box_.contains(x)) report_bad_particle(i, x, f_[i].v, "left the box", duration);
  }
  step_start_ += duration;
  now_ = step_start_;
  if (++steps_since_rebase_ >= kRebaseSteps) rebase();
  bool kicked = false;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 F = forceless_ ? Vec3{} : p_.external_force[i];  // the same forces as at the start
    if (F.x != 0 || F.y != 0 || F.z != 0) {
      move_to_now(static_cast<std::int32_t>(i));
      f_[i].v += (0.5 * duration * body_[i].inv_mass) * F;
      p_.velocity[i] = f_[i].v;
      kicked = true;
    }
    p_.position[i] = caller_position(i);
  }
  for (const std::int32_t i : step_touched_)
    p_.velocity[static_cast<std::size_t>(i)] = f_[static_cast<std::size_t>(i)].v;
  predictions_valid_ = !kicked;
  clock_.advance(duration);
  ++counters_.flow_steps;
}

// The clock back to zero at the present: every particle moved to it, every stored time shifted.
// Only between steps (the queue is empty then; partner_horizon_ is set anew by the next step).
void HardSphereSolver::rebase() {
  const double t0 = now_;
  for (std::size_t i = 0; i < f_.size(); ++i) {
    Flight& f = f_[i];
    f.x += (t0 - f.t) * f.v;
    f.t = 0;
    body_[i].last_collision -= t0;
    event_[i].face_time -= t0;
    event_[i].partner_time -= t0;
  }
  step_start_ = now_ = 0;
  steps_since_rebase_ = 0;
}

double HardSphereSolver::kinetic_energy() const {
  double e = 0;
  for (std::size_t i = 0; i < p_.size(); ++i)
    e += 0.5 * p_.mass[i] * norm2(p_.velocity[i]) + 0.5 / p_.inv_inertia[i] * norm2(p_.omega[i]);
  return e;
}

std::size_t HardSphereSolver::bytes_per_particle() const {
  if (p_.size() == 0) return 0;
  return ParticleState::bytes_per_particle() + sizeof(Flight) + sizeof(Event) + sizeof(Body) +
         2 * 16 + cells_.bytes() / p_.size();
}

}  // namespace sfb::dpm
