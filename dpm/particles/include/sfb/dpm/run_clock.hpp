#pragma once
// The run's clock as the particle solvers' messages name it: the flow step being advanced
// (counted from 1, as the gas counts its steps) and the time at its start. Each advance moves
// it on, and the run loop sets it before every flow step, so a run restarted from a checkpoint
// names its own steps and times, not those since the solver was built.
#include <cstdint>
#include <string>

namespace sfb::dpm {

struct RunClock {
  std::int64_t flow_step = 1;
  double time = 0;  // s, at the start of flow_step

  void advance(double duration) {
    ++flow_step;
    time += duration;
  }
  // "flow step K (t = T s)", with T `into` seconds after the start of the step.
  std::string at(double into = 0) const;
};

}  // namespace sfb::dpm
