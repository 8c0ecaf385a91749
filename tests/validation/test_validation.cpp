#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "sfb/core/error.hpp"
#include "sfb/validation/case_summary.hpp"
#include "sfb/validation/cases.hpp"
#include "sfb/validation/measures.hpp"
#include "sfb/validation/report.hpp"
#include "sfb/validation/technique_errors.hpp"

namespace {

using namespace sfb;
using namespace sfb::validation;
namespace fs = std::filesystem;

// A record of `seconds` at `rate`: mean + amplitude sin(2 pi f t) + white noise.
std::vector<double> sine(double f, double amplitude, double mean, double seconds, double rate,
                         double noise = 0) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0, noise > 0 ? noise : 1);
  std::vector<double> x(static_cast<std::size_t>(seconds * rate));
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] =
        mean + amplitude * std::sin(2 * std::numbers::pi * f * i / rate) + (noise > 0 ? n(rng) : 0);
  return x;
}

// Measures: a sine of 5.5 Hz and 100 Pa on 1,500 Pa with noise, 8 s at 1,000 Hz (the thesis's
// probe rate for the DPM). The peak sits on a 0.25 Hz bin: exact; the RMS of the sine
// (70.7 Pa) with the noise's 20 Pa added in quadrature within 1 %.
TEST(ValidationMeasures, SineGivesItsFrequencyRmsAndMean) {
  const std::vector<double> x = sine(5.5, 100, 1500, 8, 1000, 20);
  const ValueAndError f = dominant_frequency(x, 1000);
  EXPECT_DOUBLE_EQ(f.value, 5.5);
  EXPECT_GE(f.uncertainty, kBinWidth / 2);  // never below half a bin
  EXPECT_LT(f.uncertainty, 0.3);
  const ValueAndError r = rms(x);
  EXPECT_NEAR(r.value, std::hypot(100 / std::sqrt(2.0), 20), 0.01 * 73.5);
  EXPECT_LT(r.uncertainty, 2.0);
  EXPECT_NEAR(mean(x).value, 1500, 1.0);
  const ValueAndError w = peak_width(x, 1000);
  EXPECT_GT(w.value, 0);
  EXPECT_LE(w.value, 2 * kBinWidth);  // a pure tone: within a bin either side
}

TEST(ValidationMeasures, StandardErrorOfSegments) {
  const std::vector<double> v{1, 2, 3, 4};
  EXPECT_NEAR(standard_error(v), std::sqrt(5.0 / 3 / 4), 1e-15);
  EXPECT_EQ(standard_error(std::vector<double>{3}), 0);
}

// u_mf: a packed-bed branch of Ergun's form (linear, then with an inertial term as strong as the
// thesis's beds show) rising to a plateau of 1,800 Pa at 1.3 m/s; ramp 0 -> 2.5 m/s over 2.5 s,
// held to 3 s, with 10 Pa noise: the fit meets the plateau at the knee within 0.01 m/s, with a
// small uncertainty.
ValueAndError knee_of(double inertial_share) {
  const double rate = 1000, top = 2.5, ramp = 2.5, knee = 1.3;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0, 10);
  std::vector<double> t, dp;
  const double a = 1800 * (1 - inertial_share) / knee, b = 1800 * inertial_share / (knee * knee);
  for (int i = 0; i <= 3000; ++i) {
    const double time = i / rate, u = top * std::min(time / ramp, 1.0);
    t.push_back(time);
    dp.push_back((u < knee ? a * u + b * u * u : 1800.0) + noise(rng));
  }
  return minimum_fluidization(t, dp, top, ramp);
}

TEST(ValidationMeasures, MinimumFluidizationFromAKnee) {
  for (const double share : {0.0, 0.5}) {
    const ValueAndError u = knee_of(share);
    EXPECT_NEAR(u.value, 1.3, 0.01) << share;
    EXPECT_GT(u.uncertainty, 0);
    EXPECT_LT(u.uncertainty, 0.01) << share;
  }
  // A record that stops before the ramp's end has no plateau.
  std::vector<double> t(2000), dp(2000);
  for (int i = 0; i < 2000; ++i) t[i] = i / 1000.0, dp[i] = i;
  EXPECT_THROW(minimum_fluidization(t, dp, 2.5, 2.5), InputError);
}

TEST(ValidationMeasures, FractionOfAHistogramBetweenBounds) {
  const std::vector<double> edges{0, 100, 1000, 10000, 1e5}, counts{1, 1, 1, 1};
  // [200, 1000]: log10(5) of the second bin; [1000, 10000]: the third bin whole.
  EXPECT_NEAR(fraction_between(edges, counts, 200, 1e4), (std::log10(5.0) + 1) / 4, 1e-12);
  EXPECT_NEAR(fraction_between(edges, counts, 0, 50), 0.5 / 4, 1e-12);
  EXPECT_TRUE(std::isnan(fraction_between(edges, std::vector<double>{0, 0, 0, 0}, 1, 2)));
}

// ---- the cases file ----

std::string write_file(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("sfb_validation_" + name);
  std::ofstream(p) << text;
  return p.string();
}

std::string case_text(const std::string& quantity) {
  return "format = \"sfb-validation 1\"\n[[case]]\nname = \"small\"\nscene = \"" +
         std::string(SFB_SOURCE_DIR) +
         "/scenes/small_spout.toml\"\nset = [\"run.duration=0.3 s\"]\nskip = \"0.1 s\"\n" +
         "[[quantity]]\ncase = \"small\"\n" + quantity;
}

TEST(ValidationCases, ReadsCasesAndQuantities) {
  const Campaign c = read_campaign(write_file(
      "good.toml", case_text("name = \"dominant_frequency\"\nthesis = [5, 6]\ntolerance = "
                             "\"0.5 Hz\"\n[[quantity]]\ncase = \"small\"\nname = \"rms_dp\"\n")));
  ASSERT_EQ(c.cases.size(), 1u);
  EXPECT_EQ(c.cases[0].skip, 0.1);
  ASSERT_EQ(c.quantities.size(), 2u);
  EXPECT_EQ(*c.quantities[0].thesis_low, 5);
  EXPECT_EQ(*c.quantities[0].thesis_high, 6);
  EXPECT_EQ(c.quantities[0].unit, "Hz");
  EXPECT_FALSE(c.quantities[1].compared());
  EXPECT_NE(campaign_json(c).find("\"name\": \"small\""), std::string::npos);
}

// A case with measurements carries its scene's bed to the workflow: the chain's settings.
TEST(ValidationCases, MeasurementsCarryTheBed) {
  std::string text = case_text("name = \"piv_v_z_rms\"\n");
  text.insert(text.find("skip = "), "measurements = true\n");
  const Campaign c = read_campaign(write_file("measured.toml", text));
  ASSERT_TRUE(c.cases[0].measurements);
  EXPECT_EQ(c.quantities[0].unit, "m/s");
  EXPECT_NE(campaign_json(c).find("\"measurements\": \"600 0.00249 2526 0.05 0.01 0.15 10 1 30\""),
            std::string::npos)
      << campaign_json(c);
  EXPECT_NE(read_campaign(write_file("plain.toml", case_text("name = \"rms_dp\"\n")))
                .cases[0]
                .measurements,
            true);
}

// The chain's files: the tracers in the order of their names, whatever the folder's order.
TEST(ValidationTechniques, FindsTheChainsFiles) {
  const fs::path dir = fs::temp_directory_path() / "sfb_validation_chain";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* f : {"pept_9_track.h5", "pept_12_track.h5", "pept_12_synth.h5", "pept_x.h5"})
    std::ofstream(dir / f) << "";
  const TechniqueFiles files = technique_files(dir.string());
  EXPECT_EQ(files.piv, (dir / "piv.h5").string());
  ASSERT_EQ(files.tracers.size(), 2u);
  EXPECT_EQ(files.tracers[0].track, (dir / "pept_12_track.h5").string());
  EXPECT_EQ(files.tracers[0].synthetic, (dir / "pept_12_synth.h5").string());
  EXPECT_EQ(files.tracers[1].synthetic, (dir / "pept_9_synth.h5").string());
  fs::remove_all(dir);
}

void expect_refusal(const std::string& name, const std::string& text, const std::string& part) {
  try {
    read_campaign(write_file(name, text));
    ADD_FAILURE() << name << ": no refusal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(ValidationCases, RefusesWithLineAndKey) {
  expect_refusal("unknown.toml", case_text("name = \"dominant_frequncy\"\n"),
                 "did you mean 'dominant_frequency'");
  expect_refusal("unit.toml",
                 case_text("name = \"dominant_frequency\"\nthesis = 5\ntolerance = \"0.5 Pa\"\n"),
                 "line 11, column 13: key 'tolerance'");
  expect_refusal("no_tolerance.toml", case_text("name = \"rms_dp\"\nthesis = 50\n"),
                 "expected a `tolerance`");
  expect_refusal(
      "label.toml",
      case_text("name = \"regime\"\nthesis = \"spout-fluidization\"\ntolerance = \"1 %\"\n"),
      "expected \"exact\"");
  std::string other_case = case_text("name = \"rms_dp\"\n");
  other_case.replace(other_case.find("case = \"small\""), 14, "case = \"big\"");
  expect_refusal("case.toml", other_case, "expected the name of a [[case]]");
  std::string bad_set = case_text("name = \"rms_dp\"\n");
  bad_set.replace(bad_set.find("run.duration=0.3 s"), 18, "run.duraton=0.3 s");
  expect_refusal("set.toml", bad_set, "case small");
}

// ---- summaries and verdicts ----

MeasuredValue mv(const std::string& name, const std::string& unit, double value,
                 double uncertainty = NAN, const std::string& label = "",
                 const std::string& note = "") {
  return {name, unit, value, uncertainty, label, note};
}

TEST(ValidationSummary, RoundTripsThroughItsText) {
  CaseSummary s;
  s.case_name = "pseudo2d-A";
  s.git_revision = "abc";
  s.scene_hash = "0123456789abcdef";
  s.command = "dpm-run 'a b.toml'";
  s.overrides = {"run.duration=10 s"};
  s.threads = 2;
  s.simulated = 10, s.skip = 2, s.record = 8, s.stage_seconds = 1200, s.timed_simulated = 10;
  s.values = {mv("dominant_frequency", "Hz", 5.75, 0.2),
              mv("regime", "", NAN, NAN, "spout-fluidization", "a note, with \"quotes\"")};
  const CaseSummary r = read_case_summary(write_file("summary.toml", to_text(s)));
  EXPECT_EQ(to_text(r), to_text(s));
  EXPECT_TRUE(std::isnan(r.values[1].value));
  EXPECT_DOUBLE_EQ(r.minutes_per_simulated_second(), 2.0);
}

Quantity range_quantity(double lo, double hi, Tolerance t) {
  Quantity q;
  q.case_name = "c";
  q.name = "dominant_frequency";
  q.thesis_low = lo, q.thesis_high = hi;
  q.tolerance = t;
  return q;
}

TEST(ValidationVerdict, InsideTheRangeAndTolerance) {
  const Quantity q = range_quantity(5, 6, {0.5, false, false, "0.5 Hz"});
  EXPECT_EQ(verdict(q, mv("f", "Hz", 6.5)), "pass");
  EXPECT_EQ(verdict(q, mv("f", "Hz", 4.5)), "pass");
  EXPECT_EQ(verdict(q, mv("f", "Hz", 6.51)), "miss");
  EXPECT_EQ(verdict(q, mv("f", "Hz", NAN)), "not-run");
  const Quantity r = range_quantity(1.28, 1.28, {0.10, true, false, "10 %"});
  EXPECT_EQ(verdict(r, mv("u_mf", "m/s", 1.40)), "pass");
  EXPECT_EQ(verdict(r, mv("u_mf", "m/s", 1.43)), "miss");
  Quantity l;
  l.thesis_label = "spout-fluidization";
  l.tolerance.exact = true;
  EXPECT_EQ(verdict(l, mv("regime", "", NAN, NAN, "spout-fluidization")), "pass");
  EXPECT_EQ(verdict(l, mv("regime", "", NAN, NAN, "jet-in-fluidized-bed")), "miss");
}

TEST(ValidationReport, RowsForMissingStaleAndMeasuredCases) {
  const Campaign c = read_campaign(write_file(
      "report.toml", case_text("name = \"dominant_frequency\"\nthesis = [5, 6]\ntolerance = "
                               "\"0.5 Hz\"\n[[quantity]]\ncase = \"small\"\nname = \"rms_dp\"\n")));
  std::vector<ResultRow> rows = result_rows(c, {}, {"h"});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].verdict, "not-run");
  CaseSummary s;
  s.case_name = "small";
  s.scene_hash = "h";
  s.git_revision = "0123456789abcdef";
  s.values = {mv("dominant_frequency", "Hz", 7.0, 0.2), mv("rms_dp", "Pa", 120, 5)};
  rows = result_rows(c, {s}, {"h"});
  EXPECT_EQ(rows[0].verdict, "miss");
  EXPECT_EQ(rows[0].thesis, "5-6");
  EXPECT_EQ(rows[1].verdict, "reported");
  const std::string csv = results_csv(rows);
  EXPECT_EQ(csv, std::string(kCsvHeader) + "\nsmall,dominant_frequency,Hz,5-6,7,0.2,0.5 Hz,miss\n");
  rows = result_rows(c, {s}, {"another"});
  EXPECT_EQ(rows[0].verdict, "not-run");
  EXPECT_NE(rows[0].note.find("stale"), std::string::npos);
  const std::string md = results_markdown(c, {s}, rows);
  EXPECT_NE(md.find("| small | dominant_frequency | Hz | 5-6 |"), std::string::npos);
  const std::string doc =
      std::string("intro\n") + kBeginMarker + "\nold\n" + kEndMarker + "\nend\n";
  const std::string spliced = splice_results(doc, "new\n", "doc.md");
  EXPECT_EQ(spliced, std::string("intro\n") + kBeginMarker + "\nnew\n" + kEndMarker + "\nend\n");
  EXPECT_THROW(splice_results("no markers", "x", "doc.md"), InputError);
}

// The accuracy-vs-cost table: the baseline and each case varying it, with their values,
// verdicts, cost and cost ratio, and the --set that makes the variant.
TEST(ValidationReport, CostTableSetsVariantsBesideTheirBaseline) {
  const std::string text =
      case_text("name = \"dominant_frequency\"\nthesis = [5, 6]\ntolerance = \"0.5 Hz\"\n") +
      "[[case]]\nname = \"small-hard\"\nbaseline = \"small\"\ndescription = \"hard spheres\"\n"
      "scene = \"" +
      std::string(SFB_SOURCE_DIR) +
      "/scenes/small_spout.toml\"\nset = [\"run.duration=0.3 s\", \"effects.collisions=hard\"]\n"
      "skip = \"0.1 s\"\n[[quantity]]\ncase = \"small-hard\"\nname = \"dominant_frequency\"\n"
      "thesis = [5, 6]\ntolerance = \"0.5 Hz\"\n"
      "[[quantity]]\ncase = \"small\"\nname = \"flux_peak_13cm\"\n"
      "[[quantity]]\ncase = \"small\"\nname = \"flux_up_width_13cm\"\n";
  // The [[case]] tables must come before the quantities: move the second case up.
  std::string ordered = text;
  const std::size_t second = ordered.find("[[case]]\nname = \"small-hard\"");
  const std::size_t first_quantity = ordered.find("[[quantity]]");
  const std::string block = ordered.substr(second, ordered.find("[[quantity]]", second) - second);
  ordered.erase(second, block.size());
  ordered.insert(first_quantity, block);
  const Campaign c = read_campaign(write_file("cost.toml", ordered));
  CaseSummary base, hard;
  base.case_name = "small", hard.case_name = "small-hard";
  base.scene_hash = "a", hard.scene_hash = "b";
  base.stage_seconds = 60, base.timed_simulated = 1;
  hard.stage_seconds = 30, hard.timed_simulated = 1;
  base.values = {mv("dominant_frequency", "Hz", 5.5, 0.2), mv("flux_peak_13cm", "kg/m2 s", 790, 20),
                 mv("flux_up_width_13cm", "m", 0.072, 0.002)};
  hard.values = {mv("dominant_frequency", "Hz", 7.0, 0.2)};
  const std::vector<ResultRow> rows = result_rows(c, {base, hard}, {"a", "b"});
  const std::string md = cost_markdown(c, {base, hard}, rows);
  EXPECT_NE(md.find("| baseline | 5.5 ± 0.2 (pass) |  |  | 790 ± 20; 0.072 ± 0.002 | 1 |"),
            std::string::npos)
      << md;
  EXPECT_NE(
      md.find(
          "| hard spheres | 7 ± 0.2 (miss) |  |  |  | 0.5 | 0.5× | `effects.collisions=hard` |"),
      std::string::npos)
      << md;
}

}  // namespace

namespace {

// A case without a summary is listed with its expected wall time: from a complete run of the
// same scene when there is one, else from its own expected_minutes_per_s and source.
TEST(ValidationReport, NotRunCasesWithTheirExpectedCost) {
  const std::string scene = std::string(SFB_SOURCE_DIR) + "/scenes/small_spout.toml";
  const std::string demo = std::string(SFB_SOURCE_DIR) + "/scenes/demo.toml";
  const std::string text =
      "format = \"sfb-validation 1\"\n"
      "[[case]]\nname = \"ran\"\nscene = \"" +
      scene +
      "\"\nset = [\"run.duration=0.3 s\"]\n"
      "[[case]]\nname = \"same-scene\"\nscene = \"" +
      scene +
      "\"\nset = [\"run.duration=0.6 s\"]\n"
      "[[case]]\nname = \"other-effects\"\nscene = \"" +
      scene +
      "\"\nset = [\"run.duration=0.6 s\", \"effects.collisions=hard\"]\n"
      "[[case]]\nname = \"benched\"\nscene = \"" +
      demo +
      "\"\nset = [\"run.duration=2 s\"]\n"
      "expected_minutes_per_s = 3\nexpected_source = \"a bench\"\nthreads = 1\n"
      "[[case]]\nname = \"unknown\"\nscene = \"" +
      demo +
      "\"\nset = [\"run.duration=1 s\"]\n"
      "[[quantity]]\ncase = \"ran\"\nname = \"rms_dp\"\n";
  const Campaign c = read_campaign(write_file("not_run.toml", text));
  EXPECT_EQ(c.cases[1].simulated, 0.6);
  CaseSummary ran;
  ran.case_name = "ran";
  ran.scene_hash = "a";
  ran.stage_seconds = 120, ran.timed_simulated = 0.3;  // 6.667 min per simulated s
  ran.threads = 2;  // as same-scene's: a run on other threads would not count
  const std::string md = results_markdown(c, {ran}, result_rows(c, {ran}, {"a"}));
  EXPECT_NE(
      md.find("| same-scene |  | 0.6 s | 2 | 0.06667 h (6.667 min per simulated s) | the mean "
              "of this scene's 1 complete run | no summary |"),
      std::string::npos)
      << md;
  // Another collision model costs otherwise: the soft-sphere run says nothing of it.
  EXPECT_NE(md.find("| other-effects |  | 0.6 s | 2 |  | no estimate | no summary |"),
            std::string::npos)
      << md;
  EXPECT_NE(
      md.find("| benched |  | 2 s | 1 | 0.1 h (3 min per simulated s) | a bench | no summary |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("| unknown |  | 1 s | 2 |  | no estimate | no summary |"), std::string::npos)
      << md;
  EXPECT_EQ(md.find("| ran |  | 0.3 s"), std::string::npos) << md;
  // 0.06667 h on two threads and 0.1 h on one, which has no other beside it: 0.1667 h.
  EXPECT_NE(md.find("in all 0.1667 h for those with an estimate; 0.1 h of it in cases of one "
                    "thread, which run two at a time, so about 0.1667 h of the machine"),
            std::string::npos)
      << md;
  expect_refusal("no_source.toml",
                 "format = \"sfb-validation 1\"\n[[case]]\nname = \"x\"\nscene = \"" + scene +
                     "\"\nexpected_minutes_per_s = 3\n[[quantity]]\ncase = \"x\"\nname = "
                     "\"rms_dp\"\n",
                 "expected the source of expected_minutes_per_s");
}

}  // namespace
