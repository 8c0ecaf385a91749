#pragma once
// The event queue of the hard-sphere search (thesis 3.5.1): every particle has one next-event
// time, and the queue answers "which particle's event comes first?". Only events before the
// end of the current flow step (the horizon) need an order, and in a flow step only a fraction
// of the particles have one, so the queue is an indexed heap of just those: small enough to stay
// in cache. It is 4-ary: half the levels of a binary heap, and a node's four children lie side by
// side (64 bytes, in two cache lines at most), so a sift reads half as many places one after
// another. Ties go to the lower
// particle index, so the order of events is deterministic.
#include <bit>
#include <cstdint>
#include <vector>

namespace sfb::dpm {

class EventQueue {
 public:
  // Room for particles 0..n-1, empty, horizon -inf.
  void reset(std::size_t n);
  // Empties the queue and queues every particle i < n with time_of(i) <= horizon.
  template <class TimeOf>
  void fill(std::size_t n, double horizon, TimeOf&& time_of) {
    for (const Entry& e : heap_) pos_[static_cast<std::size_t>(e.who)] = -1;
    heap_.clear();
    horizon_ = horizon;
    for (std::size_t i = 0; i < n; ++i) {
      const double t = time_of(i);
      if (!(t <= horizon)) continue;
      pos_[i] = static_cast<std::int32_t>(heap_.size());
      heap_.push_back(entry(t, static_cast<std::int32_t>(i)));
    }
    const auto queued = static_cast<std::int32_t>(heap_.size());
    if (queued > 1)  // from the last node with children up to the root
      for (std::int32_t at = (queued - 2) / kArity; at >= 0; --at) sift_down(at);
  }
  // Particle i's next event is at time t: queued if t <= horizon, dropped otherwise.
  void set(std::int32_t i, double t) {
    const std::int32_t at = pos_[static_cast<std::size_t>(i)];
    if (!(t <= horizon_)) {
      if (at >= 0) erase(at);
      return;
    }
    if (at < 0) {
      heap_.push_back(entry(t, i));
      const auto end = static_cast<std::int32_t>(heap_.size()) - 1;
      pos_[static_cast<std::size_t>(i)] = end;
      sift_up(end);
      return;
    }
    const Entry old = heap_[static_cast<std::size_t>(at)];
    heap_[static_cast<std::size_t>(at)] = entry(t, i);
    if (before(entry(t, i), old))
      sift_up(at);
    else
      sift_down(at);
  }
  bool empty() const { return heap_.empty(); }
  std::int32_t first() const { return static_cast<std::int32_t>(heap_.front().who); }
  double first_time() const { return std::bit_cast<double>(heap_.front().time); }
  std::size_t size() const { return heap_.size(); }

 private:
  static constexpr std::int32_t kArity = 4;  // node k's children: kArity k + 1 .. kArity k + kArity
  // The order of entries is that of one unsigned 128-bit number, the time's bits above the
  // particle: one comparison without branches, ties to the lower particle. Queued times are
  // >= 0 (now + s, both >= 0; + 0.0 turns a -0 into +0), and such doubles order like their
  // bits.
  struct Entry {
    std::uint64_t who;   // the low half
    std::uint64_t time;  // the bits of the time
  };
  __extension__ using Key = unsigned __int128;
  static Entry entry(double t, std::int32_t i) {
    return {static_cast<std::uint64_t>(i), std::bit_cast<std::uint64_t>(t + 0.0)};
  }
  static bool before(const Entry& a, const Entry& b) {
    return ((Key{a.time} << 64) | a.who) < ((Key{b.time} << 64) | b.who);
  }
  void place(std::int32_t at, const Entry& e) {
    heap_[static_cast<std::size_t>(at)] = e;
    pos_[static_cast<std::size_t>(e.who)] = at;
  }
  void sift_up(std::int32_t at);
  void sift_down(std::int32_t at);
  void erase(std::int32_t at);

  double horizon_ = -1.0 / 0.0;
  std::vector<Entry> heap_;
  std::vector<std::int32_t> pos_;  // index in heap_, or -1
};

}  // namespace sfb::dpm
