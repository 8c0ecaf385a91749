// particle-detect: solids fraction per interrogation area from camera images (thesis 2.2).
// Reads an image sequence (glob of PNG/TIFF/BMP/PGM, 8 or 16 bit, or FILE.h5:/images/<camera>),
// corrects it for non-uniform lighting (white sheet, 2.7) and lamp flicker (2.4-2.8), and writes
// ε_s,2D and ε_s,3D = ε_s,2D^(3/2) per area and frame to /measurements/detection. The threshold is
// given or calibrated on a bed with all its particles in view (2.9-2.14, Fig. 2.6). From the
// time-mean solids fraction it also reports the spout channel and fountain (thesis 4.4), the
// image evidence `sapdf --regime --evidence` uses.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "common/cli.hpp"
#include "sfb/core/error.hpp"
#include "sfb/imaging/correction.hpp"
#include "sfb/imaging/detection_output.hpp"
#include "sfb/imaging/detector.hpp"
#include "sfb/imaging/spout_evidence.hpp"
#include "sfb/schema/output.hpp"

namespace {

using namespace sfb;
using namespace sfb::imaging;

struct Options {
  std::string input, output, white, calibrate, area = "32", roi;
  std::optional<double> rate, pixel_size, magnification, threshold, c_t, eps_max;
  std::optional<double> particles, diameter, volume, bed_width, bed_depth, fov_height, packed;
  int flicker_window = -1;
  bool no_temporal = false;
  apps::CommonOptions common;
};

Rect parse_roi(const std::string& text, int w, int h) {
  if (text.empty()) return {0, 0, w, h};
  Rect r;
  if (std::sscanf(text.c_str(), "%d,%d,%d,%d", &r.x, &r.y, &r.width, &r.height) != 4)
    throw InputError("", "--roi", "expected X,Y,WIDTH,HEIGHT in pixels, found '" + text + "'");
  if (r.x < 0 || r.y < 0 || r.width < 1 || r.height < 1 || r.x + r.width > w || r.y + r.height > h)
    throw InputError(
        "", "--roi",
        "expected a region inside the " + std::to_string(w) + "x" + std::to_string(h) + " frames");
  return r;
}

void require(const std::optional<double>& v, const char* option) {
  if (!v) throw InputError("", option, "is needed with --calibrate (eqs. 2.9, 2.13)");
  if (!(*v > 0 && std::isfinite(*v))) throw InputError("", option, "expected a positive number");
}

CalibrationBed bed_from(const Options& o, const FrameSource& images, const Rect& roi) {
  CalibrationBed bed;
  require(o.particles, "--particles");
  if (o.volume) {
    require(o.volume, "--particle-volume");
    bed.particle_volume = *o.volume;
  } else {
    require(o.diameter, "--particle-diameter");
    bed.particle_volume = std::numbers::pi / 6 * std::pow(*o.diameter, 3);
  }
  require(o.bed_width, "--bed-width");
  require(o.bed_depth, "--bed-depth");
  bed.particles = *o.particles;
  bed.width = *o.bed_width;
  bed.depth = *o.bed_depth;
  // h_FOV: the analysed height of the frames in the bed, unless given.
  bed.fov_height = o.fov_height ? *o.fov_height : roi.height * images.geometry().scale();
  if (o.fov_height) require(o.fov_height, "--fov-height");
  if (o.packed) {
    require(o.packed, "--packed-height");
    bed.packed_height = *o.packed;
  }
  return bed;
}

int run(const Options& o, const std::string& command_line) {
  schema::check_can_write(o.output, o.common.force);
  if (o.threshold && !o.calibrate.empty())
    throw InputError("", "--threshold/--calibrate", "expected one of the two, not both");
  if (!o.threshold && o.calibrate.empty())
    throw InputError("", "--threshold/--calibrate",
                     "expected a threshold, or calibration images with the bed's data");
  if (o.eps_max && !(*o.eps_max > 0 && *o.eps_max <= 1))
    throw InputError("", "--eps-max", "expected a fraction in (0, 1]");

  FrameSourceOptions fo{o.rate, o.pixel_size, o.magnification};
  const FrameSource frames = FrameSource::open(o.input, fo);
  if (frames.size() > 1 && frames.has_times()) frames.interval();  // refuses missing frames
  Corrections c;
  c.roi = parse_roi(o.roi, frames.width(), frames.height());
  c.flicker_half_window = o.flicker_window;
  int aw = 0, ah = 0;
  parse_area_size(o.area, aw, ah);
  const AreaGrid grid = make_area_grid(c.roi.width, c.roi.height, aw, ah);
  apps::Progress progress("particle-detect", o.common.quiet);

  if (!o.white.empty()) {
    const FrameSource white = FrameSource::open(o.white, {o.rate, {}, {}, "white sheet"});
    if (white.width() != frames.width() || white.height() != frames.height())
      throw InputError(white.source(), "",
                       "expected white-sheet frames of the images' size " +
                           std::to_string(frames.width()) + "x" + std::to_string(frames.height()));
    c.spatial = white_sheet_factors(white, c.roi);
  }

  DetectionRecord rec;
  rec.source = frames.source();
  rec.white_sheet = o.white;
  rec.geometry = frames.geometry();
  rec.image_height = frames.height();
  rec.flicker_half_window = o.flicker_window;
  if (o.threshold) {
    rec.settings.threshold = *o.threshold;
    rec.settings.c_t = o.c_t.value_or(0);
    rec.settings.eps_max = o.eps_max.value_or(1);
  } else {
    const FrameSource calib =
        FrameSource::open(o.calibrate, {o.rate, o.pixel_size, o.magnification});
    if (calib.width() != frames.width() || calib.height() != frames.height())
      throw InputError(calib.source(), "", "expected calibration frames of the images' size");
    const CalibrationBed bed = bed_from(o, frames, c.roi);
    const double eps_max = o.eps_max ? *o.eps_max : bed.eps_max().value_or(1.0);
    if (eps_max > 1)
      throw InputError("", "--packed-height", "gives eps_max > 1 (2.10): check the bed's data");
    rec.calibration = calibrate(calib, c, grid, bed.eps_3d(), eps_max,
                                [&](double f) { progress.update(0.3 * f, "calibration"); });
    rec.bed = bed;
    rec.settings.threshold = rec.calibration->fit.threshold;
    rec.settings.c_t = o.c_t ? *o.c_t : rec.calibration->fit.c_t;
    rec.settings.eps_max = eps_max;
  }
  if (o.no_temporal) rec.settings.c_t = 0;
  const double start = o.calibrate.empty() ? 0.0 : 0.3;
  rec.series = detect(frames, c, grid, rec.settings,
                      [&](double f) { progress.update(start + (1 - start) * f, "frames"); });

  schema::OutputFile out(o.output, o.common.force,
                         {"particle-detect", command_line, {}, std::nullopt});
  write_detection(out.group("measurements"), rec);
  const DetectionData data = read_detection(out.group("measurements/detection"));
  std::vector<double> mean_bottom_first, rms_bottom_first;
  mean_and_rms(data.eps_3d, mean_bottom_first, rms_bottom_first);
  const SpoutEvidence spout =
      find_spout(mean_bottom_first, grid.nx, grid.nz, data.x, ah * frames.geometry().scale());
  write_spout_evidence(out.group("measurements/detection"), spout, {});
  out.commit();

  std::vector<double> mean, rms;
  mean_and_rms(rec.series.eps_3d, mean, rms);
  double overall = 0;
  for (double m : mean) overall += m / mean.size();
  std::printf("particle-detect: %s -> %s:/measurements/detection\n", rec.source.c_str(),
              o.output.c_str());
  std::printf("  frames     %zu of %dx%d px, %d x %d areas of %dx%d px\n", frames.size(),
              frames.width(), frames.height(), grid.nx, grid.nz, aw, ah);
  std::printf("  threshold  I_T = %.6g, c_t = %.6g, eps_max = %.4g%s\n", rec.settings.threshold,
              rec.settings.c_t, rec.settings.eps_max, c.spatial ? ", white-sheet corrected" : "");
  if (rec.calibration)
    std::printf("  calibrated on %zu frame(s): bed eps_3D = %.4f (2.9), c_t %s (r2 %.3f)\n",
                rec.calibration->thresholds.size(), rec.calibration->target_eps_3d,
                rec.calibration->fit.fitted ? "fitted" : "not fitted (one frame or constant I)",
                rec.calibration->fit.r2);
  if (rec.calibration && rec.calibration->uncapped_ratio > kUncappedRatioWarning)
    std::fprintf(stderr,
                 "particle-detect: warning: the cap eps_max = %.4g met the calibration target, "
                 "not the threshold: uncapped, the calibration frames hold %.2f times the bed's "
                 "eps_3D (2.9), so I_T = %.4g may sit at the background's grey. Calibrate "
                 "without --packed-height/--eps-max, or on frames whose packed areas do not all "
                 "reach the cap\n",
                 rec.calibration->eps_max, rec.calibration->uncapped_ratio, rec.settings.threshold);
  std::printf("  eps_3D     time mean over all areas %.4f\n", overall);
  if (spout.channel_height > 0)
    std::printf("  spout      channel to %.0f %% of the bed height (surface at %.4g m)%s\n",
                100 * spout.penetration, spout.surface_height,
                spout.reaches_surface ? ", reaching the surface" : "");
  else
    std::printf("  spout      no dilute channel above the inlet\n");
  if (spout.fountain_height > 0)
    std::printf("  fountain   %.4g m above the surface\n", spout.fountain_height);
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Particle detection (thesis 2.2): solids fraction per interrogation area from camera "
      "images, eps_3D = eps_2D^(3/2).",
      "particle-detect"};
  Options o;
  apps::add_frames_output(app, o.common, o.input, o.output,
                          "HDF5 file to write (/measurements/detection)");
  app.add_option("--area", o.area, "Interrogation area N or NxM pixels")->default_str("32");
  app.add_option("--roi", o.roi, "Analyse only X,Y,WIDTH,HEIGHT (pixels, from the top-left)");
  app.add_option("--rate", o.rate, "Frame rate [Hz] of a glob (frame times)");
  app.add_option("--pixel-size", o.pixel_size, "Pixel size [m] (overrides the file's)");
  app.add_option("--magnification", o.magnification, "Magnification (overrides the file's)");
  app.add_option("--white", o.white, "White-sheet frames for the spatial correction (2.7)");
  app.add_option("--threshold", o.threshold, "Threshold I_T (grey value of the corrected image)");
  app.add_option("--ct", o.c_t, "Temporal correction constant c_t (2.4); default fitted or 0");
  app.add_option("--eps-max", o.eps_max,
                 "Maximum eps_3D (2.14); default from --packed-height or 1");
  app.add_option("--flicker-window", o.flicker_window,
                 "n of the local time average <I> over 2n+1 frames (2.6); default all frames")
      ->check(apps::kNonNegative);
  app.add_flag("--no-temporal-correction", o.no_temporal, "Do not correct lamp flicker");
  app.add_option("--calibrate", o.calibrate,
                 "Frames of a bed with all particles in view (a stagnant bed) to calibrate I_T");
  app.add_option("--particles", o.particles, "Calibration: number of particles N_p");
  app.add_option("--particle-diameter", o.diameter, "Calibration: particle diameter [m]");
  app.add_option("--particle-volume", o.volume, "Calibration: particle volume V_p [m3]");
  app.add_option("--bed-width", o.bed_width, "Calibration: bed width W [m]");
  app.add_option("--bed-depth", o.bed_depth, "Calibration: bed depth D [m]");
  app.add_option("--fov-height", o.fov_height,
                 "Calibration: h_FOV [m] (default the frames' height)");
  app.add_option("--packed-height", o.packed,
                 "Calibration: packed bed height h_s [m] -> eps_max (2.10)");
  return apps::run_main(app, argc, argv, [&](const std::string& cmd) { return run(o, cmd); });
}
