#include "sfb/dpm/gas/sources.hpp"

#include <cmath>
#include <string>

#include "parallel.hpp"
#include "sfb/core/error.hpp"

namespace sfb::dpm {

GasSources GasSources::empty(const StaggeredGrid& grid) {
  GasSources s;
  s.porosity.assign(grid.cells(), 1.0);
  for (int a = 0; a < 3; ++a) {
    s.drag_coefficient[a].assign(grid.faces(a), 0.0);
    s.drag_source[a].assign(grid.faces(a), 0.0);
  }
  return s;
}

std::array<std::vector<double>, 3> GasSources::cells_to_faces(const StaggeredGrid& grid,
                                                              const std::vector<double>& cells) {
  std::array<std::vector<double>, 3> faces;
  for (int a = 0; a < 3; ++a) {
    faces[a].assign(grid.faces(a), 0.0);
    for (std::size_t f = 0; f < faces[a].size(); ++f) {
      const Int3 hi = grid.face_coords(a, f);
      Int3 lo = shifted(hi, a, -1);
      Int3 up = hi;
      if (lo[a] < 0) lo = hi;
      if (up[a] >= grid.n(a)) up = lo;
      faces[a][f] = 0.5 * (cells[grid.cell(lo)] + cells[grid.cell(up)]);
    }
  }
  return faces;
}

// Most steps find nothing wrong: one parallel pass looks, and only when it finds something
// does the serial search name the first bad entry (name_the_fault).
void GasSources::check(const StaggeredGrid& grid) const {
  bool sizes = porosity.size() == grid.cells();
  for (int a = 0; a < 3; ++a)
    sizes = sizes && drag_coefficient[a].size() == grid.faces(a) &&
            drag_source[a].size() == grid.faces(a);
  if (!sizes) name_the_fault(grid);
  const long nc = static_cast<long>(porosity.size());
  bool bad = false;
#pragma omp parallel reduction(|| : bad) if (nc > detail::kParallelMin)
  {
#pragma omp for schedule(static) nowait
    for (long c = 0; c < nc; ++c) bad |= !(porosity[c] > 0 && porosity[c] <= 1);
    for (int a = 0; a < 3; ++a) {
      const double* beta = drag_coefficient[a].data();
      const double* src = drag_source[a].data();
      const long nf = static_cast<long>(drag_coefficient[a].size());
#pragma omp for schedule(static) nowait
      for (long f = 0; f < nf; ++f)
        bad |= !(beta[f] >= 0 && std::isfinite(beta[f]) && std::isfinite(src[f]));
    }
  }
  if (bad) name_the_fault(grid);
}

void GasSources::name_the_fault(const StaggeredGrid& grid) const {
  static const char* axes[3] = {"x", "y", "z"};
  if (porosity.size() != grid.cells())
    throw InputError(
        "", "gas sources: porosity",
        std::to_string(grid.cells()) + " cell values, got " + std::to_string(porosity.size()));
  for (std::size_t c = 0; c < porosity.size(); ++c)
    if (!(porosity[c] > 0 && porosity[c] <= 1)) {
      const Int3 ijk = grid.cell_coords(c);
      throw InputError("",
                       "gas sources: porosity of cell (" + std::to_string(ijk[0]) + ", " +
                           std::to_string(ijk[1]) + ", " + std::to_string(ijk[2]) + ")",
                       "0 < porosity <= 1, got " + std::to_string(porosity[c]));
    }
  for (int a = 0; a < 3; ++a) {
    const std::string beta = std::string("gas sources: drag_coefficient[") + axes[a] + "]";
    const std::string src = std::string("gas sources: drag_source[") + axes[a] + "]";
    if (drag_coefficient[a].size() != grid.faces(a))
      throw InputError("", beta, std::to_string(grid.faces(a)) + " face values");
    if (drag_source[a].size() != grid.faces(a))
      throw InputError("", src, std::to_string(grid.faces(a)) + " face values");
    for (std::size_t f = 0; f < grid.faces(a); ++f) {
      if (!(drag_coefficient[a][f] >= 0) || !std::isfinite(drag_coefficient[a][f]))
        throw InputError("", beta + " at face " + std::to_string(f),
                         "a finite value >= 0 (kg m-3 s-1)");
      if (!std::isfinite(drag_source[a][f]))
        throw InputError("", src + " at face " + std::to_string(f), "a finite value (N m-3)");
    }
  }
}

}  // namespace sfb::dpm
