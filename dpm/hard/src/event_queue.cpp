#include "sfb/dpm/event_queue.hpp"

#include <cmath>

namespace sfb::dpm {

void EventQueue::reset(std::size_t n) {
  heap_.clear();
  pos_.assign(n, -1);
  horizon_ = -INFINITY;
}

void EventQueue::sift_up(std::int32_t at) {
  const Entry e = heap_[static_cast<std::size_t>(at)];
  while (at > 0) {
    const std::int32_t parent = (at - 1) / kArity;
    if (!before(e, heap_[static_cast<std::size_t>(parent)])) break;
    place(at, heap_[static_cast<std::size_t>(parent)]);
    at = parent;
  }
  place(at, e);
}

void EventQueue::sift_down(std::int32_t at) {
  const Entry e = heap_[static_cast<std::size_t>(at)];
  const auto n = static_cast<std::int32_t>(heap_.size());
  const Entry* h = heap_.data();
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
    place(at, h[child]);
    at = child;
  }
  place(at, e);
}

void EventQueue::erase(std::int32_t at) {
  const Entry gone = heap_[static_cast<std::size_t>(at)];
  const Entry last = heap_.back();
  heap_.pop_back();
  pos_[gone.who] = -1;
  if (at == static_cast<std::int32_t>(heap_.size())) return;
  place(at, last);
  if (before(last, gone))
    sift_up(at);
  else
    sift_down(at);
}

}  // namespace sfb::dpm
