// sapdf: spectral analysis of pressure-drop fluctuations (thesis 2.4). Reads a signal from a
// CSV/TXT file or the schema, writes its power spectrum and peak metrics to
// /measurements/spectra of a new HDF5 file, and a one-screen summary on stdout. With --regime
// it also names the flow regime (thesis 4.3-4.5, docs/regimes.md) in .../spectra/regime.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "common/cli.hpp"
#include "common/plot.hpp"
#include "sfb/core/error.hpp"
#include "sfb/schema/address.hpp"
#include "sfb/schema/output.hpp"
#include "sfb/spectra/peaks.hpp"
#include "sfb/spectra/regime.hpp"
#include "sfb/spectra/regime_output.hpp"
#include "sfb/spectra/signal_input.hpp"
#include "sfb/spectra/spectrum_output.hpp"

namespace {

using namespace sfb;
using namespace sfb::spectra;

// Shortest record sapdf accepts: fewer samples leave no spectrum worth a peak search.
constexpr std::size_t kMinSamples = 16;

struct Options {
  std::string input, output, plot;
  SignalOptions signal;
  double rate = 0, skip = 0, fmin = 0, fmax = 0, bin_width = 0, rescale_to = 0;
  double segment = 0, overlap = -1;
  std::string window = "rect";
  apps::CommonOptions common;
  // --regime: the rules file, operating conditions (m/s) and particle-detect evidence.
  bool regime = false;
  std::string rules, evidence;
  std::optional<double> u_bg, u_sp, u_mf, area_ratio;
};

// Without --segment the whole record is one segment, under the window asked for.
Spectrum compute(const Signal& s, const Options& o) {
  const Window w = parse_window(o.window);
  if (o.segment <= 0) return averaged_spectrum(s.value, s.sample_rate, s.value.size(), 0.0, w);
  const auto length = static_cast<std::size_t>(std::llround(o.segment * s.sample_rate));
  const double overlap = o.overlap >= 0 ? o.overlap : (w == Window::kHann ? 0.5 : 0.0);
  return averaged_spectrum(s.value, s.sample_rate, length, overlap, w);
}

void print_summary(const SpectrumRecord& r, const std::string& output) {
  const Spectrum& s = r.spectrum;
  std::printf("sapdf: %s -> %s:/measurements/spectra\n", r.source.c_str(), output.c_str());
  std::printf("  record     %zu samples at %g Hz (%.3f s, %.3f s skipped)\n", s.n_samples,
              s.sample_rate, s.n_samples / s.sample_rate, r.skipped);
  std::printf("  spectrum   %zu bins of %.6g Hz, %zu segment(s), %s window\n", s.power.size(),
              s.bin_width, s.segments, window_name(s.window));
  std::printf("  peak       %.4g Hz, power %.4g %s2, width at half height %.4g Hz\n",
              r.peak.frequency, r.peak.power, r.signal_unit.c_str(), r.peak.width);
  for (const Harmonic& h : r.peak.harmonics)
    std::printf("  harmonic   %d: %.4g Hz, power %.4g\n", h.order, h.frequency, h.power);
  std::printf("  parseval   signal variance %.6g, spectrum accounts for %.6g\n", r.signal_variance,
              r.spectrum_variance);
}

struct RegimeInputs {
  RegimeRules rules;
  OperatingConditions conditions;
  std::optional<ImageEvidence> evidence;
};

// Everything --regime needs, read and checked before any output exists (exit 2 on bad input).
RegimeInputs regime_inputs(const Options& o, const Signal& signal, double signal_variance) {
  RegimeInputs in;
  const std::string exe_dir = std::filesystem::read_symlink("/proc/self/exe").parent_path();
  in.rules = load_regime_rules(o.rules.empty() ? default_regime_rules(exe_dir) : o.rules);
  if (signal.unit != in.rules.signal_unit)
    throw InputError(signal.source, "unit",
                     "the regime rules (" + in.rules.source + ") are calibrated for a signal in " +
                         in.rules.signal_unit + ", found " + signal.unit);
  if (signal.sample_rate < 2 * in.rules.band.fmax)
    throw InputError(signal.source, "sample rate",
                     "expected at least " + std::to_string(2 * in.rules.band.fmax) +
                         " Hz for the regime band up to " + std::to_string(in.rules.band.fmax) +
                         " Hz (" + in.rules.source + "), found " +
                         std::to_string(signal.sample_rate) + " Hz");
  if (!(signal_variance > 0))
    throw InputError(signal.source, "", "constant signal: no fluctuations to classify");
  // A dpm-run result carries its scene: the inflow velocities are its operating conditions. A
  // scene they cannot be read from leaves none, and the output says why.
  const schema::Address a = schema::parse_address(o.input);
  if (!a.object.empty()) {
    if (const auto stored = stored_scene(a.file)) {
      const std::string name = a.file + ":/parameters/input/scene";
      try {
        if (auto c = conditions_from_scene(stored->text, name, stored->overrides))
          in.conditions = *c;
        else
          in.conditions.source = "none from " + name + " (fewer than two inflow velocities)";
      } catch (const InputError& e) {
        in.conditions.source = std::string("none from the scene: ") + e.what();
      }
    }
  }
  if (o.u_bg || o.u_sp || o.u_mf || o.area_ratio)
    in.conditions.source =
        in.conditions.source.empty() ? "command line" : in.conditions.source + " and command line";
  if (o.u_bg) in.conditions.u_bg = o.u_bg;
  if (o.u_sp) in.conditions.u_sp = o.u_sp;
  if (o.u_mf) in.conditions.u_mf = o.u_mf;
  if (o.area_ratio) in.conditions.area_ratio = o.area_ratio;
  if (!o.evidence.empty()) in.evidence = read_image_evidence(o.evidence);
  return in;
}

void print_regime(const RegimeDecision& d, const OperatingConditions& c) {
  std::printf("regime  %s", d.label.c_str());
  if (!d.mode.empty()) std::printf("  mode %s", d.mode.c_str());
  if (!d.neighbours.empty())
    std::printf("  between %s and %s", d.neighbours[0].c_str(), d.neighbours[1].c_str());
  std::printf("  (%s: %s)\n", d.decided_by.c_str(), d.reason.c_str());
  if (!d.priors.empty())
    std::printf("  priors     %s\n", d.priors.c_str());
  else if (!d.features)  // no spectral decision to weigh them against
    std::printf("  priors     not applied (no decision from the spectrum)\n");
  else if (c.u_bg || c.u_sp || !c.source.empty())
    std::printf("  priors     none (need u_bg and u_mf; conditions: %s)\n",
                c.source.empty() ? "-" : c.source.c_str());
  if (!d.evidence.empty()) std::printf("  evidence   %s\n", d.evidence.c_str());
}

int run(const Options& o, const std::string& command_line) {
  if (o.bin_width > 0 && o.rescale_to > 0)
    throw InputError("", "--bin-width/--rescale-to", "expected one of the two, not both");
  if (o.overlap >= 0 && o.segment <= 0)
    throw InputError("", "--overlap", "expected --segment too: a whole record does not overlap");
  schema::check_can_write(o.output, o.common.force);
  if (!o.plot.empty()) schema::check_can_write(o.plot, o.common.force);
  if (!o.regime &&
      (!o.rules.empty() || !o.evidence.empty() || o.u_bg || o.u_sp || o.u_mf || o.area_ratio))
    throw InputError("", "--regime", "expected --regime with the regime options");

  SignalOptions so = o.signal;
  if (o.rate > 0) so.rate = o.rate;
  const Signal raw = read_signal(o.input, so);
  if (raw.value.size() < kMinSamples)
    throw InputError(raw.source, "",
                     "expected at least " + std::to_string(kMinSamples) + " samples, found " +
                         std::to_string(raw.value.size()));
  const Signal signal = skip_initial(raw, o.skip, kMinSamples);

  SpectrumRecord r;
  r.source = signal.source;
  r.signal_unit = signal.unit;
  r.skipped = o.skip;
  const Spectrum full = compute(signal, o);
  r.signal_variance = variance(signal.value);
  r.spectrum_variance = spectrum_variance(full);
  Spectrum reported = full;
  const double width = o.rescale_to > 0 ? 1.0 / o.rescale_to : o.bin_width;
  if (width > 0) {
    r.unscaled = full;
    reported = rescale(full, width);
  }
  const double fmax = o.fmax > 0 ? o.fmax : signal.sample_rate / 2;
  if (!(fmax > o.fmin)) throw InputError("", "--fmin/--fmax", "expected fmin < fmax");
  reported = restrict_range(reported, o.fmin, fmax);
  if (reported.power.empty())
    throw InputError("", "--fmin/--fmax", "no frequency bin lies in the range");
  r.spectrum = reported;
  r.peak = find_peak(reported);
  std::optional<RegimeInputs> regime;
  std::optional<RegimeDecision> decision;
  if (o.regime) {
    regime = regime_inputs(o, signal, r.signal_variance);
    decision = classify_regime(full, r.signal_variance, regime->rules, regime->conditions,
                               regime->evidence);
  }

  schema::OutputFile out(o.output, o.common.force, {"sapdf", command_line, {}, std::nullopt});
  write_spectrum(out.group("measurements"), r);
  if (decision)
    write_regime(out.group("measurements/spectra"), *decision, regime->rules, regime->conditions);
  if (!o.plot.empty()) {
    // With --regime the title leads with the label, so it shows however long the source is.
    const std::string title =
        decision
            ? "Regime " + decision->label +
                  (decision->mode.empty() ? "" : " (" + decision->mode + ")") +
                  (decision->neighbours.empty()
                       ? ""
                       : " (" + decision->neighbours[0] + " / " + decision->neighbours[1] + ")") +
                  ": " + signal.source
            : "Power spectrum of " + signal.source;
    // Without --fmax the plot stops where the regimes' spectra end: at 20 Hz, or past the
    // peak's fifth harmonic (up to Nyquist every peak would sit at the left edge).
    apps::Curve curve{reported.frequency, reported.power, ""};
    std::string x_label = "frequency [Hz]";
    if (o.fmax <= 0) {
      const double shown = std::max(20.0, 5.5 * r.peak.frequency);
      std::size_t n = 0;
      while (n < curve.x.size() && curve.x[n] <= shown) ++n;
      if (n >= 2 && n < curve.x.size()) {
        curve.x.resize(n);
        curve.y.resize(n);
        x_label += " (to " + number_text(shown, 3) + " Hz; --fmax sets the range)";
      }
    }
    apps::PlotSpec plot{title, x_label, "power [" + signal.unit + "^2]", {curve}};
    apps::write_plot_png(plot, o.plot);
  }
  out.commit();
  print_summary(r, o.output);
  if (decision) print_regime(*decision, regime->conditions);
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Spectral analysis of pressure-drop fluctuations (thesis 2.4): power spectrum "
      "P(k) = (|F(k)|/(N/2))^2, record-length rescaling, peak metrics.",
      "sapdf"};
  Options o;
  apps::add_input_output(app, o.common, o.input, "input",
                         "Signal: CSV/TXT (time,value or one column with --rate) or "
                         "FILE.h5:/observables/NAME",
                         o.output, "HDF5 file to write (/measurements/spectra)");
  app.add_option("--rate", o.rate, "Sample rate [Hz] (one-column input; else checked)")
      ->check(apps::kPositive);
  app.add_option("--column", o.signal.value_column,
                 "Value column of text input (1-based; default last)")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--unit", o.signal.unit, "Unit of text input values")->default_str("Pa");
  app.add_option("--skip", o.skip, "Seconds to drop at the start (start-up period)")
      ->check(apps::kNonNegative);
  app.add_option("--fmin", o.fmin, "Lowest frequency reported [Hz]")->check(apps::kNonNegative);
  app.add_option("--fmax", o.fmax, "Highest frequency reported [Hz] (default Nyquist)")
      ->check(apps::kPositive);
  app.add_option("--bin-width", o.bin_width, "Rescale: sum bins into bins of this width [Hz]")
      ->check(apps::kPositive);
  app.add_option("--rescale-to", o.rescale_to,
                 "Rescale to the bins of a record of this length [s] (thesis Fig. 2.12)")
      ->check(apps::kPositive);
  app.add_option("--segment", o.segment,
                 "Welch/Bartlett averaging over segments of this length [s]")
      ->check(apps::kPositive);
  app.add_option("--overlap", o.overlap, "Segment overlap fraction (default 0.5 hann, 0 rect)");
  app.add_option("--window", o.window,
                 "Window of each segment (of the whole record without --segment): rect | hann")
      ->default_str("rect");
  app.add_option("--plot", o.plot, "Also write a PNG plot of the spectrum");
  app.add_flag("--regime", o.regime,
               "Name the flow regime (thesis 4.3-4.5, docs/regimes.md) in .../spectra/regime");
  app.add_option("--regime-rules", o.rules,
                 "Regime rules file (default: the shipped regimes.toml)");
  app.add_option("--u-bg", o.u_bg, "Background velocity [m/s] (a prior, thesis 4.4)")
      ->check(apps::kNonNegative);
  app.add_option("--u-sp", o.u_sp, "Spout velocity [m/s] (a prior, thesis 4.5)")
      ->check(apps::kNonNegative);
  app.add_option("--u-mf", o.u_mf, "Minimum fluidization velocity [m/s]")->check(apps::kPositive);
  app.add_option("--area-ratio", o.area_ratio,
                 "Background-to-spout inflow area ratio (default the rules' or the scene's)")
      ->check(apps::kPositive);
  app.add_option("--evidence", o.evidence,
                 "particle-detect result with spout evidence (thesis 4.4, spout at the wall)");
  return apps::run_main(app, argc, argv, [&](const std::string& cmd) { return run(o, cmd); });
}
