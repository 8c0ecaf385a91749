// The hard-sphere solver's diagnostics: overlap checks, the event-budget report (where the
// collisions pile up) and bad particles.
#include <algorithm>
#include <cmath>

#include "sfb/core/error.hpp"
#include "sfb/dpm/hard_sphere.hpp"

namespace sfb::dpm {
namespace {

std::string point(Vec3 x, const char* f = "%.5g") {
  return "(" + format_number(f, x.x) + ", " + format_number(f, x.y) + ", " + format_number(f, x.z) +
         ")";
}

// Overlap of a sphere at x with the present walls of `box`, as a fraction of its radius, and
// which wall.
std::pair<double, int> wall_overlap(const BoxWalls& box, Vec3 x, double r) {
  std::pair<double, int> worst{0.0, -1};
  for (int w = 0; w < 6; ++w) {
    if (!box.walls[static_cast<std::size_t>(w)].present) continue;
    const int axis = w / 2;
    const double gap = w % 2 ? box.upper[axis] - x[axis] : x[axis] - box.lower[axis];
    const double o = (r - gap) / r;
    if (o > worst.first) worst = {o, w};
  }
  return worst;
}

}  // namespace

void HardSphereSolver::check_overlaps_of(std::int32_t a) const {
  const auto ia = static_cast<std::size_t>(a);
  const Vec3 xa = position_now(a);
  const double ra = f_[ia].r;
  std::int32_t count = 0;
  const std::int32_t* const around = cells_.around(a, count);
  for (const std::int32_t* k = around; k != around + count; ++k) {
    if (*k == a) continue;
    const Vec3 xb = position_now(*k);
    const double rb = f_[static_cast<std::size_t>(*k)].r;
    const double o = (ra + rb - norm(xa - xb)) / std::min(ra, rb);
    if (o > kOverlapTolerance)
      throw RuntimeError("hard spheres, " + clock_.at(now_ - step_start_) + ": particles " +
                         std::to_string(p_.id[ia]) + " and " +
                         std::to_string(p_.id[static_cast<std::size_t>(*k)]) + " overlap by " +
                         format_number("%.3g", o) + " of the smaller radius at " + point(xa) +
                         " m, " + format_number("%.9g", now_ - step_start_) + " s into the step");
  }
  const auto [o, w] = wall_overlap(box_, xa, ra);
  if (o > kOverlapTolerance)
    throw RuntimeError("hard spheres, " + clock_.at(now_ - step_start_) + ": particle " +
                       std::to_string(p_.id[ia]) + " overlaps wall " + std::to_string(w) +
                       " (x-, x+, y-, y+, z-, z+ = 0..5) by " + format_number("%.3g", o) +
                       " of its radius at " + point(xa) + " m");
}

// On cells of its own, placed where the particles are now.
double HardSphereSolver::worst_overlap() const {
  double worst = 0;
  CellLists cells;
  cells.build(p_.position, CellGrid::cover(box_, min_cell_width(), p_.size()));
  for (std::size_t i = 0; i < p_.size(); ++i) {
    const Vec3 x = p_.position[i];
    const double r = p_.radius[i];
    worst = std::max(worst, wall_overlap(box_, x, r).first);
    std::int32_t count = 0;
    const std::int32_t* const around = cells.around(static_cast<std::int32_t>(i), count);
    for (const std::int32_t* k = around; k != around + count; ++k) {
      const auto j = static_cast<std::size_t>(*k);
      if (j == i) continue;
      worst = std::max(worst,
                       (r + p_.radius[j] - norm(x - p_.position[j])) / std::min(r, p_.radius[j]));
    }
  }
  return worst;
}

// Sums this step's collisions over regions of about ten diameters and names the busiest: the
// thesis's warning (3.3) made concrete.
void HardSphereSolver::report_pile_up(std::uint64_t budget) const {
  double d_max = 0;
  for (const Flight& f : f_) d_max = std::max(d_max, 2 * f.r);
  const Vec3 extent = box_.upper - box_.lower;
  int cells[3];
  for (int axis = 0; axis < 3; ++axis)
    cells[axis] = std::clamp(static_cast<int>(extent[axis] / (10 * d_max)), 1, 64);
  const std::size_t regions = static_cast<std::size_t>(cells[0]) * cells[1] * cells[2];
  std::vector<double> hits(regions, 0.0), impact(regions, 0.0);
  std::vector<int> particles(regions, 0);
  double total = 0;
  for (const std::int32_t slot : step_touched_) {
    const auto i = static_cast<std::size_t>(slot);
    if (body_[i].step_collisions == 0) continue;
    const Vec3 x = position_now(static_cast<std::int32_t>(i)) - box_.lower;
    int c[3];
    for (int axis = 0; axis < 3; ++axis)
      c[axis] =
          std::clamp(static_cast<int>(x[axis] / extent[axis] * cells[axis]), 0, cells[axis] - 1);
    const std::size_t r = (static_cast<std::size_t>(c[0]) * cells[1] + c[1]) * cells[2] + c[2];
    hits[r] += body_[i].step_collisions;
    impact[r] += body_[i].step_impact;
    ++particles[r];
    total += body_[i].step_collisions;
  }
  const std::size_t top =
      static_cast<std::size_t>(std::max_element(hits.begin(), hits.end()) - hits.begin());
  const int ix = static_cast<int>(top / (static_cast<std::size_t>(cells[1]) * cells[2]));
  const int iy = static_cast<int>(top / static_cast<std::size_t>(cells[2])) % cells[1];
  const int iz = static_cast<int>(top % static_cast<std::size_t>(cells[2]));
  const Vec3 size{extent.x / cells[0], extent.y / cells[1], extent.z / cells[2]};
  const Vec3 lo = box_.lower + Vec3{ix * size.x, iy * size.y, iz * size.z};
  const Vec3 hi = lo + size;
  throw RuntimeError(
      "hard spheres, " + clock_.at(now_ - step_start_) + ": the event budget of " +
      std::to_string(budget) + " collisions per flow step (" +
      format_number("%.3g", settings_.collisions_per_particle) + " per particle) is spent " +
      format_number("%.3g", now_ - step_start_) +
      " s into the step. The collisions pile "
      "up in x " +
      format_number("%.4g", lo.x) + ".." + format_number("%.4g", hi.x) + ", y " +
      format_number("%.4g", lo.y) + ".." + format_number("%.4g", hi.y) + ", z " +
      format_number("%.4g", lo.z) + ".." + format_number("%.4g", hi.z) +
      " m: " + format_number("%.3g", total > 0 ? 100 * hits[top] / total : 0) +
      " % of them, among " + std::to_string(particles[top]) + " particles, mean impact speed " +
      format_number("%.3g", hits[top] > 0 ? impact[top] / hits[top] : 0) + " m/s; " +
      format_number("%.3g",
                    100.0 * static_cast<double>(step_elastic_) /
                        static_cast<double>(std::max<std::uint64_t>(step_collision_count_, 1))) +
      " % of this step's collisions were made elastic by the TC safeguard (tc = " +
      format_number("%.3g", settings_.tc) +
      " s). Hard spheres turn the lasting contacts of dense, slow (defluidised) zones into "
      "countless tiny collisions (thesis 3.3): use collisions = \"soft\" for this scene, or "
      "raise the budget (collisions_per_particle)");
}

void HardSphereSolver::report_bad_particle(std::size_t i, Vec3 x, Vec3 v, const char* what,
                                           double into) const {
  throw RuntimeError("hard spheres, " + clock_.at(into) + ": particle " + std::to_string(p_.id[i]) +
                     " " + what + " at " + point(x, "%.6g") + " m with velocity " +
                     point(v, "%.4g") + " m/s");
}

}  // namespace sfb::dpm
