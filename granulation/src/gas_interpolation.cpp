#include "sfb/granulation/gas_interpolation.hpp"

#include <cmath>

namespace sfb::granulation {

std::array<double, 3> max_face_speed(const dpm::GasState& gas) {
  std::array<double, 3> m{};
  for (int a = 0; a < 3; ++a)
    for (double v : gas.velocity[a]) m[a] = std::max(m[a], std::abs(v));
  return m;
}

}  // namespace sfb::granulation
