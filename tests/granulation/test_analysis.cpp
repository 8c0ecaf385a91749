// The growth analytics on the constructed history of growth_history.hpp: every output against
// values worked out by hand from the volumes and positions given there.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <unistd.h>

#include "growth_history.hpp"
#include "sfb/core/error.hpp"
#include "sfb/granulation/analysis.hpp"
#include "sfb/schema/output.hpp"

using namespace sfb;
using namespace sfb::granulation;
using sfb::test::kVu;
using sfb::test::radius_of;

namespace {

std::string history_file() {
  static const std::string path = [] {
    const std::string p = (std::filesystem::temp_directory_path() /
                           ("granulation_history_" + std::to_string(::getpid()) + ".h5"))
                              .string();
    test::write_growth_history(p);
    return p;
  }();
  return path;
}

AnalysisOptions options() {
  AnalysisOptions o;
  o.period = 0.004;
  o.compare_periods = {0.008};
  o.diameter_bins = 2;
  return o;
}

double d_of(double v) {
  return 2 * radius_of(v);
}

}  // namespace

TEST(GrowthAnalysis, PeriodsRatesAndFractions) {
  const GrowthAnalysis a = analyse_growth(history_file(), options());
  ASSERT_EQ(a.periods.size(), 2u);
  const PeriodStats& p = a.periods[0];
  EXPECT_EQ(p.periods, 4);
  EXPECT_EQ(p.samples, 12);
  EXPECT_EQ(p.growing, 5);  // particle 1 once, particle 2 four times
  EXPECT_NEAR(p.total_growth, 0.38 * kVu, 1e-12 * kVu);
  const std::size_t b1 = a.rate_bins.bin(0.3 * kVu / 0.004),
                    b2 = a.rate_bins.bin(0.02 * kVu / 0.004);
  ASSERT_NE(b1, b2);
  EXPECT_NEAR(p.frequency[b1], 1.0 / 12, 1e-12);
  EXPECT_NEAR(p.frequency[b2], 4.0 / 12, 1e-9);
  EXPECT_NEAR(p.growth_fraction[b1], 0.3 / 0.38, 1e-9);
  EXPECT_NEAR(p.growth_fraction[b2], 0.08 / 0.38, 1e-9);
  // 8 ms: two periods; particle 1 grows 0.3 Vu in the first, particle 2 0.04 Vu in each.
  const PeriodStats& q = a.periods[1];
  EXPECT_EQ(q.periods, 2);
  EXPECT_EQ(q.samples, 6);
  EXPECT_EQ(q.growing, 3);
  EXPECT_NEAR(q.frequency[a.rate_bins.bin(0.3 * kVu / 0.008)], 1.0 / 6, 1e-12);
  EXPECT_NEAR(q.growth_fraction[a.rate_bins.bin(0.04 * kVu / 0.008)], 0.08 / 0.38, 1e-9);
  // Split: the peak is particle 1's bin, the plateau particle 2's; nothing in between rises.
  EXPECT_DOUBLE_EQ(a.split_rate, a.rate_bins.edges[b1]);
  EXPECT_NEAR(a.constant_fraction, 0.08 / 0.38, 1e-9);
  EXPECT_NEAR(a.peak_fraction, 0.3 / 0.38, 1e-9);
}

TEST(GrowthAnalysis, PsdHistoriesAndGrowthVsDiameter) {
  const GrowthAnalysis a = analyse_growth(history_file(), options());
  const double d10 = d_of(10 * kVu), d12 = d_of(12 * kVu);
  EXPECT_NEAR(a.mean_before, (2 * d10 + d12) / 3, 1e-15);
  const double m = (2 * d10 + d12) / 3;
  EXPECT_NEAR(a.sd_before, std::sqrt((2 * (d10 - m) * (d10 - m) + (d12 - m) * (d12 - m)) / 2),
              1e-15);
  const double e0 = d10, e1 = d_of(10.3 * kVu), e2 = d_of(12.08 * kVu);
  EXPECT_NEAR(a.mean_after, (e0 + e1 + e2) / 3, 1e-15);
  EXPECT_NEAR(a.mean_growth_rate[1], 0.3 * kVu / 0.016, 1e-12 * kVu);
  // Histories: by growth, most first: particles 1, 2, 0 (ids 101, 102, 100).
  ASSERT_EQ(a.track_index, (std::vector<std::int64_t>{1, 2, 0}));
  EXPECT_EQ(a.track_id, (std::vector<std::int64_t>{101, 102, 100}));
  EXPECT_NEAR(a.history_radius[3 * 3 + 0], radius_of(10.15 * kVu), 1e-15);  // frame 3, particle 1
  EXPECT_NEAR(a.history_z[5 * 3 + 0], 15.5e-3, 1e-15);
  // Two diameter bins split at the middle of [d(10 Vu), d(12.08 Vu)]: particles 0 and 1 in the
  // first (8 samples, one growing), particle 2 in the second (4 samples).
  ASSERT_EQ(a.diameter_samples, (std::vector<std::int64_t>{8, 4}));
  const double r10 = radius_of(10 * kVu);
  EXPECT_NEAR(a.per_area[0], 0.3 * kVu / (0.004 * M_PI * r10 * r10) / 8, 1e-12);
  EXPECT_NEAR(a.per_diameter[0], 0.3 * kVu / (0.004 * 2 * r10) / 8, 1e-15);
  EXPECT_NEAR(a.per_volume[0], 0.3 / 10 / 0.004 / 8, 1e-9);
  double want = 0;
  for (int k = 0; k < 4; ++k) {
    const double r0 = radius_of((12 + 0.02 * k) * kVu);
    want += 0.02 * kVu / (0.004 * M_PI * r0 * r0) / 4;
  }
  EXPECT_NEAR(a.per_area[1], want, 1e-12);
  // Categories (7.4.5): mu - sigma/2 lies above d(10 Vu), mu + sigma/2 below d(12 Vu).
  EXPECT_EQ(a.category_particles, (std::array<std::int64_t, 3>{2, 0, 1}));
  EXPECT_NEAR(a.category_growth[0], 0.3 / 0.38, 1e-9);
  EXPECT_NEAR(a.category_growth[2], 0.08 / 0.38, 1e-9);
  EXPECT_NEAR(a.category_fraction[a.area_rate_bins.bin(0.3 * kVu / (0.004 * M_PI * r10 * r10))],
              1.0, 1e-12);
}

TEST(GrowthAnalysis, SpatialMapsAndDroplets) {
  const GrowthAnalysis a = analyse_growth(history_file(), options());
  ASSERT_EQ(a.nx, 3u);
  ASSERT_EQ(a.nz, 6u);
  // Growth at the period's midpoint: particle 1 at z = 13.5 mm (k 2, i 1), particle 2 (k 0, i 2).
  EXPECT_NEAR(a.cell_growth[2 * 3 + 1], 0.3 * kVu, 1e-12 * kVu);
  EXPECT_NEAR(a.cell_growth[0 * 3 + 2], 0.08 * kVu, 1e-12 * kVu);
  EXPECT_NEAR(a.cumulative_fraction[2 * 3 + 1], 0.3 / 0.38, 1e-12);
  EXPECT_NEAR(a.cumulative_fraction[0 * 3 + 2], 1.0, 1e-12);
  EXPECT_NEAR(a.cumulative_fraction[0], 1.0, 1e-12);
  // Solids fraction: particle volume per 5 x 10 x 5 mm cell, averaged over the 9 frames.
  const double cell = 0.005 * 0.01 * 0.005;
  EXPECT_NEAR(a.solids_fraction[0], 10 * kVu / cell, 1e-12);
  EXPECT_NEAR(a.solids_fraction[2], 12.04 * kVu / cell, 1e-12);
  EXPECT_NEAR(a.solids_fraction[2 * 3 + 1], (30 + 10.15 + 10.3) / 9 * kVu / cell, 1e-12);
  EXPECT_NEAR(a.solids_fraction[3 * 3 + 1], 4 * 10.3 / 9 * kVu / cell, 1e-12);
  // The spout channel is column 1 (injection x 5-10 mm).
  EXPECT_NEAR(a.spout_solids_fraction[2], a.solids_fraction[2 * 3 + 1], 1e-15);
  EXPECT_NEAR(a.spout_solids_fraction[0], 0, 1e-15);
  // Droplets: last frame's balance, crossings / injected, mean count per height bin.
  EXPECT_EQ(a.injected, test::kInjected);
  EXPECT_EQ(a.absorbed + a.pending + a.removed + a.in_flight, a.injected);
  EXPECT_EQ(a.in_flight, 15);
  EXPECT_EQ(a.fraction_remaining, (std::vector<double>{1.0, 0.4, 0.25, 0.2}));
  EXPECT_EQ(a.height_count_mean, (std::vector<double>{7.5, 5, 0}));
  EXPECT_NEAR(a.deposited_mass[1] / a.droplet_mass, 40, 1e-9);
  EXPECT_NEAR(a.deposited_cumulative[1], 40.0 / 65, 1e-12);
  EXPECT_NEAR(a.deposited_cumulative[4], 1.0, 1e-12);
}

TEST(GrowthAnalysis, BadInputNamesTheProblem) {
  AnalysisOptions o = options();
  o.period = 0.003;
  try {
    analyse_growth(history_file(), o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--period"), std::string::npos) << e.what();
  }
  o = options();
  o.track = {3};
  EXPECT_THROW(analyse_growth(history_file(), o), InputError);
  const std::string dry = history_file() + ".dry.h5";
  test::write_growth_history(dry, false);
  try {
    analyse_growth(dry, options());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/observables/droplets"), std::string::npos) << e.what();
  }
  std::filesystem::remove(dry);
}

TEST(GrowthAnalysis, BuildingBlocks) {
  EXPECT_EQ(cumulative_fraction_map({1, 3, 0, 1}), (std::vector<double>{0.8, 0.6, 1.0, 1.0}));
  const LogBins b = LogBins::make(1e-3, 1, 1);
  EXPECT_EQ(b.size(), 3u);
  EXPECT_EQ(b.bin(0.5), 2u);
  EXPECT_EQ(b.bin(1e-9), 0u);
  // A plateau of 0.1 over four bins, then a rise to a peak: peak growth starts where the rise
  // passes 1.5 x the plateau.
  const LogBins c = LogBins::make(1e-8, 1, 1);
  EXPECT_DOUBLE_EQ(peak_split_rate(c, {0.1, 0.1, 0.1, 0.1, 0.12, 0.2, 0.3, 0.08}), c.edges[5]);
}
