#pragma once
// The bed as a box of plane walls, each with its own material (thesis beds: front glass, back
// polycarbonate, sides aluminium). A particle outside the box is an error.
#include <array>

#include "sfb/dpm/vec3.hpp"

namespace sfb::dpm {

struct Wall {
  bool present = true;
  int material = 0;
};

struct BoxWalls {
  Vec3 lower{0, 0, 0}, upper{0.15, 0.015, 0.5};  // m
  // Order: x-, x+, y-, y+, z-, z+ (index = 2 axis + side).
  std::array<Wall, 6> walls{};
  static int index(int axis, int high) { return 2 * axis + high; }
  bool contains(Vec3 x) const {
    return x.x >= lower.x && x.x <= upper.x && x.y >= lower.y && x.y <= upper.y && x.z >= lower.z &&
           x.z <= upper.z;
  }
  // The same, for loops over every particle: six comparisons and no branch.
  bool contains_branch_free(Vec3 x) const {
    return (x.x >= lower.x) & (x.x <= upper.x) & (x.y >= lower.y) & (x.y <= upper.y) &
           (x.z >= lower.z) & (x.z <= upper.z);
  }
};

}  // namespace sfb::dpm
