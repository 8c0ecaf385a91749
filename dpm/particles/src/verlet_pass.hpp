#pragma once
// The pass of velocity Verlet that opens a soft-sphere sub-step, four particles at a time.
#include <cstddef>

#include "sfb/dpm/box_walls.hpp"
#include "sfb/dpm/vec3.hpp"

namespace sfb::dpm {

struct VerletArrays {
  Vec3* position;
  Vec3* velocity;
  Vec3* omega;
  const Vec3* force;
  const Vec3* torque;
  const double* inv_mass;
  const double* inv_inertia;
  const Vec3* built;  // positions at the last neighbour-list build, or null
};

struct DriftResult {
  double max_d2 = 0;     // the largest squared displacement since `built`, m^2
  bool outside = false;  // a particle is outside the box (or not finite)
};

// For particles [begin, end): the previous sub-step's closing half kick if closing_kick != 0
// (v += closing_kick F / m, omega += closing_kick T / I), the opening half kick over dt / 2,
// and the drift x += dt v. Built for several instruction sets and picked at run time; with
// contraction off, each gives the bits of doing it one particle at a time.
DriftResult kick_and_drift_range(const VerletArrays& a, std::size_t begin, std::size_t end,
                                 double dt, double closing_kick, const BoxWalls& box);

}  // namespace sfb::dpm
