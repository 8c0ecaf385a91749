#include "sfb/dpm/mapping.hpp"

#ifdef _OPENMP
#include <omp.h>
#else
inline int omp_get_num_threads() {
  return 1;
}
inline int omp_get_thread_num() {
  return 0;
}
#endif

#include <algorithm>
#include <cmath>
#include <cstring>

#include "sfb/core/error.hpp"

namespace sfb::dpm {
namespace {

using Pair = double __attribute__((vector_size(16)));

// Cumulative distribution of the 1-D profile at offset t from its centre (half-width r).
double top_hat_cdf(double t, double r) {
  return std::clamp((t + r) / (2 * r), 0.0, 1.0);
}
double tent_cdf(double t, double r) {
  if (t <= -r) return 0;
  if (t >= r) return 1;
  return t <= 0 ? (t + r) * (t + r) / (2 * r * r) : 1 - (r - t) * (r - t) / (2 * r * r);
}

// The profile's half-width for a particle of diameter d.
double half_width(const KernelSpec& k, double d) {
  switch (k.shape) {
    case KernelSpec::Shape::kHoomans:
      return 0.5 * std::cbrt(M_PI / 6) * d;  // equal volume
    case KernelSpec::Shape::kCube:
      return 0.5 * k.cube_ratio * d;  // (3.46)
    case KernelSpec::Shape::kSmooth:
      return k.cube_ratio * d / std::sqrt(2.0);  // cube's variance
  }
  return 0;
}

// The nodes a profile on [lo, hi] covers, with their bounds [u, v]: cells [i h, (i + 1) h],
// or interior faces 1..n-1 at i h, the first and last with the half-cells at the walls; f(node,
// u, v) in ascending order.
template <class F>
inline void for_nodes(double lo, double hi, double h, int n, double len, bool faces, F&& f) {
  const int first = faces ? std::clamp(static_cast<int>(std::floor(lo / h + 0.5)), 1, n - 1)
                          : std::clamp(static_cast<int>(std::floor(lo / h)), 0, n - 1);
  const int last = faces ? std::clamp(static_cast<int>(std::floor(hi / h + 0.5)), 1, n - 1)
                         : std::clamp(static_cast<int>(std::floor(hi / h)), 0, n - 1);
  for (int i = first; i <= last; ++i) {
    if (faces)
      f(i - 1, i == 1 ? 0.0 : (i - 0.5) * h, i == n - 1 ? len : (i + 0.5) * h);
    else
      f(i, i * h, (i + 1) * h);
  }
}

// The weights of a profile of half-width r centred at xc in [0, len], folded back into the box
// by images (centres 2kL + xc and 2kL - xc whose support reaches into it). Every value is a
// parameter or a local, so that it stays in a register: a value written to memory as one double
// and read back with its neighbour as a pair stalls the load, once per bound.
template <class Cdf, class Emit>
void folded_weights(Cdf cdf, double xc, double r, double h, int n, double len, bool faces,
                    Emit& emit) {
  // Away from the walls the particle is its only image; a profile narrower than the box needs
  // at most its mirror in the nearer wall; a wider one, every image that reaches in.
  double centres[3];
  int images = 0;
  if (xc - r >= 0 && xc + r <= len) {
    centres[images++] = xc;
  } else if (r < len) {
    centres[images++] = xc;
    if (xc - r < 0) centres[images++] = -xc;
    if (xc + r > len) centres[images++] = 2 * len - xc;
  }
  // A node's upper bound is the next node's lower one (the same bits: integers and halves times
  // h), so the images' cdf there is kept for it: one cdf per bound, not two.
  double upper[3] = {}, upper_at = NAN;
  const double lo = std::max(0.0, xc - r), hi = std::min(len, xc + r);
  if (images == 1) {  // the common case, in registers
    // Each node's lower bound is the upper bound of the node before (upper_at below).
    double up = 0;
    bool first = true;
    const double c = centres[0];
    for_nodes(lo, hi, h, n, len, faces, [&](int node, double u, double v) {
      const double lower = first ? cdf(u - c, r) : up;
      first = false;
      up = cdf(v - c, r);
      const double w = 0.0 + (up - lower);
      if (w > 0) emit(node, w);
    });
    return;
  }
  const int kmin = images ? 0 : static_cast<int>(std::floor((-r - xc) / (2 * len))) - 1;
  const int kmax = images ? -1 : static_cast<int>(std::ceil((len + r + xc) / (2 * len))) + 1;
  for_nodes(lo, hi, h, n, len, faces, [&](int node, double u, double v) {
    double m = 0;
    for (int k = 0; k < images; ++k) {
      const double lower = u == upper_at ? upper[k] : cdf(u - centres[k], r);
      upper[k] = cdf(v - centres[k], r);
      m += upper[k] - lower;
    }
    upper_at = v;
    for (int k = kmin; k <= kmax; ++k) {  // no image kept above: every one that reaches in
      for (const double c : {2 * k * len + xc, 2 * k * len - xc}) {
        if (c + r <= 0 || c - r >= len) continue;
        m += cdf(v - c, r) - cdf(u - c, r);
      }
    }
    if (m > 0) emit(node, m);
  });
}

}  // namespace

const NamedChoice<KernelSpec::Shape>& kernel_shapes() {
  static const NamedChoice<KernelSpec::Shape> shapes(
      "mapping kernel", {
                            {"cube", KernelSpec::Shape::kCube, "top hat a d_p wide (thesis 3.46)"},
                            {"hoomans", KernelSpec::Shape::kHoomans,
                             "top hat of the sphere's equal-volume cube (Hoomans)"},
                            {"smooth", KernelSpec::Shape::kSmooth,
                             "tent of half-width a d_p / sqrt 2 (the cube's variance)"},
                        });
  return shapes;
}

KernelSpec parse_kernel(const std::string& name, double cube_ratio) {
  KernelSpec k;
  k.cube_ratio = cube_ratio;
  k.shape = kernel_shapes().parse(name, "kernel");
  return k;
}

Mapping::Mapping(const KernelSpec& kernel, const GridGeometry& grid, double max_diameter)
    : kernel_(kernel), grid_(grid) {
  if (kernel_.shape == KernelSpec::Shape::kHoomans) {
    for (int a = 0; a < 3; ++a) {
      if (grid_.cells[static_cast<std::size_t>(a)] > 1 && grid_.spacing[a] < max_diameter)
        throw InputError(
            "", "kernel",
            "Hoomans' volume weighting needs cells no smaller than a particle (a particle "
            "in at most 2 cells per direction); use kernel = \"cube\" or \"smooth\"");
    }
  }
}

std::array<int, 3> Mapping::nodes(Lattice l) const {
  std::array<int, 3> n = grid_.cells;
  if (l != Lattice::kCells) n[static_cast<std::size_t>(static_cast<int>(l) - 1)] -= 1;
  return n;
}

// Calls f with the kernel's 1-D cumulative profile cdf(t, r): one instantiation per shape, so
// the profile is inlined where the weights are formed.
template <class F>
void Mapping::with_profile(F&& f) const {
  if (kernel_.shape == KernelSpec::Shape::kSmooth)
    f([](double t, double r) { return tent_cdf(t, r); });
  else
    f([](double t, double r) { return top_hat_cdf(t, r); });
}

template <class Cdf, class Emit>
void Mapping::profile_weights(Cdf cdf_of, int axis, double x, double d_p, bool faces,
                              Emit&& emit) const {
  const int n = grid_.cells[static_cast<std::size_t>(axis)];
  if (faces && n < 2) return;  // no interior faces along this axis: nothing to carry the value
  const double h = grid_.spacing[axis];
  folded_weights(cdf_of, x - grid_.origin[axis], half_width(kernel_, d_p), h, n, n * h, faces,
                 emit);
}

void Mapping::weights_1d(int axis, double x, double d_p, bool faces,
                         std::vector<std::pair<int, double>>& out) const {
  out.clear();
  with_profile([&](auto cdf) {
    profile_weights(cdf, axis, x, d_p, faces, [&](int i, double w) { out.emplace_back(i, w); });
  });
}

void Mapping::stencil(Vec3 x, double d_p, Lattice l, Stencil& out) const {
  out.node.clear();
  out.weight.clear();
  const std::array<int, 3> n = nodes(l);
  thread_local std::vector<std::pair<int, double>> w[3];  // reused: no allocation per call
  for (int a = 0; a < 3; ++a)
    weights_1d(a, x[a], d_p, l != Lattice::kCells && static_cast<int>(l) - 1 == a, w[a]);
  for (const auto& [k, wz] : w[2])
    for (const auto& [j, wy] : w[1])
      for (const auto& [i, wx] : w[0]) {
        out.node.push_back((k * n[1] + j) * n[0] + i);
        out.weight.push_back(wx * wy * wz);
      }
}

// The most 1-D weights a particle of diameter up to d_max has along any axis: its support
// [x - r, x + r] clipped to the box meets at most floor(2r/h) + 2 cells (or interior faces; a
// margin for the round-off of x/h), and never more than the axis has.
int Mapping::slot_width(double d_max) const {
  const double r = half_width(kernel_, d_max);
  int slot = 1;
  for (int a = 0; a < 3; ++a) {
    const int n = grid_.cells[static_cast<std::size_t>(a)];
    slot =
        std::max(slot, std::min(n, static_cast<int>(2 * r / grid_.spacing[a] * (1 + 1e-12)) + 2));
  }
  return slot;
}

void Mapping::stencils(const std::vector<Vec3>& x, const std::vector<double>& d_p,
                       ParticleStencils& out) const {
  // Every row has a slot of the same size, so each particle's rows are written in place, on any
  // thread: the result does not depend on the thread count.
  const std::size_t np = x.size();
  for (int l = 0; l < 4; ++l)
    out.dims_[static_cast<std::size_t>(l)] = nodes(static_cast<Lattice>(l));
  double d_max = 0;
  for (const double d : d_p) d_max = std::max(d_max, d);
  const int slot = slot_width(d_max);
  out.slot_ = slot;
  out.first_.resize(6 * np);
  out.count_.resize(6 * np);
  out.weight_.resize(6 * np * static_cast<std::size_t>(slot));
  bool overflow = false;
  with_profile([&](auto cdf) {
    const auto n = static_cast<long>(np);
#pragma omp parallel for schedule(static) reduction(|| : overflow) if (np >= kParallelParticles)
    for (long k = 0; k < n; ++k) {
      const auto p = static_cast<std::size_t>(k);
      for (int a = 0; a < 3; ++a)
        for (const int faces : {0, 1}) {
          const std::size_t row = 6 * p + 2 * static_cast<std::size_t>(a) + faces;
          double* w = out.weight_.data() + row * static_cast<std::size_t>(slot);
          int first = -1, count = 0;
          // The nodes come in ascending order, and next to each other: a gap (none of the
          // kernels leaves one) would get zero weights, which add nothing.
          profile_weights(cdf, a, x[p][a], d_p[p], faces == 1, [&](int i, double wi) {
            if (first < 0) first = i;
            for (; first + count < i && count < slot; ++count) w[count] = 0;
            if (count < slot)
              w[count++] = wi;
            else
              overflow = true;
          });
          out.first_[row] = std::max(first, 0);
          out.count_[row] = count;
        }
    }
  });
  if (overflow) throw RuntimeError("mapping: a particle's stencil is wider than its slot");
}

template <std::size_t K>
void ParticleStencils::distribute_all(Lattice l, double* field,
                                      const std::vector<double>& values) const {
  const std::size_t np = size();
  std::vector<int>& bounds = plane_bounds_;
#pragma omp parallel if (np >= kParallelParticles)
  {
    const int threads = omp_get_num_threads(), t = omp_get_thread_num();
#pragma omp single
    {
      // Thread t's planes: from bounds[t] to bounds[t + 1], cut where the count of particles
      // by their first plane passes t / threads of them (one thread takes them all, uncounted).
      const int planes = dims_[static_cast<std::size_t>(l)][2];
      bounds.assign(static_cast<std::size_t>(threads) + 1, planes);
      bounds[0] = 0;
      if (threads > 1) {
        std::vector<std::size_t> below(static_cast<std::size_t>(planes) + 1, 0);
        for (std::size_t p = 0; p < np; ++p)
          ++below[static_cast<std::size_t>(this->planes(l, p).first) + 1];
        for (int z = 0; z < planes; ++z) below[z + 1] += below[z];
        for (int u = 1, z = 0; u < threads; ++u) {
          while (z < planes && below[z] * threads < np * u) ++z;
          bounds[u] = z;
        }
      }
    }
    const int z0 = bounds[t], z1 = bounds[t + 1];
    for (std::size_t p = 0; p < np; ++p) {
      const auto [first, end] = planes(l, p);
      if (end <= z0 || first >= z1) continue;
      const double* v = values.data() + K * p;
      if constexpr (K == 2) {
        // A node's pair in one 16-byte load and store: w v_0 and w v_1 are the scalar products
        // (no contraction), so the bits are those of adding them one by one.
        const Pair vp = {v[0], v[1]};
        for_each(
            l, p,
            [&](std::size_t node, double w) {
              Pair f;
              std::memcpy(&f, field + 2 * node, sizeof f);
              f += w * vp;
              std::memcpy(field + 2 * node, &f, sizeof f);
            },
            z0, z1);
      } else {
        for_each(
            l, p, [&](std::size_t node, double w) { field[node] += w * v[0]; }, z0, z1);
      }
    }
  }
}
template void ParticleStencils::distribute_all<1>(Lattice, double*,
                                                  const std::vector<double>&) const;
template void ParticleStencils::distribute_all<2>(Lattice, double*,
                                                  const std::vector<double>&) const;

std::vector<double> Mapping::porosity(const std::vector<Vec3>& x,
                                      const std::vector<double>& d) const {
  const std::array<int, 3> n = grid_.cells;
  std::vector<double> solid(static_cast<std::size_t>(n[0]) * n[1] * n[2], 0.0);
  thread_local Stencil s;
  for (std::size_t p = 0; p < x.size(); ++p) {
    const double volume = M_PI / 6 * d[p] * d[p] * d[p];
    stencil(x[p], d[p], Lattice::kCells, s);
    for (std::size_t q = 0; q < s.node.size(); ++q)
      solid[static_cast<std::size_t>(s.node[q])] += s.weight[q] * volume;
  }
  const double v_cell = grid_.cell_volume();
  for (double& e : solid) e = 1 - e / v_cell;
  return solid;
}

double Mapping::interpolate(const std::vector<double>& field, Vec3 x, double d_p, Lattice l) const {
  thread_local Stencil s;
  stencil(x, d_p, l, s);
  double v = 0;
  for (std::size_t q = 0; q < s.node.size(); ++q)
    v += s.weight[q] * field[static_cast<std::size_t>(s.node[q])];
  return v;
}

void Mapping::distribute(std::vector<double>& field, Vec3 x, double d_p, Lattice l,
                         double value) const {
  thread_local Stencil s;
  stencil(x, d_p, l, s);
  for (std::size_t q = 0; q < s.node.size(); ++q)
    field[static_cast<std::size_t>(s.node[q])] += s.weight[q] * value;
}

}  // namespace sfb::dpm
