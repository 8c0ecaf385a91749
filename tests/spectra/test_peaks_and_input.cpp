// Peak metrics (the characteristic peak of Table 4.2) and signal input checks.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "sfb/core/error.hpp"
#include "sfb/schema/output.hpp"
#include "sfb/schema/timeseries.hpp"
#include "sfb/spectra/peaks.hpp"
#include "sfb/spectra/signal_input.hpp"

using namespace sfb::spectra;
namespace fs = std::filesystem;

namespace {

Spectrum gaussian_peak(double f0, double fwhm, double height, double df, std::size_t bins) {
  Spectrum s;
  s.bin_width = df;
  const double sigma = fwhm / (2 * std::sqrt(2 * std::log(2.0)));
  for (std::size_t k = 1; k <= bins; ++k) {
    const double f = k * df;
    s.frequency.push_back(f);
    s.power.push_back(height * std::exp(-0.5 * std::pow((f - f0) / sigma, 2)) + 1e-6);
  }
  return s;
}

std::string write_text(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("sfb_signal_" + name);
  std::ofstream(p) << text;
  return p.string();
}

}  // namespace

TEST(Peaks, WidthAtHalfHeightOfAGaussianPeak) {
  // Fine bins: linear interpolation error of the half-height crossings is below 1 %.
  const Spectrum s = gaussian_peak(3.0, 0.8, 10.0, 0.01, 2000);
  const PeakMetrics m = find_peak(s);
  EXPECT_NEAR(m.frequency, 3.0, 0.005);
  EXPECT_NEAR(m.power, 10.0, 1e-3);
  EXPECT_NEAR(m.width, 0.8, 0.008);
  EXPECT_NEAR(m.lower_half, 2.6, 0.005);
  EXPECT_NEAR(m.upper_half, 3.4, 0.005);
  EXPECT_TRUE(m.harmonics.empty());
}

TEST(Peaks, HarmonicsAreFound) {
  Spectrum s = gaussian_peak(2.0, 0.1, 10.0, 0.02, 1000);
  const Spectrum h2 = gaussian_peak(4.0, 0.1, 2.0, 0.02, 1000);
  const Spectrum h3 = gaussian_peak(6.0, 0.1, 0.5, 0.02, 1000);
  for (std::size_t i = 0; i < s.power.size(); ++i) s.power[i] += h2.power[i] + h3.power[i];
  const PeakMetrics m = find_peak(s);
  ASSERT_EQ(m.harmonics.size(), 2u);
  EXPECT_EQ(m.harmonics[0].order, 2);
  EXPECT_NEAR(m.harmonics[0].frequency, 4.0, 0.021);
  EXPECT_NEAR(m.harmonics[1].frequency, 6.0, 0.021);
  EXPECT_NEAR(m.harmonics[1].power, 0.5, 0.01);
}

// A broad peak near the bottom of a short record (the demo's 1.5 s pressure drop): the bins
// around 2 f0 and 3 f0 are still the peak's own shoulder, not harmonics.
TEST(Peaks, ABroadPeakIsNotItsOwnHarmonic) {
  const Spectrum s = gaussian_peak(0.67, 1.4, 2500.0, 0.67, 75);
  const PeakMetrics m = find_peak(s);
  EXPECT_NEAR(m.frequency, 0.67, 1e-9);
  for (const Harmonic& h : m.harmonics) EXPECT_GT(h.frequency, m.upper_half) << h.order;
}

TEST(SignalInput, ReadsTimeValueCsv) {
  const std::string p = write_text("ok.csv", "# comment\ntime,dp\n0,1\n0.01,2\n0.02,3\n0.03,4\n");
  const Signal s = read_signal(p, {});
  EXPECT_NEAR(s.sample_rate, 100.0, 1e-9);
  EXPECT_EQ(s.value, (std::vector<double>{1, 2, 3, 4}));
  const Signal skipped = skip_initial(s, 0.02, 2);
  EXPECT_EQ(skipped.value, (std::vector<double>{3, 4}));
  EXPECT_THROW(skip_initial(s, 0.03, 2), sfb::InputError);
}

TEST(SignalInput, OneColumnNeedsRate) {
  const std::string p = write_text("one.txt", "1\n2\n3\n");
  EXPECT_THROW(read_signal(p, {}), sfb::InputError);
  SignalOptions o;
  o.rate = 50;
  EXPECT_EQ(read_signal(p, o).sample_rate, 50);
}

TEST(SignalInput, BadInputNamesTheLine) {
  auto message = [](const std::string& text) {
    try {
      read_signal(write_text("bad.csv", text), {});
    } catch (const sfb::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("0,1\n0.1,2\n0.25,3\n0.3,4\n").find("line 3"), std::string::npos);
  EXPECT_NE(message("0,1\n0.1,x\n").find("line 2, column 2"), std::string::npos);
  EXPECT_NE(message("0,1\n0.1,nan\n").find("finite"), std::string::npos);
  EXPECT_NE(message("").find("no rows"), std::string::npos);
  EXPECT_NE(message("0,1\n0.1,2,3\n").find("columns"), std::string::npos);
  EXPECT_NE(message("0.1,1\n0.0,2\n0.1,3\n").find("time"), std::string::npos);
}

TEST(SignalInput, ReadsAnObservableFromTheSchema) {
  const std::string p = (fs::temp_directory_path() / "sfb_signal_obs.h5").string();
  {
    sfb::schema::OutputFile out(p, true, {"test", "test", {}, std::nullopt});
    auto ts = sfb::schema::TimeSeries::create<double>(out.group("observables"), "pressure_drop", {},
                                                      "Pa");
    for (int i = 0; i < 20; ++i) {
      const double v = 100 + i;
      ts.append(i, i * 1e-3, &v);
    }
    out.commit();
  }
  const Signal s = read_signal(p + ":/observables/pressure_drop", {});
  EXPECT_NEAR(s.sample_rate, 1000, 1e-6);
  EXPECT_EQ(s.value.size(), 20u);
  EXPECT_EQ(s.unit, "Pa");
  EXPECT_THROW(read_signal(p + ":/observables/missing", {}), sfb::InputError);
  EXPECT_THROW(read_signal(p, {}), sfb::InputError);  // an HDF5 file needs an object path
}
