// Assembly of the momentum predictor (docs/gas.md "Momentum"): for each face velocity u_a the
// implicit equation of 3.2 on the staggered control volume around the face, in advective form
//   (eps rho)^n (u - u^n) V / dt + sum_k [max(inflow flux, 0) + D_k] (u - u_k)
//     = -eps_f (p_hi - p_lo) A_a + eps_f rho_f g_a V - beta u V + beta v_p V
//       + (TVD deferred correction) + (explicit part of the viscous stress 3.4),
// i.e. a_P u_P - sum a_nb u_nb = b with a_P - sum a_nb = ((eps rho)^n / dt + beta) V > 0: an
// M-matrix for any time step and any beta. The outlet face's control volume is the half cell
// between the top cell centre and the outlet plane.
//
// Layout: the unknown faces of an axis come in rows along x (i contiguous) that are all
// interior or all on the outlet plane; each row is assembled by six passes, one per control
// volume face (-x, +x, -y, +y, -z, +z), whose offsets and boundary tests are constants of the
// row. The sums into a_P and b run in that fixed order, the order of the generic face loop
// this replaced, so the coefficients are the same bits; rows are independent, so they are
// also the same for any thread count.
#include <algorithm>
#include <vector>

#include "solver_impl.hpp"

namespace sfb::dpm {

namespace {

bool tangential_dirichlet(CellKind k) {
  return k == CellKind::wall || k == CellKind::inflow;
}

// Impl (GasSolver's private state) comes in as a template argument: a free class may not
// name it.
template <int A, class Impl>
class MomentumAssembly {
 public:
  MomentumAssembly(Impl& m, const GasSources& src)
      : m_(m), src_(src), g_(m.grid), n_(g_.counts()), fd_(g_.face_dims(A)) {
    for (int b = 0; b < 3; ++b) {
      const Int3 d = g_.face_dims(b);
      fs_[b] = {1, d[0], static_cast<long>(d[0]) * d[1]};
      area_[b] = g_.face_area(b);
      inv_h_[b] = 1 / g_.h(b);
      u_[b] = m.s.velocity[b].data();
      F_[b] = m.s.mass_flux[b].data();
    }
    cs_ = {1, n_[0], static_cast<long>(n_[0]) * n_[1]};
    dt_ = m.opt.time_step;
    mu_ = m.gas.viscosity;
    V_ = g_.cell_volume();
    Aa_ = g_.face_area(A);
    tvd_ = m.opt.convection != ConvectionScheme::upwind;
    rec_ = m.momentum_rows[A].c.data();
    rhs_ = m.momentum_rhs[A].data();
    eps_ = m.s.porosity.data();
  }

  void run() {
    prescribed_faces();
    if (mu_ > 0) m_.normal_stress.resize(g_.cells());
    const long rows = static_cast<long>(fd_[1]) * fd_[2];
    const long nf = static_cast<long>(g_.faces(A));
    detail::TeamBarrier barrier;
#pragma omp parallel if (nf > kParallelMin)
    {
      if (mu_ > 0) {
        normal_stress();
        barrier.wait();  // the rows read it
      }
      thread_local Row r;  // kept between calls: no allocation per step
      r.ap.resize(static_cast<std::size_t>(fd_[0]));
      r.nb.resize(r.ap.size());
      r.b.resize(r.ap.size());
#pragma omp for schedule(static) nowait  // (the region's end waits)
      for (long row = 0; row < rows; ++row) assemble_row(r, row);
    }
  }

 private:
  struct Row {
    int j = 0, k = 0, i0 = 0, i1 = 0;  // unknown faces i0 <= i < i1
    bool outlet = false;
    double cv = 1;                       // control volume fraction (0.5 on the outlet plane)
    Int3 P{}, lo{}, hi{};                // at i = 0: the face, the cells on either side along A
    long f0 = 0, clo0 = 0, dchi = 0;     // face index and low cell at i = 0; chi - clo
    std::array<long, 3> fhb0{}, flb0{};  // faces along b of the cells hi and lo at i = 0
    std::vector<double> ap, nb, b;       // a_P, sum a_nb, b of the row's faces
  };

  // Prescribed faces: a diagonal row scaled like the others (the gas's inertia), so it weighs
  // no more than they do in the solver's residual norm.
  void prescribed_faces() {
    const double* erho = m_.erho_face_old[A].data();
    const double* u = u_[A];
    for (const std::size_t f : m_.prescribed_faces[A]) {
      const double scale = erho[f] * V_ / dt_;
      double* c = rec_ + kRecord * f;
      std::fill(c, c + kRecord, 0.0);
      c[kDiagonal] = scale;
      c[kRecord - 1] = 1 / scale;
      rhs_[f] = scale * u[f];
    }
  }

  // The explicit normal stress at each cell centre (3.4): mu du_A/dx_A + (lambda - 2/3 mu)
  // div u; the implicit part supplies the other mu du_A/dx_A. Shared out among the threads
  // of the caller's parallel region (sized by the caller; no barrier at its end).
  void normal_stress() {
    const double lambda_eff = m_.gas.bulk_viscosity - 2.0 / 3.0 * mu_;
    double* sigma = m_.normal_stress.data();
#pragma omp for schedule(static) nowait
    for (int k = 0; k < n_[2]; ++k)
      for (int j = 0; j < n_[1]; ++j) {
        const long c0 = cs_[1] * j + cs_[2] * k;
        long fc[3];
        for (int d = 0; d < 3; ++d) fc[d] = fs_[d][1] * j + fs_[d][2] * k;
        const double *u0 = u_[0] + fc[0], *u1 = u_[1] + fc[1], *u2 = u_[2] + fc[2];
        const long s1 = fs_[1][1], s2 = fs_[2][2];
        for (int i = 0; i < n_[0]; ++i) {
          const double d0 = (u0[i + 1] - u0[i]) * inv_h_[0];
          const double d1 = (u1[i + s1] - u1[i]) * inv_h_[1];
          const double d2 = (u2[i + s2] - u2[i]) * inv_h_[2];
          double div = 0;
          div += d0;
          div += d1;
          div += d2;
          const double dudx = A == 0 ? d0 : A == 1 ? d1 : d2;
          sigma[c0 + i] = mu_ * dudx + lambda_eff * div;
        }
      }
  }

  long face_of(int b, const Int3& c) const {
    return c[0] + fs_[b][1] * c[1] + fs_[b][2] * c[2];
  }

  void assemble_row(Row& r, long row) {
    r.j = static_cast<int>(row % fd_[1]);
    r.k = static_cast<int>(row / fd_[1]);
    r.i0 = A == 0 ? 1 : 0;
    r.i1 = n_[0];
    r.f0 = fs_[A][1] * r.j + fs_[A][2] * r.k;
    if (r.i0 >= r.i1) return;
    const FaceKind kind = m_.face_kind[A][r.f0 + r.i0];
    if (!is_unknown(kind)) return;  // a boundary row, done in prescribed_faces
    r.outlet = kind == FaceKind::outlet;
    r.cv = r.outlet ? 0.5 : 1.0;
    r.P = {0, r.j, r.k};
    r.lo = shifted(r.P, A, -1);
    r.hi = r.outlet ? r.lo : r.P;  // the cells on either side (the top cell twice)
    r.clo0 = r.lo[0] + cs_[1] * r.lo[1] + cs_[2] * r.lo[2];
    r.dchi = r.outlet ? 0 : cs_[A];
    for (int b = 0; b < 3; ++b) {
      r.fhb0[b] = face_of(b, r.hi);
      r.flb0[b] = face_of(b, r.lo);
    }
    start(r);
    side_passes<0>(r);
    side_passes<1>(r);
    side_passes<2>(r);
    finish(r);
  }

  template <int B>
  void side_passes(Row& r) {
    if (m_.momentum_side_inert[A][B]) return;
    pass<B, -1>(r);
    pass<B, 1>(r);
  }

  // Inertia, drag, gravity and the old pressure gradient.
  void start(Row& r) {
    const double vol = V_ * r.cv;
    const double* erho = m_.erho_face_old[A].data() + r.f0;
    const double* beta = src_.drag_coefficient[A].data() + r.f0;
    const double* drag = src_.drag_source[A].data() + r.f0;
    const double* ef = m_.eps_face[A].data() + r.f0;
    const double* rho = m_.rho_face[A].data() + r.f0;
    const double* u = u_[A] + r.f0;
    const double* p = m_.s.pressure.data();
    const double gA = m_.opt.gravity[A], p_out = m_.boundaries.outlet_pressure;
    std::fill(rec_ + kRecord * (r.f0 + r.i0), rec_ + kRecord * (r.f0 + r.i1), 0.0);
    for (int i = r.i0; i < r.i1; ++i) {
      const long clo = r.clo0 + i;
      const double inertia = erho[i] * vol / dt_;
      r.ap[i] = inertia + beta[i] * vol;
      r.nb[i] = 0;
      double b = inertia * u[i] + drag[i] * vol + ef[i] * rho[i] * gA * vol;
      const double p_hi = r.outlet ? p_out : p[clo + r.dchi];
      b -= ef[i] * (p_hi - p[clo]) * Aa_;
      r.b[i] = b;
    }
  }

  // The control volume face on side S of axis B: convection (upwind implicit, TVD deferred
  // correction from u^n), diffusion and the explicit shear stress mu du_B/dx_A on it.
  template <int B, int S>
  void pass(Row& r) {
    if (B == A && S > 0 && r.outlet) return;  // above the outlet plane: zero gradient
    constexpr double side = S;
    constexpr int ns = 1 + 2 * B + (S > 0 ? 1 : 0);  // detail::neighbour_slot(B, S)
    constexpr int position = detail::StencilRows::position(B, S);
    const long step = fs_[A][B];  // to the neighbouring face along B
    const double* u = u_[A];
    const double* F = F_[A];
    const ConvectionScheme scheme = m_.opt.convection;
    const double face_area = B == A ? Aa_ : area_[B] * r.cv;
    const double inv_h = inv_h_[B];
    const bool shear = B != A && !r.outlet && mu_ > 0;
    const long add = S > 0 ? fs_[B][B] : 0;
    const double* Fh = F_[B] + r.fhb0[B] + add;
    const double* Fl = F_[B] + r.flb0[B] + add;
    const double* uh = u_[B] + r.fhb0[B] + add;
    const std::uint16_t* bnd = m_.momentum_boundary[A].data();
    const double* ul = u_[B] + r.flb0[B] + add;
    for (int i = r.i0; i < r.i1; ++i) {
      const long f = r.f0 + i, N = f + S * step;
      const long clo = r.clo0 + i, chi = clo + r.dchi;
      const int pb = B == 0 ? i : r.P[B];  // the face's coordinate along B
      const int hb = B == 0 ? i : r.hi[B];
      double G, eps_k;  // mass flux (+B direction) and porosity on the CV face
      bool inside, beyond_cells;
      if constexpr (B == A) {
        G = S > 0 ? (r.outlet ? F[f] : 0.5 * (F[f] + F[N])) : 0.5 * (F[N] + F[f]);
        eps_k = S > 0 ? eps_[chi] : eps_[clo];
        inside = S > 0 ? pb + 1 < fd_[B] : pb > 0;
        beyond_cells = true;
      } else {
        G = 0.5 * (Fh[i] + Fl[i]) * r.cv;
        beyond_cells = S > 0 ? hb + 1 < n_[B] : hb > 0;
        inside = S > 0 ? pb + 1 < fd_[B] : pb > 0;
        const long off = beyond_cells ? S * cs_[B] : 0;  // ghosts copy their neighbour
        eps_k = 0.25 * (eps_[chi] + eps_[clo] + eps_[chi + off] + eps_[clo + off]);
      }
      const double D = eps_k * mu_ * face_area * inv_h;
      const double inflow = std::max(-side * G, 0.0);
      if (inside) {
        const double anb = D + inflow;
        rec_[kRecord * f + position] = -anb;
        r.ap[i] += anb;
        r.nb[i] += anb;
        if (tvd_) {
          // Deferred correction: the TVD face value minus the upwind one.
          const long L = S > 0 ? f : N, R = S > 0 ? N : f;
          const int coord_L = S > 0 ? pb : pb - 1;
          const bool up = G >= 0;
          const bool has_uu = up ? coord_L > 0 : coord_L + 2 < fd_[B];
          if (has_uu) {
            const long U = up ? L : R, Dn = up ? R : L, UU = up ? L - step : R + step;
            const double uU = u[U];
            r.b[i] -= side * G * 0.5 * limited_difference(scheme, uU - u[UU], u[Dn] - uU);
          }
        }
      } else if (B != A) {
        // Tangential velocity beyond a boundary: 0 on no-slip walls and inflow (ghost value
        // -u_P); free-slip, outlet: zero gradient.
        if (bnd[f] & (1u << (ns - 1))) r.ap[i] += 2 * D + inflow;
      }
      if (shear) {
        // Explicit part of the shear stress: mu du_B/dx_A on this CV face (an edge).
        if (!beyond_cells && (bnd[f] & (1u << (5 + ns)))) continue;  // stress-free outlet
        const double dvdx = (uh[i] - ul[i]) * inv_h_[A];
        r.b[i] += side * eps_k * mu_ * dvdx * area_[B];
      }
    }
  }

  // The explicit normal stress, then the row into the matrix.
  void finish(Row& r) {
    const bool normal = !r.outlet && mu_ > 0;
    const double* sigma = m_.normal_stress.data();
    double* ac = m_.a_c[A].data() + r.f0;
    for (int i = r.i0; i < r.i1; ++i) {
      const long f = r.f0 + i, clo = r.clo0 + i, chi = clo + r.dchi;
      double b = r.b[i];
      if (normal) b += (eps_[chi] * sigma[chi] - eps_[clo] * sigma[clo]) * Aa_;
      rec_[kRecord * f + kDiagonal] = r.ap[i];
      rec_[kRecord * f + kRecord - 1] = 1 / r.ap[i];
      ac[i] = r.ap[i] - r.nb[i];
      rhs_[f] = b;
    }
  }

  Impl& m_;
  const GasSources& src_;
  const StaggeredGrid& g_;
  const Int3 n_, fd_;
  std::array<std::array<long, 3>, 3> fs_{};  // fs_[b][d]: stride of b's face array along d
  std::array<long, 3> cs_{};                 // strides of the cell array
  std::array<double, 3> area_{}, inv_h_{};
  std::array<const double*, 3> u_{}, F_{};
  double dt_ = 0, mu_ = 0, V_ = 0, Aa_ = 0;
  bool tvd_ = false;
  static constexpr int kRecord = detail::StencilRows::kRecord;
  static constexpr int kDiagonal = detail::StencilRows::position(0, 0);
  double* rec_ = nullptr;  // the rows' records (momentum_rows[A])
  double* rhs_ = nullptr;
  const double* eps_ = nullptr;
};

}  // namespace

void GasSolver::Impl::classify_momentum_boundaries() {
  for (int a = 0; a < 3; ++a) {
    momentum_boundary[a].assign(grid.faces(a), 0);
    const Int3 fd = grid.face_dims(a);
    for (std::size_t f = 0; f < grid.faces(a); ++f) {
      if (!is_unknown(face_kind[a][f])) continue;
      const Int3 P = grid.face_coords(a, f);
      const Int3 lo = shifted(P, a, -1);
      const Int3 hi = face_kind[a][f] == FaceKind::outlet ? lo : P;
      for (int b = 0; b < 3; ++b) {
        if (b == a) continue;
        for (int side = -1; side <= 1; side += 2) {
          const int s = 2 * b + (side > 0 ? 1 : 0);
          const bool inside = side > 0 ? P[b] + 1 < fd[b] : P[b] > 0;
          const bool beyond_cells = side > 0 ? hi[b] + 1 < grid.n(b) : hi[b] > 0;
          const CellKind k1 = flags.kind(shifted(hi, b, side));
          const CellKind k2 = flags.kind(shifted(lo, b, side));
          if (!inside && (tangential_dirichlet(k1) || tangential_dirichlet(k2)))
            momentum_boundary[a][f] |= std::uint16_t(1u << s);
          if (!beyond_cells && k1 == CellKind::outlet)
            momentum_boundary[a][f] |= std::uint16_t(1u << (6 + s));
        }
      }
    }
  }
  // One cell deep along b between walls: the rows of a have no neighbour along b, and with
  // free-slip walls (no bit 2b, 2b + 1) no ghost term either. The shear term reads u_b on
  // those walls, which stays 0, so it adds only zeros.
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const std::uint16_t bits = std::uint16_t(3u << (2 * b));
      const bool free_slip = std::none_of(momentum_boundary[a].begin(), momentum_boundary[a].end(),
                                          [&](std::uint16_t m) { return (m & bits) != 0; });
      momentum_side_inert[a][b] = b != a && wall_axis[b] && free_slip;
    }
}

void GasSolver::Impl::assemble_momentum(int a, const GasSources& src) {
  if (a == 0) MomentumAssembly<0, Impl>(*this, src).run();
  if (a == 1) MomentumAssembly<1, Impl>(*this, src).run();
  if (a == 2) MomentumAssembly<2, Impl>(*this, src).run();
}

}  // namespace sfb::dpm
