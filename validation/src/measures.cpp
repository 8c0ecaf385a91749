#include "sfb/validation/measures.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numeric>
#include <optional>

#include "sfb/core/config.hpp"
#include "sfb/core/error.hpp"
#include "sfb/dpm/scene.hpp"
#include "sfb/schema/h5.hpp"
#include "sfb/schema/timeseries.hpp"
#include "sfb/spectra/peaks.hpp"
#include "sfb/spectra/power_spectrum.hpp"
#include "sfb/sweep/point_summary.hpp"
#include "sfb/validation/flux_profile.hpp"
#include "sfb/validation/technique_errors.hpp"

namespace sfb::validation {
namespace {

using Series = std::span<const double>;

// The kSegments equal consecutive parts of a record (the remainder left at the end).
std::vector<Series> segments(Series x) {
  std::vector<Series> out;
  const std::size_t n = x.size() / kSegments;
  for (int k = 0; k < kSegments; ++k) out.push_back(x.subspan(k * n, n));
  return out;
}

spectra::PeakMetrics peak_of(Series dp, double rate) {
  spectra::Spectrum s = spectra::power_spectrum(dp, rate);
  s = spectra::rescale(s, std::max(kBinWidth, s.bin_width));
  s = spectra::restrict_range(s, kLowestFrequency, kHighestFrequency);
  if (s.frequency.empty())
    throw InputError("pressure record of " + number_text(dp.size() / rate) +
                     " s: too short for a spectrum between 0.5 and 20 Hz");
  return spectra::find_peak(s);
}

template <class F>
ValueAndError over_segments(Series x, double whole, F of) {
  std::vector<double> v;
  for (Series s : segments(x)) v.push_back(of(s));
  return {whole, standard_error(v)};
}

double mean_of(Series x) {
  return std::accumulate(x.begin(), x.end(), 0.0) / x.size();
}
double rms_of(Series x) {
  return std::sqrt(spectra::variance(x));
}

struct Record {
  std::vector<double> time, value;
  double rate = 0;
};

Record read_pressure(const schema::Group& root, const std::string& path, double skip) {
  if (!root.has_group("observables/pressure_drop"))
    throw InputError(path, "/observables/pressure_drop",
                     "expected a pressure-drop record (a scene with [gas] probe)");
  const schema::SeriesView dp = schema::open_series(root.group("observables/pressure_drop"));
  const std::vector<double> v = dp.value.read<double>();
  Record r;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (dp.time[i] >= skip - 1e-12) r.time.push_back(dp.time[i]), r.value.push_back(v[i]);
  if (r.time.size() < 16 * kSegments)
    throw InputError(path, "/observables/pressure_drop",
                     "expected at least " + std::to_string(16 * kSegments) +
                         " samples after the skip, found " + std::to_string(r.time.size()));
  r.rate = (r.time.size() - 1) / (r.time.back() - r.time.front());
  return r;
}

// Re_p counts per bin summed over the frames of [from, to).
std::vector<double> reynolds_counts(const schema::SeriesView& re, double from, double to) {
  std::vector<double> sum(re.frame.empty() ? 0 : re.frame[0], 0.0);
  for (std::size_t i = 0; i < re.frames(); ++i) {
    if (re.time[i] < from - 1e-12 || re.time[i] >= to - 1e-12) continue;
    const std::vector<std::int64_t> c = re.read_frame<std::int64_t>(i);
    for (std::size_t k = 0; k < c.size() && k < sum.size(); ++k) sum[k] += c[k];
  }
  return sum;
}

ValueAndError reynolds_fraction(const schema::Group& root, const std::string& path, double skip,
                                double end) {
  if (!root.has_group("observables/particle_reynolds"))
    throw InputError(path, "/observables/particle_reynolds",
                     "expected Re_p histograms (a scene with [output] fields)");
  const schema::Group g = root.group("observables/particle_reynolds");
  const schema::SeriesView re = schema::open_series(g);
  const std::vector<double> edges = g.dataset("bin_edges").read<double>();
  auto of = [&](double from, double to) {
    const std::vector<double> c = reynolds_counts(re, from, to);
    return fraction_between(edges, c, 200, 1e4);
  };
  std::vector<double> v;
  const double length = (end - skip) / kSegments;
  for (int k = 0; k < kSegments; ++k) v.push_back(of(skip + k * length, skip + (k + 1) * length));
  return {of(skip, end + 1), standard_error(v)};
}

// Re_p of every particle of the frames at field times after the skip, with the gas of its
// nearest cell (cell-centred gas velocity, density, porosity): eq. 3.9, or without its eps_f.
ValueAndError reynolds_from_frames(const schema::Group& root, const std::string& path, double skip,
                                   double end, const dpm::Scene& scene, bool with_porosity) {
  for (const char* g : {"particles/all/position", "fields/gas_velocity"})
    if (!root.has_group(g))
      throw InputError(path, std::string("/") + g, "expected particle frames and fields");
  const schema::SeriesView x = schema::open_series(root.group("particles/all/position"));
  const schema::SeriesView v = schema::open_series(root.group("particles/all/velocity"));
  const schema::SeriesView r = schema::open_series(root.group("particles/all/radius"));
  const schema::SeriesView ug = schema::open_series(root.group("fields/gas_velocity"));
  const schema::SeriesView eps = schema::open_series(root.group("fields/porosity"));
  const schema::SeriesView rho = schema::open_series(root.group("fields/gas_density"));
  const std::array<int, 3> n = scene.cells;
  const double mu = scene.gas_spec->viscosity;
  const double length = (end - skip) / kSegments;
  std::vector<double> inside(kSegments, 0), all(kSegments, 0);
  std::size_t field = 0;
  for (std::size_t i = 0; i < x.frames(); ++i) {
    if (x.time[i] < skip - 1e-12) continue;
    while (field < ug.frames() && ug.time[field] < x.time[i] - 1e-9) ++field;
    if (field >= ug.frames() || std::abs(ug.time[field] - x.time[i]) > 1e-9) continue;
    const std::vector<double> p = x.read_frame<double>(i), pv = v.read_frame<double>(i),
                              pr = r.read_frame<double>(i), u = ug.read_frame<double>(field),
                              e = eps.read_frame<double>(field), d = rho.read_frame<double>(field);
    const int k = std::min(kSegments - 1, static_cast<int>((x.time[i] - skip) / length));
    for (std::size_t j = 0; j < pr.size(); ++j) {
      if (!(pr[j] > 0)) continue;  // absent: left through an open face
      int c[3];
      for (int a = 0; a < 3; ++a)
        c[a] = std::clamp(static_cast<int>(p[3 * j + a] / (scene.size[a] / n[a])), 0, n[a] - 1);
      const std::size_t cell = (static_cast<std::size_t>(c[2]) * n[1] + c[1]) * n[0] + c[0];
      double slip = 0;
      for (int a = 0; a < 3; ++a) slip += std::pow(u[3 * cell + a] - pv[3 * j + a], 2);
      const double re =
          (with_porosity ? e[cell] : 1.0) * d[cell] * std::sqrt(slip) * 2 * pr[j] / mu;
      inside[k] += re >= 200 && re <= 1e4;
      all[k] += 1;
    }
  }
  std::vector<double> f;
  for (int k = 0; k < kSegments; ++k) f.push_back(all[k] > 0 ? inside[k] / all[k] : 0.0);
  const double total = std::accumulate(all.begin(), all.end(), 0.0);
  if (!(total > 0))
    throw InputError(path, "/particles/all",
                     "expected particle frames at field times after the skip");
  return {std::accumulate(inside.begin(), inside.end(), 0.0) / total, standard_error(f)};
}

ValueAndError near_lid(const schema::Group& root, const std::string& path, double skip, double end,
                       double lid) {
  if (!root.has_group("particles/all/position"))
    throw InputError(path, "/particles/all/position",
                     "expected particle frames (a scene with [output] particles)");
  const schema::SeriesView x = schema::open_series(root.group("particles/all/position"));
  std::optional<schema::SeriesView> ids;
  if (root.has_group("particles/all/id")) ids = schema::open_series(root.group("particles/all/id"));
  const double length = (end - skip) / kSegments;
  std::vector<double> near(kSegments, 0), all(kSegments, 0);
  for (std::size_t i = 0; i < x.frames(); ++i) {
    if (x.time[i] < skip - 1e-12) continue;
    const int k = std::min(kSegments - 1, static_cast<int>((x.time[i] - skip) / length));
    const std::vector<double> p = x.read_frame<double>(i);
    std::vector<std::int64_t> id(p.size() / 3, 0);  // id -1: left through an open face
    if (ids) id = ids->read_frame<std::int64_t>(i);
    for (std::size_t j = 0; j < id.size(); ++j) {
      if (id[j] < 0) continue;
      near[k] += p[3 * j + 2] > lid - kLidBand;
      all[k] += 1;
    }
  }
  std::vector<double> f;
  for (int k = 0; k < kSegments; ++k) f.push_back(all[k] > 0 ? near[k] / all[k] : 0.0);
  const double total = std::accumulate(all.begin(), all.end(), 0.0);
  if (!(total > 0))
    throw InputError(path, "/particles/all/position", "expected frames after the skip");
  return {std::accumulate(near.begin(), near.end(), 0.0) / total, standard_error(f)};
}

// The particles' radius frames; InputError with fewer than `frames`.
schema::SeriesView radius_frames(const schema::Group& root, const std::string& path,
                                 std::size_t frames) {
  if (!root.has_group("particles/all/radius"))
    throw InputError(path, "/particles/all/radius",
                     "expected particle frames (a scene with [output] particles)");
  schema::SeriesView r = schema::open_series(root.group("particles/all/radius"));
  if (r.frames() < frames)
    throw InputError(path, "/particles/all/radius",
                     "expected at least " + std::to_string(frames) + " frame(s)");
  return r;
}

ValueAndError mean_diameter_end(const schema::Group& root, const std::string& path) {
  const schema::SeriesView r = radius_frames(root, path, 1);
  const std::vector<double> last = r.read_frame<double>(r.frames() - 1);
  std::vector<double> d;  // radius 0: a particle that left through an open face
  for (double r : last)
    if (r > 0) d.push_back(2e3 * r);
  if (d.empty()) throw InputError(path, "/particles/all/radius", "no particle in the last frame");
  double sd = std::sqrt(spectra::variance(d));
  return {mean_of(d), sd / std::sqrt(static_cast<double>(d.size()))};
}

// The sample standard deviation (N - 1) of at least two values.
double sample_sd(const std::vector<double>& d) {
  const double m = mean_of(d);
  double s = 0;
  for (double x : d) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(d.size() - 1));
}

// The diameters' sample standard deviation in the last frame, mm; uncertainty
// sigma / sqrt(2 (N - 1)) (a normal sample's).
ValueAndError sigma_diameter_end(const schema::Group& root, const std::string& path) {
  const schema::SeriesView r = radius_frames(root, path, 1);
  std::vector<double> d;
  for (double v : r.read_frame<double>(r.frames() - 1))
    if (v > 0) d.push_back(2e3 * v);
  if (d.size() < 2) throw InputError(path, "/particles/all/radius", "expected two particles");
  const double sd = sample_sd(d);
  return {sd, sd / std::sqrt(2.0 * static_cast<double>(d.size() - 1))};
}

// The radii of the particles in both the first and the last frame (column i is one particle
// in every frame; radius 0: it left through an open face).
std::pair<std::vector<double>, std::vector<double>> first_and_last_radii(const schema::Group& root,
                                                                         const std::string& path) {
  const schema::SeriesView r = radius_frames(root, path, 2);
  const std::vector<double> first = r.read_frame<double>(0);
  const std::vector<double> last = r.read_frame<double>(r.frames() - 1);
  std::vector<double> a, b;
  for (std::size_t i = 0; i < first.size() && i < last.size(); ++i)
    if (first[i] > 0 && last[i] > 0) a.push_back(first[i]), b.push_back(last[i]);
  return {a, b};
}

// Their diameters, mm: at least 2 kSegments particles.
std::pair<std::vector<double>, std::vector<double>> first_and_last_diameters(
    const schema::Group& root, const std::string& path) {
  auto [a, b] = first_and_last_radii(root, path);
  if (a.size() < 2 * kSegments)
    throw InputError(
        path, "/particles/all/radius",
        "expected " + std::to_string(2 * kSegments) + " particles in the first and the last frame");
  for (double& d : a) d *= 2e3;
  for (double& d : b) d *= 2e3;
  return {a, b};
}

// The mean diameter's change over the run, mm; uncertainty the standard error of the
// particles' own changes (the same particles at both ends).
ValueAndError mean_diameter_growth(const schema::Group& root, const std::string& path) {
  const auto [a, b] = first_and_last_diameters(root, path);
  std::vector<double> change(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) change[i] = b[i] - a[i];
  return {mean_of(b) - mean_of(a),
          std::sqrt(spectra::variance(change) / static_cast<double>(change.size()))};
}

// The sample standard deviation (N - 1) of the diameters over the same particles: its change
// from the first frame to the last, mm; uncertainty the standard error of that change over
// kSegments groups of the particles (every kSegments-th one).
ValueAndError sigma_diameter_change(const schema::Group& root, const std::string& path) {
  const auto [a, b] = first_and_last_diameters(root, path);
  std::vector<double> parts;
  for (int k = 0; k < kSegments; ++k) {
    std::vector<double> ga, gb;
    for (std::size_t i = static_cast<std::size_t>(k); i < a.size(); i += kSegments)
      ga.push_back(a[i]), gb.push_back(b[i]);
    parts.push_back(sample_sd(gb) - sample_sd(ga));
  }
  return {sample_sd(b) - sample_sd(a), standard_error(parts)};
}

// The share of particles whose radius in the last frame is that of the first (column i is one
// particle in every frame); binomial uncertainty sqrt(p (1 - p) / N).
ValueAndError no_growth_fraction(const schema::Group& root, const std::string& path) {
  const auto [first, last] = first_and_last_radii(root, path);
  const auto n = static_cast<double>(first.size());
  double same = 0;
  for (std::size_t i = 0; i < first.size(); ++i) same += !(last[i] > first[i]);
  if (n == 0) throw InputError(path, "/particles/all/radius", "no particle stayed in the bed");
  const double p = same / n;
  return {p, std::sqrt(p * (1 - p) / n)};
}

// The share of the deposited droplet mass absorbed less than `height` above the distributor
// (the spout mouth), from the run's exact deposition map; the standard error over the mass
// deposited in each of kSegments equal parts of the record.
ValueAndError deposition_below(const schema::Group& root, const std::string& path, double height) {
  if (!root.has_group("observables/droplets/deposited_mass"))
    throw InputError(path, "/observables/droplets/deposited_mass",
                     "expected droplet observables (a scene with droplets and particle frames)");
  const schema::Group g = root.group("observables/droplets");
  const schema::SeriesView m = schema::open_series(g.group("deposited_mass"));
  const std::vector<std::int64_t> shape = g.group("grid").dataset("shape").read<std::int64_t>();
  const std::vector<double> h = g.group("grid").dataset("spacing").read<double>();
  const std::vector<double> o = g.group("grid").dataset("origin").read<double>();
  const std::size_t layer = static_cast<std::size_t>(shape.at(0) * shape.at(1));
  auto share = [&](std::size_t from, std::size_t to) {  // frames: the mass deposited between
    const std::vector<double> a = m.read_frame<double>(from), b = m.read_frame<double>(to);
    double below = 0, all = 0;
    for (std::size_t c = 0; c < b.size(); ++c) {
      const double dm = b[c] - (from == to ? 0 : a[c]);
      const double z_top = o.at(2) + (static_cast<double>(c / layer) + 1) * h.at(2);
      all += dm;
      if (z_top <= height + 1e-12) below += dm;
    }
    return all > 0 ? below / all : NAN;
  };
  const std::size_t n = m.frames();
  if (n < kSegments + 1)
    throw InputError(path, "/observables/droplets/deposited_mass",
                     "expected at least " + std::to_string(kSegments + 1) + " frames");
  std::vector<double> parts;
  for (int k = 0; k < kSegments; ++k)
    parts.push_back(share(k * (n - 1) / kSegments, (k + 1) * (n - 1) / kSegments));
  return {share(n - 1, n - 1), standard_error(parts)};
}

// The ramp all inflow sections share (u_mf needs one uniform superficial velocity).
std::pair<double, double> uniform_ramp(const dpm::Scene& s, const std::string& path) {
  if (!s.gas_spec || s.gas_spec->inflow.empty())
    throw InputError(path, "/parameters/input/scene", "expected a scene with gas inflow");
  const dpm::InflowSpec& first = s.gas_spec->inflow.front();
  for (const dpm::InflowSpec& in : s.gas_spec->inflow)
    if (in.velocity != first.velocity || in.ramp != first.ramp)
      throw InputError(path, "/parameters/input/scene",
                       "expected every inflow section at one velocity and ramp for u_mf");
  if (!(first.ramp > 0))
    throw InputError(path, "/parameters/input/scene", "expected a gas ramp for u_mf");
  return {first.velocity, first.ramp};
}

double stage_sum(const schema::Group& st, double& particle_calls) {
  double sum = 0;
  for (const char* name : {"particles", "gas", "mapping", "droplets", "output"})
    sum += st.dataset(std::string(name) + "_seconds").read<double>().at(0);
  particle_calls = static_cast<double>(st.dataset("particles_calls").read<std::int64_t>().at(0));
  return sum;
}

std::string read_label(const std::string& spectrum) {
  if (spectrum.empty() || !std::filesystem::exists(spectrum))
    throw InputError(spectrum, "", "no sapdf --regime output (sapdf failed or was not run)");
  const schema::File f = schema::File::open_read(spectrum);
  return f.root().group("measurements/spectra/regime").dataset("label").read_string();
}

// dpm-run's command line with the folders of the machine that ran it replaced by the
// repository's: the tool from build/bin, the scene from scenes/, the result in
// validation/runs/CASE (a committed summary names no machine's paths).
std::string portable_command(const std::string& command, const std::string& case_name) {
  std::string out;
  std::size_t i = 0;
  bool output_next = false;
  while (i < command.size()) {
    const std::size_t end = std::min(command.find(' ', i), command.size());
    std::string word = command.substr(i, end - i);
    if (output_next) {
      word = "validation/runs/" + case_name + "/run.h5";
      output_next = false;
    } else if (word == "-o" || word == "--output") {
      output_next = true;
    } else if (word.size() > 8 && word.compare(word.size() - 8, 8, "/dpm-run") == 0) {
      word = "build/bin/dpm-run";
    } else if (const std::size_t at = word.rfind("/scenes/");
               at != std::string::npos && word[0] == '/') {
      word = word.substr(at + 1);
    }
    out += (out.empty() ? "" : " ") + word;
    i = end + 1;
  }
  return out;
}

}  // namespace

double standard_error(std::span<const double> v) {
  if (v.size() < 2) return 0;
  const double m = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / (v.size() - 1) / v.size());
}

ValueAndError dominant_frequency(Series dp, double rate) {
  ValueAndError r = over_segments(dp, peak_of(dp, rate).frequency,
                                  [&](Series s) { return peak_of(s, rate).frequency; });
  r.uncertainty = std::hypot(r.uncertainty, kBinWidth / 2);
  return r;
}

ValueAndError peak_width(Series dp, double rate) {
  ValueAndError r =
      over_segments(dp, peak_of(dp, rate).width, [&](Series s) { return peak_of(s, rate).width; });
  r.uncertainty = std::hypot(r.uncertainty, kBinWidth / 2);
  return r;
}

ValueAndError rms(Series dp) {
  return over_segments(dp, rms_of(dp), rms_of);
}
ValueAndError mean(Series dp) {
  return over_segments(dp, mean_of(dp), mean_of);
}

ValueAndError minimum_fluidization(Series time, Series dp, double top, double ramp) {
  const std::size_t n = dp.size();
  if (n < 8 || time.size() != n) throw InputError("u_mf: expected a pressure record of the ramp");
  if (time.back() < ramp)
    throw InputError("u_mf: expected the record to reach the end of the ramp (" +
                     number_text(ramp) + " s)");
  std::vector<double> plateau;
  for (std::size_t i = 0; i < n; ++i)
    if (time[i] >= 0.8 * ramp) plateau.push_back(dp[i]);
  const double level = mean_of(plateau);
  const double level_error = over_segments(plateau, level, mean_of).uncertainty;
  auto velocity = [&](double t) { return top * std::min(t / ramp, 1.0); };
  // The packed-bed branch: the samples before the pressure drop first reaches 0.9 of the
  // plateau, between `lo` and `hi` of it; Ergun's form dp = a u + b u^2 (3.6: viscous and
  // inertial terms) fitted by least squares meets the plateau.
  std::size_t end = 0;
  while (end < n && dp[end] < 0.9 * level) ++end;
  auto crossing = [&](double lo, double hi) {
    double s11 = 0, s12 = 0, s22 = 0, r1 = 0, r2 = 0;
    std::size_t m = 0;
    for (std::size_t i = 0; i < end; ++i) {
      if (dp[i] < lo * level || dp[i] > hi * level) continue;
      const double u = velocity(time[i]), u2 = u * u;
      s11 += u2, s12 += u * u2, s22 += u2 * u2, r1 += u * dp[i], r2 += u2 * dp[i];
      ++m;
    }
    const double det = s11 * s22 - s12 * s12;
    if (m < 10 || !(det > 0))
      throw InputError("u_mf: expected a rising packed-bed branch before the plateau");
    const double ca = (r1 * s22 - r2 * s12) / det, cb = (s11 * r2 - s12 * r1) / det;
    const double u = std::abs(cb) < 1e-12 * std::abs(ca)
                         ? level / ca
                         : (-ca + std::sqrt(ca * ca + 4 * cb * level)) / (2 * cb);
    const double slope = ca + 2 * cb * u;
    if (!(u > 0) || !(slope > 0))
      throw InputError("u_mf: the pressure drop does not rise with the gas");
    return std::pair{u, slope};
  };
  const auto [u, slope] = crossing(0.1, 0.9);
  const double lower = crossing(0.1, 0.5).first, upper = crossing(0.5, 0.9).first;
  return {u, std::hypot((upper - lower) / 2, level_error / slope)};
}

double fraction_between(std::span<const double> edges, std::span<const double> counts, double low,
                        double high) {
  double inside = 0, total = 0;
  for (std::size_t k = 0; k < counts.size() && k + 1 < edges.size(); ++k) {
    total += counts[k];
    const double a = edges[k], b = edges[k + 1];
    const double lo = std::max(a, low), hi = std::min(b, high);
    if (hi <= lo) continue;
    if (lo == a && hi == b) {
      inside += counts[k];
    } else if (a > 0) {  // a partial bin: in proportion to its logarithmic width
      inside += counts[k] * std::log(hi / lo) / std::log(b / a);
    } else {  // the bin from 0: in proportion to its width
      inside += counts[k] * (hi - lo) / (b - a);
    }
  }
  return total > 0 ? inside / total : NAN;
}

CaseSummary measure_case(const Campaign& campaign, const Case& c, const std::string& run,
                         const std::string& spectrum, int threads,
                         const std::string& measurements) {
  CaseSummary s;
  s.case_name = c.name;
  s.skip = c.skip;
  s.threads = threads;
  if (!std::filesystem::exists(run)) {
    s.status = "failed";
    s.message = "no result file " + run;
    return s;
  }
  const schema::File f = schema::File::open_read(run);
  const schema::Group root = f.root();
  const schema::Group params = root.group("parameters");
  const std::string status = params.dataset("status").read_string();
  s.git_revision = params.dataset("git_revision").read_string();
  s.command = portable_command(params.dataset("command_line").read_string(), c.name);
  const std::string text = params.dataset("input/scene").read_string();
  if (params.has_dataset("overrides"))
    s.overrides = config::overrides_from_text(params.dataset("overrides").read_string());
  s.scene_hash = sweep::scene_hash(text, s.overrides);
  if (status != "complete") {
    s.status = "failed";
    s.message = "the run's status is " + status;
    return s;
  }
  const dpm::Scene scene = dpm::parse_scene(text, run + ":/parameters/input/scene", s.overrides);
  s.simulated = scene.duration;
  double calls = 0;
  s.stage_seconds = stage_sum(root.group("observables/stage_times"), calls);
  s.timed_simulated = calls * scene.flow_dt;
  s.record = std::round((scene.duration - c.skip) * 1e9) / 1e9;  // without the round-off
  std::optional<Record> after_skip;
  for (const Quantity& q : campaign.quantities) {
    if (q.case_name != c.name) continue;
    MeasuredValue m;
    m.name = q.name;
    m.unit = q.unit;
    try {
      ValueAndError v{NAN, NAN};
      auto pressure = [&]() -> const Record& {  // read once, for every quantity of it
        if (!after_skip) after_skip = read_pressure(root, run, c.skip);
        return *after_skip;
      };
      switch (q.measure) {
        case Measure::kMinimumFluidization: {
          const Record r = read_pressure(root, run, 0);
          const auto [top, ramp] = uniform_ramp(scene, run);
          v = minimum_fluidization(r.time, r.value, top, ramp);
          m.note =
              "Ergun-form fit a u + b u^2 of the packed bed (0.1-0.9 of the plateau) meets "
              "the plateau (t >= 0.8 ramp)";
          break;
        }
        case Measure::kDominantFrequency: {
          const Record& r = pressure();
          v = dominant_frequency(r.value, r.rate);
          break;
        }
        case Measure::kPeakWidth: {
          const Record& r = pressure();
          v = peak_width(r.value, r.rate);
          break;
        }
        case Measure::kRmsPressureDrop:
          v = rms(pressure().value);
          break;
        case Measure::kMeanPressureDrop:
          v = mean(pressure().value);
          break;
        case Measure::kRegime:
          m.label = read_label(spectrum);
          break;
        case Measure::kReynoldsFraction:
          v = reynolds_fraction(root, run, c.skip, scene.duration);
          break;
        case Measure::kReynoldsNearest:
        case Measure::kReynoldsNoPorosity:
          v = reynolds_from_frames(root, run, c.skip, scene.duration, scene,
                                   q.measure == Measure::kReynoldsNearest);
          break;
        case Measure::kNearLidFraction:
          v = near_lid(root, run, c.skip, scene.duration, scene.size.z);
          break;
        case Measure::kMeanDiameterEnd:
          v = mean_diameter_end(root, run);
          break;
        case Measure::kSigmaDiameterEnd:
          v = sigma_diameter_end(root, run);
          break;
        case Measure::kNoGrowthFraction:
          v = no_growth_fraction(root, run);
          break;
        case Measure::kMeanDiameterGrowth:
          v = mean_diameter_growth(root, run);
          break;
        case Measure::kSigmaDiameterChange:
          v = sigma_diameter_change(root, run);
          break;
        case Measure::kDepositionBelow3cm:
          v = deposition_below(root, run, 0.03);
          m.note =
              "the exact deposition map's cells whose top is at most 0.03 m above the distributor";
          break;
        case Measure::kFluxPeak:
        case Measure::kFluxUpwardWidth: {
          const FluxProfileMeasures f =
              flux_profile_measures(root, run, kFluxProfileHeight, c.skip, scene.duration);
          v = q.measure == Measure::kFluxPeak ? f.peak : f.upward_width;
          m.note = "/fields/solids_flux, linear between the cell centres around 0.13 m";
          break;
        }
        case Measure::kDetectionEps2d:
        case Measure::kDetectionEps3dBias:
        case Measure::kDetectionEps3d:
        case Measure::kPivVxRms:
        case Measure::kPivVzBias:
        case Measure::kPivVzRms:
        case Measure::kSolidsVsFieldBias:
        case Measure::kSolidsVsFieldRms:
        case Measure::kFluxVsFieldBias:
        case Measure::kFluxVsFieldRms:
        case Measure::kWallSolidsVsField:
        case Measure::kWallFluxVsField:
        case Measure::kPeptMap:
        case Measure::kPeptAveraging:
          if (measurements.empty())
            throw InputError(
                "no measurement chain for this case (sfb-validate case --measurements)");
          v = technique_error(q.measure, technique_files(measurements), root, run,
                              scene.species.at(0).density);
          break;
      }
      m.value = v.value;
      m.uncertainty = v.uncertainty;
    } catch (const InputError& e) {
      m.note = e.what();
    }
    s.values.push_back(std::move(m));
  }
  return s;
}

}  // namespace sfb::validation
