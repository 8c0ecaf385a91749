#pragma once
// Below this many particles the soft-sphere solver and its neighbour list run on one thread:
// a parallel region would cost more than it saves. Measured on 2 cores (the particle stage over
// 0.3 s): 600 beads of scenes/small_spout.toml take 1.6 s on two threads against 1.0 s on one;
// 2,000 beads of scenes/verification_umf.toml 6.0 s against 7.3 s. Internal to sfb_dpm_particles.
#include <cstddef>

namespace sfb::dpm::detail {

inline constexpr std::size_t kSoftSphereParallelMin = 1024;

}  // namespace sfb::dpm::detail
