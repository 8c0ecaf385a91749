#include "contact_batch.hpp"

#include <cmath>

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

}  // namespace sfb::dpm
