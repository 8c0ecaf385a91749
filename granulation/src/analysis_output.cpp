// write_growth: /measurements/granulation (docs/schema.md), a unit on every numeric dataset.
#include <string>

#include "sfb/granulation/analysis.hpp"
#include "sfb/schema/write.hpp"

namespace sfb::granulation {

namespace {

using schema::Group;
using schema::write_array;
using schema::write_scalar;
using schema::write_vector;

void write_map(const Group& g, const std::string& name, const std::vector<double>& v,
               std::size_t nz, std::size_t nx, const std::string& unit) {
  write_array(g, name, v.data(), {nz, nx}, unit);
}

void write_period(const Group& g, const PeriodStats& p, const LogBins& bins) {
  write_scalar(g, "period", p.period, "s");
  write_scalar(g, "periods", p.periods, "1");
  write_scalar(g, "samples", p.samples, "1");
  write_scalar(g, "growing_samples", p.growing, "1");
  write_vector(g, "rate_edges", bins.edges, "m3 s-1");
  write_vector(g, "frequency", p.frequency, "1");
  write_vector(g, "growth_fraction", p.growth_fraction, "1");
  write_scalar(g, "total_growth", p.total_growth, "m3");
}

}  // namespace

void write_growth(const Group& measurements, const GrowthAnalysis& a, const AnalysisOptions& o) {
  const Group g = measurements.create_group("granulation");
  schema::write_string(g, "source", a.source);
  write_scalar(g, "particles", static_cast<std::int64_t>(a.particles), "1");
  write_scalar(g, "frames", static_cast<std::int64_t>(a.frames), "1");
  write_scalar(g, "frame_interval", a.frame_interval, "s");
  write_scalar(g, "start_time", a.start_time, "s");
  write_scalar(g, "end_time", a.end_time, "s");
  g.set_attr("definitions",
             std::string("growth dV = 4/3 pi (r_end^3 - r_start^3) per particle and analysis "
                         "period; rate dV/period; positions at the period's midpoint; see "
                         "docs/granulate.md"));

  const Group psd = g.create_group("psd");
  write_vector(psd, "edges", a.psd_edges, "m");
  write_vector(psd, "before", a.psd_before, "1");
  write_vector(psd, "after", a.psd_after, "1");
  write_scalar(psd, "mean_before", a.mean_before, "m");
  write_scalar(psd, "sd_before", a.sd_before, "m");
  write_scalar(psd, "mean_after", a.mean_after, "m");
  write_scalar(psd, "sd_after", a.sd_after, "m");

  const Group pp = g.create_group("per_particle");
  write_vector(pp, "diameter_initial", a.diameter_initial, "m");
  write_vector(pp, "diameter_final", a.diameter_final, "m");
  write_vector(pp, "mean_growth_rate", a.mean_growth_rate, "m3 s-1");

  const Group h = g.create_group("histories");
  const std::size_t k = a.track_index.size();
  write_vector(h, "index", a.track_index, "1");
  write_vector(h, "id", a.track_id, "1");
  write_vector(h, "time", a.history_time, "s");
  write_array(h, "radius", a.history_radius.data(), {a.history_time.size(), k}, "m");
  write_array(h, "z", a.history_z.data(), {a.history_time.size(), k}, "m");

  const Group periods = g.create_group("periods");
  for (std::size_t i = 0; i < a.periods.size(); ++i)
    write_period(periods.create_group(std::to_string(i)), a.periods[i], a.rate_bins);

  const Group gr = g.create_group("growth");
  write_period(gr, a.periods[0], a.rate_bins);
  write_scalar(gr, "split_rate", a.split_rate, "m3 s-1");
  gr.set_attr("split", std::string(a.split_given ? "given (--peak-rate)" : "from the data"));
  write_scalar(gr, "constant_fraction", a.constant_fraction, "1");
  write_scalar(gr, "peak_fraction", a.peak_fraction, "1");
  write_vector(gr, "diameter_edges", a.diameter_edges, "m");
  write_vector(gr, "diameter_samples", a.diameter_samples, "1");
  write_vector(gr, "per_projected_area", a.per_area, "m s-1");
  write_vector(gr, "per_diameter", a.per_diameter, "m2 s-1");
  write_vector(gr, "per_volume", a.per_volume, "s-1");

  const Group cat = gr.create_group("categories");
  cat.set_attr("names", std::string("small medium large"));
  write_array(cat, "diameter_limits", a.category_limits.data(), {2}, "m");
  write_array(cat, "particles", a.category_particles.data(), {3}, "1");
  write_array(cat, "growth_fraction", a.category_growth.data(), {3}, "1");
  write_vector(cat, "area_rate_edges", a.area_rate_bins.edges, "m s-1");
  write_array(cat, "fraction", a.category_fraction.data(), {3, a.area_rate_bins.size()}, "1");

  const Group sp = g.create_group("spatial");
  write_scalar(sp, "cell_x", o.cell_x, "m");
  write_scalar(sp, "cell_z", o.cell_z, "m");
  write_vector(sp, "x_edges", a.x_edges, "m");
  write_vector(sp, "z_edges", a.z_edges, "m");
  write_map(sp, "growth", a.cell_growth, a.nz, a.nx, "m3");
  write_map(sp, "cumulative_fraction", a.cumulative_fraction, a.nz, a.nx, "1");
  write_map(sp, "solids_fraction", a.solids_fraction, a.nz, a.nx, "1");
  write_array(sp, "spout_x", a.spout_x.data(), {2}, "m");
  write_vector(sp, "spout_solids_fraction", a.spout_solids_fraction, "1");

  const Group d = g.create_group("droplets");
  write_scalar(d, "droplet_mass", a.droplet_mass, "kg");
  write_scalar(d, "injected", a.injected, "1");
  write_scalar(d, "absorbed", a.absorbed, "1");
  write_scalar(d, "pending", a.pending, "1");
  write_scalar(d, "removed", a.removed, "1");
  write_scalar(d, "in_flight", a.in_flight, "1");
  write_vector(d, "height_edges", a.height_edges, "m");
  write_vector(d, "fraction_remaining", a.fraction_remaining, "1");
  write_vector(d, "height_count_mean", a.height_count_mean, "1");
  write_vector(d, "x_edges", a.gx_edges, "m");
  write_vector(d, "z_edges", a.gz_edges, "m");
  write_map(d, "deposited_mass", a.deposited_mass, a.gnz, a.gnx, "kg");
  write_map(d, "deposited_cumulative_fraction", a.deposited_cumulative, a.gnz, a.gnx, "1");
}

}  // namespace sfb::granulation
