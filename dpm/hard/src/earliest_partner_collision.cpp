#include <cmath>
#include <cstddef>

#include "sfb/dpm/hard_flight.hpp"
#include "sfb/dpm/lanes4.hpp"

namespace sfb::dpm {
using lanes4::at;
using lanes4::broadcast;
using lanes4::load;
using lanes4::transpose;
using lanes4::v4d;
using lanes4::v4l;

// Eq. 3.55 with r = x_a - x_b and v = v_a - v_b now, b = r.v and c = r^2 - sigma^2. A pair can
// meet before `best` only if approaching (b < 0) and |r + v best|^2 <= sigma^2, so
// c + 2 b best <= 0: a test made for four partners at once that drops nearly all of them; the
// few left get the root, in the form free of cancellation s = c / (sqrt(b^2 - v^2 c) - b), one
// at a time and in list order. A group short of four is filled with `self` (r = v = 0: b = 0).
__attribute__((target_clones("avx512f", "avx2", "default"))) PartnerCollision
earliest_partner_collision(const Flight& a, std::int32_t self, const Flight* f,
                           const std::int32_t* partners, std::int32_t count, double now,
                           double before) {
  PartnerCollision best{-1, before};
  const v4d ax = broadcast(a.x.x), ay = broadcast(a.x.y), az = broadcast(a.x.z);
  const v4d avx = broadcast(a.v.x), avy = broadcast(a.v.y), avz = broadcast(a.v.z);
  auto group = [&](const std::int32_t* j) __attribute__((always_inline)) {
    v4d x, y, z, t, vx, vy, vz, r;
    transpose(load(&f[j[0]].x.x), load(&f[j[1]].x.x), load(&f[j[2]].x.x), load(&f[j[3]].x.x), x, y,
              z, t);
    transpose(load(&f[j[0]].v.x), load(&f[j[1]].v.x), load(&f[j[2]].v.x), load(&f[j[3]].v.x), vx,
              vy, vz, r);
    const v4d dt = now - t;  // the partners' positions now: their lazy moves (3.5.1)
    const v4d rx = ax - (x + dt * vx), ry = ay - (y + dt * vy), rz = az - (z + dt * vz);
    const v4d ux = avx - vx, uy = avy - vy, uz = avz - vz;
    const v4d b = rx * ux + ry * uy + rz * uz;
    const v4d sigma = a.r + r;
    const v4d c = rx * rx + ry * ry + rz * rz - sigma * sigma;
    const v4l may_meet = (c + 2 * b * best.s <= 0) & (b < 0);
    if (!lanes4::any(may_meet)) return;
    for (int l = 0; l < 4; ++l) {  // the test again against the best so far, as one at a time
      if (!may_meet[l] || c[l] + 2 * b[l] * best.s > 0) continue;
      double s = 0;  // touching or overlapping while approaching: now
      if (c[l] > 0) {
        const double disc = b[l] * b[l] - (ux[l] * ux[l] + uy[l] * uy[l] + uz[l] * uz[l]) * c[l];
        if (disc <= 0) continue;  // they pass
        s = c[l] / (std::sqrt(disc) - b[l]);
      }
      if (s < best.s) best = {j[l], s};
    }
  };
  std::int32_t k = 0;
  for (; k + 4 <= count; k += 4) group(partners + k);
  if (k < count) {
    std::int32_t last[4] = {self, self, self, self};
    for (int l = 0; k + l < count; ++l) last[l] = partners[k + l];
    group(last);
  }
  return best;
}

}  // namespace sfb::dpm
