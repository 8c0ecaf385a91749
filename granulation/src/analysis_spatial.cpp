// Building blocks of the growth analytics: bins, histograms, the cumulative-fraction map of
// Fig. 7.5 and the constant/peak split of 7.4.3.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "sfb/granulation/analysis.hpp"

namespace sfb::granulation {

LogBins LogBins::make(double lo, double hi, int per_decade) {
  const double a = std::floor(std::log10(lo) * per_decade);
  double b = std::ceil(std::log10(hi) * per_decade);
  if (b <= a) b = a + 1;
  LogBins bins;
  for (double k = a; k <= b; k += 1) bins.edges.push_back(std::pow(10.0, k / per_decade));
  return bins;
}

std::size_t LogBins::bin(double v) const {
  const auto it = std::upper_bound(edges.begin(), edges.end(), v);
  if (it == edges.begin()) return 0;
  return std::min(static_cast<std::size_t>(it - edges.begin()) - 1, size() - 1);
}

std::vector<double> histogram_fractions(const std::vector<double>& v,
                                        const std::vector<double>& edges) {
  std::vector<double> h(edges.size() - 1, 0.0);
  for (double x : v) {
    const auto it = std::upper_bound(edges.begin(), edges.end(), x);
    std::size_t b = it == edges.begin() ? 0 : static_cast<std::size_t>(it - edges.begin()) - 1;
    h[std::min(b, h.size() - 1)] += 1;
  }
  for (double& x : h) x /= v.empty() ? 1.0 : double(v.size());
  return h;
}

void mean_and_sd(const std::vector<double>& v, double& mean, double& sd) {
  mean = v.empty() ? 0 : std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  sd = v.size() > 1 ? std::sqrt(ss / double(v.size() - 1)) : 0;
}

std::vector<double> cumulative_fraction_map(const std::vector<double>& values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return values[a] > values[b]; });
  const double total = std::accumulate(values.begin(), values.end(), 0.0);
  std::vector<double> out(values.size(), 0.0);
  if (!(total > 0)) return out;
  double sum = 0;
  for (std::size_t c : order) {
    sum += values[c];
    out[c] = sum / total;
  }
  return out;
}

double peak_split_rate(const LogBins& bins, const std::vector<double>& f) {
  if (f.empty()) return 0;
  const std::size_t peak =
      static_cast<std::size_t>(std::max_element(f.begin(), f.end()) - f.begin());
  std::vector<double> below;
  for (std::size_t b = 0; b < peak; ++b)
    if (f[b] > 0) below.push_back(f[b]);
  if (below.empty()) return bins.edges[peak];
  std::nth_element(below.begin(), below.begin() + below.size() / 2, below.end());
  const double plateau = below[below.size() / 2];
  std::size_t start = peak;
  while (start > 0 && f[start - 1] > 1.5 * plateau) --start;
  return bins.edges[start];
}

}  // namespace sfb::granulation
