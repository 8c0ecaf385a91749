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
    const std::int32_t parent = (at - 1) / 2;
    if (!before(e, heap_[static_cast<std::size_t>(parent)])) break;
    place(at, heap_[static_cast<std::size_t>(parent)]);
    at = parent;
  }
  place(at, e);
}

void EventQueue::sift_down(std::int32_t at) {
  const Entry e = heap_[static_cast<std::size_t>(at)];
  const auto n = static_cast<std::int32_t>(heap_.size());
  for (;;) {
    std::int32_t child = 2 * at + 1;
    if (child >= n) break;
    if (child + 1 < n)  // the earlier child, chosen without a branch
      child += before(heap_[static_cast<std::size_t>(child + 1)],
                      heap_[static_cast<std::size_t>(child)]);
    if (!before(heap_[static_cast<std::size_t>(child)], e)) break;
    place(at, heap_[static_cast<std::size_t>(child)]);
    at = child;
  }
  place(at, e);
}

void EventQueue::erase(std::int32_t at) {
  const Entry gone = heap_[static_cast<std::size_t>(at)];
  const Entry last = heap_.back();
  heap_.pop_back();
  pos_[static_cast<std::size_t>(gone.who)] = -1;
  if (at == static_cast<std::int32_t>(heap_.size())) return;
  place(at, last);
  if (before(last, gone))
    sift_up(at);
  else
    sift_down(at);
}

}  // namespace sfb::dpm
