// The two pair kernels of hard_flight.hpp agree bit for bit: sweeping every pair once
// (lower_pair_collisions, used after a kick) gives each sphere the partner and time that
// predicting it alone against all others gives (earliest_partner_collision), ties included.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "sfb/dpm/hard_flight.hpp"

using namespace sfb::dpm;

namespace {

// Appends copies of `self` up to a multiple of 4.
std::vector<std::int32_t> padded(std::vector<std::int32_t> list, std::int32_t self) {
  while (list.size() % 4) list.push_back(self);
  return list;
}

}  // namespace

TEST(PairKernels, SweepingPairsOnceEqualsPredictingEachSphereAlone) {
  constexpr int n = 300;
  constexpr double d = 2.5e-3;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Flight> f(n);
  for (Flight& a : f) {  // a cloud at phi ~ 0.3, 8 d across, at t = 0 (a flow step's start)
    a.x = {8 * d * u(rng), 8 * d * u(rng), 8 * d * u(rng)};
    a.t = 0;
    a.v = {u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5};
    a.r = 0.5 * d * (0.8 + 0.2 * u(rng));
  }
  // Random spheres overlap here and there, so many meet now (s = 0): ties, in list order. And
  // one pair touching exactly and approaching.
  f[1].x = f[0].x + Vec3{d, 0, 0};
  f[0].r = f[1].r = 0.5 * d;
  f[0].v = {1, 0, 0};
  f[1].v = {-1, 0, 0};
  std::vector<double> start(n);  // the faces' and walls' times, as the bound to beat
  for (double& s : start) s = 2e-3 * u(rng);

  std::vector<double> best = start;
  std::vector<std::int32_t> with(n, -1);
  int met = 0;
  for (std::int32_t i = 0; i < n; ++i) {
    std::vector<std::int32_t> later;
    for (std::int32_t j = i + 1; j < n; ++j) later.push_back(j);
    const std::vector<std::int32_t> list = padded(later, i);
    lower_pair_collisions(f[static_cast<std::size_t>(i)], i, f.data(), list.data(),
                          static_cast<std::int32_t>(list.size()), 0.0, best.data(), with.data());
  }
  for (std::int32_t i = 0; i < n; ++i) {
    std::vector<std::int32_t> all;
    for (std::int32_t j = 0; j < n; ++j) all.push_back(j);  // i among them: never a partner
    const std::vector<std::int32_t> list = padded(all, i);
    const PartnerCollision alone = earliest_partner_collision(
        f[static_cast<std::size_t>(i)], f.data(), list.data(),
        static_cast<std::int32_t>(list.size()), 0.0, start[static_cast<std::size_t>(i)]);
    const auto k = static_cast<std::size_t>(i);
    ASSERT_EQ(with[k], alone.with) << "sphere " << i;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(best[k]),
              std::bit_cast<std::uint64_t>(alone.with >= 0 ? alone.s : start[k]))
        << "sphere " << i;
    met += alone.with >= 0;
  }
  EXPECT_EQ(with[0], 1);
  EXPECT_EQ(best[0], 0.0);
  EXPECT_GT(met, n / 4);  // the case is not trivial: many spheres meet a partner first
}
