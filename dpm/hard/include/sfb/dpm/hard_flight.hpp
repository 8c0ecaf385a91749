#pragma once
// A hard sphere's straight-line flight between events (thesis 3.5.1) and the pair collision
// times of eq. 3.55 evaluated against a whole neighbour list at once.
#include <cstdint>

#include "sfb/dpm/vec3.hpp"

namespace sfb::dpm {

// What a pair prediction reads, in one 64-byte line: the position at time t (the "time
// already moved" of 3.5.1), the velocity and the radius.
struct alignas(64) Flight {  // aligned, so that it is one line and not two
  Vec3 x;
  double t;
  Vec3 v;
  double r;
};

// The earliest collision (eq. 3.55) of sphere `a` (position at `now`, velocity, radius) with one
// of f[partners[0 .. count)] that comes before `before` (s from now): the partner's slot, or -1
// if none does, and the time. `count` is a multiple of 4: pad the list with a's own slot (its
// relative position and velocity are 0: never a partner). A pair touching or overlapping while
// approaching meets now (s = 0). Ties go to the partner listed first. Built for several instruction
// sets and picked at run time; with contraction off, each gives the same bits.
struct PartnerCollision {
  std::int32_t with;
  double s;
};
PartnerCollision earliest_partner_collision(const Flight& a, const Flight* f,
                                            const std::int32_t* partners, std::int32_t count,
                                            double now, double before);

// Each pair of sphere `a` (slot `self`, position at `now`) and one of f[partners[0 .. count)],
// once for both: a collision (3.55) before best[self] lowers best[self] to its time and sets
// with[self] to the partner, and one before best[partner] does the same for the partner. Both
// arrays are indexed by slot. `count` is a multiple of 4, padded with `self`; ties go to the pair
// seen first. Each side is tested as earliest_partner_collision tests it, so sweeping all pairs
// this way gives each particle the same bits as predicting it alone (at a common time).
void lower_pair_collisions(const Flight& a, std::int32_t self, const Flight* f,
                           const std::int32_t* partners, std::int32_t count, double now,
                           double* best, std::int32_t* with);

}  // namespace sfb::dpm
