#include "sfb/dpm/run_clock.hpp"

#include "sfb/core/error.hpp"

namespace sfb::dpm {

std::string RunClock::at(double into) const {
  return "flow step " + std::to_string(flow_step) + " (t = " + format_number("%.6g", time + into) +
         " s)";
}

}  // namespace sfb::dpm
