#include "verlet_pass.hpp"

#include <algorithm>

#include "sfb/dpm/lanes4.hpp"

namespace sfb::dpm {
namespace {

using lanes4::load, lanes4::store, lanes4::v4d, lanes4::v4l;
static_assert(sizeof(Vec3) == 3 * sizeof(double), "four Vec3s are three rows of four doubles");

// The Vec3s of four particles as three rows of lanes: (x0 y0 z0 x1) (y1 z1 x2 y2) (z2 x3 y3 z3).
struct Rows {
  v4d r[3];
};

[[gnu::always_inline]] inline Rows load_rows(const Vec3* p) {  // the 96 bytes of p[0 .. 4)
  const char* d = reinterpret_cast<const char*>(p);
  return {{load(d), load(d + 32), load(d + 64)}};
}

[[gnu::always_inline]] inline void store_rows(Vec3* p, const Rows& v) {
  char* d = reinterpret_cast<char*>(p);
  store(d, v.r[0]), store(d + 32, v.r[1]), store(d + 64, v.r[2]);
}

// A factor per particle, spread over the three rows to meet its particle's components.
[[gnu::always_inline]] inline Rows spread(v4d k) {
  return {{__builtin_shuffle(k, v4l{0, 0, 0, 1}), __builtin_shuffle(k, v4l{1, 1, 2, 2}),
           __builtin_shuffle(k, v4l{2, 3, 3, 3})}};
}

// v += k f, as v += (k * f) per component.
[[gnu::always_inline]] inline void kick(Rows& v, const Rows& f, v4d k) {
  const Rows s = spread(k);
  for (int c = 0; c < 3; ++c) v.r[c] += s.r[c] * f.r[c];
}

// One particle: the same operations in the same order as four at a time.
void one(const VerletArrays& a, std::size_t i, double dt, double closing_kick, const BoxWalls& box,
         DriftResult& r) {
  if (closing_kick != 0) {
    a.velocity[i] += (closing_kick * a.inv_mass[i]) * a.force[i];
    a.omega[i] += (closing_kick * a.inv_inertia[i]) * a.torque[i];
  }
  a.velocity[i] += (0.5 * dt * a.inv_mass[i]) * a.force[i];
  a.omega[i] += (0.5 * dt * a.inv_inertia[i]) * a.torque[i];
  a.position[i] += dt * a.velocity[i];
  if (a.built) r.max_d2 = std::max(r.max_d2, norm2(a.position[i] - a.built[i]));
  r.outside |= !box.contains_branch_free(a.position[i]);
}

}  // namespace

__attribute__((target_clones("avx512f", "avx2", "default"))) DriftResult kick_and_drift_range(
    const VerletArrays& a, std::size_t begin, std::size_t end, double dt, double closing_kick,
    const BoxWalls& box) {
  DriftResult r;
  const Vec3 lo = box.lower, hi = box.upper;
  const Rows lower{{{lo.x, lo.y, lo.z, lo.x}, {lo.y, lo.z, lo.x, lo.y}, {lo.z, lo.x, lo.y, lo.z}}};
  const Rows upper{{{hi.x, hi.y, hi.z, hi.x}, {hi.y, hi.z, hi.x, hi.y}, {hi.z, hi.x, hi.y, hi.z}}};
  const double half = 0.5 * dt;
  v4l inside = ~v4l{};
  std::size_t i = begin;
  for (; i + 4 <= end; i += 4) {
    const v4d inv_m = load(a.inv_mass + i), inv_i = load(a.inv_inertia + i);
    Rows v = load_rows(a.velocity + i), w = load_rows(a.omega + i);
    const Rows f = load_rows(a.force + i), t = load_rows(a.torque + i);
    if (closing_kick != 0) kick(v, f, closing_kick * inv_m), kick(w, t, closing_kick * inv_i);
    kick(v, f, half * inv_m), kick(w, t, half * inv_i);
    Rows x = load_rows(a.position + i);
    for (int c = 0; c < 3; ++c) {
      x.r[c] += dt * v.r[c];
      inside &= (x.r[c] >= lower.r[c]) & (x.r[c] <= upper.r[c]);  // false for NaN too
    }
    store_rows(a.velocity + i, v), store_rows(a.omega + i, w), store_rows(a.position + i, x);
    if (a.built) {  // |x - built|^2 per particle, summed x, y, z as norm2 does
      const Rows b = load_rows(a.built + i);
      v4d s[3];
      for (int c = 0; c < 3; ++c) s[c] = (x.r[c] - b.r[c]) * (x.r[c] - b.r[c]);
      const double d2[4] = {s[0][0] + s[0][1] + s[0][2], s[0][3] + s[1][0] + s[1][1],
                            s[1][2] + s[1][3] + s[2][0], s[2][1] + s[2][2] + s[2][3]};
      for (double d : d2) r.max_d2 = std::max(r.max_d2, d);
    }
  }
  r.outside = !((inside[0] & inside[1]) & (inside[2] & inside[3]));
  for (; i < end; ++i) one(a, i, dt, closing_kick, box, r);
  return r;
}

}  // namespace sfb::dpm
