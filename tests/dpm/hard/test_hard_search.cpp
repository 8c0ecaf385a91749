// The event search does not depend on its own cost parameter. The same gas run with narrow
// and with wide search cells (skin 0 and 1.5 d) meets a different sequence of cell crossings,
// and so computes its pair times at different moments and from different partner lists; the
// collisions themselves must be the same, in the same order, at the same times (to round-off,
// which the gas's chaos amplifies only slowly over the first collisions compared here). A
// collision that one search missed or found late would show as a difference at once. Once
// without forces (predictions kept over flow steps) and once with gravity kicks (every flow
// step predicted anew).
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "gas_rig.hpp"
#include "sfb/dpm/hard_sphere.hpp"

using namespace sfb::dpm;
using namespace sfb::dpm::test;

namespace {

struct Met {
  double time;        // s since the start of the run
  std::int64_t a, b;  // particle ids; b < 0: wall code
};

std::vector<Met> collisions(double skin, bool gravity, std::size_t count) {
  Gas gas = make_gas(600, 0.2, 1.0, 77);
  const ContactTable table({"glass"}, {1.0, 0.0, 0.33}, 1e4);
  HardSphereSettings s;
  s.gravity = gravity ? Vec3{0, 0, -9.81} : Vec3{0, 0, 0};
  s.skin = skin;
  s.tc = 0;
  HardSphereSolver solver(gas.p, gas.box, table, {0}, s);
  std::vector<Met> met;
  double start = 0;
  solver.set_observer([&](const CollisionEvent& e) {
    const std::int64_t a = gas.p.id[static_cast<std::size_t>(e.a)];
    const std::int64_t b = e.b >= 0 ? gas.p.id[static_cast<std::size_t>(e.b)] : e.b;
    met.push_back({start + e.time, std::min(a, b >= 0 ? b : a), b >= 0 ? std::max(a, b) : b});
  });
  while (met.size() < count) {
    solver.advance(1e-4);
    start += 1e-4;
  }
  met.resize(count);
  return met;
}

void expect_same_collisions(bool gravity) {
  constexpr std::size_t kCount = 3000;  // each sphere in about ten
  const std::vector<Met> narrow = collisions(0, gravity, kCount);
  const std::vector<Met> wide = collisions(1.5 * 2 * kGasRadius, gravity, kCount);
  for (std::size_t k = 0; k < kCount; ++k) {
    ASSERT_EQ(narrow[k].a, wide[k].a) << "collision " << k;
    ASSERT_EQ(narrow[k].b, wide[k].b) << "collision " << k;
    ASSERT_NEAR(narrow[k].time, wide[k].time, 1e-11) << "collision " << k;
  }
}

}  // namespace

TEST(Search, CollisionsDoNotDependOnTheCellSize) {
  expect_same_collisions(false);
}

TEST(Search, CollisionsDoNotDependOnTheCellSizeUnderGravityKicks) {
  expect_same_collisions(true);
}
