#include "sfb/dpm/event_queue.hpp"

#include <algorithm>
#include <cmath>

namespace sfb::dpm {

void EventQueue::reset(std::size_t n) {
  clear();
  place_.assign(n, Place{});
  horizon_ = -INFINITY;
}

void EventQueue::clear() {
  for (std::vector<Entry>& b : buckets_) {
    for (const Entry& e : b) place_[e.who] = Place{};
    b.clear();
  }
  size_ = 0;
  current_ = 0;
  scratch_.clear();
}

// The queued entries of fill() into about one bucket per two of them.
void EventQueue::distribute() {
  std::size_t buckets = 16;
  while (2 * buckets < scratch_.size()) buckets *= 2;
  if (buckets_.size() < buckets) buckets_.resize(buckets);
  last_ = static_cast<std::int32_t>(buckets) - 1;
  inv_width_ = horizon_ > origin_ ? static_cast<double>(buckets) / (horizon_ - origin_) : 0;
  for (const Entry& e : scratch_) {
    const std::int32_t b = bucket_of(std::bit_cast<double>(e.time));
    std::vector<Entry>& bucket = buckets_[static_cast<std::size_t>(b)];
    place_[e.who] = {b, static_cast<std::int32_t>(bucket.size())};
    bucket.push_back(e);
  }
  size_ = scratch_.size();
  scratch_.clear();
  current_ = 0;
  advance();
}

// On to the earliest bucket with events (or the last), made a heap: a bucket that was not
// current is unsorted.
void EventQueue::advance() {
  while (current_ < last_ && buckets_[static_cast<std::size_t>(current_)].empty()) ++current_;
  heapify();
}

void EventQueue::set(std::int32_t i, double t) {
  const Place p = place_[static_cast<std::size_t>(i)];
  if (!(t <= horizon_)) {
    if (p.bucket >= 0) remove(i);
    return;
  }
  const Entry e = entry(t, i);
  const std::int32_t b = bucket_of(t);
  if (p.bucket == b && b != current_) {  // the same unsorted bucket
    buckets_[static_cast<std::size_t>(b)][static_cast<std::size_t>(p.slot)] = e;
    return;
  }
  if (p.bucket == b) {  // in the current bucket's heap
    const Entry old = buckets_[static_cast<std::size_t>(b)][static_cast<std::size_t>(p.slot)];
    buckets_[static_cast<std::size_t>(b)][static_cast<std::size_t>(p.slot)] = e;
    if (before(e, old))
      sift_up(p.slot);
    else
      sift_down(p.slot);
    return;
  }
  if (p.bucket >= 0) remove(i);
  insert(e);
}

void EventQueue::insert(const Entry& e) {
  const std::int32_t b = bucket_of(std::bit_cast<double>(e.time));
  if (b < current_) current_ = b;  // buckets before the current one are empty: a heap of one
  std::vector<Entry>& bucket = buckets_[static_cast<std::size_t>(b)];
  place_[e.who] = {b, static_cast<std::int32_t>(bucket.size())};
  bucket.push_back(e);
  ++size_;
  if (b == current_) sift_up(static_cast<std::int32_t>(bucket.size()) - 1);
}

void EventQueue::remove(std::int32_t i) {
  const Place p = place_[static_cast<std::size_t>(i)];
  std::vector<Entry>& bucket = buckets_[static_cast<std::size_t>(p.bucket)];
  const Entry gone = bucket[static_cast<std::size_t>(p.slot)];
  const Entry last = bucket.back();
  bucket.pop_back();
  place_[static_cast<std::size_t>(i)] = Place{};
  --size_;
  if (p.slot < static_cast<std::int32_t>(bucket.size())) {
    place(p.bucket, p.slot, last);
    if (p.bucket == current_) {
      if (before(last, gone))
        sift_up(p.slot);
      else
        sift_down(p.slot);
    }
  }
  if (p.bucket == current_ && bucket.empty()) advance();
}

void EventQueue::heapify() {
  const auto queued = static_cast<std::int32_t>(current().size());
  if (queued > 1)  // from the last node with children up to the root
    for (std::int32_t at = (queued - 2) / kArity; at >= 0; --at) sift_down(at);
}

void EventQueue::sift_up(std::int32_t at) {
  std::vector<Entry>& h = buckets_[static_cast<std::size_t>(current_)];
  const Entry e = h[static_cast<std::size_t>(at)];
  while (at > 0) {
    const std::int32_t parent = (at - 1) / kArity;
    if (!before(e, h[static_cast<std::size_t>(parent)])) break;
    place(current_, at, h[static_cast<std::size_t>(parent)]);
    at = parent;
  }
  place(current_, at, e);
}

void EventQueue::sift_down(std::int32_t at) {
  const Entry* h = buckets_[static_cast<std::size_t>(current_)].data();
  const auto n = static_cast<std::int32_t>(current().size());
  const Entry e = h[at];
  for (;;) {
    const std::int32_t first = kArity * at + 1;
    if (first >= n) break;
    std::int32_t child = first;  // the earliest child, chosen without branches
    if (first + kArity <= n) {
      const std::int32_t a = first + before(h[first + 1], h[first]);
      const std::int32_t b = first + 2 + before(h[first + 3], h[first + 2]);
      child = before(h[b], h[a]) ? b : a;
    } else {
      for (std::int32_t c = first + 1; c < n; ++c) child = before(h[c], h[child]) ? c : child;
    }
    if (!before(h[child], e)) break;
    place(current_, at, h[child]);
    at = child;
  }
  place(current_, at, e);
}

}  // namespace sfb::dpm
