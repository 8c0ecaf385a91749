// Particle-grid mapping (thesis 3.4): weights that sum to one everywhere (folding at walls and
// corners, cells smaller than a particle), the uniform porosity of a uniform lattice up to the
// walls, Newton's third law for the distributed force, Fig. 5.11's scatter comparison, and the
// whole-set forms' bits.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <random>

#include "sfb/core/error.hpp"
#include "sfb/dpm/mapping.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace sfb::dpm;

namespace {

const KernelSpec kKernels[] = {{KernelSpec::Shape::kCube, 5},
                               {KernelSpec::Shape::kCube, 3},
                               {KernelSpec::Shape::kSmooth, 5},
                               {KernelSpec::Shape::kHoomans, 5}};

GridGeometry box(double cell, std::array<int, 3> n) {
  return {{0, 0, 0}, {cell, cell, cell}, n};
}

double sum(const Stencil& s) {
  return std::accumulate(s.weight.begin(), s.weight.end(), 0.0);
}

}  // namespace

TEST(Mapping, WeightsSumToOneAnywhere) {
  const double d = 4e-3;
  std::mt19937_64 rng(1);
  for (double ratio : {0.5, 1.0, 2.0, 4.0}) {
    const GridGeometry g = box(ratio * d, {std::max(2, int(32 / ratio)), 2 + int(8 / ratio),
                                           std::max(2, int(16 / ratio))});
    for (const KernelSpec& k : kKernels) {
      if (k.shape == KernelSpec::Shape::kHoomans && ratio < 1) continue;
      const Mapping m(k, g, d);
      std::uniform_real_distribution<double> ux(d / 2, g.length(0) - d / 2),
          uy(d / 2, g.length(1) - d / 2), uz(d / 2, g.length(2) - d / 2);
      Stencil s;
      for (int t = 0; t < 300; ++t) {
        // Random, plus the corner and wall positions where folding matters most.
        Vec3 x{ux(rng), uy(rng), uz(rng)};
        if (t == 0) x = {d / 2, d / 2, d / 2};
        if (t == 1) x = {g.length(0) - d / 2, d / 2, g.length(2) - d / 2};
        for (Lattice l : {Lattice::kCells, Lattice::kFacesX, Lattice::kFacesY, Lattice::kFacesZ}) {
          m.stencil(x, d, l, s);
          ASSERT_NEAR(sum(s), 1.0, 1e-12) << "ratio " << ratio << " lattice " << int(l);
          for (double w : s.weight) ASSERT_GE(w, 0);
        }
      }
    }
  }
}

// 4 mm spheres at 4 mm spacing (eps_f = 1 - pi/6 = 0.476): every cell, up to the walls, gets
// that porosity, for cells of 0.5 to 4 particle diameters (folding makes the walls invisible).
TEST(Mapping, UniformLatticeGivesUniformPorosityUpToTheWalls) {
  const double d = 4e-3, spacing = 4e-3;
  std::vector<Vec3> x;
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 16; ++i)
        x.push_back({spacing * (i + 0.5), spacing * (j + 0.5), spacing * (k + 0.5)});
  const std::vector<double> diam(x.size(), d);
  for (double ratio : {0.5, 1.0, 2.0, 4.0}) {
    const GridGeometry g = box(ratio * d, {int(16 / ratio), int(8 / ratio), int(16 / ratio)});
    for (const KernelSpec& k : kKernels) {
      if (k.shape == KernelSpec::Shape::kHoomans && ratio < 1) continue;
      const std::vector<double> eps = Mapping(k, g, d).porosity(x, diam);
      for (double e : eps) ASSERT_NEAR(e, 1 - M_PI / 6, 1e-12) << "ratio " << ratio;
    }
  }
}

// Newton's third law: what the particles give the gas is what they lose, to round-off, on
// every velocity lattice, also for a particle touching a wall corner.
TEST(Mapping, DistributedForceIsConserved) {
  const double d = 2.49e-3;
  const GridGeometry g = box(1.25e-3, {24, 12, 40});  // cells half a particle wide
  const Mapping m({KernelSpec::Shape::kCube, 5}, g, d);
  for (Vec3 x : {Vec3{d / 2, d / 2, d / 2}, Vec3{0.011, 0.007, 0.03},
                 Vec3{g.length(0) - d / 2, 0.0075, d / 2}}) {
    for (Lattice l : {Lattice::kFacesX, Lattice::kFacesY, Lattice::kFacesZ}) {
      const std::array<int, 3> n = m.nodes(l);
      std::vector<double> field(static_cast<std::size_t>(n[0]) * n[1] * n[2], 0.0);
      m.distribute(field, x, d, l, 3.7e-4);
      EXPECT_NEAR(std::accumulate(field.begin(), field.end(), 0.0), 3.7e-4, 1e-14 * 3.7e-4);
      // A constant field interpolates to itself (3.49 with the same weights).
      std::vector<double> ones(field.size(), 2.5);
      EXPECT_NEAR(m.interpolate(ones, x, d, l), 2.5, 1e-12);
    }
  }
}

TEST(Mapping, HoomansRefusesCellsSmallerThanAParticle) {
  EXPECT_THROW(Mapping({KernelSpec::Shape::kHoomans, 5}, box(2e-3, {10, 10, 10}), 4e-3),
               sfb::InputError);
  EXPECT_NO_THROW(Mapping({KernelSpec::Shape::kHoomans, 5}, box(4e-3, {10, 10, 10}), 4e-3));
  EXPECT_THROW(parse_kernel("gaussian", 5), sfb::InputError);
}

// Fig. 5.11: a random configuration on a fine grid (d_cell/d_p = 1) scatters strongly with
// Hoomans' method and hardly with the cube; the mean porosity is exact for every kernel.
TEST(Mapping, RandomConfigurationScatter) {
  const double d = 4e-3;
  const GridGeometry g = box(d, {32, 4, 32});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(d / 2, g.length(0) - d / 2),
      uy(d / 2, g.length(1) - d / 2), uz(d / 2, g.length(2) - d / 2);
  std::vector<Vec3> x;
  for (int i = 0; i < 2000; ++i)
    x.push_back({ux(rng), uy(rng), uz(rng)});  // may overlap: a porosity test
  const std::vector<double> diam(x.size(), d);
  const double mean_exact =
      1 - x.size() * M_PI / 6 * d * d * d / (g.length(0) * g.length(1) * g.length(2));
  auto stats = [&](const KernelSpec& k) {
    const std::vector<double> e = Mapping(k, g, d).porosity(x, diam);
    const double mean = std::accumulate(e.begin(), e.end(), 0.0) / e.size();
    double var = 0;
    for (double v : e) var += (v - mean) * (v - mean);
    return std::pair{mean, std::sqrt(var / e.size())};
  };
  const auto [mean_cube, sd_cube] = stats({KernelSpec::Shape::kCube, 5});
  const auto [mean_hoomans, sd_hoomans] = stats({KernelSpec::Shape::kHoomans, 5});
  const auto [mean_smooth, sd_smooth] = stats({KernelSpec::Shape::kSmooth, 5});
  EXPECT_NEAR(mean_cube, mean_exact, 1e-12);
  EXPECT_NEAR(mean_hoomans, mean_exact, 1e-12);
  EXPECT_NEAR(mean_smooth, mean_exact, 1e-12);
  EXPECT_GT(sd_hoomans, 3 * sd_cube);
  RecordProperty("sd_hoomans", std::to_string(sd_hoomans));
  RecordProperty("sd_cube5", std::to_string(sd_cube));
  RecordProperty("sd_smooth5", std::to_string(sd_smooth));
}

// A dense plug (eps_f 0.36) on cells half a particle wide: no negative porosity, no NaN.
TEST(Mapping, DensePlugOnFineCellsStaysPhysical) {
  const double d = 2.49e-3, a = d * std::cbrt(M_PI / 6 / 0.64);  // simple cubic at eps_p 0.64
  std::vector<Vec3> x;
  for (int k = 0; k < 10; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 10; ++i) x.push_back({a * (i + 0.5), a * (j + 0.5), a * (k + 0.5)});
  const GridGeometry g = box(a / 2, {20, 12, 20});
  const std::vector<double> e =
      Mapping({KernelSpec::Shape::kCube, 3}, g, d).porosity(x, std::vector<double>(x.size(), d));
  for (double v : e) {
    ASSERT_TRUE(std::isfinite(v));
    ASSERT_NEAR(v, 0.36, 1e-9);
  }
}

// The whole-set forms the coupling uses (distribute_all on several threads, interpolate of two
// fields at once) give the same bits as distribute() and interpolate() particle by particle, on
// any number of threads, on every lattice, with walls folding and a bed denser at the bottom.
TEST(Mapping, WholeSetFormsGiveTheBitsOfOneParticleAtATime) {
  const double d = 3e-3;
  const GridGeometry g = box(5e-3, {12, 6, 40});
  const Mapping m({KernelSpec::Shape::kCube, 5}, g, d);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  const std::size_t np = 2 * kParallelParticles;
  std::vector<Vec3> x(np);
  for (Vec3& p : x)
    p = {d / 2 + u(rng) * (0.06 - d), d / 2 + u(rng) * (0.03 - d), 0.2 * u(rng) * u(rng) + d};
  const std::vector<double> diameter(np, d);
  ParticleStencils st;
  m.stencils(x, diameter, st);
  std::vector<double> values(2 * np);
  for (double& v : values) v = u(rng) - 0.3;
  for (int l = 0; l < 4; ++l) {
    const auto lattice = static_cast<Lattice>(l);
    const std::array<int, 3> n = m.nodes(lattice);
    const auto nodes = static_cast<std::size_t>(n[0] * n[1] * n[2]);
    std::vector<double> a(nodes, 0.0), b(nodes, 0.0);
    for (std::size_t p = 0; p < np; ++p) {
      st.distribute(lattice, a, p, values[2 * p]);
      st.distribute(lattice, b, p, values[2 * p + 1]);
    }
#ifdef _OPENMP
    const int threads_before = omp_get_max_threads();
#endif
    for (int threads : {1, 2, 3}) {
#ifdef _OPENMP
      omp_set_num_threads(threads);
#endif
      std::vector<double> pair(2 * nodes, 0.0), a2(nodes), b2(nodes);
      st.distribute_all<2>(lattice, pair.data(), values);
      for (std::size_t j = 0; j < nodes; ++j) a2[j] = pair[2 * j], b2[j] = pair[2 * j + 1];
      ASSERT_EQ(0, std::memcmp(a.data(), a2.data(), nodes * sizeof(double))) << l << threads;
      ASSERT_EQ(0, std::memcmp(b.data(), b2.data(), nodes * sizeof(double))) << l << threads;
    }
#ifdef _OPENMP
    omp_set_num_threads(threads_before);  // the later tests run as configured
#endif
    for (std::size_t p = 0; p < np; p += 7) {
      const auto both = st.interpolate<2>(lattice, {a.data(), b.data()}, p);
      ASSERT_EQ(std::bit_cast<std::uint64_t>(both[0]),
                std::bit_cast<std::uint64_t>(st.interpolate(lattice, a, p)));
      ASSERT_EQ(std::bit_cast<std::uint64_t>(both[1]),
                std::bit_cast<std::uint64_t>(st.interpolate(lattice, b, p)));
    }
  }
}

// Every kernel, cells from half a particle to four particles wide, particles against the walls:
// the stencils of a whole set (Mapping::stencils, fixed-size rows) interpolate with the same
// bits as each particle's own stencil (Mapping::stencil), on all four lattices.
TEST(Mapping, StencilsOfASetMatchEachParticlesOwn) {
  const double d = 4e-3;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(0, 1);
  for (double ratio : {0.5, 1.0, 4.0}) {
    const GridGeometry g = box(
        ratio * d,
        {std::max(2, int(12 / ratio)), std::max(1, int(4 / ratio)), std::max(2, int(20 / ratio))});
    for (const KernelSpec& k : kKernels) {
      if (k.shape == KernelSpec::Shape::kHoomans && ratio < 1) continue;
      const Mapping m(k, g, d);
      std::vector<Vec3> x(300);
      std::vector<double> diameter(x.size());
      for (std::size_t p = 0; p < x.size(); ++p) {
        diameter[p] = d * (0.6 + 0.4 * u(rng));
        const double r = diameter[p] / 2;
        for (int a = 0; a < 3; ++a)  // a third of them touching a wall
          x[p][a] =
              p % 3 == 0 ? (a == 0 ? r : g.length(a) - r) : r + u(rng) * (g.length(a) - 2 * r);
      }
      ParticleStencils st;
      m.stencils(x, diameter, st);
      for (int l = 0; l < 4; ++l) {
        const auto lattice = static_cast<Lattice>(l);
        const std::array<int, 3> n = m.nodes(lattice);
        std::vector<double> field(static_cast<std::size_t>(std::max(0, n[0] * n[1] * n[2])));
        for (double& f : field) f = u(rng);
        for (std::size_t p = 0; p < x.size(); ++p)
          ASSERT_EQ(std::bit_cast<std::uint64_t>(st.interpolate(lattice, field, p)),
                    std::bit_cast<std::uint64_t>(m.interpolate(field, x[p], diameter[p], lattice)))
              << "ratio " << ratio << " kernel " << int(k.shape) << " lattice " << l;
      }
    }
  }
}
