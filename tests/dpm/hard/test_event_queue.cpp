// The event queue (event_queue.hpp) against a sorted reference: the same particle first at every
// turn, ties to the lower index, times beyond the horizon dropped, over many random updates.
#include <gtest/gtest.h>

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

TEST(EventQueue, PopsInTheOrderOfASortedReference) {
  for (const std::size_t n :
       {std::size_t{0}, std::size_t{1}, std::size_t{2}, std::size_t{5}, std::size_t{1000}}) {
    std::mt19937_64 rng(7 + n);
    // Times on a coarse grid, so that ties are common; a quarter beyond the horizon of 1.
    auto draw = [&]() { return static_cast<double>(rng() % 40) / 30.0; };
    Reference ref{{}, std::vector<double>(n, INFINITY), 1.0};
    std::vector<double> start(n);
    for (std::size_t i = 0; i < n; ++i) {
      start[i] = draw();
      ref.set(static_cast<std::int32_t>(i), start[i]);
    }
    EventQueue q;
    q.reset(n);
    q.fill(n, 1.0, [&](std::size_t i) { return start[i]; });
    ASSERT_EQ(q.size(), ref.order.size());
    for (int turn = 0; turn < 20000 && !ref.order.empty(); ++turn) {
      ASSERT_FALSE(q.empty());
      ASSERT_EQ(q.first(), ref.order.begin()->second) << "turn " << turn << ", n " << n;
      ASSERT_EQ(q.first_time(), ref.order.begin()->first);
      const std::int32_t first = q.first();
      const double later = ref.order.begin()->first + draw() / 4;  // popped: its next event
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
