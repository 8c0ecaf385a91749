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
// meet before a bound T only if approaching (b < 0) and |r + v T|^2 <= sigma^2, so
// c + 2 b T <= 0: a test that drops nearly all partners. It runs four partners at a time over up
// to 64 of them, without branches, and keeps b, c, v^2 and one bit per partner that passed
// (`Terms`). Only those bits are visited then, in list order, with the test again against the
// bound as it stands, and get the root in the form free of cancellation
// s = c / (sqrt(b^2 - v^2 c) - b).
namespace {

constexpr std::int32_t kChunk = 64;  // partners per pass: one bit each in a word

struct alignas(32) Terms {
  double b[kChunk], c[kChunk], vv[kChunk];
  std::uint64_t may_meet = 0;
};

// Terms of a with f[j[0 .. n)] (n <= kChunk, a multiple of 4); `bound(k)` is the bound of the
// four partners j[k .. k + 4) as a vector.
template <class Bound>
[[gnu::always_inline]] inline void pair_terms(const Flight& a, const Flight* f,
                                              const std::int32_t* j, std::int32_t n, double now,
                                              Bound&& bound, Terms& out) {
  const v4d ax = broadcast(a.x.x), ay = broadcast(a.x.y), az = broadcast(a.x.z);
  const v4d avx = broadcast(a.v.x), avy = broadcast(a.v.y), avz = broadcast(a.v.z);
  out.may_meet = 0;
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
    store(out.b + k, b);
    store(out.c + k, c);
    store(out.vv + k, ux * ux + uy * uy + uz * uz);
    out.may_meet |= std::uint64_t{lanes4::bits((c + 2 * b * bound(k) <= 0) & (b < 0))} << k;
  }
}

// The pair time of lane l if it comes before `bound`, else a value >= bound (touching or
// overlapping while approaching: 0).
[[gnu::always_inline]] inline double pair_time(const Terms& t, int l, double bound) {
  const double b = t.b[l], c = t.c[l];
  if (c + 2 * b * bound > 0) return bound;
  if (!(c > 0)) return 0;
  const double disc = b * b - t.vv[l] * c;
  return disc > 0 ? c / (std::sqrt(disc) - b) : bound;  // disc <= 0: they pass
}

}  // namespace

__attribute__((target_clones("avx512f", "avx2", "default"))) PartnerCollision
earliest_partner_collision(const Flight& a, const Flight* f, const std::int32_t* partners,
                           std::int32_t count, double now, double before) {
  PartnerCollision best{-1, before};
  Terms terms;
  for (std::int32_t k0 = 0; k0 < count; k0 += kChunk) {
    const std::int32_t* j = partners + k0;
    pair_terms(
        a, f, j, std::min(count - k0, kChunk), now, [&](std::int32_t) { return broadcast(best.s); },
        terms);
    for (std::uint64_t m = terms.may_meet; m; m &= m - 1) {
      const int l = std::countr_zero(m);
      const double s = pair_time(terms, l, best.s);
      if (s < best.s) best = {j[l], s};
    }
  }
  return best;
}

__attribute__((target_clones("avx512f", "avx2", "default"))) void lower_pair_collisions(
    const Flight& a, std::int32_t self, const Flight* f, const std::int32_t* partners,
    std::int32_t count, double now, double* best, std::int32_t* with) {
  Terms terms;
  for (std::int32_t k0 = 0; k0 < count; k0 += kChunk) {
    const std::int32_t* j = partners + k0;
    auto bound = [&](std::int32_t k) {  // the later of the two particles' best times
      const v4d mine = broadcast(best[self]);
      const v4d theirs = {best[j[k]], best[j[k + 1]], best[j[k + 2]], best[j[k + 3]]};
      return mine > theirs ? mine : theirs;
    };
    pair_terms(a, f, j, std::min(count - k0, kChunk), now, bound, terms);
    for (std::uint64_t m = terms.may_meet; m; m &= m - 1) {
      const int l = std::countr_zero(m);
      const std::int32_t other = j[l];
      const double s = pair_time(terms, l, std::max(best[self], best[other]));
      // Each side with its own test, as earliest_partner_collision makes it: the same bits.
      const double c = terms.c[l], b2 = 2 * terms.b[l];
      if (s < best[self] && !(c + b2 * best[self] > 0)) best[self] = s, with[self] = other;
      if (s < best[other] && !(c + b2 * best[other] > 0)) best[other] = s, with[other] = self;
    }
  }
}

}  // namespace sfb::dpm
