#pragma once
// A hash of the particle positions' bits: equal hashes mean bit-identical states (thread
// counts, instruction sets, before and after a change that should not alter results).
#include <cstdint>
#include <cstring>

#include "sfb/dpm/particle_state.hpp"

namespace sfb::bench {

inline std::uint64_t checksum(const sfb::dpm::ParticleState& p) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the coordinates' bits
  for (const sfb::dpm::Vec3& x : p.position)
    for (double c : {x.x, x.y, x.z}) {
      std::uint64_t bits;
      std::memcpy(&bits, &c, sizeof bits);
      h = (h ^ bits) * 1099511628211ull;
    }
  return h;
}

}  // namespace sfb::bench
