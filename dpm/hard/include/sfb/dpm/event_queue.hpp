#pragma once
// The event queue of the hard-sphere search (thesis 3.5.1): every particle has one next-event
// time, and the queue answers "which particle's event comes first?". Only events before the end
// of the current flow step (the horizon) need an order, and in a flow step only a fraction of the
// particles have one, so only those are queued. They are kept in buckets, equal slices of the
// flow step (a calendar queue, about two events per bucket): an event goes into its bucket
// unsorted, in a few instructions, and only the earliest non-empty bucket is kept in order, as a
// small 4-ary heap. Events never come before the present, so buckets before that one stay
// empty. Ties go to the lower particle index, so the order of events is deterministic.
#include <bit>
#include <cstdint>
#include <vector>

namespace sfb::dpm {

class EventQueue {
 public:
  // Room for particles 0..n-1, empty, horizon -inf.
  void reset(std::size_t n);
  // Empties the queue and queues every particle i < n with time_of(i) <= horizon, times in
  // [origin, horizon] (0 <= origin: the present).
  template <class TimeOf>
  void fill(std::size_t n, double origin, double horizon, TimeOf&& time_of) {
    clear();
    origin_ = origin;
    horizon_ = horizon;
    for (std::size_t i = 0; i < n; ++i) {
      const double t = time_of(i);
      if (t <= horizon) scratch_.push_back(entry(t, static_cast<std::int32_t>(i)));
    }
    distribute();
  }
  // Particle i's next event is at time t (>= the time of the first event): queued if
  // t <= horizon, dropped otherwise.
  void set(std::int32_t i, double t);
  bool empty() const { return size_ == 0; }
  std::int32_t first() const { return static_cast<std::int32_t>(current().front().who); }
  double first_time() const { return std::bit_cast<double>(current().front().time); }
  std::size_t size() const { return size_; }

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
  struct Place {
    std::int32_t bucket = -1;  // -1: not queued
    std::int32_t slot = 0;     // in the bucket
  };
  std::int32_t bucket_of(double t) const {
    const double b = (t - origin_) * inv_width_;
    return b < static_cast<double>(last_) ? static_cast<std::int32_t>(b) : last_;
  }
  const std::vector<Entry>& current() const { return buckets_[static_cast<std::size_t>(current_)]; }
  void place(std::int32_t bucket, std::int32_t slot, const Entry& e) {
    buckets_[static_cast<std::size_t>(bucket)][static_cast<std::size_t>(slot)] = e;
    place_[e.who] = {bucket, slot};
  }
  void clear();
  void distribute();
  void insert(const Entry& e);
  void remove(std::int32_t i);
  void advance();
  // The current bucket as a heap.
  void heapify();
  void sift_up(std::int32_t at);
  void sift_down(std::int32_t at);

  double origin_ = 0, horizon_ = -1.0 / 0.0, inv_width_ = 0;
  std::int32_t last_ = 0;  // the last bucket
  std::int32_t current_ =
      0;  // the earliest bucket with events (or the last); those before are empty
  std::size_t size_ = 0;
  std::vector<std::vector<Entry>> buckets_;
  std::vector<Place> place_;    // per particle
  std::vector<Entry> scratch_;  // of fill()
};

}  // namespace sfb::dpm
