// Regression: the small spouted bed (scenes/small_spout.toml) for 0.4 s, its statistics against
// the stored reference (tests/data/small_spout_reference.txt). The bed is chaotic: a change of
// round-off (compiler, thread layout of a future kernel) moves the statistics by as much as a
// change of seed, so the tolerances are 3x the spread over seeds 1-4 measured when the reference
// was stored (`--gtest_also_run_disabled_tests --gtest_filter=*SeedSpread*` prints it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "sfb/dpm/scene.hpp"
#include "sfb/dpm/simulation.hpp"

using namespace sfb::dpm;

namespace {

using Statistics = std::map<std::string, double>;

// Mean and standard deviation of the pressure drop after 0.2 s, the mean and largest bead
// height and the mean speed at the end.
Statistics run_statistics(std::uint64_t seed) {
  Scene scene = load_scene(std::string(SFB_SOURCE_DIR) + "/scenes/small_spout.toml");
  scene.seed = seed;
  scene.duration = 0.4;
  Simulation sim(scene);
  while (!sim.done()) sim.step();
  const PressureProbes& probes = sim.gas()->probes();
  double n = 0, sum = 0, squares = 0;
  for (std::size_t i = 0; i < probes.times().size(); ++i) {
    if (probes.times()[i] < 0.2) continue;
    const double p = probes.values(0)[i];
    n += 1, sum += p, squares += p * p;
  }
  Statistics s;
  s["pressure_drop_mean"] = sum / n;
  s["pressure_drop_std"] = std::sqrt(squares / n - (sum / n) * (sum / n));
  const ParticleState& p = sim.particles();
  double z = 0, top = 0, speed = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    z += p.position[i].z;
    top = std::max(top, p.position[i].z);
    speed += norm(p.velocity[i]);
  }
  s["height_mean"] = z / static_cast<double>(p.size());
  s["height_max"] = top;
  s["speed_mean"] = speed / static_cast<double>(p.size());
  return s;
}

// name value tolerance (absolute), one per line; '#' starts a comment.
std::map<std::string, std::pair<double, double>> read_reference(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  std::map<std::string, std::pair<double, double>> ref;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string name;
    double value = 0, tolerance = 0;
    words >> name >> value >> tolerance;
    ref[name] = {value, tolerance};
  }
  return ref;
}

}  // namespace

TEST(SpoutRegression, StatisticsMatchTheStoredReference) {
  const auto ref =
      read_reference(std::string(SFB_SOURCE_DIR) + "/tests/data/small_spout_reference.txt");
  const Statistics s = run_statistics(1);
  ASSERT_EQ(ref.size(), s.size());
  for (const auto& [name, value] : s) {
    const auto [expected, tolerance] = ref.at(name);
    EXPECT_NEAR(value, expected, tolerance) << name;
  }
}

TEST(SpoutRegression, DISABLED_SeedSpread) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed)
    for (const auto& [name, value] : run_statistics(seed))
      std::printf("seed %d %s %.6g\n", static_cast<int>(seed), name.c_str(), value);
}
