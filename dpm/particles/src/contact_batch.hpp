#pragma once
// Touching pairs gathered into structure-of-arrays form, so that the spring–dashpot of
// soft_contact.hpp runs over several contacts per SIMD instruction. The pair loop is most of a
// DEM step, and one contact as scalar code is ~300 instructions.
#include <cstdint>

#include "sfb/dpm/particle_records.hpp"
#include "sfb/dpm/soft_contact.hpp"

namespace sfb::dpm {

struct ContactBatch {
  static constexpr int kCapacity = 64;
  struct Lanes3 {
    alignas(64) double x[kCapacity], y[kCapacity], z[kCapacity];
    Vec3 get(int c) const { return {x[c], y[c], z[c]}; }
    void set(int c, Vec3 v) { x[c] = v.x, y[c] = v.y, z[c] = v.z; }
  };
  int size = 0;
  // Inputs: the centre-to-centre vector a -> b, v_a - v_b, r_a w_a + r_b w_b, the history
  // (updated in place), r_a + r_b, sqrt(m_ab) and the contact class.
  Lanes3 d, v_ab, r_omega, shear, normal;
  alignas(64) double reach[kCapacity], sqrt_m_ab[kCapacity];
  alignas(64) std::int32_t pair_class[kCapacity];
  // Outputs: the force on a (3.34), n x f_t for the torques (3.35), the overlap (3.37).
  Lanes3 force, n_cross_ft;
  alignas(64) double overlap[kCapacity];
  // The pair: particle a and particle b, or wall -1 - b, and where its history is kept.
  std::int32_t a[kCapacity], b[kCapacity];
  ContactHistory* history[kCapacity];
};

// The contact forces of every pair in the batch over a step of dt (soft_contact.hpp). Built for
// several instruction sets and picked at run time; with contraction off, each gives the same
// bits.
void evaluate_contacts(ContactBatch& batch, const SpringDashpot* springs, double dt);

// Where a neighbour list's pairs find their data, for gather_pairs.
struct PairSources {
  const SphereRecord* spheres;
  const MotionRecord* motion;
  const std::int32_t* owner;  // pair k is (owner[k], neighbor[k])
  const std::int32_t* neighbor;
  ContactHistory* history;
  const double* sqrt_m_ab;
  const std::int32_t* pair_class;
};

// Appends the listed pairs pairs[0 .. count) to the batch at b.size, four at a time (the
// records of four pairs transposed into lanes); the batch needs room for count rounded up to
// four. The same values as filling it one pair at a time.
void gather_pairs(ContactBatch& batch, const std::int32_t* pairs, int count,
                  const PairSources& sources);

}  // namespace sfb::dpm
