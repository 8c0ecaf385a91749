// Coupled-run speed on the thesis's scenes, from a developed state (the scene run past its
// start-up, created once and cached as a checkpoint beside the binary's working folder):
//   build/bench/bench_coupled CASE [timed_seconds] [skin_m]   (skin: the Verlet skin of the timed
//   stretch instead of the scene's; the contacts are the same, only the cost differs)
//   CASE  case_a  scenes/pseudo2d_case_A.toml  developed 1.5 s, timed 0.1 s (soft spheres)
//         g2      scenes/granulator_G2.toml    developed 0.5 s, timed 0.02 s (hard, droplets;
//                 the spout still forming: 0.73 collisions per particle and flow step)
//         g2_5s   scenes/granulator_G2.toml    developed 5 s, timed 0.02 s (the bed fully
//                 fluidised: 2.96 collisions per particle and flow step; made with the validation
//                 case's --set values, so the checkpoint of a validation run of G2 at 5 s,
//                 copied to developed_g2_5s.checkpoint.h5, serves as the cached state)
//         a1      scenes/3d_case_A1.toml       developed 0.6 s, timed 0.01 s (soft, 3-D)
//         a2      scenes/3d_case_A2.toml       developed 0.6 s, timed 0.01 s (hard, 3-D)
// Prints the stage shares, particle-steps per second, resident bytes per particle and the
// state's checksum (the same bits before and after a change that keeps the algorithm); then
// times the soft-sphere anchor bed (bench_dem's) for ~2 s and prints the ratio of the two
// rates; its last line is `min per simulated s: X`. Threads: OMP_NUM_THREADS.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "anchor_bed.hpp"
#include "sfb/dpm/checkpoint.hpp"
#include "sfb/dpm/hard_sphere.hpp"
#include "sfb/dpm/scene.hpp"
#include "sfb/dpm/simulation.hpp"
#include "sfb/dpm/soft_sphere.hpp"
#include "state_checksum.hpp"

using namespace sfb::dpm;

namespace {

struct BenchCase {
  const char* name;
  const char* scene;
  double developed, timed;  // s
  // The scene's --set values; none: without output and run on past any stretch. Either way the
  // bench writes no output (it steps the Simulation alone).
  std::vector<std::string> set;
};

const BenchCase kCases[] = {
    {"case_a", "scenes/pseudo2d_case_A.toml", 1.5, 0.1, {}},
    {"g2", "scenes/granulator_G2.toml", 0.5, 0.02, {}},
    {"g2_5s",
     "scenes/granulator_G2.toml",
     5.0,
     0.02,
     {"run.duration=20 s", "output.particles=1 Hz",
      "output.fields=0 Hz"}},  // validation/cases.toml
    {"a1", "scenes/3d_case_A1.toml", 0.6, 0.01, {}},
    {"a2", "scenes/3d_case_A2.toml", 0.6, 0.01, {}},
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double resident_bytes() {  // VmRSS of /proc/self/status
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmRSS:") {
      double kb = 0;
      in >> kb;
      return kb * 1024;
    }
    in.ignore(1 << 20, '\n');
  }
  return 0;
}

Scene scene_of(const BenchCase& c) {
  std::vector<std::string> set = c.set;
  if (set.empty())
    set = {"run.duration=" + std::to_string(c.developed + 100) + " s", "output.particles=0 Hz",
           "output.fields=0 Hz"};
  return load_scene(std::string(SFB_SOURCE_DIR) + "/" + c.scene, set);
}

double sum(const StageTimes& t) {
  return t.particles.seconds + t.gas.seconds + t.mapping.seconds + t.droplets.seconds +
         t.output.seconds;
}

// The anchor bed's particle-steps per second over ~2 s, in flow steps of 20 sub-steps.
double anchor_rate() {
  ParticleState p = sfb::bench::settled_anchor();
  const ContactTable t = sfb::bench::anchor_table(0.97);
  SoftSphereSettings s;
  s.time_step = 5e-6;
  SoftSphereSolver solver(p, sfb::bench::anchor_box(), t, {0}, s);
  solver.step();
  long steps = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (seconds_since(t0) < 2) {
    solver.advance(20 * solver.time_step());
    steps += 20;
  }
  return static_cast<double>(p.size()) * steps / seconds_since(t0);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_coupled case_a|g2|g2_5s|a1|a2 [timed_seconds] [skin_m]\n");
    return 2;
  }
  const BenchCase* c = nullptr;
  for (const BenchCase& k : kCases)
    if (std::string(argv[1]) == k.name) c = &k;
  if (c == nullptr) {
    std::fprintf(stderr, "bench_coupled: unknown case %s (case_a, g2, g2_5s, a1, a2)\n", argv[1]);
    return 2;
  }
  const double timed = argc > 2 ? std::atof(argv[2]) : c->timed;
  const double skin = argc > 3 ? std::atof(argv[3]) : 0;  // m, 0: the scene's
  const std::string cache = std::string("developed_") + c->name + ".checkpoint.h5";
  // One scene for the cached state and every timed stretch (its duration: 100 s past the
  // developed state, or the validation case's for g2_5s).
  Scene scene = scene_of(*c);
  const auto timed_steps = static_cast<std::int64_t>(std::llround(timed / scene.flow_dt));
  if (timed_steps < 1 || c->developed + timed > scene.duration) {
    std::fprintf(stderr, "bench_coupled: a stretch of at least one flow step, to at most %g s\n",
                 scene.duration);
    return 2;
  }
  Simulation sim(scene);
  const auto developed_steps =
      static_cast<std::int64_t>(std::llround(c->developed / scene.flow_dt));
  if (std::filesystem::exists(cache)) {
    read_checkpoint(sim, cache);
  } else {
    const auto t0 = std::chrono::steady_clock::now();
    while (sim.steps() < developed_steps) sim.step();
    write_checkpoint(sim, cache);
    std::printf("%s: developed state of %.2f s made in %.0f s -> %s\n", c->name, c->developed,
                seconds_since(t0), cache.c_str());
  }
  if (sim.steps() != developed_steps) {
    std::fprintf(stderr, "bench_coupled: %s is of another stretch; remove it\n", cache.c_str());
    return 2;
  }
  if (skin > 0 && sim.soft_spheres()) sim.soft_spheres()->set_skin(skin);
  const StageTimes before = sim.stages();
  const SoftSphereCounters counted =
      sim.soft_spheres() ? sim.soft_spheres()->counters() : SoftSphereCounters{};
  const HardSphereCounters hard_counted =
      sim.hard_spheres() ? sim.hard_spheres()->counters() : HardSphereCounters{};
  const auto t0 = std::chrono::steady_clock::now();
  while (sim.steps() < developed_steps + timed_steps) sim.step();
  const double wall = seconds_since(t0);
  StageTimes d = sim.stages();
  for (auto [a, b] :
       {std::pair{&d.particles, &before.particles}, std::pair{&d.gas, &before.gas},
        std::pair{&d.mapping, &before.mapping}, std::pair{&d.droplets, &before.droplets},
        std::pair{&d.output, &before.output}})
    a->seconds -= b->seconds;
  const double staged = sum(d);
  const double simulated = static_cast<double>(sim.steps() - developed_steps) * scene.flow_dt;
  const std::size_t n = sim.particles().size();
  double sub_steps = 1;  // per flow step: the soft spheres' sub-steps, 1 for hard spheres
  if (const SoftSphereSolver* soft = sim.soft_spheres())
    sub_steps = std::round(scene.flow_dt / soft->time_step());
  const double rate = static_cast<double>(n) * sub_steps * simulated / scene.flow_dt / wall;
  std::printf("%s: %zu particles, %.3f s simulated from t = %.2f s in %.2f s on %d thread(s)\n",
              c->name, n, simulated, c->developed, wall, omp_get_max_threads());
  std::printf("  stages: particles %.1f %%, mapping %.1f %%, gas %.1f %%, droplets %.1f %%\n",
              100 * d.particles.seconds / staged, 100 * d.mapping.seconds / staged,
              100 * d.gas.seconds / staged, 100 * d.droplets.seconds / staged);
  std::printf("  %.3g particle-steps/s (%s), %.0f resident bytes per particle, state %016llx\n",
              rate, sim.soft_spheres() ? "soft sub-steps" : "flow steps",
              resident_bytes() / static_cast<double>(n),
              static_cast<unsigned long long>(sfb::bench::checksum(sim.particles())));
  if (const SoftSphereSolver* soft = sim.soft_spheres()) {
    const SoftSphereCounters& c = soft->counters();
    const double steps = static_cast<double>(c.steps - counted.steps);
    std::printf(
        "  neighbour list: a rebuild every %.1f sub-steps, %.2f pairs evaluated per "
        "particle-step\n",
        steps / std::max<double>(1, static_cast<double>(c.rebuilds - counted.rebuilds)),
        static_cast<double>(c.pair_evaluations - counted.pair_evaluations) /
            (steps * static_cast<double>(n)));
  }
  if (const HardSphereSolver* hard = sim.hard_spheres()) {
    const HardSphereCounters& c = hard->counters();
    const double steps = static_cast<double>(c.flow_steps - hard_counted.flow_steps);
    const double collisions = static_cast<double>(c.collisions - hard_counted.collisions);
    const double walls = static_cast<double>(c.wall_collisions - hard_counted.wall_collisions);
    const double elastic =
        static_cast<double>(c.elastic_collisions - hard_counted.elastic_collisions);
    std::printf(
        "  hard spheres: %.2f collisions per particle and flow step (%.1f %% of them and of the "
        "wall collisions made elastic by the TC safeguard), %.3g collisions per s of the "
        "particle stage\n",
        collisions / std::max(1.0, steps * static_cast<double>(n)),
        100 * elastic / std::max(1.0, collisions + walls),
        collisions / std::max(1e-9, d.particles.seconds));
  }
  const double anchor = anchor_rate();
  std::printf("  anchor bed %.3g particle-steps/s; coupled / anchor %.3f\n", anchor, rate / anchor);
  std::printf("min per simulated s: %.2f\n", wall / simulated / 60);
}
