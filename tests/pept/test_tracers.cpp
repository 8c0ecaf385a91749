// More than one tracer in view (sfb/pept/tracers.hpp): two synthetic tracers 190 mm apart,
// located as one, are flagged with their jump statistics; one tracer, circulating or at rest,
// is not. (The real one-tracer recording: RealRecording.*.)
#include <gtest/gtest.h>

#include "merged_lors.hpp"
#include "pept_test_paths.hpp"
#include "sfb/pept/birmingham.hpp"
#include "sfb/pept/synthetic.hpp"
#include "sfb/pept/tracers.hpp"

using namespace sfb::pept;

namespace {

std::vector<Vec3> located(const LorSet& lors, double f_opt, LocateRule rule) {
  LocateOptions o{250, 0, f_opt};
  o.rule = rule;
  std::vector<Vec3> p;
  for (const Location& l : locate(lors, o).locations) p.push_back(l.position);
  return p;
}

SynthLors tracer(const TracerPath& path, std::uint64_t seed, double rate) {
  SynthLorOptions o;
  o.seed = seed;
  o.lor_rate = rate;
  return synth_lors(path, test::test_screens(), o);
}

}  // namespace

TEST(Tracers, TwoTracersAreFlaggedWithTheirDistance) {
  const Vec3 c = test::view_centre();
  // Two tracers circling slowly (r 20 mm, 0.1 m/s), centres 190 mm apart along x.
  const TracerPath a = test::circle_path({c[0] - 0.095, c[1], c[2]}, 0.02, 5.0, 3.0, 200);
  const TracerPath b = test::circle_path({c[0] + 0.095, c[1], c[2]}, 0.02, -4.0, 3.0, 200);
  const LorSet lors = test::merged({tracer(a, 3, 15000).lors, tracer(b, 4, 15000).lors});
  for (const LocateRule rule : {LocateRule::kSfb, LocateRule::kPept})
    for (const double f : {0.05, 0.3}) {
      const JumpStatistics j = jump_statistics(located(lors, f, rule));
      SCOPED_TRACE(std::string(rule_name(rule)) + " f " + std::to_string(f) + ": " + j.evidence());
      EXPECT_TRUE(j.several_tracers);
      EXPECT_GT(j.jumps, j.steps / 10);
      // The centres' distance, +- the circles; the sfb rule at f 0.3 also lands between them.
      if (rule == LocateRule::kPept || f < 0.1) {
        EXPECT_NEAR(j.median_jump, 0.19, 0.05);
      }
    }
}

TEST(Tracers, OneTracerIsNotFlagged) {
  const Vec3 c = test::view_centre();
  const SynthLors still = tracer(test::static_path(c, 3.0), 5, 30000);
  const SynthLors moving = tracer(test::circulation_path({2.5, 3.3}, 2), 6, 30000);
  for (const LorSet* l : {&still.lors, &moving.lors})
    for (const double f : {0.05, 0.3}) {
      const JumpStatistics j = jump_statistics(located(*l, f, LocateRule::kSfb));
      SCOPED_TRACE(j.evidence());
      EXPECT_FALSE(j.several_tracers);
    }
}
