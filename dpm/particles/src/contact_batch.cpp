#include "contact_batch.hpp"

#include <cmath>
#include <cstddef>

#include "sfb/dpm/lanes4.hpp"

namespace sfb::dpm {

__attribute__((target_clones("avx512f", "avx2", "default"))) void evaluate_contacts(
    ContactBatch& b, const SpringDashpot* springs, double dt) {
#pragma GCC ivdep
  for (int c = 0; c < b.size; ++c) {
    const Vec3 d = b.d.get(c);
    const double dist = std::sqrt(norm2(d));
    const Vec3 n = (1.0 / dist) * d;                               // (3.29)
    const double delta = b.reach[c] - dist;                        // (3.37)
    const Vec3 v_ab = b.v_ab.get(c) + cross(b.r_omega.get(c), n);  // (3.30)
    ContactHistory h{b.shear.get(c), b.normal.get(c)};
    const ContactForce f =
        contact_force(springs[b.pair_class[c]], b.sqrt_m_ab[c], dt, delta, n, v_ab, h);
    b.force.set(c, f.normal + f.tangential);  // (3.34)
    b.n_cross_ft.set(c, cross(n, f.tangential));
    b.shear.set(c, h.shear);
    b.normal.set(c, h.normal);
    b.overlap[c] = delta;
  }
}

__attribute__((target_clones("avx512f", "avx2", "default"))) void gather_pairs(
    ContactBatch& b, const std::int32_t* pairs, int count, const PairSources& s) {
  using lanes4::load, lanes4::store, lanes4::transpose, lanes4::v4d;
  for (int g = 0; g < count; g += 4) {
    std::int32_t k[4], i[4], j[4];
    for (int l = 0; l < 4; ++l) {  // lanes past the end repeat the group's first pair
      k[l] = pairs[g + l < count ? g + l : g];
      i[l] = s.owner[k[l]];
      j[l] = s.neighbor[k[l]];
    }
    // The row `offset` bytes into each of the four records records[at[l]], transposed.
    auto rows = [](const auto* records, const std::int32_t* at, std::size_t offset, v4d& c0,
                   v4d& c1, v4d& c2, v4d& c3) __attribute__((always_inline)) {
      transpose(load(lanes4::at(records[at[0]], offset)), load(lanes4::at(records[at[1]], offset)),
                load(lanes4::at(records[at[2]], offset)), load(lanes4::at(records[at[3]], offset)),
                c0, c1, c2, c3);
    };
    constexpr std::size_t kVelocity = offsetof(MotionRecord, vx),
                          kSpin = offsetof(MotionRecord, wx);
    // A history is shear then normal (48 bytes): rows at the shear's x and at its z.
    constexpr std::size_t kShear = offsetof(ContactHistory, shear), kNormal = kShear + 16;
    // Field by field, so that few lanes are live at once (AVX2 has 16 registers).
    const int c = b.size + g;
    v4d xi, yi, zi, ri, xj, yj, zj, rj, unused;
    rows(s.spheres, i, 0, xi, yi, zi, ri);
    rows(s.spheres, j, 0, xj, yj, zj, rj);
    store(&b.d.x[c], xj - xi), store(&b.d.y[c], yj - yi), store(&b.d.z[c], zj - zi);
    store(&b.reach[c], ri + rj);
    rows(s.motion, i, kVelocity, xi, yi, zi, unused);
    rows(s.motion, j, kVelocity, xj, yj, zj, unused);
    store(&b.v_ab.x[c], xi - xj), store(&b.v_ab.y[c], yi - yj), store(&b.v_ab.z[c], zi - zj);
    rows(s.motion, i, kSpin, xi, yi, zi, unused);
    rows(s.motion, j, kSpin, xj, yj, zj, unused);
    store(&b.r_omega.x[c], xi + xj), store(&b.r_omega.y[c], yi + yj);
    store(&b.r_omega.z[c], zi + zj);
    rows(s.history, k, kShear, xi, yi, zi, unused);
    store(&b.shear.x[c], xi), store(&b.shear.y[c], yi), store(&b.shear.z[c], zi);
    rows(s.history, k, kNormal, unused, xi, yi, zi);  // (shear z, normal x, y, z)
    store(&b.normal.x[c], xi), store(&b.normal.y[c], yi), store(&b.normal.z[c], zi);
    for (int l = 0; l < 4; ++l) {
      b.a[c + l] = i[l], b.b[c + l] = j[l], b.history[c + l] = s.history + k[l];
      b.sqrt_m_ab[c + l] = s.sqrt_m_ab[k[l]];
      b.pair_class[c + l] = s.pair_class[k[l]];
    }
  }
  b.size += count;
}

}  // namespace sfb::dpm
