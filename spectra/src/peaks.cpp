#include "sfb/spectra/peaks.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "sfb/core/error.hpp"

namespace sfb::spectra {
namespace {

// Frequency where the power crosses `level` between bins i (above) and j (below).
double crossing(const Spectrum& s, std::size_t i, std::size_t j, double level) {
  const double pi = s.power[i], pj = s.power[j];
  const double t = pi == pj ? 0.0 : (pi - level) / (pi - pj);
  return s.frequency[i] + t * (s.frequency[j] - s.frequency[i]);
}

double median(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

PeakMetrics find_peak(const Spectrum& s, const PeakOptions& options) {
  if (s.power.empty()) throw InputError("", "spectrum", "expected at least one frequency bin");
  PeakMetrics m;
  const auto it = std::max_element(s.power.begin(), s.power.end());
  const std::size_t peak = static_cast<std::size_t>(it - s.power.begin());
  m.frequency = s.frequency[peak];
  m.power = *it;
  m.mean_power = std::accumulate(s.power.begin(), s.power.end(), 0.0) / s.power.size();

  const double half = m.power / 2;
  std::size_t lo = peak, hi = peak;
  while (lo > 0 && s.power[lo - 1] >= half) --lo;
  while (hi + 1 < s.power.size() && s.power[hi + 1] >= half) ++hi;
  m.lower_half = lo > 0 ? crossing(s, lo, lo - 1, half) : s.frequency[lo] - s.bin_width / 2;
  m.upper_half =
      hi + 1 < s.power.size() ? crossing(s, hi, hi + 1, half) : s.frequency[hi] + s.bin_width / 2;
  m.width = m.upper_half - m.lower_half;

  // Harmonics: the largest local value within ± max(width, 2 bins) of order × f0, above the
  // peak's own upper half-height crossing and the previous harmonic (a broad peak of a short
  // record must not be reported as its own harmonic).
  const double floor = median(s.power);
  const double reach = std::max(m.width, 2 * s.bin_width);
  double above = m.upper_half;
  for (int order = 2; order <= options.max_harmonic; ++order) {
    const double target = order * m.frequency;
    if (target - reach > s.frequency.back()) break;
    std::size_t best = s.power.size();
    for (std::size_t i = 0; i < s.power.size(); ++i) {
      if (s.frequency[i] > above && std::abs(s.frequency[i] - target) <= reach &&
          (best == s.power.size() || s.power[i] > s.power[best]))
        best = i;
    }
    if (best == s.power.size()) continue;
    const bool local_max = (best == 0 || s.power[best] >= s.power[best - 1]) &&
                           (best + 1 == s.power.size() || s.power[best] >= s.power[best + 1]);
    if (local_max && s.power[best] >= options.min_relative_power * m.power &&
        s.power[best] >= options.prominence * floor) {
      m.harmonics.push_back({order, s.frequency[best], s.power[best]});
      above = s.frequency[best];
    }
  }
  return m;
}

}  // namespace sfb::spectra
