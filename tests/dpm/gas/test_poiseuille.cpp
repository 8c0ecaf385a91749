// Verification: fully developed laminar flow between plates (2-D, w = 6 U x (h - x) / h^2,
// dp/dz = -12 mu U / h^2) and in a square duct (3-D, the series solution of White, Viscous
// Fluid Flow, eq. 3.48), entering as plug flow at the bottom and developed after ~1 width.
// Tolerances: the profile within 1.5 % (2-D, 8 cells across) and 4.5 % (3-D, 8 x 8) of the
// maximum, the pressure gradient within 0.5 % (2-D, 32 cells) and 2 % (3-D, 16 x 16); the
// observed order of both errors under refinement >= 1.8. Cells 8x taller than wide on the
// finest 2-D grid.
// The plates again, one cell deep between no-slip front and back walls h_y apart: each face
// row then also feels the wall shear mu u / (h_y / 2) at each wall (the ghost value -u),
// mu w'' - 4 mu / h_y^2 w = dp/dz, so w = W (1 - cosh(k (x - h/2)) / cosh(k h/2)) with
// k = 2 / h_y; against one no-slip wall (the other free-slip) 2 mu / h_y^2 w, k = sqrt(2) / h_y.
// (A resolved gap's parabola would give 12 mu U / h_y^2, three times the first: one cell models
// the gap's friction only roughly.) h_y = h here. Tolerances: the profile within 2 % (8 cells
// across), the gradient within 1 % (16), order >= 1.8. This checks that the one-deep axis's
// wall terms are kept where a wall is no-slip and left out where both are free-slip.
#include <gtest/gtest.h>

#include <cmath>

#include "gas_cases.hpp"

using namespace sfb::dpm;

namespace {

constexpr double kWidth = 1e-3;     // m, gap between the plates / duct side
constexpr double kLength = 4e-3;    // m
constexpr double kVelocity = 0.01;  // m s-1, mean (Re = 0.6)

struct ProfileError {
  double max_error = 0;       // max |w - w_exact| / w_max over the row at z = 3 h
  double gradient_error = 0;  // |dp/dz / exact - 1| at z = 3 h
};

// The series solution for the duct |x| < a, |y| < a, per unit of G / mu (= -dp/dz / mu).
double duct_velocity(double x, double y, double a) {
  double w = 0;
  for (int i = 1; i < 200; i += 2) {
    const double sign = ((i - 1) / 2) % 2 ? -1.0 : 1.0;
    const double c = i * M_PI / (2 * a);
    w += sign * (1 - std::cosh(c * y) / std::cosh(c * a)) * std::cos(c * x) / (i * i * i);
  }
  return 16 * a * a / (M_PI * M_PI * M_PI) * w;
}
double duct_mean(double a) {  // mean of duct_velocity over the section
  double s = 0;
  for (int i = 1; i < 200; i += 2) s += std::tanh(i * M_PI / 2) / std::pow(i, 5);
  return 4 * a * a * a * a / 3 * (1 - 192 / std::pow(M_PI, 5) * s) / (4 * a * a);
}

enum class Channel { plates, plates_in_a_gap, plates_on_a_wall, duct };

// The plates one cell deep with the wall friction mu k^2 w, per unit of the mean velocity: the
// profile at x and the pressure gradient.
double gap_shape(double k, double x) {
  const double half = k * kWidth / 2;
  return (1 - std::cosh(k * (x - kWidth / 2)) / std::cosh(half)) / (1 - std::tanh(half) / half);
}
double gap_gradient(double k, double mu) {
  const double half = k * kWidth / 2;
  return -mu * k * k / (1 - std::tanh(half) / half);
}

ProfileError solve_channel(int n, Channel channel) {
  const bool duct = channel == Channel::duct;
  const bool gap = channel == Channel::plates_in_a_gap || channel == Channel::plates_on_a_wall;
  const double k_gap = (channel == Channel::plates_in_a_gap ? 2 : std::sqrt(2.0)) / kWidth;
  const int nz = 16;
  const int ny = duct ? n : 1;
  const StaggeredGrid grid({n, ny, nz}, {kWidth / n, duct ? kWidth / n : kWidth, kLength / nz});
  GasBoundaries bc;
  bc.inflow.push_back(test::whole_bottom(grid, kVelocity));
  if (channel == Channel::plates) bc.walls[int(Side::y_min)] = Slip::free_slip;
  if (channel == Channel::plates || channel == Channel::plates_on_a_wall)
    bc.walls[int(Side::y_max)] = Slip::free_slip;
  GasProperties air = test::air(false);
  GasSolverOptions opt;
  opt.time_step = 2e-3;  // ~ 0.03 h^2 / nu: the steady state in a few hundred steps
  opt.gravity = {0, 0, 0};
  GasSolver gas(grid, bc, air, opt);
  const GasSources src = GasSources::empty(grid);
  EXPECT_GT(test::run_to_steady(gas, src, 2000, 1e-9 * kVelocity), 0) << "no steady state";

  const double mu = air.viscosity, a = kWidth / 2;
  const int k = 3 * nz / 4;  // z-face row at z = 3 h
  ProfileError e;
  const double w_max = duct  ? kVelocity * duct_velocity(0, 0, a) / duct_mean(a)
                       : gap ? kVelocity * gap_shape(k_gap, a)
                             : 1.5 * kVelocity;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < n; ++i) {
      const Point3 x = grid.face_centre(2, {i, j, k});
      const double exact = duct  ? kVelocity * duct_velocity(x[0] - a, x[1] - a, a) / duct_mean(a)
                           : gap ? kVelocity * gap_shape(k_gap, x[0])
                                 : 6 * kVelocity * x[0] * (kWidth - x[0]) / (kWidth * kWidth);
      const double w = gas.state().velocity[2][grid.face(2, {i, j, k})];
      e.max_error = std::max(e.max_error, std::abs(w - exact) / w_max);
    }
  const double dpdz_exact = duct  ? -mu * kVelocity / duct_mean(a)
                            : gap ? gap_gradient(k_gap, mu) * kVelocity
                                  : -12 * mu * kVelocity / (kWidth * kWidth);
  const double z0 = grid.cell_centre({0, 0, k - 1})[2], z1 = grid.cell_centre({0, 0, k})[2];
  const double dpdz = (gas.pressure_at({a, a, z1}) - gas.pressure_at({a, a, z0})) / (z1 - z0);
  e.gradient_error = std::abs(dpdz / dpdz_exact - 1);
  return e;
}

}  // namespace

TEST(Poiseuille, PlaneChannelSecondOrder) {
  const ProfileError e8 = solve_channel(8, Channel::plates),
                     e16 = solve_channel(16, Channel::plates),
                     e32 = solve_channel(32, Channel::plates);
  std::printf(
      "plane Poiseuille: max error / w_max = %.3e %.3e %.3e (n = 8, 16, 32); "
      "dp/dz error %.2e %.2e %.2e\n",
      e8.max_error, e16.max_error, e32.max_error, e8.gradient_error, e16.gradient_error,
      e32.gradient_error);
  EXPECT_LT(e8.max_error, 0.015);
  EXPECT_GE(std::log2(e8.max_error / e16.max_error), 1.8);
  EXPECT_GE(std::log2(e16.max_error / e32.max_error), 1.8);
  EXPECT_LT(e32.gradient_error, 0.005);
  EXPECT_GE(std::log2(e8.gradient_error / e32.gradient_error) / 2, 1.8);
}

namespace {

// Solved with 8 and 16 cells across: the errors at n = 8 (profile) and 16 (gradient) below
// their tolerances, both of order >= 1.8.
void expect_second_order(const char* name, Channel channel, double profile_tolerance,
                         double gradient_tolerance) {
  const ProfileError e8 = solve_channel(8, channel), e16 = solve_channel(16, channel);
  std::printf("%s: max error / w_max = %.3e %.3e (n = 8, 16); dp/dz error %.2e %.2e\n", name,
              e8.max_error, e16.max_error, e8.gradient_error, e16.gradient_error);
  EXPECT_LT(e8.max_error, profile_tolerance);
  EXPECT_GE(std::log2(e8.max_error / e16.max_error), 1.8);
  EXPECT_LT(e16.gradient_error, gradient_tolerance);
  EXPECT_GE(std::log2(e8.gradient_error / e16.gradient_error), 1.8);
}

}  // namespace

TEST(Poiseuille, SquareDuctSecondOrder) {
  expect_second_order("square duct", Channel::duct, 0.045, 0.02);
}

TEST(Poiseuille, PlatesInAOneCellGapSecondOrder) {
  expect_second_order("plates in a gap", Channel::plates_in_a_gap, 0.02, 0.01);
  expect_second_order("plates on one wall", Channel::plates_on_a_wall, 0.02, 0.01);
}
