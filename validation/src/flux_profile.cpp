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

namespace {

// Adds frame t's profile (the vertical component at the height, averaged later) into sum.
void add_frame(const ProfileReader& r, std::size_t t, std::vector<double>& sum) {
  const std::vector<double> v = r.series.read_frame<double>(t);
  for (std::size_t j = 0; j < r.ny; ++j)
    for (std::size_t i = 0; i < r.nx; ++i) {
      const std::size_t lower = (r.below * r.ny + j) * r.nx + i;
      const std::size_t upper = r.nz > 1 ? lower + r.ny * r.nx : lower;
      sum[i] += (1 - r.upper_weight) * v[3 * lower + 2] + r.upper_weight * v[3 * upper + 2];
    }
}

std::vector<double> mean_of(std::vector<double> sum, std::size_t frames, const ProfileReader& r,
                            const std::string& run, double from, double to) {
  if (frames == 0)
    throw InputError(
        run, "/fields/solids_flux",
        "expected frames between t = " + number_text(from) + " and " + number_text(to) + " s");
  for (double& s : sum) s /= static_cast<double>(frames * r.ny);
  return sum;
}

}  // namespace

std::vector<double> vertical_flux_profile(const schema::Group& root, const std::string& run,
                                          double height, double from, double to) {
  const ProfileReader r = open_profile(root, run, height);
  std::vector<double> sum(r.nx, 0.0);
  std::size_t frames = 0;
  for (std::size_t t = 0; t < r.series.frames(); ++t) {
    if (r.series.time[t] < from - 1e-12 || r.series.time[t] >= to - 1e-12) continue;
    add_frame(r, t, sum);
    ++frames;
  }
  return mean_of(std::move(sum), frames, r, run, from, to);
}

FluxProfileMeasures flux_profile_measures(const schema::Group& root, const std::string& run,
                                          double height, double skip, double end) {
  // One pass over the frames: the whole record's sum and each segment's (a frame on a
  // segment's bound opens the next, as in vertical_flux_profile).
  const ProfileReader r = open_profile(root, run, height);
  const double length = (end - skip) / kSegments;
  std::vector<double> whole(r.nx, 0.0);
  std::vector<std::vector<double>> part(kSegments, std::vector<double>(r.nx, 0.0));
  std::size_t frames = 0;
  std::vector<std::size_t> part_frames(kSegments, 0);
  for (std::size_t t = 0; t < r.series.frames(); ++t) {
    const double time = r.series.time[t];
    if (time < skip - 1e-12 || time >= end + 1 - 1e-12) continue;
    add_frame(r, t, whole);
    ++frames;
    const auto k = static_cast<std::size_t>(
        std::clamp(std::floor((time - skip + 1e-12) / length), 0.0, kSegments - 1.0));
    add_frame(r, t, part[k]);
    ++part_frames[k];
  }
  auto peak_of = [](const std::vector<double>& f) { return *std::max_element(f.begin(), f.end()); };
  const std::vector<double> mean = mean_of(std::move(whole), frames, r, run, skip, end);
  std::vector<double> peaks, widths;
  for (std::size_t k = 0; k < part.size(); ++k) {
    const double a = skip + static_cast<double>(k) * length;
    const std::vector<double> f =
        mean_of(std::move(part[k]), part_frames[k], r, run, a, a + length);
    peaks.push_back(peak_of(f));
    widths.push_back(upward_width(f, r.dx));
  }
  return {{peak_of(mean), standard_error(peaks)},
          {upward_width(mean, r.dx), standard_error(widths)}};
}

}  // namespace sfb::validation
