#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "sfb/dpm/hard_flight.hpp"
#include "sfb/dpm/lanes4.hpp"

namespace sfb::dpm {
using lanes4::broadcast;
using lanes4::load;
using lanes4::store;
using lanes4::transpose;
using lanes4::v4d;

// Eq. 3.55 with r = x_a - x_b and v = v_a - v_b now, b = r.v and c = r^2 - sigma^2. A pair can
// meet before `best` only if approaching (b < 0) and |r + v best|^2 <= sigma^2, so
// c + 2 b best <= 0: a test that drops nearly all partners. It runs four partners at a time
// over up to 64 of them, without branches, and keeps b, c, v^2 and one bit per partner that
// passed. Only those bits are visited then, in list order, with the test again against the best
// so far, and get the root in the form free of cancellation s = c / (sqrt(b^2 - v^2 c) - b).
__attribute__((target_clones("avx512f", "avx2", "default"))) PartnerCollision
earliest_partner_collision(const Flight& a, const Flight* f, const std::int32_t* partners,
                           std::int32_t count, double now, double before) {
  constexpr std::int32_t kChunk = 64;  // partners per pass: one bit each in a word
  PartnerCollision best{-1, before};
  const v4d ax = broadcast(a.x.x), ay = broadcast(a.x.y), az = broadcast(a.x.z);
  const v4d avx = broadcast(a.v.x), avy = broadcast(a.v.y), avz = broadcast(a.v.z);
  alignas(32) double bs[kChunk], cs[kChunk], vvs[kChunk];
  for (std::int32_t k0 = 0; k0 < count; k0 += kChunk) {
    const std::int32_t n = std::min(count - k0, kChunk);
    const std::int32_t* j = partners + k0;
    std::uint64_t may_meet = 0;
    for (std::int32_t k = 0; k < n; k += 4) {
      v4d x, y, z, t, vx, vy, vz, r;
      transpose(load(&f[j[k]].x.x), load(&f[j[k + 1]].x.x), load(&f[j[k + 2]].x.x),
                load(&f[j[k + 3]].x.x), x, y, z, t);
      transpose(load(&f[j[k]].v.x), load(&f[j[k + 1]].v.x), load(&f[j[k + 2]].v.x),
                load(&f[j[k + 3]].v.x), vx, vy, vz, r);
      const v4d dt = now - t;  // the partners' positions now: their lazy moves (3.5.1)
      const v4d rx = ax - (x + dt * vx), ry = ay - (y + dt * vy), rz = az - (z + dt * vz);
      const v4d ux = avx - vx, uy = avy - vy, uz = avz - vz;
      const v4d b = rx * ux + ry * uy + rz * uz;
      const v4d sigma = a.r + r;
      const v4d c = rx * rx + ry * ry + rz * rz - sigma * sigma;
      store(bs + k, b);
      store(cs + k, c);
      store(vvs + k, ux * ux + uy * uy + uz * uz);
      may_meet |= std::uint64_t{lanes4::bits((c + 2 * b * best.s <= 0) & (b < 0))} << k;
    }
    for (; may_meet; may_meet &= may_meet - 1) {
      const int l = std::countr_zero(may_meet);
      const double b = bs[l], c = cs[l];
      if (c + 2 * b * best.s > 0) continue;
      double s = 0;  // touching or overlapping while approaching: now
      if (c > 0) {
        const double disc = b * b - vvs[l] * c;
        if (disc <= 0) continue;  // they pass
        s = c / (std::sqrt(disc) - b);
      }
      if (s < best.s) best = {j[l], s};
    }
  }
  return best;
}

}  // namespace sfb::dpm
