#include "sfb/dpm/placement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "sfb/core/error.hpp"
#include "sfb/core/text_table.hpp"

namespace sfb::dpm {
namespace {

struct Sphere {
  double radius;
  int species;
};

// Every particle's size and species, species by species, in a reproducible order.
std::vector<Sphere> draw_sizes(const Scene& s, std::mt19937_64& rng) {
  std::vector<Sphere> out;
  for (std::size_t k = 0; k < s.species.size(); ++k) {
    const SpeciesSpec& sp = s.species[k];
    std::normal_distribution<double> size(sp.diameter, sp.diameter_sigma);
    for (std::int64_t i = 0; i < sp.count; ++i) {
      double d = sp.diameter;
      if (sp.diameter_sigma > 0) {
        do d = size(rng);  // truncated at ±3 sigma, so no size is negative
        while (std::abs(d - sp.diameter) > 3 * sp.diameter_sigma);
      }
      out.push_back({d / 2, static_cast<int>(k)});
    }
  }
  return out;
}

double largest_radius(const std::vector<Sphere>& spheres) {
  double r = 0;
  for (const Sphere& s : spheres) r = std::max(r, s.radius);
  return r;
}

[[noreturn]] void does_not_fit(const Scene& s, std::size_t placed, std::size_t total) {
  throw InputError(s.file, s.placement.region_at,
                   "[placement]: only " + std::to_string(placed) + " of " + std::to_string(total) +
                       " particles fit the placement region; enlarge it (upper), reduce the count "
                       "or the spacing");
}

// Sites on a simple cubic lattice filling the region bottom-up, x fastest, jittered by 5 % of
// the gap so the bed does not settle as a crystal.
void lattice(const Scene& s, const std::vector<Sphere>& spheres, std::mt19937_64& rng,
             ParticleState& p) {
  const PlacementSpec& pl = s.placement;
  const double r_max = largest_radius(spheres);
  const double a = pl.spacing > 0 ? pl.spacing : 2.4 * r_max;
  if (a < 2 * r_max)
    throw InputError(s.file, pl.spacing_at,
                     "[placement] spacing: expected at least the largest diameter, " +
                         number_text(2 * r_max) + " m");
  // Sites keep the jitter inside the region: hard spheres may not start touching a wall.
  const double play = 0.05 * (a - 2 * r_max), edge = r_max + play;
  int n[3];
  for (int k = 0; k < 3; ++k)
    n[k] = static_cast<int>(std::floor((pl.upper[k] - pl.lower[k] - 2 * edge) / a)) + 1;
  if (n[0] < 1 || n[1] < 1 || n[2] < 1) does_not_fit(s, 0, spheres.size());
  const std::size_t sites = static_cast<std::size_t>(n[0]) * n[1] * n[2];
  if (sites < spheres.size()) does_not_fit(s, sites, spheres.size());
  std::uniform_real_distribution<double> jitter(-1, 1);
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const std::size_t ix = i % n[0], iy = (i / n[0]) % n[1],
                      iz = i / (static_cast<std::size_t>(n[0]) * n[1]);
    const Vec3 x{pl.lower.x + edge + a * ix + play * jitter(rng),
                 pl.lower.y + edge + a * iy + play * jitter(rng),
                 pl.lower.z + edge + a * iz + play * jitter(rng)};
    p.add(static_cast<std::int64_t>(i), x, {}, spheres[i].radius, spheres[i].species,
          s.species[static_cast<std::size_t>(spheres[i].species)].density);
  }
}

// Cells of at least the largest diameter over a box, for the overlap tests: spheres that touch
// lie in the same or neighbouring cells. Coarser where a fine grid would hold more than ~8
// cells per sphere (few small spheres in a large box), so its memory follows the spheres.
class SphereGrid {
 public:
  SphereGrid(Vec3 lower, Vec3 upper, double r_max, std::size_t spheres)
      : lower_(lower), extent_(upper - lower) {
    for (int k = 0; k < 3; ++k) n_[k] = std::max(1, static_cast<int>(extent_[k] / (2 * r_max)));
    auto cells = [&] { return static_cast<double>(n_[0]) * n_[1] * n_[2]; };
    while (cells() > 8.0 * static_cast<double>(spheres) + 64) {
      int& widest = *std::max_element(n_, n_ + 3);
      widest = (widest + 1) / 2;
    }
    cells_.resize(static_cast<std::size_t>(cells()));
  }
  void add(Vec3 x, std::int32_t i) { cells_[index(x)].push_back(i); }
  // Whether f(j) holds for a sphere j added in x's cell or a neighbouring one.
  template <class F>
  bool any_near(Vec3 x, F f) const {
    int c[3];
    for (int k = 0; k < 3; ++k) c[k] = cell(x, k);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const int a = c[0] + dx, b = c[1] + dy, e = c[2] + dz;
          if (a < 0 || b < 0 || e < 0 || a >= n_[0] || b >= n_[1] || e >= n_[2]) continue;
          for (std::int32_t j : cells_[(static_cast<std::size_t>(a) * n_[1] + b) * n_[2] + e])
            if (f(j)) return true;
        }
    return false;
  }

 private:
  int cell(Vec3 x, int k) const {
    return std::clamp(static_cast<int>((x[k] - lower_[k]) / extent_[k] * n_[k]), 0, n_[k] - 1);
  }
  std::size_t index(Vec3 x) const {
    return (static_cast<std::size_t>(cell(x, 0)) * n_[1] + cell(x, 1)) * n_[2] + cell(x, 2);
  }
  Vec3 lower_, extent_;
  int n_[3];
  std::vector<std::vector<std::int32_t>> cells_;
};

// Random sequential addition with a cell grid for the overlap test; largest spheres first.
void random(const Scene& s, std::vector<Sphere> spheres, std::mt19937_64& rng, ParticleState& p) {
  const PlacementSpec& pl = s.placement;
  std::stable_sort(spheres.begin(), spheres.end(),
                   [](const Sphere& a, const Sphere& b) { return a.radius > b.radius; });
  SphereGrid grid(pl.lower, pl.upper, largest_radius(spheres), spheres.size());
  constexpr int kTries = 1000;
  for (std::size_t i = 0; i < spheres.size(); ++i) {
    const double r = spheres[i].radius;
    std::uniform_real_distribution<double> ux(pl.lower.x + r, pl.upper.x - r),
        uy(pl.lower.y + r, pl.upper.y - r), uz(pl.lower.z + r, pl.upper.z - r);
    bool placed = false;
    for (int t = 0; t < kTries && !placed; ++t) {
      const Vec3 x{ux(rng), uy(rng), uz(rng)};
      const bool taken = grid.any_near(x, [&](std::int32_t j) {
        const double reach = r + p.radius[static_cast<std::size_t>(j)];
        return norm2(p.position[static_cast<std::size_t>(j)] - x) < reach * reach;
      });
      if (taken) continue;
      grid.add(x, static_cast<std::int32_t>(p.size()));
      p.add(static_cast<std::int64_t>(i), x, {}, r, spheres[i].species,
            s.species[static_cast<std::size_t>(spheres[i].species)].density);
      placed = true;
    }
    if (!placed) does_not_fit(s, i, spheres.size());
  }
}

// Spheres of a placement file may not overlap: hard spheres not at all (the event search
// assumes apart pairs), soft ones by no more than kFileOverlap of the smaller diameter (a bed
// saved from a soft-sphere run keeps its small contact overlaps; a larger one would be blown
// apart at the first step).
constexpr double kFileOverlap = 0.1;

void check_file_overlaps(const Scene& s, const TextTable& t, const ParticleState& p) {
  if (s.collisions == Collisions::kNone || p.size() == 0) return;
  const double allowed = s.collisions == Collisions::kHard ? 0.0 : kFileOverlap;
  double r_max = 0;
  for (const double r : p.radius) r_max = std::max(r_max, r);
  SphereGrid grid({0, 0, 0}, s.size, r_max, p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3 x = p.position[i];
    std::size_t other = 0;
    double overlap = 0;
    const bool overlaps = grid.any_near(x, [&](std::int32_t j) {
      const auto J = static_cast<std::size_t>(j);
      const double reach = p.radius[i] + p.radius[J];
      const double depth = reach - std::sqrt(norm2(p.position[J] - x));
      other = J;
      overlap = depth / (2 * std::min(p.radius[i], p.radius[J]));
      return depth > 0 && overlap > allowed;
    });
    if (overlaps) {
      char what[200];
      std::snprintf(what, sizeof what,
                    "expected the sphere apart from the one on line %d (they overlap by %.3g %% "
                    "of the smaller diameter; %s spheres allow %g %%)",
                    t.line_of_row[other], 100 * overlap, collisions_name(s.collisions),
                    100 * allowed);
      throw InputError(s.placement.file, "line " + std::to_string(t.line_of_row[i]), what);
    }
    grid.add(x, static_cast<std::int32_t>(i));
  }
}

void from_file(const Scene& s, const std::vector<Sphere>& spheres, ParticleState& p) {
  const TextTable t = read_text_table_file(s.placement.file);
  if (t.columns.size() < 3) throw InputError(s.placement.file, "", "expected columns x, y, z [m]");
  if (t.rows() != spheres.size())
    throw InputError(s.placement.file, "",
                     "expected " + std::to_string(spheres.size()) +
                         " rows (the scene's count), found " + std::to_string(t.rows()));
  for (std::size_t i = 0; i < t.rows(); ++i) {
    const Vec3 x{t.columns[0][i], t.columns[1][i], t.columns[2][i]};
    const double r = spheres[i].radius;
    for (int k = 0; k < 3; ++k)
      if (x[k] - r < 0 || x[k] + r > s.size[k])
        throw InputError(s.placement.file, "line " + std::to_string(t.line_of_row[i]),
                         "expected the sphere inside the domain");
    p.add(static_cast<std::int64_t>(i), x, {}, r, spheres[i].species,
          s.species[static_cast<std::size_t>(spheres[i].species)].density);
  }
  check_file_overlaps(s, t, p);
}

// Before any sphere is drawn: at their smallest sizes the spheres must fit the placement
// region at the densest packing (pi / sqrt(18)), else no method can place them.
void check_region_volume(const Scene& s) {
  const PlacementSpec& pl = s.placement;
  double solid = 0, count = 0;
  for (const SpeciesSpec& sp : s.species) {
    solid +=
        static_cast<double>(sp.count) * M_PI / 6 * std::pow(sp.diameter - 3 * sp.diameter_sigma, 3);
    count += static_cast<double>(sp.count);
  }
  const Vec3 extent = pl.upper - pl.lower;
  if (solid > kDensestPacking * extent.x * extent.y * extent.z)
    throw InputError(s.file, pl.region_at,
                     "[placement]: the " + std::to_string(static_cast<long long>(count)) +
                         " particles do not fit the placement region even at the densest "
                         "packing; enlarge it (upper) or reduce the count");
}

}  // namespace

ParticleState place_particles(const Scene& scene) {
  if (scene.placement.method != PlacementSpec::Method::kFile) check_region_volume(scene);
  std::mt19937_64 rng(scene.seed);
  const std::vector<Sphere> spheres = draw_sizes(scene, rng);
  ParticleState p;
  switch (scene.placement.method) {
    case PlacementSpec::Method::kLattice:
      lattice(scene, spheres, rng, p);
      break;
    case PlacementSpec::Method::kRandom:
      random(scene, spheres, rng, p);
      break;
    case PlacementSpec::Method::kFile:
      from_file(scene, spheres, p);
      break;
  }
  return p;
}

}  // namespace sfb::dpm
