#include "sfb/dpm/gas/boundaries.hpp"

#include <algorithm>
#include <cmath>

#include "sfb/core/error.hpp"

namespace sfb::dpm {

double InflowSection::velocity_at(double time) const {
  if (!ramp || time >= ramp->end) return superficial_velocity;
  if (time <= ramp->start) return ramp->from;
  const double s = (time - ramp->start) / (ramp->end - ramp->start);
  return ramp->from + s * (superficial_velocity - ramp->from);
}

namespace {

void check_section(const InflowSection& s) {
  const std::string place = "gas inflow section '" + s.name + "'";
  const bool finite = std::isfinite(s.x_min) && std::isfinite(s.x_max) && std::isfinite(s.y_min) &&
                      std::isfinite(s.y_max);
  if (!finite || !(s.x_max > s.x_min) || !(s.y_max > s.y_min))
    throw InputError("", place, "a rectangle with x_min < x_max and y_min < y_max (m)");
  if (!std::isfinite(s.superficial_velocity))
    throw InputError("", place, "a finite superficial velocity (m s-1)");
  if (s.ramp && (!std::isfinite(s.ramp->from) || !std::isfinite(s.ramp->start) ||
                 !(s.ramp->end > s.ramp->start)))
    throw InputError("", place + ": ramp", "a finite start velocity and start < end (s)");
}

}  // namespace

CellFlags::CellFlags(const StaggeredGrid& grid, const GasBoundaries& b) {
  dims_ = {grid.n(0) + 2, grid.n(1) + 2, grid.n(2) + 2};
  const std::size_t total = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
  kind_.assign(total, CellKind::wall);
  section_.assign(total, -1);
  section_faces_.assign(b.inflow.size(), 0);
  auto wall_of = [&](Side s) {
    return b.walls[static_cast<int>(s)] == Slip::no_slip ? CellKind::wall : CellKind::slip_wall;
  };
  const Int3 n = grid.counts();
  for (int k = -1; k <= n[2]; ++k)
    for (int j = -1; j <= n[1]; ++j)
      for (int i = -1; i <= n[0]; ++i) {
        const Int3 c{i, j, k};
        int outside = 0;
        for (int a = 0; a < 3; ++a) outside += (c[a] < 0 || c[a] >= n[a]);
        if (outside > 1) continue;  // edges and corners of the ghost layer
        CellKind& kind = kind_[index(c)];
        if (outside == 0)
          kind = CellKind::fluid;
        else if (i < 0)
          kind = wall_of(Side::x_min);
        else if (i >= n[0])
          kind = wall_of(Side::x_max);
        else if (j < 0)
          kind = wall_of(Side::y_min);
        else if (j >= n[1])
          kind = wall_of(Side::y_max);
        else if (k >= n[2])
          kind = CellKind::outlet;
        else
          kind = wall_of(Side::bottom);
      }

  for (std::size_t s = 0; s < b.inflow.size(); ++s) {
    const InflowSection& sec = b.inflow[s];
    check_section(sec);
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const Point3 x = grid.face_centre(2, {i, j, 0});
        if (x[0] < sec.x_min || x[0] >= sec.x_max || x[1] < sec.y_min || x[1] >= sec.y_max)
          continue;
        const Int3 ghost{i, j, -1};
        if (section_[index(ghost)] >= 0)
          throw InputError("", "gas inflow section '" + sec.name + "'",
                           "expected sections that do not overlap; it overlaps section '" +
                               b.inflow[section_[index(ghost)]].name +
                               "' (both contain the bottom face at x = " + std::to_string(x[0]) +
                               " m, y = " + std::to_string(x[1]) + " m)");
        kind_[index(ghost)] = CellKind::inflow;
        section_[index(ghost)] = static_cast<int>(s);
        ++section_faces_[s];
      }
    if (section_faces_[s] == 0)
      throw InputError("", "gas inflow section '" + sec.name + "'",
                       "a rectangle containing the centre of at least one bottom face");
  }
}

}  // namespace sfb::dpm
