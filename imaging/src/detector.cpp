#include "sfb/imaging/detector.hpp"

#include "sfb/core/error.hpp"
#include "sfb/imaging/correction.hpp"

namespace sfb::imaging {

Image corrected_frame(const FrameSource& frames, std::size_t t, const Corrections& c) {
  const Image full = frames.read(t);
  Image img =
      (c.roi.x == 0 && c.roi.y == 0 && c.roi.width == full.width && c.roi.height == full.height)
          ? full
          : crop(full, c.roi);
  if (c.spatial) apply_spatial_correction(img, *c.spatial);
  return img;
}

Calibration calibrate(const FrameSource& images, const Corrections& c, const AreaGrid& grid,
                      double target, double eps_max, const ProgressFn& progress) {
  Calibration cal;
  cal.source = images.source();
  cal.target_eps_3d = target;
  cal.eps_max = eps_max;
  if (!(target > 0 && target <= eps_max))
    throw InputError(images.source(), "calibration",
                     "expected the bed's solids fraction " + std::to_string(target) +
                         " (2.9) to lie in (0, eps_max = " + std::to_string(eps_max) + "]");
  double uncapped = 0;
  for (std::size_t t = 0; t < images.size(); ++t) {
    const Image img = corrected_frame(images, t, c);
    cal.frame_means.push_back(mean_intensity(img));
    try {
      cal.thresholds.push_back(calibrate_threshold(img, grid, target, eps_max));
    } catch (const InputError& e) {
      throw InputError(images.frame_name(t), "calibration", e.what());
    }
    uncapped += mean_solids_fraction_3d(img, cal.thresholds.back(), grid, 1.0) / target;
    if (progress) progress(static_cast<double>(t + 1) / images.size());
  }
  cal.uncapped_ratio = images.size() ? uncapped / images.size() : 1;
  cal.fit = fit_temporal_constant(cal.thresholds, cal.frame_means);
  return cal;
}

DetectionSeries detect(const FrameSource& frames, const Corrections& c, const AreaGrid& grid,
                       const DetectionSettings& s, const ProgressFn& progress) {
  DetectionSeries out;
  out.grid = grid;
  out.roi = c.roi;
  out.time = frames.times();
  out.step = frames.steps();
  const std::size_t n = frames.size();
  const bool temporal = s.c_t != 0;
  if (temporal) {
    for (std::size_t t = 0; t < n; ++t) {
      out.frame_mean.push_back(mean_intensity(corrected_frame(frames, t, c)));
      if (progress) progress(0.5 * (t + 1) / n);
    }
    out.intensity_shift = temporal_correction(out.frame_mean, s.c_t, c.flicker_half_window);
  }
  const double done = temporal ? 0.5 : 0.0;
  for (std::size_t t = 0; t < n; ++t) {
    const Image img = corrected_frame(frames, t, c);
    if (!temporal) {
      out.frame_mean.push_back(mean_intensity(img));
      out.intensity_shift.push_back(0.0);
    }
    // I' = c_x I - ΔI > I_T  ⇔  c_x I > I_T + ΔI  (2.8, 2.11)
    std::vector<double> e2 = solids_fraction_2d(img, s.threshold + out.intensity_shift[t], grid);
    std::vector<double> e3(e2.size());
    for (std::size_t a = 0; a < e2.size(); ++a) e3[a] = solids_fraction_3d(e2[a], s.eps_max);
    out.eps_2d.push_back(std::move(e2));
    out.eps_3d.push_back(std::move(e3));
    if (progress) progress(done + (1 - done) * (t + 1) / n);
  }
  return out;
}

}  // namespace sfb::imaging
