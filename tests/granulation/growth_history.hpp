#pragma once
// A constructed dpm-run result with droplets, for the analytics tests: three particles over
// nine frames 2 ms apart (500 Hz), volumes and positions given below, and two frames of
// droplet observables from a hand-made DropletSnapshot.
//   particle 0: V = 10 Vu throughout, at (2.5, 5, 2.5) mm: no growth.
//   particle 1: V = 10 Vu until frame 2, 10.15 at frame 3, 10.3 from frame 4; at x = 7.5 mm,
//               z = 10.5 + f mm: all its growth, 0.3 Vu, in the 4 ms period of frames 2-4.
//   particle 2: V = 12 + 0.01 f Vu, at (12.5, 5, 2.5) mm: 0.02 Vu every 4 ms.
// Vu = 1e-9 m3. Box 15 x 10 x 30 mm from the origin. Droplets injected over x 5-10 mm.
#include <cmath>
#include <cstdint>
#include <string>

namespace sfb::test {

inline constexpr double kVu = 1e-9;
inline constexpr int kHistoryFrames = 9;
inline constexpr double kHistoryInterval = 0.002;

inline double history_volume(int particle, int frame) {
  if (particle == 0) return 10 * kVu;
  if (particle == 1) return (frame <= 2 ? 10 : frame == 3 ? 10.15 : 10.3) * kVu;
  return (12 + 0.01 * frame) * kVu;
}
inline double radius_of(double volume) {
  return std::cbrt(3 * volume / (4 * M_PI));
}
inline double history_x(int particle) {
  return particle == 0 ? 2.5e-3 : particle == 1 ? 7.5e-3 : 12.5e-3;
}
inline double history_z(int particle, int frame) {
  return particle == 1 ? 10.5e-3 + 1e-3 * frame : 2.5e-3;
}

// Droplet observables of the last frame (see growth_history.cpp).
inline constexpr std::int64_t kInjected = 100, kAbsorbed = 60, kPending = 5, kRemoved = 20;

// Writes the file (committed through OutputFile); `with_droplets` = false leaves out
// /observables/droplets.
void write_growth_history(const std::string& path, bool with_droplets = true);

}  // namespace sfb::test
