#include "sfb/dpm/gas_coupling.hpp"

#include <cmath>

#include "sfb/core/error.hpp"

namespace sfb::dpm {
namespace {

Lattice faces_of(int axis) {
  return static_cast<Lattice>(axis + 1);
}

}  // namespace

GasCoupling::GasCoupling(const Mapping& mapping, const StaggeredGrid& grid, DragLaw drag,
                         double viscosity)
    : mapping_(mapping), grid_(grid), drag_(drag), viscosity_(viscosity) {
  for (int a = 0; a < 3; ++a)
    if (grid_.n(a) != mapping_.grid().cells[static_cast<std::size_t>(a)])
      throw RuntimeError("GasCoupling: the mapping and the gas use different grids");
}

void GasCoupling::interior(int axis, const std::vector<double>& faces,
                           std::vector<double>& out) const {
  const std::array<int, 3> n = mapping_.nodes(faces_of(axis));
  out.resize(static_cast<std::size_t>(std::max(0, n[0] * n[1] * n[2])));
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        Int3 f{i, j, k};
        f[static_cast<std::size_t>(axis)] += 1;  // interior face m is the gas's face m + 1
        out[static_cast<std::size_t>((k * n[1] + j) * n[0] + i)] = faces[grid_.face(axis, f)];
      }
}

void GasCoupling::faces(int axis, const std::vector<double>& interior,
                        std::vector<double>& out) const {
  out.assign(grid_.faces(axis), 0.0);
  const std::array<int, 3> n = mapping_.nodes(faces_of(axis));
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        Int3 f{i, j, k};
        f[static_cast<std::size_t>(axis)] += 1;
        out[grid_.face(axis, f)] = interior[static_cast<std::size_t>((k * n[1] + j) * n[0] + i)];
      }
}

CouplingResult GasCoupling::map(const ParticleState& p, const GasState& gas,
                                GasSources& sources) const {
  CouplingResult r;
  map(p, gas, sources, r);
  return r;
}

void GasCoupling::map(const ParticleState& p, const GasState& gas, GasSources& sources,
                      CouplingResult& r) const {
  const std::size_t np = p.size();
  CouplingResult::Work& w = r.work;
  std::vector<double>& d = w.diameter;
  d.resize(np);
  for (std::size_t i = 0; i < np; ++i) d[i] = 2 * p.radius[i];
  r.total = {};
  // One stencil per particle and lattice, used for every quantity below and in forces().
  mapping_.stencils(p.position, d, r.stencils);
  const ParticleStencils& st = r.stencils;
  constexpr Lattice kCells = Lattice::kCells;

  // Porosity (3.48).
  std::vector<double>& eps = sources.porosity;
  eps.assign(grid_.cells(), 0.0);
  w.volume.resize(np);
  for (std::size_t i = 0; i < np; ++i) w.volume[i] = M_PI / 6 * d[i] * d[i] * d[i];
  st.distribute_all<1>(kCells, eps.data(), w.volume);
  const double v_cell = grid_.cell_volume();
  for (std::size_t c = 0; c < eps.size(); ++c) {
    eps[c] = 1 - eps[c] / v_cell;
    if (!(eps[c] > 0)) {
      const Int3 ijk = grid_.cell_coords(c);
      throw RuntimeError("coupling: porosity " + number_text(eps[c], 3) + " in cell (" +
                         std::to_string(ijk[0]) + ", " + std::to_string(ijk[1]) + ", " +
                         std::to_string(ijk[2]) +
                         "): the particles overfill it (use a larger cube ratio)");
    }
  }
  std::array<std::vector<double>, 3>&u = w.u, &beta = w.beta, &beta_v = w.beta_v;
  for (int a = 0; a < 3; ++a) {
    const auto A = static_cast<std::size_t>(a);
    interior(a, gas.velocity[A], u[A]);
    w.beta_pair[A].assign(2 * u[A].size(), 0.0);
  }
  r.drag.resize(np);
  r.coefficient.resize(np);
  r.reynolds.resize(np);
  // The drag coefficient of each particle from its own stencils, then the reaction distributed
  // (both in parallel; the sums do not depend on the threads: distribute_all).
  std::array<std::vector<double>, 3>& reaction = w.reaction;
  for (std::vector<double>& r_a : reaction) r_a.resize(2 * np);
  const auto n = static_cast<long>(np);
  const bool count = range_.has_value();
  const FittedRange range = range_.value_or(FittedRange{});
  std::int64_t outside_eps_p = 0, outside_re = 0, outside = 0;
#pragma omp parallel for schedule(static) if (np >= kParallelParticles) \
    reduction(+ : outside_eps_p, outside_re, outside)
  for (long k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    DragInput in;
    in.d_p = d[i];
    in.mu_f = viscosity_;
    const auto [eps_f, rho_f] = st.interpolate<2>(kCells, {eps.data(), gas.density.data()}, i);
    in.eps_p = 1 - eps_f;  // (3.49)
    in.rho_f = rho_f;
    Vec3 uf;
    for (int a = 0; a < 3; ++a) {
      const auto A = static_cast<std::size_t>(a);
      uf[a] = u[A].empty() ? p.velocity[i][a] : st.interpolate(faces_of(a), u[A], i);
    }
    const Vec3 slip = uf - p.velocity[i];
    in.slip = norm(slip);
    r.coefficient[i] = w.volume[i] * drag_(in);  // V beta / eps_p, kg s-1
    r.reynolds[i] = particle_reynolds(in);
    if (count) {
      const bool eps_ok = range.contains_eps_p(in.eps_p), re_ok = range.contains_re(r.reynolds[i]);
      outside_eps_p += !eps_ok, outside_re += !re_ok, outside += !(eps_ok && re_ok);
    }
    r.drag[i] = r.coefficient[i] * slip;
    const double c = r.coefficient[i];
    for (int a = 0; a < 3; ++a) {
      reaction[static_cast<std::size_t>(a)][2 * i] = c / v_cell;
      reaction[static_cast<std::size_t>(a)][2 * i + 1] = c * p.velocity[i][a] / v_cell;
    }
  }
  r.outside_eps_p = outside_eps_p, r.outside_re = outside_re, r.outside = outside;
  for (std::size_t i = 0; i < np; ++i) r.total += r.drag[i];
  for (int a = 0; a < 3; ++a) {
    const auto A = static_cast<std::size_t>(a);
    if (u[A].empty()) continue;  // no interior faces: one cell deep
    st.distribute_all<2>(faces_of(a), w.beta_pair[A].data(), reaction[A]);
  }
  for (int a = 0; a < 3; ++a) {
    const auto A = static_cast<std::size_t>(a);
    const std::vector<double>& pair = w.beta_pair[A];
    beta[A].resize(u[A].size());
    beta_v[A].resize(u[A].size());
    for (std::size_t j = 0; j < u[A].size(); ++j)
      beta[A][j] = pair[2 * j], beta_v[A][j] = pair[2 * j + 1];
  }
  // Back onto the gas's face arrays (boundary faces: no drag, their velocity is prescribed).
  for (int a = 0; a < 3; ++a) {
    const auto A = static_cast<std::size_t>(a);
    faces(a, beta[A], sources.drag_coefficient[A]);
    faces(a, beta_v[A], sources.drag_source[A]);
  }
}

GasForces GasCoupling::forces(const ParticleState& p, const GasState& gas,
                              const CouplingResult& mapped) const {
  const std::size_t np = p.size();
  if (mapped.coefficient.size() != np || mapped.stencils.size() != np)
    throw RuntimeError("GasCoupling::forces: the mapping of another particle set");
  // The pressure gradient on the interior faces: (p_hi - p_lo) / h between the two cells.
  std::array<std::vector<double>, 3> u, grad;
  for (int a = 0; a < 3; ++a) {
    const auto A = static_cast<std::size_t>(a);
    interior(a, gas.velocity[A], u[A]);
    const std::array<int, 3> n = mapping_.nodes(faces_of(a));
    grad[A].resize(u[A].size());
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const Int3 lo{i, j, k};
          const Int3 hi = shifted(lo, a, 1);
          grad[A][static_cast<std::size_t>((k * n[1] + j) * n[0] + i)] =
              (gas.pressure[grid_.cell(hi)] - gas.pressure[grid_.cell(lo)]) / grid_.h(a);
        }
  }
  GasForces f;
  f.drag.resize(np);
  f.pressure.resize(np);
  const auto n = static_cast<long>(np);
#pragma omp parallel for schedule(static) if (np >= kParallelParticles)
  for (long k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const double d = 2 * p.radius[i];
    const double volume = M_PI / 6 * d * d * d;
    Vec3 uf, gp;
    for (int a = 0; a < 3; ++a) {
      const auto A = static_cast<std::size_t>(a);
      if (u[A].empty()) {  // one cell deep: no gas velocity across, no gradient
        uf[a] = p.velocity[i][a];
        continue;
      }
      const auto [u_a, grad_a] =
          mapped.stencils.interpolate<2>(faces_of(a), {u[A].data(), grad[A].data()}, i);
      uf[a] = u_a;
      gp[a] = grad_a;
    }
    f.drag[i] = mapped.coefficient[i] * (uf - p.velocity[i]);
    f.pressure[i] = -volume * gp;
  }
  for (std::size_t i = 0; i < np; ++i) f.total_drag += f.drag[i];
  return f;
}

}  // namespace sfb::dpm
