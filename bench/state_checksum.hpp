#pragma once
// A hash of the particle positions' bits: equal hashes mean bit-identical states (thread
// counts, instruction sets, before and after a change that should not alter results).
#include <cstdint>

#include "bits_hash.hpp"
#include "sfb/dpm/particle_state.hpp"

namespace sfb::bench {

inline std::uint64_t checksum(const sfb::dpm::ParticleState& p) {
  std::uint64_t h = kHashStart;
  for (const sfb::dpm::Vec3& x : p.position)
    for (double c : {x.x, x.y, x.z}) h = hash_bits(h, c);
  return h;
}

}  // namespace sfb::bench
