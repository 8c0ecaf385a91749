// The vertical flux profile at the height of Fig. 5.20: the upward part's width on profiles
// with known crossings, and the profile read from a run's solids-flux frames.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "sfb/core/error.hpp"
#include "sfb/schema/fields.hpp"
#include "sfb/schema/output.hpp"
#include "sfb/validation/flux_profile.hpp"

namespace {

using namespace sfb;
using namespace sfb::validation;
namespace fs = std::filesystem;

constexpr double kH = 0.01;  // m, the cells' width

// A tent of height 800 about x = 0.075 m, reaching 0 at 0.043 m from it (plus `lift`): its
// centres 0.035 and 0.115 m are upward, 0.025 and 0.125 m downward, all on its straight flanks,
// so linear interpolation finds the crossings exactly: a width of 0.086 m.
std::vector<double> tent(double lift = 0) {
  std::vector<double> f(15);
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double x = (static_cast<double>(i) + 0.5) * kH;
    f[i] = 800 * (1 - std::abs(x - 0.075) / 0.043) + lift;
  }
  return f;
}

TEST(FluxProfile, UpwardWidthBetweenTheCrossings) {
  EXPECT_NEAR(upward_width(tent(), kH), 0.086, 1e-12);
  // Shifted up by 800 the tent is upward to both walls: the outer centres bound it.
  EXPECT_NEAR(upward_width(tent(800), kH), 0.14, 1e-12);
  // Nothing upward: no width.
  std::vector<double> down(15, -10.0);
  EXPECT_EQ(upward_width(down, kH), 0);
  // A second, lower upward stretch beyond a downward cell is not the peak's.
  std::vector<double> two = tent();
  two[0] = 50;
  EXPECT_NEAR(upward_width(two, kH), 0.086, 1e-12);
}

// A run file with solids-flux frames on 4 x 1 x 3 cells of 0.01 m, frame t (t = 0 .. 9 at
// 0.1 s) holding v_z = (t + 1) (i + 1) in row 1 and 3 (t + 1) (i + 1) in row 2.
fs::path write_run(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("sfb_flux_profile_" + name + ".h5");
  fs::remove(p);
  schema::OutputFile out(p.string(), true, {"test", "write_run", {}, {}});
  schema::Grid g;
  g.spacing = {kH, kH, kH};
  g.nx = 4, g.ny = 1, g.nz = 3;
  schema::FieldWriter w(out.group("fields"), g, {{"solids_flux", 3, "kg m-2 s-1"}});
  for (int t = 0; t < 10; ++t) {
    std::vector<double> v(3 * g.cells(), 0.0);
    for (std::size_t i = 0; i < 4; ++i) {
      v[3 * (1 * 4 + i) + 2] = (t + 1.0) * (i + 1.0);
      v[3 * (2 * 4 + i) + 2] = 3 * (t + 1.0) * (i + 1.0);
    }
    w.write(t, 0.1 * t, {{"solids_flux", v.data()}});
  }
  out.commit();
  return p;
}

TEST(FluxProfile, LinearBetweenCentresAndMeanOverFrames) {
  const fs::path p = write_run("mean");
  const schema::File f = schema::File::open_read(p.string());
  // 0.02 m lies halfway between the centres of rows 1 (0.015 m) and 2 (0.025 m): 2 (t + 1)
  // (i + 1); the frames t = 5 .. 9 have a mean t + 1 of 8.
  const std::vector<double> prof = vertical_flux_profile(f.root(), p.string(), 0.02, 0.5, 1.0);
  ASSERT_EQ(prof.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(prof[i], 16.0 * (i + 1), 1e-12) << i;
  // Peak: the last cell; over 4 segments of 0.25 s from 0 to 1 s, with a spread.
  const FluxProfileMeasures m = flux_profile_measures(f.root(), p.string(), 0.02, 0.0, 0.9);
  EXPECT_NEAR(m.peak.value, 2 * 5.5 * 4, 1e-12);
  EXPECT_GT(m.peak.uncertainty, 0);
  EXPECT_NEAR(m.upward_width.value, 0.03, 1e-12);  // upward to both walls: 0.005 to 0.035 m
  EXPECT_THROW(vertical_flux_profile(f.root(), p.string(), 0.02, 2.0, 3.0), InputError);
  fs::remove(p);
}

TEST(FluxProfile, RefusesARunWithoutTheField) {
  const fs::path p = fs::temp_directory_path() / "sfb_flux_profile_none.h5";
  fs::remove(p);
  {
    schema::OutputFile out(p.string(), true, {"test", "write_run", {}, {}});
    out.group("particles");
    out.commit();
  }
  const schema::File f = schema::File::open_read(p.string());
  try {
    vertical_flux_profile(f.root(), p.string(), 0.13, 0, 1);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/fields/solids_flux"), std::string::npos) << e.what();
  }
  fs::remove(p);
}

}  // namespace
