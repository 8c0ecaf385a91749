#pragma once
// Per-particle records the soft-sphere force loop fills once a sub-step and its kernels load by
// index: each a whole number of aligned 32-byte rows, so that four of them transpose into SIMD
// lanes (lanes4.hpp).
namespace sfb::dpm {

struct alignas(32) SphereRecord {  // centre and radius
  double x, y, z, r;
};

struct alignas(64) MotionRecord {  // velocity and r omega (3.30), each padded to a row
  double vx, vy, vz, unused_v;
  double wx, wy, wz, unused_w;
};

}  // namespace sfb::dpm
