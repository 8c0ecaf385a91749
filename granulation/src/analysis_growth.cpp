// analyse_growth: one pass over the particle frames (frame by frame, so a 20 s run of 40,000
// particles at 250 Hz never has to fit in memory), then the droplet observables.
#include <algorithm>
#include <cmath>
#include <numeric>

#include "analysis_input.hpp"
#include "sfb/core/error.hpp"
#include "sfb/granulation/analysis.hpp"

namespace sfb::granulation {

namespace {

constexpr double kSphere = 4.0 / 3.0 * M_PI;

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// Frames per period; InputError unless the period is a whole number of frame intervals that
// fits in the record.
std::int64_t frames_per(double period, double interval, std::size_t frames, const char* option) {
  const double k = std::round(period / interval);
  if (!(period > 0) || k < 1 || std::abs(k * interval - period) > 1e-6 * period)
    throw InputError("", option,
                     "expected a positive multiple of the frame interval " + num(interval) +
                         " s, found " + num(period) + " s");
  if (k > double(frames - 1))
    throw InputError("", option,
                     "expected at most the record length " + num(interval * double(frames - 1)) +
                         " s, found " + num(period) + " s");
  return static_cast<std::int64_t>(k);
}

std::vector<double> uniform_edges(double lo, double hi, std::size_t bins) {
  if (!(hi > lo)) hi = lo * (1 + 1e-6) + 1e-12;
  std::vector<double> e(bins + 1);
  for (std::size_t i = 0; i <= bins; ++i) e[i] = lo + (hi - lo) * double(i) / double(bins);
  return e;
}

std::size_t edge_bin(const std::vector<double>& e, double v) {
  const auto it = std::upper_bound(e.begin(), e.end(), v);
  const std::size_t b = it == e.begin() ? 0 : static_cast<std::size_t>(it - e.begin()) - 1;
  return std::min(b, e.size() - 2);
}

template <class T>
T scalar(const schema::Group& g, const std::string& name) {
  if (!g.has_dataset(name))
    throw InputError(g.file(), g.path() + "/" + name,
                     "expected a droplet property (dpm-run writes it)");
  const std::vector<T> v = g.dataset(name).read<T>();
  if (v.size() != 1) throw InputError(g.file(), g.path() + "/" + name, "expected a scalar");
  return v[0];
}

std::vector<double> numbers(const schema::Group& g, const std::string& name, std::size_t n) {
  if (!g.has_dataset(name))
    throw InputError(g.file(), g.path() + "/" + name,
                     "expected a droplet property (dpm-run writes it)");
  std::vector<double> v = g.dataset(name).read<double>();
  if (n && v.size() != n)
    throw InputError(g.file(), g.path() + "/" + name, "expected " + std::to_string(n) + " values");
  return v;
}

void read_droplets(const detail::RunFrames& run, GrowthAnalysis& a) {
  const schema::Group& g = run.droplets();
  a.droplet_mass = scalar<double>(g, "droplet_mass");
  a.height_edges = numbers(g, "height_edges", 0);
  a.injected = detail::last_frame<std::int64_t>(g, "injected", {})[0];
  a.absorbed = detail::last_frame<std::int64_t>(g, "absorbed", {})[0];
  a.pending = detail::last_frame<std::int64_t>(g, "pending", {})[0];
  a.removed = detail::last_frame<std::int64_t>(g, "removed", {})[0];
  a.in_flight = detail::last_frame<std::int64_t>(g, "in_flight", {})[0];
  const std::size_t edges = a.height_edges.size();
  const std::vector<std::int64_t> cross = detail::last_frame<std::int64_t>(g, "crossings", {edges});
  a.fraction_remaining.assign(edges, 0.0);
  for (std::size_t e = 0; e < edges; ++e)
    a.fraction_remaining[e] = a.injected > 0 ? double(cross[e]) / double(a.injected) : 0.0;
  if (edges >= 2) {
    detail::last_frame<std::int64_t>(g, "height_count", {edges - 1});  // shape check
    const schema::SeriesView s = schema::open_series(g.group("height_count"));
    const std::vector<double> all = s.value.read<double>();
    a.height_count_mean.assign(edges - 1, 0.0);
    for (std::size_t i = 0; i < all.size(); ++i) a.height_count_mean[i % (edges - 1)] += all[i];
    for (double& v : a.height_count_mean) v /= double(s.frames());
  }
  // The exact deposition map on the gas grid, summed over the depth.
  if (!g.has_group("grid")) throw InputError(g.file(), g.path() + "/grid", "expected the gas grid");
  const schema::Group grid = g.group("grid");
  const std::vector<double> origin = numbers(grid, "origin", 3), h = numbers(grid, "spacing", 3);
  const std::vector<double> shape = numbers(grid, "shape", 3);
  const auto gx = static_cast<std::size_t>(shape[0]), gy = static_cast<std::size_t>(shape[1]),
             gz = static_cast<std::size_t>(shape[2]);
  const std::vector<double> dep = detail::last_frame<double>(g, "deposited_mass", {gz, gy, gx});
  a.gnx = gx, a.gnz = gz;
  a.gx_edges = uniform_edges(origin[0], origin[0] + h[0] * double(gx), gx);
  a.gz_edges = uniform_edges(origin[2], origin[2] + h[2] * double(gz), gz);
  a.deposited_mass.assign(gx * gz, 0.0);
  for (std::size_t k = 0; k < gz; ++k)
    for (std::size_t j = 0; j < gy; ++j)
      for (std::size_t i = 0; i < gx; ++i)
        a.deposited_mass[k * gx + i] += dep[(k * gy + j) * gx + i];
  a.deposited_cumulative = cumulative_fraction_map(a.deposited_mass);
}

struct PeriodRun {
  std::int64_t frames;
  PeriodStats stats;
  std::vector<double> r0, x0;  // at the period's start
};

}  // namespace

GrowthAnalysis analyse_growth(const std::string& file, const AnalysisOptions& o) {
  const detail::RunFrames run(file);
  GrowthAnalysis a;
  a.source = file;
  a.particles = run.particles();
  a.frames = run.frames();
  a.frame_interval = run.interval();
  a.start_time = run.time().front();
  a.end_time = run.time().back();
  a.box_offset = run.box_offset();
  a.box_edges = run.box_edges();
  const std::size_t n = a.particles, frames = a.frames;
  if (!(o.cell_x > 0 && o.cell_z > 0))
    throw InputError("", "--cell", "expected two positive lengths (x, z) in m");

  std::vector<PeriodRun> runs;
  runs.push_back({frames_per(o.period, a.frame_interval, frames, "--period"), {}, {}, {}});
  std::vector<double> compare;
  for (double p : o.compare_periods) {
    try {
      runs.push_back({frames_per(p, a.frame_interval, frames, "--compare-periods"), {}, {}, {}});
      compare.push_back(p);
    } catch (const InputError&) {
      if (!o.skip_unfit_compare_periods) throw;
    }
  }

  read_droplets(run, a);
  const schema::Group& dg = run.droplets();
  const double d_drop = scalar<double>(dg, "droplet_diameter");
  const double flow = scalar<double>(dg, "volume_flow");
  const double v_drop = M_PI / 6 * d_drop * d_drop * d_drop;
  const std::vector<double> inj_x = numbers(dg, "injection_x", 2);
  a.spout_x = o.spout_x ? *o.spout_x : std::array<double, 2>{inj_x[0], inj_x[1]};

  // First and last frames: PSD (Table 7.5), per-particle growth (Fig. 7.4), default tracks.
  const std::vector<double> r_first = run.radius(0), r_last = run.radius(frames - 1);
  a.diameter_initial.resize(n), a.diameter_final.resize(n), a.mean_growth_rate.resize(n);
  const double duration = a.end_time - a.start_time;
  for (std::size_t i = 0; i < n; ++i) {
    a.diameter_initial[i] = 2 * r_first[i];
    a.diameter_final[i] = 2 * r_last[i];
    a.mean_growth_rate[i] = kSphere * (std::pow(r_last[i], 3) - std::pow(r_first[i], 3)) / duration;
  }
  const auto [dmin, dmax0] =
      std::minmax_element(a.diameter_initial.begin(), a.diameter_initial.end());
  const double d_lo = *dmin, d_hi = std::max(*dmax0, *std::max_element(a.diameter_final.begin(),
                                                                       a.diameter_final.end()));
  a.psd_edges = uniform_edges(d_lo, d_hi, static_cast<std::size_t>(o.psd_bins));
  a.psd_before = histogram_fractions(a.diameter_initial, a.psd_edges);
  a.psd_after = histogram_fractions(a.diameter_final, a.psd_edges);
  mean_and_sd(a.diameter_initial, a.mean_before, a.sd_before);
  mean_and_sd(a.diameter_final, a.mean_after, a.sd_after);

  const std::vector<std::int64_t> ids = run.ids();
  if (!o.track.empty()) {
    for (std::int64_t t : o.track)
      if (t < 0 || t >= static_cast<std::int64_t>(n))
        throw InputError("", "--track",
                         "expected particle indices 0 .. " + std::to_string(n - 1) + ", found " +
                             std::to_string(t));
    a.track_index = o.track;
  } else {
    std::vector<std::int64_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::int64_t p, std::int64_t q) {
      return a.mean_growth_rate[std::size_t(p)] > a.mean_growth_rate[std::size_t(q)];
    });
    order.resize(std::min(n, o.track_default));
    a.track_index = order;
  }
  for (std::int64_t t : a.track_index) a.track_id.push_back(ids[std::size_t(t)]);
  const std::size_t tracks = a.track_index.size();

  // Bins: a single droplet in the longest period up to the whole droplet flow.
  double p_min = o.period, p_max = o.period;
  for (double p : compare) p_min = std::min(p_min, p), p_max = std::max(p_max, p);
  const double rate_hi = 2 * std::max(flow, v_drop / p_min);
  a.rate_bins = LogBins::make(0.5 * v_drop / p_max, rate_hi, o.bins_per_decade);
  const double r_lo = 0.5 * d_lo, r_hi = 0.5 * d_hi;
  a.area_rate_bins = LogBins::make(0.5 * v_drop / (o.period * M_PI * r_hi * r_hi),
                                   rate_hi / (M_PI * r_lo * r_lo), o.bins_per_decade);
  for (PeriodRun& p : runs) {
    p.stats.period = double(p.frames) * a.frame_interval;
    p.stats.frequency.assign(a.rate_bins.size(), 0.0);
    p.stats.growth_fraction.assign(a.rate_bins.size(), 0.0);
  }
  a.diameter_edges = uniform_edges(d_lo, d_hi, static_cast<std::size_t>(o.diameter_bins));
  const std::size_t nd = a.diameter_edges.size() - 1;
  a.diameter_samples.assign(nd, 0);
  a.per_area.assign(nd, 0.0), a.per_diameter.assign(nd, 0.0), a.per_volume.assign(nd, 0.0);
  a.category_limits = {a.mean_before - 0.5 * a.sd_before, a.mean_before + 0.5 * a.sd_before};
  std::vector<int> category(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double d = a.diameter_initial[i];
    category[i] = d < a.category_limits[0] ? 0 : d > a.category_limits[1] ? 2 : 1;
    ++a.category_particles[std::size_t(category[i])];
  }
  a.category_fraction.assign(3 * a.area_rate_bins.size(), 0.0);

  // Analysis cells: cell_x x whole depth x cell_z from the box's lower corner.
  a.nx = static_cast<std::size_t>(std::max(1.0, std::ceil(a.box_edges[0] / o.cell_x - 1e-9)));
  a.nz = static_cast<std::size_t>(std::max(1.0, std::ceil(a.box_edges[2] / o.cell_z - 1e-9)));
  a.x_edges = uniform_edges(a.box_offset[0], a.box_offset[0] + o.cell_x * double(a.nx), a.nx);
  a.z_edges = uniform_edges(a.box_offset[2], a.box_offset[2] + o.cell_z * double(a.nz), a.nz);
  a.cell_growth.assign(a.nx * a.nz, 0.0);
  a.solids_fraction.assign(a.nx * a.nz, 0.0);
  auto cell_of = [&](double x, double z) {
    const auto i = static_cast<std::size_t>(
        std::clamp(std::floor((x - a.box_offset[0]) / o.cell_x), 0.0, double(a.nx - 1)));
    const auto k = static_cast<std::size_t>(
        std::clamp(std::floor((z - a.box_offset[2]) / o.cell_z), 0.0, double(a.nz - 1)));
    return k * a.nx + i;
  };

  a.history_time = run.time();
  a.history_radius.resize(frames * tracks), a.history_z.resize(frames * tracks);
  for (std::size_t f = 0; f < frames; ++f) {
    const std::vector<double> r = f == 0 ? r_first : f + 1 == frames ? r_last : run.radius(f);
    const std::vector<double> x = run.position(f);
    for (std::size_t t = 0; t < tracks; ++t) {
      const auto i = static_cast<std::size_t>(a.track_index[t]);
      a.history_radius[f * tracks + t] = r[i];
      a.history_z[f * tracks + t] = x[3 * i + 2];
    }
    for (std::size_t i = 0; i < n; ++i)
      a.solids_fraction[cell_of(x[3 * i], x[3 * i + 2])] += kSphere * r[i] * r[i] * r[i];
    for (std::size_t pi = 0; pi < runs.size(); ++pi) {
      PeriodRun& p = runs[pi];
      if (f > 0 && std::int64_t(f) % p.frames == 0) {
        const double period = p.stats.period;
        ++p.stats.periods;
        for (std::size_t i = 0; i < n; ++i) {
          const double r0 = p.r0[i], dv = kSphere * (r[i] * r[i] * r[i] - r0 * r0 * r0);
          ++p.stats.samples;
          if (pi == 0) {  // Figs. 7.12-7.14 average over every period, growing or not
            const std::size_t db = edge_bin(a.diameter_edges, 2 * r0);
            ++a.diameter_samples[db];
            a.per_area[db] += dv / (period * M_PI * r0 * r0);
            a.per_diameter[db] += dv / (period * 2 * r0);
            a.per_volume[db] += dv / (period * kSphere * r0 * r0 * r0);
          }
          if (!(dv > 0)) continue;
          ++p.stats.growing;
          const std::size_t b = a.rate_bins.bin(dv / period);
          p.stats.frequency[b] += 1;
          p.stats.growth_fraction[b] += dv;
          p.stats.total_growth += dv;
          if (pi == 0) {
            const auto c = static_cast<std::size_t>(category[i]);
            a.category_growth[c] += dv;
            a.category_fraction[c * a.area_rate_bins.size() +
                                a.area_rate_bins.bin(dv / (period * M_PI * r0 * r0))] += dv;
            const double xm = 0.5 * (p.x0[3 * i] + x[3 * i]);
            const double zm = 0.5 * (p.x0[3 * i + 2] + x[3 * i + 2]);
            a.cell_growth[cell_of(xm, zm)] += dv;
          }
        }
      }
      if (std::int64_t(f) % p.frames == 0) {
        p.r0 = r;
        if (pi == 0) p.x0 = x;
      }
    }
  }

  for (PeriodRun& p : runs) {
    for (double& v : p.stats.frequency) v /= p.stats.samples > 0 ? double(p.stats.samples) : 1.0;
    for (double& v : p.stats.growth_fraction)
      v /= p.stats.total_growth > 0 ? p.stats.total_growth : 1.0;
    a.periods.push_back(std::move(p.stats));
  }
  for (std::size_t b = 0; b < nd; ++b) {
    const double k = a.diameter_samples[b] > 0 ? double(a.diameter_samples[b]) : 1.0;
    a.per_area[b] /= k, a.per_diameter[b] /= k, a.per_volume[b] /= k;
  }
  const double total = a.periods[0].total_growth;
  for (std::size_t c = 0; c < 3; ++c) {
    const double g = a.category_growth[c];
    for (std::size_t b = 0; b < a.area_rate_bins.size(); ++b)
      a.category_fraction[c * a.area_rate_bins.size() + b] /= g > 0 ? g : 1.0;
    a.category_growth[c] /= total > 0 ? total : 1.0;
  }
  a.split_given = o.peak_rate > 0;
  a.split_rate =
      a.split_given ? o.peak_rate : peak_split_rate(a.rate_bins, a.periods[0].growth_fraction);
  for (std::size_t b = 0; b < a.rate_bins.size(); ++b)
    (a.rate_bins.edges[b] < a.split_rate ? a.constant_fraction : a.peak_fraction) +=
        a.periods[0].growth_fraction[b];

  a.cumulative_fraction = cumulative_fraction_map(a.cell_growth);
  const double cell_volume = o.cell_x * a.box_edges[1] * o.cell_z;
  for (double& v : a.solids_fraction) v /= double(frames) * cell_volume;
  // The spout channel: the cell columns whose centres lie over the spout (at least the one
  // under the spout's middle).
  std::vector<std::size_t> columns;
  for (std::size_t i = 0; i < a.nx; ++i) {
    const double xc = 0.5 * (a.x_edges[i] + a.x_edges[i + 1]);
    if (xc >= a.spout_x[0] && xc <= a.spout_x[1]) columns.push_back(i);
  }
  if (columns.empty()) columns.push_back(cell_of(0.5 * (a.spout_x[0] + a.spout_x[1]), 0) % a.nx);
  a.spout_solids_fraction.assign(a.nz, 0.0);
  for (std::size_t k = 0; k < a.nz; ++k) {
    for (std::size_t i : columns) a.spout_solids_fraction[k] += a.solids_fraction[k * a.nx + i];
    a.spout_solids_fraction[k] /= double(columns.size());
  }
  return a;
}

}  // namespace sfb::granulation
