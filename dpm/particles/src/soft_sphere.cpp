#include "sfb/dpm/soft_sphere.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sfb/core/error.hpp"

namespace sfb::dpm {
namespace {

// Fewer particles than this run on one thread: a parallel region would cost more than it saves.
constexpr std::size_t kParallelThreshold = 4096;

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

SoftSphereSolver::SoftSphereSolver(ParticleState& particles, const BoxWalls& box,
                                   const ContactTable& table, std::vector<int> species_material,
                                   const SoftSphereSettings& settings)
    : p_(particles),
      box_(box),
      table_(table),
      species_material_(std::move(species_material)),
      settings_(settings),
      neighbors_(settings.skin) {
  const int ns = static_cast<int>(species_material_.size());
  species_class_.resize(static_cast<std::size_t>(ns * ns));
  for (int a = 0; a < ns; ++a)
    for (int b = 0; b < ns; ++b)
      species_class_[static_cast<std::size_t>(a * ns + b)] =
          table_.index(species_material_[static_cast<std::size_t>(a)],
                       species_material_[static_cast<std::size_t>(b)]);
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (p_.species[i] < 0 || p_.species[i] >= ns)
      throw InputError("", "particle " + std::to_string(p_.id[i]), "species out of range");
    if (!box_.contains(p_.position[i]))
      throw InputError("", "particle " + std::to_string(p_.id[i]), "starts outside the box");
  }

  // Shortest contact (eq. 3.51): the lightest pair of each class, walls with m_ab = m_a.
  t_contact_ = INFINITY;
  std::vector<double> lightest(static_cast<std::size_t>(ns), INFINITY);
  for (std::size_t i = 0; i < p_.size(); ++i)
    lightest[static_cast<std::size_t>(p_.species[i])] =
        std::min(lightest[static_cast<std::size_t>(p_.species[i])], p_.mass[i]);
  for (int a = 0; a < ns; ++a) {
    const double ma = lightest[static_cast<std::size_t>(a)];
    if (!std::isfinite(ma)) continue;
    for (int b = 0; b < ns; ++b) {
      const double mb = lightest[static_cast<std::size_t>(b)];
      if (!std::isfinite(mb)) continue;
      const SpringDashpot& s = table_.spring(species_class_[static_cast<std::size_t>(a * ns + b)]);
      t_contact_ = std::min(t_contact_, s.contact_time_per_sqrt_m * std::sqrt(ma * mb / (ma + mb)));
    }
    for (const Wall& w : box_.walls) {
      if (!w.present) continue;
      const SpringDashpot& s =
          table_.spring(species_material_[static_cast<std::size_t>(a)], w.material);
      t_contact_ = std::min(t_contact_, s.contact_time_per_sqrt_m * std::sqrt(ma));
    }
  }
  if (!std::isfinite(t_contact_)) t_contact_ = 1.0;  // no particles: nothing to resolve
  if (settings_.time_step > 0) {
    dt_ = settings_.time_step;
    if (dt_ > t_contact_ / kMinStepsPerContact)
      throw InputError("", "soft-sphere time step",
                       "dt_soft = " + fmt("%.3g", dt_) + " s resolves the contact time " +
                           fmt("%.3g", t_contact_) + " s (eq. 3.51) in only " +
                           fmt("%.1f", t_contact_ / dt_) + " steps; at least " +
                           std::to_string(kMinStepsPerContact) + " are needed: use dt_soft <= " +
                           fmt("%.3g", t_contact_ / kMinStepsPerContact) + " s or a softer spring");
  } else {
    if (settings_.steps_per_contact < kMinStepsPerContact)
      throw InputError("", "steps_per_contact",
                       "expected at least " + std::to_string(kMinStepsPerContact) + ", found " +
                           std::to_string(settings_.steps_per_contact));
    dt_ = t_contact_ / settings_.steps_per_contact;
  }
  wall_history_.assign(6 * p_.size(), {});
  set_gravity_forces();
}

std::string SoftSphereSolver::describe() const {
  return "soft spheres: " + std::to_string(p_.size()) +
         " particles, k_n = " + fmt("%.3g", table_.k_n()) + " N/m, contact time " +
         fmt("%.4g", t_contact_) + " s (eq. 3.51), dt_soft = " + fmt("%.4g", dt_) + " s (" +
         fmt("%.1f", t_contact_ / dt_) + " steps per contact), skin " +
         fmt("%.3g", settings_.skin) + " m";
}

void SoftSphereSolver::set_gravity_forces() {
  for (std::size_t i = 0; i < p_.size(); ++i) p_.external_force[i] = p_.mass[i] * settings_.gravity;
  forces_valid_ = false;
}

// First half of a velocity-Verlet step: half kick and drift of every particle; returns the
// largest squared displacement since the last neighbour-list build and flags particles
// that left the box.
double SoftSphereSolver::kick_and_drift(double dt) {
  const std::size_t n = p_.size();
  const Vec3* built = neighbors_.built_positions();
  const bool have_built = neighbors_.built_for(n);
  double max_d2 = 0;
  std::int64_t outside = 0;
#pragma omp parallel for schedule(static) reduction(max : max_d2) reduction(+ : outside) \
    if (n >= kParallelThreshold)
  for (std::size_t i = 0; i < n; ++i) {
    p_.velocity[i] += (0.5 * dt * p_.inv_mass[i]) * p_.force[i];
    p_.omega[i] += (0.5 * dt * p_.inv_inertia[i]) * p_.torque[i];
    p_.position[i] += dt * p_.velocity[i];
    if (have_built) max_d2 = std::max(max_d2, norm2(p_.position[i] - built[i]));
    if (!box_.contains(p_.position[i])) ++outside;
  }
  if (outside > 0) report_outside();
  return have_built ? max_d2 : INFINITY;
}

void SoftSphereSolver::report_outside() const {
  std::size_t worst = p_.size();
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (!box_.contains(p_.position[i]) && (worst == p_.size() || p_.id[i] < p_.id[worst]))
      worst = i;
  }
  const Vec3 x = p_.position[worst], v = p_.velocity[worst];
  const bool finite = std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z);
  throw RuntimeError("soft spheres, step " + std::to_string(counters_.steps) + ": particle " +
                     std::to_string(p_.id[worst]) +
                     (finite ? " left the box at (" : " has a non-finite position (") +
                     fmt("%.6g", x.x) + ", " + fmt("%.6g", x.y) + ", " + fmt("%.6g", x.z) +
                     ") m with velocity (" + fmt("%.4g", v.x) + ", " + fmt("%.4g", v.y) + ", " +
                     fmt("%.4g", v.z) + ") m/s; the time step or the forces are too large");
}

void SoftSphereSolver::rebuild_neighbors() {
  neighbors_.rebuild(p_, box_, wall_history_, species_class_,
                     static_cast<int>(species_material_.size()));
  radius_at_build_ = p_.radius;
  growth_ = 0;
  slab_worst_.assign(neighbors_.slabs(), {});
  slab_contacts_.assign(neighbors_.slabs(), 0);
}

// Contact forces over a sub-step of dt — walls first, then the pairs slab by slab — and the
// closing half kick of `half_kick` seconds, in one parallel region.
void SoftSphereSolver::forces_and_kick(double dt, double half_kick) {
  const std::size_t n = p_.size();
  NeighborList& nl = neighbors_;
  const std::size_t slabs = nl.slabs();
  Vec3* force = p_.force.data();
  Vec3* torque = p_.torque.data();
  const Vec3* x = p_.position.data();
  const Vec3* v = p_.velocity.data();
  const Vec3* w = p_.omega.data();
  const double* r = p_.radius.data();
  r_omega_.resize(n);
  Vec3* rw = r_omega_.data();
  const double max_frac = settings_.max_overlap_fraction;
  const SpringDashpot* springs = &table_.spring(0);
  std::int64_t wall_overlaps = 0;

#pragma omp parallel if (n >= kParallelThreshold)
  {
    // Walls: each particle with its own walls, independent of every other particle. Only the
    // nearer wall of each axis can touch a particle narrower than the box.
#pragma omp for schedule(static) reduction(+ : wall_overlaps)
    for (std::size_t i = 0; i < n; ++i) {
      rw[i] = r[i] * w[i];  // r omega, used by every contact of i (3.30)
      Vec3 f = p_.external_force[i], t{};
      const int mat = species_material_[static_cast<std::size_t>(p_.species[i])];
      ContactHistory* hist = &wall_history_[6 * i];
      for (int axis = 0; axis < 3; ++axis) {
        const double lo = x[i][axis] - box_.lower[axis], hi = box_.upper[axis] - x[i][axis];
        const int near = lo <= hi ? 0 : 1;
        const double gap = near ? hi : lo;
        const int wi = 2 * axis + near;
        ContactHistory& h = hist[wi];
        ContactHistory& far = hist[2 * axis + 1 - near];
        if (norm2(far.normal) > 0) far = {};
        const Wall& wall = box_.walls[static_cast<std::size_t>(wi)];
        const double delta = r[i] - gap;
        if (delta <= 0 || !wall.present) {
          if (norm2(h.normal) > 0) h = {};
          continue;
        }
        if (delta > max_frac * r[i]) ++wall_overlaps;
        Vec3 nrm{};
        nrm[axis] = near ? 1.0 : -1.0;               // from the particle towards the wall
        const Vec3 v_ab = v[i] + cross(rw[i], nrm);  // (3.30)
        const ContactForce c = contact_force(springs[table_.index(mat, wall.material)],
                                             std::sqrt(p_.mass[i]), dt, delta, nrm, v_ab, h);
        f += c.normal + c.tangential;
        t += r[i] * cross(nrm, c.tangential);  // (3.35)
      }
      force[i] = f;
      torque[i] = t;
    }

    // Pairs: even slabs, then odd slabs (neighbor_list.hpp: race-free, and every particle's
    // sum runs in the same order whatever the thread count).
    for (std::size_t parity = 0; parity < 2; ++parity) {
#pragma omp for schedule(dynamic, 1)
      for (std::size_t s = parity; s < slabs; s += 2) {
        WorstOverlap worst;
        int contacts = 0;
        for (auto i = nl.slab_start(s); i < nl.slab_start(s + 1); ++i) {
          const auto ui = static_cast<std::size_t>(i);
          // i's state in registers; its sums are written once, after its row.
          const Vec3 xi = x[i], vi = v[i], rwi = rw[i];
          const double ri = r[i];
          Vec3 fi{}, ti{};
          for (auto k = nl.row_start(ui); k < nl.row_start(ui + 1); ++k) {
            const auto uk = static_cast<std::size_t>(k);
            const std::int32_t j = nl.neighbor(uk);
            const Vec3 d = x[j] - xi;
            const double reach = ri + r[j];
            const double d2 = norm2(d);
            ContactHistory& h = nl.history(uk);
            if (d2 >= reach * reach) {
              if (norm2(h.normal) > 0) h = {};
              continue;
            }
            ++contacts;
            const double dist = std::sqrt(d2);
            const Vec3 nrm = (1.0 / dist) * d;  // (3.29)
            const double delta = reach - dist;  // (3.37)
            if (delta > max_frac * std::min(ri, r[j])) {
              const double frac = delta / std::min(ri, r[j]);
              if (frac > worst.fraction) worst = {frac, i, j};
            }
            const Vec3 v_ab = (vi - v[j]) + cross(rwi + rw[j], nrm);  // (3.30)
            const ContactForce c = contact_force(springs[nl.pair_class(uk)], nl.sqrt_m_ab(uk), dt,
                                                 delta, nrm, v_ab, h);
            const Vec3 total = c.normal + c.tangential;  // (3.34)
            const Vec3 nxt = cross(nrm, c.tangential);   // (3.35)
            fi += total;
            ti += ri * nxt;
            force[j] -= total;
            torque[j] += r[j] * nxt;
          }
          force[i] += fi;
          torque[i] += ti;
        }
        slab_worst_[s] = worst;
        slab_contacts_[s] = contacts;
      }
    }

#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      p_.velocity[i] += (half_kick * p_.inv_mass[i]) * force[i];
      p_.omega[i] += (half_kick * p_.inv_inertia[i]) * torque[i];
    }
  }

  last_contacts_ = 0;
  WorstOverlap worst;
  for (std::size_t s = 0; s < slabs; ++s) {
    last_contacts_ += slab_contacts_[s];
    if (slab_worst_[s].fraction > worst.fraction) worst = slab_worst_[s];
  }
  counters_.pair_evaluations += nl.pairs();
  if (worst.fraction > max_frac) {
    const auto a = static_cast<std::size_t>(worst.a), b = static_cast<std::size_t>(worst.b);
    throw RuntimeError("soft spheres, step " + std::to_string(counters_.steps) + ": particles " +
                       std::to_string(p_.id[a]) + " and " + std::to_string(p_.id[b]) +
                       " overlap by " + fmt("%.3g", 100 * worst.fraction) +
                       " % of the smaller radius (limit " + fmt("%.3g", 100 * max_frac) +
                       " %) at (" + fmt("%.5g", x[a].x) + ", " + fmt("%.5g", x[a].y) + ", " +
                       fmt("%.5g", x[a].z) +
                       ") m: the spring is too soft for the impact velocities (raise k_n) or "
                       "the time step too large");
  }
  if (wall_overlaps > 0) {
    std::size_t a = n;
    int wall = -1;
    for (std::size_t i = 0; i < n && a == n; ++i)
      for (int wi = 0; wi < 6; ++wi) {
        const int axis = wi / 2;
        const double gap = wi % 2 ? box_.upper[axis] - x[i][axis] : x[i][axis] - box_.lower[axis];
        if (box_.walls[static_cast<std::size_t>(wi)].present && r[i] - gap > max_frac * r[i]) {
          a = i;
          wall = wi;
          break;
        }
      }
    throw RuntimeError("soft spheres, step " + std::to_string(counters_.steps) + ": particle " +
                       std::to_string(p_.id[a]) + " overlaps wall " + std::to_string(wall) +
                       " (x-, x+, y-, y+, z-, z+ = 0..5) by more than " +
                       fmt("%.3g", 100 * max_frac) + " % of its radius");
  }
}

void SoftSphereSolver::restore(Snapshot s) {
  neighbors_.restore(std::move(s.neighbors));
  wall_history_ = std::move(s.wall_history);
  counters_ = s.counters;
  forces_valid_ = s.forces_valid;
  radius_at_build_ = std::move(s.radius_at_build);
  growth_ = 0;
  slab_worst_.assign(neighbors_.slabs(), {});
  slab_contacts_.assign(neighbors_.slabs(), 0);
}

void SoftSphereSolver::step() {
  const bool pairs = settings_.pair_contacts;
  if (!forces_valid_) {
    if (pairs && !neighbors_.built_for(p_.size())) rebuild_neighbors();
    forces_and_kick(0.0, 0.0);
    forces_valid_ = true;
  }
  const double max_d2 = kick_and_drift(dt_);
  // Two spheres that each moved d closer and grew by g still touch no unlisted partner while
  // 2 (d + g) <= skin.
  if (pairs && std::sqrt(max_d2) + growth_ > 0.5 * neighbors_.skin()) rebuild_neighbors();
  forces_and_kick(dt_, 0.5 * dt_);
  ++counters_.steps;
  counters_.rebuilds = neighbors_.rebuilds();
}

void SoftSphereSolver::advance(double duration) {
  const auto steps = static_cast<std::int64_t>(std::ceil(duration / dt_ - 1e-9));
  const double saved = dt_;
  dt_ = duration / static_cast<double>(std::max<std::int64_t>(steps, 1));  // fits the flow step
  // Particles may have grown since the list was built (droplets, granulation): the growth
  // eats into the skin.
  if (radius_at_build_.size() == p_.size())
    for (std::size_t i = 0; i < p_.size(); ++i)
      growth_ = std::max(growth_, p_.radius[i] - radius_at_build_[i]);
  for (std::int64_t s = 0; s < steps; ++s) step();
  dt_ = saved;
}

double SoftSphereSolver::kinetic_energy() const {
  double e = 0;
  for (std::size_t i = 0; i < p_.size(); ++i)
    e += 0.5 * p_.mass[i] * norm2(p_.velocity[i]) + 0.5 / p_.inv_inertia[i] * norm2(p_.omega[i]);
  return e;
}

double SoftSphereSolver::spring_energy() const {
  double e = 0;
  const NeighborList& nl = neighbors_;
  const bool listed = nl.built_for(p_.size());  // before the first step there is no list
  for (std::size_t i = 0; i < p_.size(); ++i) {
    for (auto k = listed ? nl.row_start(i) : 0; listed && k < nl.row_start(i + 1); ++k) {
      const auto uk = static_cast<std::size_t>(k);
      const auto j = static_cast<std::size_t>(nl.neighbor(uk));
      const double delta = p_.radius[i] + p_.radius[j] - norm(p_.position[j] - p_.position[i]);
      if (delta <= 0) continue;
      const SpringDashpot& s = table_.spring(nl.pair_class(uk));
      e += 0.5 * s.k_n * delta * delta + 0.5 * s.k_t * norm2(neighbors_.history_at(uk).shear);
    }
    const int mat = species_material_[static_cast<std::size_t>(p_.species[i])];
    for (int wi = 0; wi < 6; ++wi) {
      const Wall& wall = box_.walls[static_cast<std::size_t>(wi)];
      const int axis = wi / 2;
      const double gap = wi % 2 ? box_.upper[axis] - p_.position[i][axis]
                                : p_.position[i][axis] - box_.lower[axis];
      const double delta = p_.radius[i] - gap;
      if (!wall.present || delta <= 0) continue;
      const SpringDashpot& s = table_.spring(mat, wall.material);
      e += 0.5 * s.k_n * delta * delta + 0.5 * s.k_t * norm2(wall_history_[6 * i + wi].shear);
    }
  }
  return e;
}

int SoftSphereSolver::contacts() const {
  return last_contacts_;
}

std::size_t SoftSphereSolver::bytes_per_particle() const {
  if (p_.size() == 0) return 0;
  return ParticleState::bytes_per_particle() + 6 * sizeof(ContactHistory) +
         neighbors_.bytes() / p_.size();
}

}  // namespace sfb::dpm
