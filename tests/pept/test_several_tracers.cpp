// Several tracers located and tracked (sfb/pept/several_tracers.hpp), against the truth of
// synthetic recordings: two tracers circling 190 mm apart and three 60 mm apart. Tolerances,
// set before the first run: every sample finds each tracer in >= 90 % of the samples; no
// location is nearer another tracer's true position than its own (no swapped tracks); each
// track's RMS 3-D error <= 1.5 x that of the same tracer's lines located alone (same lines per
// tracer, same f_opt). The same bits for any thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "merged_lors.hpp"
#include "pept_test_paths.hpp"
#include "sfb/core/error.hpp"
#include "sfb/pept/birmingham.hpp"
#include "sfb/pept/several_tracers.hpp"
#include "sfb/pept/synthetic.hpp"
#include "sfb/pept/threads.hpp"
#include "sfb/schema/check.hpp"
#include "sfb/schema/h5.hpp"

using namespace sfb::pept;

namespace {

constexpr double kRate = 15000;  // LoRs/s per tracer
constexpr double kDuration = 2.0;

LorSet lors_of(const TracerPath& path, std::uint64_t seed) {
  SynthLorOptions o;
  o.seed = seed;
  o.lor_rate = kRate;
  return synth_lors(path, test::test_screens(), o).lors;
}

double rms_error(const std::vector<Location>& track, const TracerPath& truth) {
  double sum = 0;
  for (const Location& l : track) {
    const Vec3 d = l.position - truth.position_at(l.time);
    sum += dot(d, d);
  }
  return std::sqrt(sum / static_cast<double>(track.size()));
}

// Locates the merged recording of `paths` and checks every tolerance above.
void expect_tracked(const std::vector<TracerPath>& paths) {
  std::vector<LorSet> sets;
  for (std::size_t k = 0; k < paths.size(); ++k) sets.push_back(lors_of(paths[k], 11 + k));
  const LorSet all = test::merged(sets);
  const LocateOptions alone{250, 0, 0.3};
  LocateOptions together = alone;
  together.sample_size = 250 * paths.size();
  SeveralTracerOptions s;
  s.tracers = paths.size();
  const std::vector<LocateResult> tracks = locate_several(all, together, s);
  ASSERT_EQ(tracks.size(), paths.size());

  // Which truth each track follows: the one nearest its first location.
  for (const LocateResult& track : tracks) {
    ASSERT_FALSE(track.locations.empty());
    std::size_t own = 0;
    const Location& first = track.locations.front();
    for (std::size_t k = 1; k < paths.size(); ++k)
      if (norm(first.position - paths[k].position_at(first.time)) <
          norm(first.position - paths[own].position_at(first.time)))
        own = k;
    SCOPED_TRACE("tracer " + std::to_string(own));
    EXPECT_GE(track.locations.size(), 0.9 * static_cast<double>(track.samples));
    std::size_t swapped = 0;
    for (const Location& l : track.locations)
      for (std::size_t k = 0; k < paths.size(); ++k)
        swapped += k != own && norm(l.position - paths[k].position_at(l.time)) <
                                   norm(l.position - paths[own].position_at(l.time));
    EXPECT_EQ(swapped, 0u);
    const double error = rms_error(track.locations, paths[own]);
    const double error_alone = rms_error(locate(sets[own], alone).locations, paths[own]);
    std::printf("tracer %zu: %zu of %zu samples, RMS error %.2f mm (alone %.2f mm), %zu swapped\n",
                own, track.locations.size(), track.samples, 1e3 * error, 1e3 * error_alone,
                swapped);
    EXPECT_LE(error, 1.5 * error_alone)
        << "RMS error " << 1e3 * error << " mm, alone " << 1e3 * error_alone << " mm";
  }
}

}  // namespace

TEST(SeveralTracers, TwoTracers190mmApart) {
  const Vec3 c = test::view_centre();
  expect_tracked({test::circle_path({c[0] - 0.095, c[1], c[2]}, 0.02, 5.0, kDuration, 200),
                  test::circle_path({c[0] + 0.095, c[1], c[2]}, 0.02, -4.0, kDuration, 200)});
}

TEST(SeveralTracers, ThreeTracers60mmApart) {
  const Vec3 c = test::view_centre();
  expect_tracked({test::circle_path({c[0] - 0.06, c[1], c[2]}, 0.01, 5.0, kDuration, 200),
                  test::circle_path({c[0], c[1], c[2] + 0.02}, 0.01, -4.0, kDuration, 200),
                  test::circle_path({c[0] + 0.06, c[1], c[2]}, 0.01, 3.0, kDuration, 200)});
}

TEST(SeveralTracers, SameBitsOnOneAndTwoThreads) {
  const Vec3 c = test::view_centre();
  const LorSet all = test::merged({lors_of(test::static_path({c[0] - 0.05, c[1], c[2]}, 0.5), 1),
                                   lors_of(test::static_path({c[0] + 0.05, c[1], c[2]}, 0.5), 2)});
  const LocateOptions o{500, 100, 0.3};
  const SeveralTracerOptions s;
  set_thread_count(1);
  const std::vector<LocateResult> one = locate_several(all, o, s);
  set_thread_count(2);
  const std::vector<LocateResult> two = locate_several(all, o, s);
  set_thread_count(0);
  for (std::size_t k = 0; k < 2; ++k) {
    ASSERT_EQ(one[k].locations.size(), two[k].locations.size());
    for (std::size_t i = 0; i < one[k].locations.size(); ++i)
      EXPECT_EQ(one[k].locations[i].position, two[k].locations[i].position);
  }
}

TEST(SeveralTracers, BadOptionsNameTheOption) {
  SeveralTracerOptions s;
  s.tracers = 1;
  EXPECT_THROW(check_several_options(s), sfb::InputError);
  s.tracers = 7;
  EXPECT_THROW(check_several_options(s), sfb::InputError);
  s.tracers = 2;
  s.cut_distance = 0;
  EXPECT_THROW(check_several_options(s), sfb::InputError);
}

// The tool: a two-tracer recording as a 7-column CSV -> locate --tracers 2 -> one located
// group and one CSV per tracer, each on its own tracer; one tracer's method warns and names
// --tracers.
TEST(SeveralTracers, LocateToolWritesOneGroupPerTracer) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "sfb_several_tracers";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Vec3 c = test::view_centre();
  const std::vector<TracerPath> paths = {
      test::circle_path({c[0] - 0.095, c[1], c[2]}, 0.02, 5.0, 1.0, 200),
      test::circle_path({c[0] + 0.095, c[1], c[2]}, 0.02, -4.0, 1.0, 200)};
  const LorSet all = test::merged({lors_of(paths[0], 21), lors_of(paths[1], 22)});
  {
    std::ofstream csv(dir / "two.csv");
    csv.precision(17);
    for (std::size_t i = 0; i < all.size(); ++i)
      csv << all.time[i] << ',' << all.start[i][0] << ',' << all.start[i][1] << ','
          << all.start[i][2] << ',' << all.end[i][0] << ',' << all.end[i][1] << ',' << all.end[i][2]
          << '\n';
  }
  const std::string in = (dir / "two.csv").string(), out = (dir / "two.h5").string();
  const auto run = [&](const std::string& args, const std::string& log) {
    const std::string cmd = std::string(PEPT_PROCESS_BIN) + " locate " + in + " " + args +
                            " -q --force > " + (dir / log).string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  ASSERT_EQ(
      run("-o " + out + " --tracers 2 --csv " + (dir / "two.csv.out").string() + " --fopt 0.3",
          "several.txt"),
      0);
  EXPECT_TRUE(sfb::schema::check_file(out).ok());
  EXPECT_TRUE(fs::exists(dir / "two.csv_1.out"));
  EXPECT_TRUE(fs::exists(dir / "two.csv_2.out"));
  const sfb::schema::File f = sfb::schema::File::open_read(out);
  std::vector<double> x_mean;
  for (const char* g : {"tracer_1", "tracer_2"}) {
    const sfb::schema::Group located =
        f.root().group(std::string("measurements/pept/") + g + "/located");
    const std::vector<double> p = located.dataset("position").read<double>();
    ASSERT_GE(p.size(), 3u * 40);  // 45 samples of 500 lines in view
    double x = 0;
    for (std::size_t i = 0; i < p.size(); i += 3) x += p[i];
    x_mean.push_back(x / static_cast<double>(p.size() / 3));
  }
  // One track on each circle (x centres 190 mm apart).
  EXPECT_NEAR(std::abs(x_mean[0] - x_mean[1]), 0.19, 0.01);

  ASSERT_EQ(run("-o " + (dir / "one.h5").string() + " --fopt 0.05", "one.txt"), 0);
  std::ifstream log(dir / "one.txt");
  const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("--tracers N locates each"), std::string::npos) << text;
  EXPECT_EQ(run("-o " + out + " --tracers 9", "bad.txt"), 2);
  fs::remove_all(dir);
}
