#pragma once
// Which listed pairs touch, four pairs at a time: the first half of the soft-sphere force loop.
#include <cstdint>

#include "sfb/dpm/particle_records.hpp"

namespace sfb::dpm {

// For the pairs k in [k0, k1) of spheres owner[k] and neighbor[k]: touching[k] = 1 if
// |x_j - x_i| < r_i + r_j (as norm2(x_j - x_i) < (r_i + r_j)^2, the same bits), else 0; the
// touching k are written to hits, the k that touched before and no longer do to ended (room
// for k1 - k0 each). Returns the number of hits; *ended_count gets the number ended. Built for
// several instruction sets and picked at run time; each gives the same result.
std::int32_t find_touching_pairs(const SphereRecord* spheres, const std::int32_t* owner,
                                 const std::int32_t* neighbor, std::int32_t k0, std::int32_t k1,
                                 std::uint8_t* touching, std::int32_t* hits, std::int32_t* ended,
                                 std::int32_t* ended_count);

}  // namespace sfb::dpm
