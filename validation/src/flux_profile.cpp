#include "sfb/validation/flux_profile.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "sfb/core/error.hpp"
#include "sfb/schema/timeseries.hpp"

namespace sfb::validation {

double upward_width(std::span<const double> flux, double h) {
  if (flux.empty()) return 0;
  const auto top =
      static_cast<std::size_t>(std::max_element(flux.begin(), flux.end()) - flux.begin());
  if (!(flux[top] > 0)) return 0;
  auto centre = [&](std::size_t i) { return (static_cast<double>(i) + 0.5) * h; };
  // Where the flux falls from f_in > 0 (inside) to f_out <= 0 (outside), one cell further out.
  auto crossing = [&](std::size_t in, std::size_t out) {
    const double f_in = flux[in], f_out = flux[out];
    return centre(in) + (centre(out) - centre(in)) * f_in / (f_in - f_out);
  };
  std::size_t lo = top, hi = top;
  while (lo > 0 && flux[lo - 1] > 0) --lo;
  while (hi + 1 < flux.size() && flux[hi + 1] > 0) ++hi;
  const double left = lo > 0 ? crossing(lo, lo - 1) : centre(0);
  const double right = hi + 1 < flux.size() ? crossing(hi, hi + 1) : centre(flux.size() - 1);
  return right - left;
}

namespace {

struct ProfileReader {
  schema::SeriesView series;
  std::size_t nx = 0, ny = 0, nz = 0;
  double dx = 0;            // m, the cells' width
  std::size_t below = 0;    // the cell row whose centre lies at or below the height
  double upper_weight = 0;  // the row above's share of the interpolation
};

ProfileReader open_profile(const schema::Group& root, const std::string& run, double height) {
  const std::string path = "fields/solids_flux";
  if (!root.has_group(path))
    throw InputError(run, "/" + path, "expected the solids-flux frames ([output] fields)");
  const schema::Group g = root.group(path);
  ProfileReader r{schema::open_series(g)};
  const std::vector<std::int64_t> n = g.group("grid").dataset("shape").read<std::int64_t>();
  const std::vector<double> h = g.group("grid").dataset("spacing").read<double>();
  const std::vector<double> o = g.group("grid").dataset("origin").read<double>();
  r.nx = static_cast<std::size_t>(n.at(0));
  r.ny = static_cast<std::size_t>(n.at(1));
  r.nz = static_cast<std::size_t>(n.at(2));
  r.dx = h.at(0);
  // Row k's centre is at o_z + (k + 1/2) h_z; the height between two centres (or clamped).
  const double s =
      std::clamp((height - o.at(2)) / h.at(2) - 0.5, 0.0, static_cast<double>(r.nz) - 1);
  r.below = std::min(static_cast<std::size_t>(s), r.nz > 1 ? r.nz - 2 : 0);
  r.upper_weight = r.nz > 1 ? s - static_cast<double>(r.below) : 0;
  return r;
}

}  // namespace

std::vector<double> vertical_flux_profile(const schema::Group& root, const std::string& run,
                                          double height, double from, double to) {
  const ProfileReader r = open_profile(root, run, height);
  std::vector<double> sum(r.nx, 0.0);
  std::size_t frames = 0;
  for (std::size_t t = 0; t < r.series.frames(); ++t) {
    if (r.series.time[t] < from - 1e-12 || r.series.time[t] >= to - 1e-12) continue;
    const std::vector<double> v = r.series.read_frame<double>(t);
    ++frames;
    for (std::size_t j = 0; j < r.ny; ++j)
      for (std::size_t i = 0; i < r.nx; ++i) {
        const std::size_t lower = (r.below * r.ny + j) * r.nx + i;
        const std::size_t upper = r.nz > 1 ? lower + r.ny * r.nx : lower;
        sum[i] += (1 - r.upper_weight) * v[3 * lower + 2] + r.upper_weight * v[3 * upper + 2];
      }
  }
  if (frames == 0)
    throw InputError(
        run, "/fields/solids_flux",
        "expected frames between t = " + number_text(from) + " and " + number_text(to) + " s");
  for (double& s : sum) s /= static_cast<double>(frames * r.ny);
  return sum;
}

FluxProfileMeasures flux_profile_measures(const schema::Group& root, const std::string& run,
                                          double height, double skip, double end) {
  const double h = open_profile(root, run, height).dx;
  auto peak_of = [](const std::vector<double>& f) { return *std::max_element(f.begin(), f.end()); };
  const std::vector<double> whole = vertical_flux_profile(root, run, height, skip, end + 1);
  std::vector<double> peaks, widths;
  const double length = (end - skip) / kSegments;
  for (int k = 0; k < kSegments; ++k) {
    const double a = skip + k * length;
    const std::vector<double> f =
        vertical_flux_profile(root, run, height, a, k + 1 == kSegments ? end + 1 : a + length);
    peaks.push_back(peak_of(f));
    widths.push_back(upward_width(f, h));
  }
  return {{peak_of(whole), standard_error(peaks)},
          {upward_width(whole, h), standard_error(widths)}};
}

}  // namespace sfb::validation
