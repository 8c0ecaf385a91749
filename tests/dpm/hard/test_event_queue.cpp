// The event queue (event_queue.hpp) against a sorted reference: the same particle first at every
// turn, ties to the lower index, times beyond the horizon dropped, over many random updates.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "sfb/dpm/event_queue.hpp"

using sfb::dpm::EventQueue;

namespace {

struct Reference {
  std::set<std::pair<double, std::int32_t>> order;
  std::vector<double> time;
  double horizon;
  void set(std::int32_t i, double t) {
    order.erase({time[static_cast<std::size_t>(i)], i});
    time[static_cast<std::size_t>(i)] = t;
    if (t <= horizon) order.insert({t, i});
  }
};

}  // namespace

// Also with the buckets starting later than 0 (the solver's clock runs on over flow steps).
TEST(EventQueue, PopsInTheOrderOfASortedReference) {
  for (const double origin : {0.0, 5.0})
    for (const std::size_t n :
         {std::size_t{0}, std::size_t{1}, std::size_t{2}, std::size_t{5}, std::size_t{1000}}) {
      std::mt19937_64 rng(7 + n);
      // Times on a coarse grid, so that ties are common; a quarter beyond the horizon.
      auto draw = [&]() { return origin + static_cast<double>(rng() % 40) / 30.0; };
      Reference ref{{}, std::vector<double>(n, INFINITY), origin + 1.0};
      std::vector<double> start(n);
      for (std::size_t i = 0; i < n; ++i) {
        start[i] = draw();
        ref.set(static_cast<std::int32_t>(i), start[i]);
      }
      EventQueue q;
      q.reset(n);
      q.fill(n, origin, origin + 1.0, [&](std::size_t i) { return start[i]; });
      ASSERT_EQ(q.size(), ref.order.size());
      for (int turn = 0; turn < 20000 && !ref.order.empty(); ++turn) {
        ASSERT_FALSE(q.empty());
        ASSERT_EQ(q.first(), ref.order.begin()->second) << "turn " << turn << ", n " << n;
        ASSERT_EQ(q.first_time(), ref.order.begin()->first);
        const std::int32_t first = q.first();
        const double later = ref.order.begin()->first + (draw() - origin) / 4;  // its next event
        q.set(first, later);
        ref.set(first, later);
        const auto other = static_cast<std::int32_t>(rng() % n);  // any other particle moves too
        const double t = draw();
        q.set(other, t);
        ref.set(other, t);
        ASSERT_EQ(q.size(), ref.order.size());
      }
      EXPECT_EQ(q.empty(), ref.order.empty());
    }
}

// A -0 time is a 0 (the heap orders times by their bits), a time at the horizon is queued and
// one beyond it is not, and a queue filled again forgets what it held.
TEST(EventQueue, SignedZeroHorizonAndRefill) {
  EventQueue q;
  q.reset(4);
  const double first[4] = {0.0, -0.0, 1.0, 1.5};
  q.fill(4, 0.0, 1.0, [&](std::size_t i) { return first[i]; });
  ASSERT_EQ(q.size(), 3u);
  EXPECT_EQ(q.first(), 0);  // a tie of +0 and -0: the lower particle
  q.set(0, 2.0);            // beyond the horizon: dropped
  EXPECT_EQ(q.first(), 1);
  EXPECT_FALSE(std::signbit(q.first_time()));
  q.set(1, -0.0);  // again, as a set
  EXPECT_EQ(q.first(), 1);
  q.set(3, 0.5);
  q.set(1, 1.0);  // at the horizon: queued, after particle 3
  EXPECT_EQ(q.first(), 3);
  const double second[4] = {0.5, 0.25, 0.75, INFINITY};
  q.fill(4, 0.0, 1.0, [&](std::size_t i) { return second[i]; });
  ASSERT_EQ(q.size(), 3u);
  for (const std::int32_t expected : {1, 0, 2}) {
    ASSERT_EQ(q.first(), expected);
    q.set(expected, INFINITY);
  }
  EXPECT_TRUE(q.empty());
}
