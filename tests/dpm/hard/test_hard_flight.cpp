// Flight between collisions and the solver's guards.
// - External forces act as two half kicks per flow step (hard_sphere.hpp): free fall under
//   gravity is then exact to round-off over many flow steps, where one kick per step would be
//   off by g t dt/2; a sphere bouncing elastically on the floor keeps its height.
// - Bad input and numerical trouble end in a clear error, and a failed step leaves the state
//   of its start; the same input gives the same output.
#include <gtest/gtest.h>

#include <cmath>

#include "gas_rig.hpp"
#include "sfb/core/error.hpp"
#include "sfb/dpm/collision_model.hpp"
#include "sfb/dpm/hard_sphere.hpp"
#include "sfb/dpm/soft_sphere.hpp"

using namespace sfb::dpm;
using namespace sfb::dpm::test;

namespace {

constexpr double kG = 9.81, kStep = 1e-4;

BoxWalls tall_box() {
  BoxWalls b;
  b.lower = {0, 0, 0};
  b.upper = {0.02, 0.02, 0.2};
  return b;
}

const ContactTable& elastic() {
  static const ContactTable t({"glass"}, {1.0, 0.0, 0.33}, 1e4);
  return t;
}

}  // namespace

TEST(Flight, FreeFallIsExactOverManyFlowSteps) {
  ParticleState p;
  const double z0 = 0.19, v0 = 0.3;
  p.add(0, {0.01, 0.01, z0}, {0.02, 0, v0}, kGasRadius, 0, kGasDensity);
  HardSphereSolver solver(p, tall_box(), elastic(), {0}, HardSphereSettings{});
  const int steps = 1500;  // 0.15 s, above the floor all the way
  for (int k = 0; k < steps; ++k) solver.advance(kStep);
  const double t = steps * kStep;
  EXPECT_NEAR(p.position[0].z, z0 + v0 * t - 0.5 * kG * t * t, 1e-14);
  EXPECT_NEAR(p.velocity[0].z, v0 - kG * t, 1e-13);
  EXPECT_NEAR(p.position[0].x, 0.01 + 0.02 * t, 1e-15);
  // One full kick per step would have put it lower by g t dt / 2:
  RecordProperty("one_kick_error_m", std::to_string(0.5 * kG * t * kStep));
}

// An elastic sphere dropped from 10 mm bounces on the floor: the collisions fall inside flow
// steps, where the split kick is not exact, so the energy wobbles by O(g dt v) per bounce
// but does not drift. Over 20 bounces every apex stays within 1 % of the drop height.
TEST(Flight, ElasticBounceKeepsItsHeight) {
  ParticleState p;
  const double h0 = 0.01;
  p.add(0, {0.01, 0.01, kGasRadius + h0}, {}, kGasRadius, 0, kGasDensity);
  HardSphereSolver solver(p, tall_box(), elastic(), {0}, HardSphereSettings{});
  double apex = 0, lowest_apex = INFINITY, highest_apex = 0, prev_v = 0;
  int bounces = 0;
  while (bounces < 20) {
    solver.advance(kStep);
    const double h = p.position[0].z - kGasRadius, v = p.velocity[0].z;
    apex = std::max(apex, h);
    if (prev_v > 0 && v <= 0) {  // passed an apex
      lowest_apex = std::min(lowest_apex, apex);
      highest_apex = std::max(highest_apex, apex);
      apex = 0;
      ++bounces;
    }
    prev_v = v;
  }
  RecordProperty("apex_range",
                 std::to_string(lowest_apex / h0) + ".." + std::to_string(highest_apex / h0));
  EXPECT_NEAR(lowest_apex, h0, 0.01 * h0);
  EXPECT_NEAR(highest_apex, h0, 0.01 * h0);
  EXPECT_EQ(solver.counters().wall_collisions, 20u);
}

TEST(Guards, BadInputIsRefusedWithAClearMessage) {
  BoxWalls box = tall_box();
  ParticleState overlap;
  overlap.add(7, {0.01, 0.01, 0.01}, {}, kGasRadius, 0, kGasDensity);
  overlap.add(8, {0.01 + 1.9 * kGasRadius, 0.01, 0.01}, {}, kGasRadius, 0, kGasDensity);
  try {
    HardSphereSolver solver(overlap, box, elastic(), {0}, HardSphereSettings{});
    FAIL() << "overlapping spheres accepted";
  } catch (const sfb::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("particles 7 and 8"), std::string::npos) << e.what();
  }
  ParticleState wall;
  wall.add(3, {0.5 * kGasRadius, 0.01, 0.01}, {}, kGasRadius, 0, kGasDensity);
  EXPECT_THROW(HardSphereSolver(wall, box, elastic(), {0}, HardSphereSettings{}), sfb::InputError);
  ParticleState fine;
  fine.add(0, {0.01, 0.01, 0.01}, {}, kGasRadius, 0, kGasDensity);
  HardSphereSettings bad;
  bad.tc = -1;
  EXPECT_THROW(HardSphereSolver(fine, box, elastic(), {0}, bad), sfb::InputError);
  HardSphereSolver solver(fine, box, elastic(), {0}, HardSphereSettings{});
  EXPECT_THROW(solver.advance(0), sfb::InputError);
  EXPECT_THROW(solver.advance(NAN), sfb::InputError);
}

TEST(Guards, NumericalTroubleStopsAndLeavesTheStartOfTheStep) {
  ParticleState p;
  p.add(5, {0.01, 0.01, 0.01}, {0, 0, 0}, kGasRadius, 0, kGasDensity);
  HardSphereSolver solver(p, tall_box(), elastic(), {0}, HardSphereSettings{});
  solver.advance(kStep);
  EXPECT_EQ(solver.counters().flow_steps, 1u);
  p.velocity[0].x = NAN;  // the caller's coupling went wrong
  try {
    solver.advance(kStep);
    FAIL() << "a NaN velocity was accepted";
  } catch (const sfb::RuntimeError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("particle 5 has a non-finite velocity"), std::string::npos) << m;
    EXPECT_NE(m.find("flow step 2 (t = 0.0001 s)"), std::string::npos) << m;
  }
  solver.set_clock({41, 2.5});  // a run restarted at its flow step 41 names its own clock
  try {
    solver.advance(kStep);
    FAIL() << "a NaN velocity was accepted";
  } catch (const sfb::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("flow step 41 (t = 2.5 s)"), std::string::npos)
        << e.what();
  }
  p.velocity[0].x = 0;  // repaired: the solver starts afresh
  EXPECT_NO_THROW(solver.advance(kStep));
  // A missing wall lets a sphere out: the error names it, the state is that of the step start.
  BoxWalls open = tall_box();
  open.walls[1].present = false;  // x+
  ParticleState q;
  q.add(9, {0.0195, 0.01, 0.1}, {10, 0, 0}, kGasRadius, 0, kGasDensity);
  HardSphereSettings s;
  s.gravity = {0, 0, 0};
  HardSphereSolver leaving(q, open, elastic(), {0}, s);
  try {
    leaving.advance(kStep);
    FAIL() << "a sphere left the box unnoticed";
  } catch (const sfb::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("particle 9 left the box"), std::string::npos) << e.what();
  }
  EXPECT_EQ(q.position[0].x, 0.0195);
}

TEST(Guards, SameInputSameOutput) {
  auto run = [] {
    Gas gas = make_gas(500, 0.2, 1.0, 3);
    const ContactTable table({"glass"}, {0.9, 0.2, 0.33}, 1e4);
    HardSphereSolver solver(gas.p, gas.box, table, {0}, HardSphereSettings{});
    for (int k = 0; k < 100; ++k) solver.advance(kStep);
    return gas.p;
  };
  const ParticleState a = run(), b = run();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.id[i], b.id[i]);
    ASSERT_EQ(a.position[i].x, b.position[i].x);
    ASSERT_EQ(a.velocity[i].z, b.velocity[i].z);
    ASSERT_EQ(a.omega[i].y, b.omega[i].y);
  }
}

// The caller's changes between flow steps are taken whatever comes before them in the slots,
// even after a change of the sign of a zero only: elastic smooth spheres keep the energy the
// caller gave them (a change that was missed would be undone at the end of the step).
TEST(Guards, ChangesAfterASignOfZeroAreTaken) {
  Gas gas = make_gas(500, 0.2, 1.0, 3);
  gas.p.velocity[0].x = 0.0;
  const ContactTable table({"glass"}, {1.0, 0.0, 0.33}, 1e4);
  HardSphereSettings s;
  s.gravity = {0, 0, 0};
  HardSphereSolver solver(gas.p, gas.box, table, {0}, s);
  solver.advance(kStep);
  int flipped = 0;
  for (Vec3& v : gas.p.velocity)
    if (v.x == 0) v.x = -0.0, ++flipped;
  ASSERT_GT(flipped, 0);
  Vec3& last = gas.p.velocity.back();  // a real change, in the last slot
  last = 2.0 * last;
  const double given = solver.kinetic_energy();
  for (int k = 0; k < 20; ++k) solver.advance(kStep);
  EXPECT_GT(solver.counters().collisions, 100u);
  EXPECT_NEAR(solver.kinetic_energy(), given, 1e-12 * given);
}

// The solver's clock runs on over flow steps and is set back every few (hard_sphere.cpp): a
// change by the caller after many steps, past such a rebase, is taken like one after the
// first. Two lone spheres go on from where the caller put them on straight lines, to
// round-off; a gas whose speeds the caller halves keeps a quarter of its energy, and no pair
// ever overlaps.
TEST(Guards, ChangesLateInARunAreTaken) {
  ParticleState p;
  p.add(0, {0.005, 0.01, 0.05}, {0.01, 0, 0}, 1.245e-3, 0, 2526);
  p.add(1, {0.015, 0.01, 0.15}, {0, 0, 0}, 1.245e-3, 0, 2526);
  HardSphereSettings s;
  s.gravity = {0, 0, 0};
  HardSphereSolver lone(p, tall_box(), elastic(), {0}, s);
  for (int k = 0; k < 45; ++k) lone.advance(kStep);
  const std::size_t a = p.id[0] == 0 ? 0 : 1, b = 1 - a;
  const Vec3 xa{0.01, 0.01, 0.1}, va{0, 0, 0.1}, vb{0.02, 0, 0}, xb = p.position[b];
  p.position[a] = xa;
  p.velocity[a] = va;
  p.velocity[b] = vb;
  for (int k = 1; k <= 40; ++k) {
    lone.advance(kStep);
    ASSERT_LT(norm(p.position[a] - (xa + (k * kStep) * va)), 1e-15) << "step " << k;
    ASSERT_LT(norm(p.position[b] - (xb + (k * kStep) * vb)), 1e-15) << "step " << k;
  }
  EXPECT_EQ(lone.counters().collisions + lone.counters().wall_collisions, 0u);

  Gas gas = make_gas(500, 0.2, 1.0, 8);
  s.check_overlaps = true;
  HardSphereSolver solver(gas.p, gas.box, elastic(), {0}, s);
  for (int k = 0; k < 45; ++k) solver.advance(kStep);
  for (Vec3& v : gas.p.velocity) v = 0.5 * v;
  const double given = solver.kinetic_energy();
  double worst = -INFINITY;
  for (int k = 0; k < 100; ++k) {
    solver.advance(kStep);
    worst = std::max(worst, worst_pair_overlap(gas.p, gas.box));
  }
  EXPECT_GT(solver.counters().collisions, 1000u);
  EXPECT_NEAR(solver.kinetic_energy(), given, 1e-12 * given);
  EXPECT_LT(worst, kOverlapTolerance);
}

// A sphere the caller grows between flow steps (as droplets do): within what the search cells
// allow it is taken in place, beyond it with a new set-up. Either way the head-on pair meets
// when the gap closes at the new radius and leaves with the elastic velocities of the new
// masses.
TEST(Guards, GrownSpheresCollideAtTheirNewSize) {
  for (const double grown : {1.5e-3, 2e-3}) {  // cells of 3.125 mm: in place, then a set-up
    ParticleState p;
    p.add(0, {0.004, 0.01, 0.1}, {0.1, 0, 0}, 1.245e-3, 0, 2526);
    p.add(1, {0.016, 0.01, 0.1}, {-0.1, 0, 0}, 1.245e-3, 0, 2526);
    HardSphereSettings s;
    s.gravity = {0, 0, 0};
    HardSphereSolver solver(p, tall_box(), elastic(), {0}, s);
    double start = 0, met = -1;
    solver.set_observer([&](const CollisionEvent& e) {
      if (met < 0) met = start + e.time;
    });
    for (int k = 0; k < 10; ++k, start += kStep) solver.advance(kStep);
    ASSERT_NEAR(solver.cell_width(), 3.125e-3, 1e-12);
    const std::size_t a = p.id[0] == 0 ? 0 : 1, b = 1 - a;
    const double m = 2526 * 4.0 / 3.0 * M_PI * grown * grown * grown;
    p.radius[a] = grown;
    p.mass[a] = m;
    p.inv_mass[a] = 1 / m;
    p.inv_inertia[a] = 1 / (0.4 * m * grown * grown);
    while (met < 0 && start < 0.1) {
      solver.advance(kStep);
      start += kStep;
    }
    EXPECT_NEAR(met, (0.012 - grown - 1.245e-3) / 0.2, 1e-12) << "radius " << grown;
    const double mb = p.mass[b], va = ((m - mb) * 0.1 - 2 * mb * 0.1) / (m + mb);
    const std::size_t a_now = p.id[0] == 0 ? 0 : 1;
    EXPECT_NEAR(p.velocity[a_now].x, va, 1e-12) << "radius " << grown;
  }
}

// The run loop's view: both contact models behind ParticleCollisions (the soft one through the
// adapter) run the same head-on elastic collision in flow steps and agree.
TEST(Interface, HardAndSoftRunBehindParticleCollisions) {
  ParticleState hard_state, soft_state;
  for (ParticleState* p : {&hard_state, &soft_state}) {
    p->add(0, {0.008, 0.01, 0.1}, {0.5, 0, 0}, kGasRadius, 0, kGasDensity);
    p->add(1, {0.012, 0.01, 0.1}, {-0.5, 0, 0}, kGasRadius, 0, kGasDensity);
  }
  HardSphereSettings hs;
  hs.gravity = {0, 0, 0};
  SoftSphereSettings ss;
  ss.gravity = {0, 0, 0};
  ss.steps_per_contact = 200;
  HardSphereSolver hard(hard_state, tall_box(), elastic(), {0}, hs);
  SoftSphereSolver soft(soft_state, tall_box(), elastic(), {0}, ss);
  const double e0 = hard.kinetic_energy();
  for (ParticleCollisions* model :
       {static_cast<ParticleCollisions*>(&hard), static_cast<ParticleCollisions*>(&soft)}) {
    for (int k = 0; k < 50; ++k) model->advance(kStep);
    EXPECT_NEAR(model->kinetic_energy(), e0, 0.005 * e0) << model->describe();
  }
  EXPECT_EQ(hard.describe().rfind("hard spheres", 0), 0u);
  EXPECT_EQ(soft.describe().rfind("soft spheres", 0), 0u);
  for (const ParticleState* p : {&hard_state, &soft_state}) {  // slots may be re-sorted
    for (std::size_t i = 0; i < 2; ++i)
      EXPECT_NEAR(p->velocity[i].x, p->id[i] == 0 ? -0.5 : 0.5, 0.005 * 0.5);
  }
}

// The run loop may start without particles and insert them later (inflow, droplets).
TEST(Guards, EmptyStateThenParticlesInserted) {
  ParticleState p;
  HardSphereSolver solver(p, tall_box(), elastic(), {0}, HardSphereSettings{});
  solver.advance(kStep);
  EXPECT_EQ(solver.kinetic_energy(), 0.0);
  p.add(0, {0.01, 0.01, 0.05}, {0, 0, 1}, kGasRadius, 0, kGasDensity);
  p.add(1, {0.01, 0.01, 0.06}, {0, 0, -1}, kGasRadius, 0, kGasDensity);
  for (int k = 0; k < 100; ++k) solver.advance(kStep);  // no gravity: added after it was set
  EXPECT_GE(solver.cell_width(), 2 * kGasRadius);       // chosen when spheres arrived
  EXPECT_EQ(solver.counters().collisions, 1u);
  EXPECT_LT(worst_pair_overlap(p, tall_box()), kOverlapTolerance);
}
