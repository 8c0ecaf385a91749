// Particle detection (thesis 2.2): ε per area (2.11, 2.12, 2.14), the threshold calibration
// (2.13), the white-sheet correction (2.7) and the temporal correction of lamp flicker with
// c_t fitted from I_T against Ī (2.4-2.8, Fig. 2.6).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "../support/temp_dir.hpp"
#include "sfb/core/error.hpp"
#include "sfb/imaging/correction.hpp"
#include "sfb/imaging/detection.hpp"
#include "sfb/imaging/detector.hpp"
#include "sfb/imaging/image_files.hpp"

namespace fs = std::filesystem;
using namespace sfb::imaging;
using sfb::test::TempDir;

namespace {

// A bed image: shaded discs of radius 4 px (grey 200 at the centre, 100 at the rim) on a dark
// background (20), their number falling with height so the areas differ; `light` multiplies
// every pixel.
Image bed_image(int w, int h, std::uint64_t seed, const std::function<double(int, int)>& light) {
  Image img(w, h, 20.0f);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  for (int n = 0; n < w * h / 60; ++n) {
    const double cx = u(rng) * w, cy = h * std::sqrt(u(rng));  // denser at the bottom
    for (int y = std::max(0, int(cy) - 5); y < std::min(h, int(cy) + 6); ++y)
      for (int x = std::max(0, int(cx) - 5); x < std::min(w, int(cx) + 6); ++x)
        if (const double r2 = (x - cx) * (x - cx) + (y - cy) * (y - cy); r2 < 16)
          img.at(x, y) = static_cast<float>(200 * (0.5 + 0.5 * std::sqrt(1 - r2 / 16)));
  }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.at(x, y) *= static_cast<float>(light(x, y));
  return img;
}

double uniform(int, int) {
  return 1.0;
}

}  // namespace

TEST(Detection, SolidsFractionPerArea) {
  Image img(8, 4, 10.0f);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 3; ++x) img.at(x, y) = 100.0f;  // area 0: 12 of 16 pixels bright
  img.at(5, 0) = 100.0f;                                // area 1: 1 of 16
  const AreaGrid g = make_area_grid(8, 4, 4, 4);
  ASSERT_EQ(g.count(), 2u);
  const auto e = solids_fraction_2d(img, 50, g);
  EXPECT_DOUBLE_EQ(e[0], 0.75);
  EXPECT_DOUBLE_EQ(e[1], 1.0 / 16);
  EXPECT_DOUBLE_EQ(solids_fraction_3d(0.75, 1.0), std::pow(0.75, 1.5));  // (2.12)
  EXPECT_DOUBLE_EQ(solids_fraction_3d(0.9, 0.6), 0.6);                   // (2.14)
  // A pixel equal to the threshold is not a particle (2.1, 2.2).
  EXPECT_DOUBLE_EQ(solids_fraction_2d(img, 100, g)[0], 0.0);
  EXPECT_THROW(make_area_grid(8, 4, 16, 4), sfb::InputError);
}

TEST(Detection, CalibrationReachesTheBedsSolidsFraction) {
  // 2.9 and 2.10: N_p V_p / (W D h).
  CalibrationBed bed{1000, 1e-9, 0.1, 0.01, 0.05, 0.02};
  EXPECT_DOUBLE_EQ(bed.eps_3d(), 0.02);
  EXPECT_DOUBLE_EQ(*bed.eps_max(), 0.05);
  // A ramp image: the threshold for a given mean ε_3D is found to within one grey level.
  Image ramp(64, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) ramp.at(x, y) = static_cast<float>(x * 4);
  const AreaGrid g = make_area_grid(64, 64, 64, 64);
  const double t = calibrate_threshold(ramp, g, std::pow(0.25, 1.5), 1.0);
  EXPECT_NEAR(mean_solids_fraction_3d(ramp, t, g, 1.0), std::pow(0.25, 1.5), 1e-9);
  EXPECT_GE(t, 188.0);  // 16 of 64 columns (x ≥ 48, grey ≥ 192) above it
  EXPECT_LT(t, 192.0);
  EXPECT_THROW(calibrate_threshold(ramp, g, 0.5, 0.4), sfb::InputError);
}

TEST(Detection, WhiteSheetRemovesNonUniformLighting) {
  const TempDir dir("sfb_detect_white");
  auto light = [](int x, int y) {
    return 1.0 -
           0.35 * ((x - 80.0) * (x - 80.0) + (y - 60.0) * (y - 60.0)) / (80.0 * 80.0 + 60.0 * 60.0);
  };
  const Image flat = bed_image(160, 120, 3, uniform);
  const Image lit = bed_image(160, 120, 3, light);
  for (int k = 0; k < 3; ++k) {
    Image sheet(160, 120);
    for (int y = 0; y < 120; ++y)
      for (int x = 0; x < 160; ++x) sheet.at(x, y) = static_cast<float>(230 * light(x, y));
    write_image_file((dir.path / ("white_" + std::to_string(k) + ".png")).string(), sheet, 16);
  }
  write_image_file((dir.path / "bed_0.png").string(), lit, 16);
  const FrameSource white = FrameSource::open((dir.path / "white_*.png").string(), {});
  const Rect roi{0, 0, 160, 120};
  Corrections c;
  c.roi = roi;
  c.spatial = white_sheet_factors(white, roi);
  const FrameSource bed = FrameSource::open((dir.path / "bed_*.png").string(), {});
  const AreaGrid g = make_area_grid(160, 120, 20, 20);
  // The flat image thresholded at 60 (between background and the dimmest rim) is the truth.
  // c_x I is the flat image times <Ī_sheet>/230, so the same threshold scales with it; the
  // uncorrected image loses its dim corners' particles and rims at that threshold.
  const auto truth = solids_fraction_2d(flat, 60, g);
  double sheet_mean = 0;
  for (float v : c.spatial->pixels) sheet_mean += 1.0 / v;  // <I(i,j)> / <Ī> per pixel
  sheet_mean /= static_cast<double>(c.spatial->pixels.size());
  const double scale = 1.0 / sheet_mean;  // c_x L = <Ī>/230 ... = 1/mean(1/c_x)
  const DetectionSeries corrected = detect(bed, c, g, {60 * scale, 0, 1});
  Corrections none;
  none.roi = roi;
  const DetectionSeries raw = detect(bed, none, g, {60 * 1.6, 0, 1});
  double err_corrected = 0, err_raw = 0;
  for (std::size_t a = 0; a < g.count(); ++a) {
    err_corrected = std::max(err_corrected, std::abs(corrected.eps_2d[0][a] - truth[a]));
    err_raw = std::max(err_raw, std::abs(raw.eps_2d[0][a] - truth[a]));
  }
  EXPECT_LT(err_corrected, 0.01);  // c_x I recovers the flat image up to a constant factor
  EXPECT_GT(err_raw, 0.05);
}

TEST(Detection, TemporalCorrectionFromFittedCt) {
  // A stagnant bed under flickering lamps: I(t) = f(t) I_0. Calibrated per frame (2.13), the
  // thresholds follow Ī linearly (Fig. 2.6); with the fitted c_t one threshold then gives
  // every frame the same ε, as the thesis reports for stagnant parts of the bed.
  const TempDir dir("sfb_detect_flicker");
  const int frames = 12;
  for (int t = 0; t < frames; ++t) {
    const double f = 1 + 0.12 * std::sin(2.1 * t);
    const Image img = bed_image(120, 120, 9, [&](int, int) { return f; });
    write_image_file((dir.path / ("frame_" + std::to_string(100 + t) + ".png")).string(), img, 16);
  }
  const FrameSource seq = FrameSource::open((dir.path / "frame_*.png").string(), {});
  ASSERT_EQ(seq.size(), static_cast<std::size_t>(frames));
  Corrections c;
  c.roi = {0, 0, 120, 120};
  const AreaGrid g = make_area_grid(120, 120, 20, 20);
  // The bed's "true" mean ε_3D: that of the flicker-free frame at threshold 150 (2.13).
  const Image steady = bed_image(120, 120, 9, uniform);
  const double target = mean_solids_fraction_3d(steady, 150, g, 1.0);
  const Calibration cal = calibrate(seq, c, g, target, 1.0);
  ASSERT_TRUE(cal.fit.fitted);
  EXPECT_GT(cal.fit.r2, 0.99);
  // I_T(t) = f(t) I_T0 and Ī(t) = f(t) Ī_0: slope c_t = I_T0 / Ī_0.
  double mean_frame = 0;
  for (double m : cal.frame_means) mean_frame += m / frames;
  EXPECT_NEAR(cal.fit.c_t, cal.fit.threshold / mean_frame, 0.05 * cal.fit.c_t);

  const DetectionSeries with = detect(seq, c, g, {cal.fit.threshold, cal.fit.c_t, 1.0});
  const DetectionSeries without = detect(seq, c, g, {cal.fit.threshold, 0.0, 1.0});
  const auto truth = solids_fraction_2d(steady, 150, g);
  double worst_with = 0, worst_without = 0;
  for (int t = 0; t < frames; ++t)
    for (std::size_t a = 0; a < g.count(); ++a) {
      worst_with = std::max(worst_with, std::abs(with.eps_2d[t][a] - truth[a]));
      worst_without = std::max(worst_without, std::abs(without.eps_2d[t][a] - truth[a]));
    }
  std::printf("flicker ±12%%: c_t = %.4f (r² %.5f); worst ε_2D error %.4f corrected, %.4f not\n",
              cal.fit.c_t, cal.fit.r2, worst_with, worst_without);
  EXPECT_LT(worst_with, 0.025);  // 10 of 400 pixels of an area
  EXPECT_GT(worst_without, 4 * worst_with);
}

// A cap that meets the target instead of the threshold (2.10, 2.14): a stagnant bed of two
// area rows (the bottom one 90 % bright pixels, the one above 50 %, the rest dark "gaps") under
// an empty, noisy view. Uncapped, the calibration finds the bed's threshold and its uncapped
// ratio is 1. Capped at 0.6, below the bottom row's 0.9^1.5, the capped bed falls short of the
// target at any threshold the bed's pixels set, so I_T falls into the background's noise, and
// the ratio says so (particle-detect warns above kUncappedRatioWarning).
TEST(Detection, UncappedRatioFlagsACapThatMetTheTarget) {
  Image img(64, 64, 20.0f);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, 3);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const double bright = y >= 48 ? 0.9 : y >= 32 ? 0.5 : -1;
      img.at(x, y) = static_cast<float>(bright < 0 ? 20 + noise(rng) : u(rng) < bright ? 200 : 60);
    }
  const TempDir dir("sfb_detect_cap");
  for (int t = 0; t < 3; ++t)
    write_image_file((dir.path / ("frame_" + std::to_string(10 + t) + ".png")).string(), img, 16);
  const FrameSource seq = FrameSource::open((dir.path / "frame_*.png").string(), {});
  Corrections c;
  c.roi = {0, 0, 64, 64};
  const AreaGrid g = make_area_grid(64, 64, 16, 16);
  const double target = mean_solids_fraction_3d(img, 100, g, 1.0);
  const Calibration open = calibrate(seq, c, g, target, 1.0);
  EXPECT_NEAR(open.uncapped_ratio, 1.0, 1e-9);
  EXPECT_GT(open.fit.threshold, 60.0);  // between the gaps' grey and the beads'
  EXPECT_LT(open.fit.threshold, 200.0);
  const Calibration capped = calibrate(seq, c, g, target, 0.6);
  std::printf("cap 0.6: I_T %.3g (open %.3g), uncapped ratio %.3g\n", capped.fit.threshold,
              open.fit.threshold, capped.uncapped_ratio);
  EXPECT_LT(capped.fit.threshold, 35.0);  // in the background's noise (20 +- 3)
  EXPECT_GT(capped.uncapped_ratio, kUncappedRatioWarning);
}

TEST(Detection, LocalTimeAverage) {
  const std::vector<double> m{1, 2, 3, 4, 5};
  const auto avg = local_time_average(m, 1);  // (2.6), fewer frames at the ends
  EXPECT_DOUBLE_EQ(avg[0], 1.5);
  EXPECT_DOUBLE_EQ(avg[2], 3.0);
  EXPECT_DOUBLE_EQ(avg[4], 4.5);
  EXPECT_DOUBLE_EQ(local_time_average(m, -1)[1], 3.0);
  const auto shift = temporal_correction(m, 0.5, -1);  // (2.4)
  EXPECT_DOUBLE_EQ(shift[0], -1.0);
  EXPECT_DOUBLE_EQ(shift[4], 1.0);
}
