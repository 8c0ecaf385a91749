#pragma once
// The particle-detection procedure over an image sequence (thesis 2.2): corrections (2.7,
// 2.4-2.8), the threshold calibration on a bed with every particle in view (2.9-2.14,
// Fig. 2.6), and ε_s,2D / ε_s,3D per area and frame.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sfb/imaging/area_grid.hpp"
#include "sfb/imaging/detection.hpp"
#include "sfb/imaging/frame_source.hpp"

namespace sfb::imaging {

// Called with the fraction done, for a progress display.
using ProgressFn = std::function<void(double)>;

struct Corrections {
  Rect roi;                      // the analysed part of every frame
  std::optional<Image> spatial;  // c_x over the roi (2.7); none = all ones
  int flicker_half_window = -1;  // n of 2.6 (frames); < 0 = the whole record
};

// Spatially corrected frame t of `frames`, cut to the roi (the c_x I term of 2.8).
Image corrected_frame(const FrameSource& frames, std::size_t t, const Corrections& c);

struct Calibration {
  std::string source;               // the calibration images
  double target_eps_3d = 0;         // (2.9)
  double eps_max = 1;               // (2.10), or as given
  std::vector<double> thresholds;   // I_T per calibration frame (2.13)
  std::vector<double> frame_means;  // Ī per calibration frame (2.5)
  TemporalFit fit;                  // Fig. 2.6: I_T and c_t
  // Mean over the frames of the uncapped mean eps_s,2D^1.5 at each frame's threshold over the
  // target: 1 without a binding cap. Well above 1 the cap eps_max, not the threshold, met the
  // target: the threshold fell towards the background (a bed whose packed areas, capped, cannot
  // reach the target whole).
  double uncapped_ratio = 1;
};
// Above this uncapped_ratio particle-detect warns.
inline constexpr double kUncappedRatioWarning = 1.5;

// Finds I_T for every frame of `images` (2.13 with 2.14) and fits c_t (Fig. 2.6).
Calibration calibrate(const FrameSource& images, const Corrections& c, const AreaGrid& grid,
                      double target_eps_3d, double eps_max, const ProgressFn& progress = {});

struct DetectionSettings {
  double threshold = 0;  // I_T
  double c_t = 0;        // temporal correction constant (2.4); 0 = none
  double eps_max = 1;    // (2.14)
};

struct DetectionSeries {
  AreaGrid grid;
  Rect roi;
  std::vector<double> time;
  std::vector<std::int64_t> step;
  std::vector<double> frame_mean;                   // Ī(t) of the spatially corrected frames (2.5)
  std::vector<double> intensity_shift;              // ΔI(t) (2.4)
  std::vector<std::vector<double>> eps_2d, eps_3d;  // per frame, areas row-major from the top
};

// Two passes over the frames: Ī(t) first (the local average of 2.6 needs it), then the
// corrected frames (2.8) thresholded per area.
DetectionSeries detect(const FrameSource& frames, const Corrections& c, const AreaGrid& grid,
                       const DetectionSettings& s, const ProgressFn& progress = {});

}  // namespace sfb::imaging
