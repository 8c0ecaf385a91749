// Soft-sphere DEM throughput: the scene of ../shared/anchors/lammps (in.settle, in.bench).
// 24,500 glass spheres (d = 2.49 mm, 2526 kg m-3) in a 0.15 x 0.015 x 0.5 m box, k_n = 1e4 N/m,
// k_t = 2/7 k_n, eta_t = 0.5 eta_n, mu = 0.1. Settles with e = 0.5, dt = 1e-5 s (cached in
// settled.bin), then times NSTEPS steps with e = 0.97, dt = 5e-6 s on 1 and 2 threads.
//   build/bench/bench_dem [settle_steps=40000] [steps=20000] [threads: both 1 and 2] [skin=5e-4 m]
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <random>
#include <vector>

#include "sfb/dpm/soft_sphere.hpp"
#include "state_checksum.hpp"

using namespace sfb::dpm;

namespace {

constexpr double kRadius = 1.245e-3, kDensity = 2526;

ParticleState lattice() {
  ParticleState p;
  std::mt19937_64 rng(15485863);
  std::uniform_real_distribution<double> u(-1, 1);
  std::int64_t id = 0;
  for (int iz = 0; iz < 98; ++iz)
    for (int iy = 0; iy < 5; ++iy)
      for (int ix = 0; ix < 50; ++ix) {
        const Vec3 x{0.003 * (ix + 0.5) + 1e-4 * u(rng), 0.003 * (iy + 0.5) + 1e-4 * u(rng),
                     0.0027 * (iz + 0.5) + 4e-5 * u(rng)};
        p.add(id++, x, {}, kRadius, 0, kDensity);
      }
  return p;
}

BoxWalls box() {
  BoxWalls b;
  b.lower = {0, 0, 0};
  b.upper = {0.15, 0.015, 0.5};
  return b;
}

ContactTable table(double e) {
  SpringOverrides o;
  o.kt_over_kn = 2.0 / 7.0;
  o.eta_t_over_eta_n = 0.5;
  return ContactTable({"glass"}, {e, 0.1, e}, 1e4, o);
}

bool load(const char* path, ParticleState& p) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  for (auto* v : {&p.position, &p.velocity, &p.omega})
    in.read(reinterpret_cast<char*>(v->data()),
            static_cast<std::streamsize>(v->size() * sizeof(Vec3)));
  in.read(reinterpret_cast<char*>(p.id.data()), static_cast<std::streamsize>(p.id.size() * 8));
  return static_cast<bool>(in);
}

void save(const char* path, const ParticleState& p) {
  std::ofstream out(path, std::ios::binary);
  for (auto* v : {&p.position, &p.velocity, &p.omega})
    out.write(reinterpret_cast<const char*>(v->data()),
              static_cast<std::streamsize>(v->size() * sizeof(Vec3)));
  out.write(reinterpret_cast<const char*>(p.id.data()),
            static_cast<std::streamsize>(p.id.size() * 8));
}

double zmax(const ParticleState& p) {
  double z = 0;
  for (const Vec3& x : p.position) z = std::max(z, x.z);
  return z;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  const long settle_steps = argc > 1 ? std::atol(argv[1]) : 40000;
  const long steps = argc > 2 ? std::atol(argv[2]) : 20000;
  ParticleState settled = lattice();
  const char* cache = "settled.bin";
  if (!load(cache, settled)) {
    settled = lattice();
    const ContactTable t = table(0.5);
    SoftSphereSettings s;
    s.time_step = 1e-5;
    SoftSphereSolver solver(settled, box(), t, {0}, s);
    const auto t0 = std::chrono::steady_clock::now();
    for (long i = 0; i < settle_steps; ++i) solver.step();
    std::printf("settled %ld steps in %.1f s: zmax %.4f m, kinetic energy %.3g J\n", settle_steps,
                seconds_since(t0), zmax(settled), solver.kinetic_energy());
    save(cache, settled);
  }
  std::vector<int> thread_counts = {1, 2};
  if (argc > 3 && std::atoi(argv[3]) > 0) thread_counts = {std::atoi(argv[3])};
  const double skin = argc > 4 ? std::atof(argv[4]) : 5e-4;
  for (int threads : thread_counts) {
    omp_set_num_threads(threads);
    ParticleState p = settled;
    const ContactTable t = table(0.97);
    SoftSphereSettings s;
    s.time_step = 5e-6;
    s.skin = skin;
    SoftSphereSolver solver(p, box(), t, {0}, s);
    solver.step();  // first list build outside the timing, as LAMMPS's setup
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    // In flow steps of 1e-4 s (20 sub-steps), as dpm-run advances the particles.
    constexpr long kPerFlowStep = 20;
    for (long i = 0; i < steps / kPerFlowStep; ++i)
      solver.advance(kPerFlowStep * solver.time_step());
    for (long i = 0; i < steps % kPerFlowStep; ++i) solver.step();
    const double wall = seconds_since(t0);
    const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    std::printf(
        "threads %d, skin %.2g m: %ld steps in %.2f s (cpu %.2f s), %.3g particle-steps/s, "
        "zmax %.4f m, %d contacts, %.1f listed pairs per particle, %llu list rebuilds, "
        "%zu bytes/particle, state %016llx\n",
        threads, skin, steps, wall, cpu, p.size() * steps / wall, zmax(p), solver.contacts(),
        static_cast<double>(solver.neighbors().pairs()) / static_cast<double>(p.size()),
        static_cast<unsigned long long>(solver.counters().rebuilds), solver.bytes_per_particle(),
        static_cast<unsigned long long>(sfb::bench::checksum(p)));
  }
}
