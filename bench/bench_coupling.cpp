// Cost of a flow step's particle-gas coupling (GasCoupling::map before the gas step, forces
// after it: thesis 3.4, eqs. 3.5, 3.48, 3.49) in the configurations of the scenes where it
// weighs most, with a hash of every output's bits (equal hashes: bit-identical results, also
// across thread counts).
//   3d:  3-D case A1, 44,800 beads of 4.04 mm, 21 x 14 x 100 cells of 7 mm, cube a = 5
//   g2:  granulator G2, 38,084 beads of 3 mm, 30 x 1 x 240 cells of 5 mm, cube a = 5
//   build/bench/bench_coupling [steps=20] [3d|g2]     (OMP_NUM_THREADS sets the threads)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "bits_hash.hpp"
#include "sfb/dpm/gas_coupling.hpp"

using namespace sfb::dpm;

namespace {

struct Case {
  const char* name;
  int particles;
  double diameter;  // m
  Int3 cells;
  double h;           // m, cubic cells except one-deep y
  double depth;       // m, the y extent
  double bed_height;  // m, the particles are spread uniformly below it
};

std::uint64_t hash_vec3(std::uint64_t h, const std::vector<Vec3>& v) {
  for (const Vec3& x : v) h = sfb::bench::hash_bits(h, {x.x, x.y, x.z});
  return h;
}

void run(const Case& c, int steps) {
  const double width = c.cells[0] * c.h;
  const double dy = c.cells[1] == 1 ? c.depth : c.h;
  const StaggeredGrid grid(c.cells, {c.h, dy, c.h});
  const GridGeometry geometry{{0, 0, 0}, {c.h, dy, c.h}, {c.cells[0], c.cells[1], c.cells[2]}};
  const Mapping mapping({KernelSpec::Shape::kCube, 5}, geometry, c.diameter);
  const GasCoupling coupling(mapping, grid, find_drag_law("koch-hill"), 1.9e-5);

  std::mt19937_64 rng(7);
  const double r = c.diameter / 2;
  std::uniform_real_distribution<double> ux(r, width - r), uy(r, c.cells[1] * dy - r),
      uz(r, c.bed_height), uv(-0.5, 0.5);
  ParticleState p;
  for (int i = 0; i < c.particles; ++i)
    p.add(i, {ux(rng), uy(rng), uz(rng)}, {uv(rng), uv(rng), uv(rng)}, r, 0, 2526);
  // In the solvers' order: sorted by cells of one diameter, x slowest (neighbor_list.cpp,
  // hard_sphere.cpp), which is what the mapping meets in a run.
  std::vector<std::int32_t> order(p.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::int32_t>(i);
  auto key = [&](std::int32_t i) {
    const Vec3 x = p.position[static_cast<std::size_t>(i)];
    const auto cell = [&](double u) { return static_cast<long>(u / c.diameter); };
    return (cell(x.x) * 1000 + cell(x.y)) * 1000 + cell(x.z);
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::int32_t a, std::int32_t b) { return key(a) < key(b); });
  p.permute(order);
  GasState gas;
  gas.pressure.resize(grid.cells());
  gas.density.resize(grid.cells());
  for (std::size_t k = 0; k < grid.cells(); ++k) {
    gas.pressure[k] = 101325 + 3000 * uv(rng);
    gas.density[k] = 1.13 + 0.01 * uv(rng);
  }
  for (int a = 0; a < 3; ++a) {
    gas.velocity[static_cast<std::size_t>(a)].resize(grid.faces(a));
    for (double& u : gas.velocity[static_cast<std::size_t>(a)]) u = 2 * uv(rng) + (a == 2);
  }
  GasSources sources = GasSources::empty(grid);
  CouplingResult mapped;
  double map_s = 0, forces_s = 0;
  GasForces f;
  for (int s = 0; s < steps; ++s) {
    auto t0 = std::chrono::steady_clock::now();
    coupling.map(p, gas, sources, mapped);
    auto t1 = std::chrono::steady_clock::now();
    f = coupling.forces(p, gas, mapped);
    auto t2 = std::chrono::steady_clock::now();
    if (s > 0) {  // the first step allocates
      map_s += std::chrono::duration<double>(t1 - t0).count();
      forces_s += std::chrono::duration<double>(t2 - t1).count();
    }
  }
  std::uint64_t h = sfb::bench::kHashStart;
  h = sfb::bench::hash_bits(h, sources.porosity);
  for (int a = 0; a < 3; ++a) {
    h = sfb::bench::hash_bits(h, sources.drag_coefficient[static_cast<std::size_t>(a)]);
    h = sfb::bench::hash_bits(h, sources.drag_source[static_cast<std::size_t>(a)]);
  }
  h = hash_vec3(h, mapped.drag);
  h = hash_vec3(h, f.drag);
  h = hash_vec3(h, f.pressure);
  const double n = steps > 1 ? steps - 1 : 1;
  std::printf(
      "%-3s %d beads, %d x %d x %d cells: map %.2f ms, forces %.2f ms per step (%.0f ns "
      "per particle); outputs %016llx\n",
      c.name, c.particles, c.cells[0], c.cells[1], c.cells[2], 1e3 * map_s / n, 1e3 * forces_s / n,
      1e9 * (map_s + forces_s) / n / c.particles, static_cast<unsigned long long>(h));
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 20;
  const std::string only = argc > 2 ? argv[2] : "";
  for (const Case& c : {Case{"3d", 44800, 4.04e-3, {21, 14, 100}, 7e-3, 0, 0.25},
                        Case{"g2", 38084, 3e-3, {30, 1, 240}, 5e-3, 0.027, 0.3}})
    if (only.empty() || only == c.name) run(c, steps);
}
