#pragma once
// Several synthetic recordings as one, their lines merged in time order (ties: the earlier
// recording first): what a camera with several tracers in view records.
#include <vector>

#include "sfb/pept/lor.hpp"

namespace sfb::pept::test {

inline LorSet merged(const std::vector<LorSet>& sets) {
  LorSet m;
  std::vector<std::size_t> at(sets.size(), 0);
  for (;;) {
    std::size_t from = sets.size();
    for (std::size_t k = 0; k < sets.size(); ++k)
      if (at[k] < sets[k].size() &&
          (from == sets.size() || sets[k].time[at[k]] < sets[from].time[at[from]]))
        from = k;
    if (from == sets.size()) return m;
    const std::size_t i = at[from]++;
    m.time.push_back(sets[from].time[i]);
    m.start.push_back(sets[from].start[i]);
    m.end.push_back(sets[from].end[i]);
  }
}

}  // namespace sfb::pept::test
