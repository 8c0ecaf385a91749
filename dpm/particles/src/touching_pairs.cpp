#include "sfb/dpm/touching_pairs.hpp"

#include "sfb/dpm/lanes4.hpp"

namespace sfb::dpm {
using lanes4::load;
using lanes4::transpose;
using lanes4::v4d;
using lanes4::v4l;

// Four pairs at a time: the two spheres' records transposed into lanes, one comparison, and the
// results written out without branches (every slot is written, the counts advance by the test),
// since whether a pair touches goes either way.
__attribute__((target_clones("avx512f", "avx2", "default"))) std::int32_t find_touching_pairs(
    const SphereRecord* spheres, const std::int32_t* owner, const std::int32_t* neighbor,
    std::int32_t k0, std::int32_t k1, std::uint8_t* touching, std::int32_t* hits,
    std::int32_t* ended, std::int32_t* ended_count) {
  std::int32_t m = 0, e = 0;
  auto group = [&](std::int32_t k, const std::int32_t* a, const std::int32_t* b, int lanes)
      __attribute__((always_inline)) {
    v4d xa, ya, za, ra, xb, yb, zb, rb;
    transpose(load(&spheres[a[0]]), load(&spheres[a[1]]), load(&spheres[a[2]]),
              load(&spheres[a[3]]), xa, ya, za, ra);
    transpose(load(&spheres[b[0]]), load(&spheres[b[1]]), load(&spheres[b[2]]),
              load(&spheres[b[3]]), xb, yb, zb, rb);
    const v4d dx = xb - xa, dy = yb - ya, dz = zb - za;
    const v4d reach = ra + rb;
    const v4l touches = dx * dx + dy * dy + dz * dz < reach * reach;
    for (int l = 0; l < lanes; ++l) {
      const bool now = touches[l] != 0;
      const std::uint8_t before = touching[k + l];
      touching[k + l] = now;
      ended[e] = k + l;
      e += before > now;
      hits[m] = k + l;
      m += now;
    }
  };
  std::int32_t k = k0;
  for (; k + 4 <= k1; k += 4) group(k, owner + k, neighbor + k, 4);
  if (k < k1) {  // the last few, the lanes beyond them filled with the first pair
    std::int32_t a[4], b[4];
    for (int l = 0; l < 4; ++l) {
      a[l] = owner[k + l < k1 ? k + l : k];
      b[l] = neighbor[k + l < k1 ? k + l : k];
    }
    group(k, a, b, k1 - k);
  }
  *ended_count = e;
  return m;
}

}  // namespace sfb::dpm
