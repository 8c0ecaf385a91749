#pragma once
// What the particles give the gas each flow step (thesis 3.2, 3.5), filled by the coupling:
//   porosity          eps_f per cell                                       [cells]
//   drag_coefficient  beta per face of each axis, kg m-3 s-1: the implicit part of the
//                     interphase term, S_p = beta u_f - drag_source      [faces(a)]
//   drag_source       beta v_p per face of each axis, N m-3: its explicit part   [faces(a)]
// beta here is the coefficient per unit volume of the grid, i.e. what 3.5 sums:
// (1 / V_cell) sum_i V_i beta_i / eps_p,i D(r - r_i). Values on wall and inflow faces (whose
// velocity is prescribed) are ignored; outlet faces use them.
#include <array>
#include <vector>

#include "sfb/dpm/gas/grid.hpp"

namespace sfb::dpm {

struct GasSources {
  std::vector<double> porosity;
  std::array<std::vector<double>, 3> drag_coefficient;
  std::array<std::vector<double>, 3> drag_source;

  // No particles: porosity 1, no drag.
  static GasSources empty(const StaggeredGrid& grid);

  // Face values of a cell field: the mean of the two cells beside a face (the one inside for
  // a boundary face). Handy for closures evaluated at cell centres.
  static std::array<std::vector<double>, 3> cells_to_faces(const StaggeredGrid& grid,
                                                           const std::vector<double>& cells);

  // InputError naming the array and the first bad entry unless the sizes fit the grid,
  // 0 < porosity <= 1, beta >= 0, and every value is finite.
  void check(const StaggeredGrid& grid) const;

 private:
  void name_the_fault(const StaggeredGrid& grid) const;  // the serial search of check()
};

}  // namespace sfb::dpm
