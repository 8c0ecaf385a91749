#include "sfb/imaging/detection_output.hpp"

#include <cmath>

#include "sfb/core/error.hpp"
#include "sfb/schema/timeseries.hpp"
#include "sfb/schema/write.hpp"

namespace sfb::imaging {

using schema::write_scalar;
using schema::write_vector;

void mean_and_rms(const std::vector<std::vector<double>>& frames, std::vector<double>& mean,
                  std::vector<double>& rms) {
  const std::size_t n = frames.empty() ? 0 : frames.front().size();
  mean.assign(n, 0.0);
  rms.assign(n, 0.0);
  if (frames.empty()) return;
  for (const auto& f : frames)
    for (std::size_t i = 0; i < n; ++i) mean[i] += f[i];
  for (double& m : mean) m /= static_cast<double>(frames.size());
  for (const auto& f : frames)
    for (std::size_t i = 0; i < n; ++i) rms[i] += (f[i] - mean[i]) * (f[i] - mean[i]);
  for (double& r : rms) r = std::sqrt(r / static_cast<double>(frames.size()));
}

void write_detection(const schema::Group& measurements, const DetectionRecord& r) {
  const schema::Group g = measurements.create_group("detection");
  const DetectionSeries& s = r.series;
  const AreaGrid& grid = s.grid;
  schema::write_string(g, "source", r.source);
  if (!r.white_sheet.empty()) schema::write_string(g, "white_sheet", r.white_sheet);
  std::vector<double> x(grid.nx), z(grid.nz);
  for (int i = 0; i < grid.nx; ++i) x[i] = r.geometry.bed_x(s.roi.x + grid.centre_x(i));
  for (int k = 0; k < grid.nz; ++k)
    z[grid.nz - 1 - k] = r.geometry.bed_z(s.roi.y + grid.centre_y(k), r.image_height);
  write_vector(g, "x", x, "m");
  write_vector(g, "z", z, "m");
  write_vector<std::int64_t>(g, "area_size", {grid.area_width, grid.area_height}, "1");
  write_vector<std::int64_t>(g, "roi", {s.roi.x, s.roi.y, s.roi.width, s.roi.height}, "1");
  write_scalar(g, "pixel_size", r.geometry.pixel_size, "m");
  write_scalar(g, "magnification", r.geometry.magnification, "1");
  write_scalar(g, "threshold", r.settings.threshold, "1");
  write_scalar(g, "c_t", r.settings.c_t, "1");
  write_scalar(g, "eps_max", r.settings.eps_max, "1");
  write_scalar<std::int64_t>(g, "flicker_half_window", r.flicker_half_window, "1");

  // Every series below shares the clock of solids_fraction_2d.
  std::shared_ptr<schema::Clock> clock;
  {
    const schema::Shape frame{static_cast<hsize_t>(grid.nz), static_cast<hsize_t>(grid.nx)};
    schema::TimeSeries e2 = schema::TimeSeries::create<double>(g, "solids_fraction_2d", frame, "1");
    clock = e2.clock();
    schema::TimeSeries e3 =
        schema::TimeSeries::create<double>(g, "solids_fraction_3d", frame, "1", clock);
    schema::TimeSeries im = schema::TimeSeries::create<double>(g, "mean_intensity", {}, "1", clock);
    schema::TimeSeries sh =
        schema::TimeSeries::create<double>(g, "intensity_shift", {}, "1", clock);
    std::vector<std::vector<double>> f2, f3;
    for (std::size_t t = 0; t < s.time.size(); ++t) {
      clock->tick(s.step[t], s.time[t]);
      f2.push_back(flip_rows(s.eps_2d[t], grid.nx));
      f3.push_back(flip_rows(s.eps_3d[t], grid.nx));
      e2.write_current(f2.back().data());
      e3.write_current(f3.back().data());
      im.write_current(&s.frame_mean[t]);
      sh.write_current(&s.intensity_shift[t]);
    }
    for (auto [ts, frames] : {std::pair{&e2, &f2}, std::pair{&e3, &f3}}) {
      std::vector<double> mean, rms;
      mean_and_rms(*frames, mean, rms);
      schema::write_array(ts->group(), "mean", mean.data(), frame, "1");
      schema::write_array(ts->group(), "rms", rms.data(), frame, "1");
    }
  }

  if (r.calibration) {
    const Calibration& c = *r.calibration;
    const schema::Group cg = g.create_group("calibration");
    schema::write_string(cg, "source", c.source);
    write_scalar(cg, "target_solids_fraction_3d", c.target_eps_3d, "1");
    write_scalar(cg, "eps_max", c.eps_max, "1");
    write_vector(cg, "thresholds", c.thresholds, "1");
    write_vector(cg, "frame_mean_intensity", c.frame_means, "1");
    write_scalar(cg, "threshold", c.fit.threshold, "1");
    write_scalar(cg, "c_t", c.fit.c_t, "1");
    write_scalar(cg, "r2", c.fit.r2, "1");
    write_scalar<std::int64_t>(cg, "c_t_fitted", c.fit.fitted ? 1 : 0, "1");
    write_scalar(cg, "uncapped_ratio", c.uncapped_ratio, "1");
    if (r.bed) {
      write_scalar(cg, "particles", r.bed->particles, "1");
      write_scalar(cg, "particle_volume", r.bed->particle_volume, "m3");
      write_scalar(cg, "bed_width", r.bed->width, "m");
      write_scalar(cg, "bed_depth", r.bed->depth, "m");
      write_scalar(cg, "fov_height", r.bed->fov_height, "m");
      if (r.bed->packed_height) write_scalar(cg, "packed_height", *r.bed->packed_height, "m");
    }
  }
  g.set_attr("equations", std::string("eps_2d (2.11) with I' = c_x I - c_t (I_mean - <I_mean>) "
                                      "(2.4-2.8); eps_3d = min(eps_2d^1.5, eps_max) (2.12, 2.14)"));
}

DetectionData read_detection(const schema::Group& g) {
  DetectionData d;
  d.where = g.where();
  d.x = g.dataset("x").read<double>();
  d.z = g.dataset("z").read<double>();
  const auto area = g.dataset("area_size").read<std::int64_t>();
  if (area.size() != 2) throw InputError(g.file(), g.path() + "/area_size", "expected 2 values");
  d.area_width = static_cast<int>(area[0]);
  d.area_height = static_cast<int>(area[1]);
  const schema::SeriesView e2 = schema::open_series(g.group("solids_fraction_2d"));
  const schema::SeriesView e3 = schema::open_series(g.group("solids_fraction_3d"));
  const schema::Shape want{d.z.size(), d.x.size()};
  if (e2.frame != want || e3.frame != want || e2.frames() != e3.frames())
    throw InputError(g.file(), g.path(), "expected solids fractions of [T][len(z)][len(x)] frames");
  d.time = e3.time;
  for (std::size_t t = 0; t < e3.frames(); ++t) {
    d.eps_2d.push_back(e2.read_frame<double>(t));
    d.eps_3d.push_back(e3.read_frame<double>(t));
  }
  return d;
}

}  // namespace sfb::imaging
