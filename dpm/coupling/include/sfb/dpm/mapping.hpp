#pragma once
// Mapping between particles and the Eulerian grid (thesis 3.4): one kernel interface for the
// porosity (3.45, 3.48), for interpolating gas quantities to a particle (3.49) and for
// distributing the reaction force to the staggered velocity nodes (3.5).
//
// A kernel spreads a particle over a 1-D profile per axis (a tensor product): the thesis's
// porous cube is a top hat of width a·d_p (3.46); Hoomans' volume weighting is the top hat of
// the sphere's equal-volume cube (a = (pi/6)^(1/3), only for cells no smaller than a particle,
// so a particle touches at most 2 cells per direction); the smooth kernel is a tent with the
// cube's second moment (half-width a·d_p/sqrt(2)), whose weights change smoothly as the
// particle crosses a cell face. Folding at walls (Fig. 3.4) is the method of images: the part
// of a profile beyond a wall is mirrored back, so the weights over the nodes always sum to one,
// whatever the cell size, and the order of folding at a corner does not matter.
#include <algorithm>
#include <array>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "sfb/core/named_choice.hpp"
#include "sfb/dpm/vec3.hpp"

namespace sfb::dpm {

// The gas grid's geometry: nx × ny × nz cells of `spacing` from `origin` (the box's corner).
struct GridGeometry {
  Vec3 origin, spacing;
  std::array<int, 3> cells{1, 1, 1};
  double cell_volume() const { return spacing.x * spacing.y * spacing.z; }
  double length(int axis) const { return spacing[axis] * cells[static_cast<std::size_t>(axis)]; }
};

// Where the values live: cell centres, or the faces normal to x, y or z (the MAC grid's
// velocity nodes). Face lattices hold the interior faces only (1 .. n-1 along their axis): the
// boundary faces carry boundary values, so the half-cells next to a wall are given to the
// first interior face and no force is lost there.
enum class Lattice { kCells, kFacesX, kFacesY, kFacesZ };

struct KernelSpec {
  enum class Shape { kCube, kHoomans, kSmooth } shape = Shape::kCube;
  double cube_ratio = 5;  // a of eq. 3.46 (cube and smooth)
};
// Every kernel a scene can name ([coupling] kernel), registered in mapping.cpp.
const NamedChoice<KernelSpec::Shape>& kernel_shapes();
KernelSpec parse_kernel(const std::string& name, double cube_ratio);  // InputError at "kernel"

// Weights of one particle on the nodes of one lattice: node indices (x fastest) and weights
// summing to 1.
struct Stencil {
  std::vector<int> node;
  std::vector<double> weight;
};

// Fewer particles than this are mapped on one thread: below it OpenMP's start-up and
// barriers (seven parallel regions a flow step) cost more than they save. Measured on this
// 2-core machine: scenes/small_spout.toml (600 beads) maps in 0.95 s on one thread and 1.07 s
// on two; the demo's 3,000 beads in 3.8 s on one and 2.2-3.6 s on two (0.4 s simulated).
inline constexpr std::size_t kParallelParticles = 2048;

// The stencils of many particles on all four lattices, kept as each particle's 1-D kernel
// weights per axis for cells and for faces: the stencil on a lattice is their tensor product
// (faces along the lattice's own axis, cells along the others), formed when used — the same
// products in the same order as Mapping::stencil, at a fraction of the memory traffic.
// Computed once per flow step and used for every quantity mapped with it.
class ParticleStencils {
 public:
  std::size_t size() const { return first_.size() / 6; }
  // sum_j w_j field_j over particle p's stencil on lattice l (3.49).
  double interpolate(Lattice l, const std::vector<double>& field, std::size_t p) const {
    return interpolate<1>(l, {field.data()}, p)[0];
  }
  // The same for K fields at once (one pass over the stencil), each sum in the same order.
  template <std::size_t K>
  std::array<double, K> interpolate(Lattice l, const std::array<const double*, K>& fields,
                                    std::size_t p) const {
    std::array<double, K> v{};
    for_each(l, p, [&](std::size_t node, double w) {
      for (std::size_t k = 0; k < K; ++k) v[k] += w * fields[k][node];
    });
    return v;
  }
  // field_j += w_j value (3.5).
  void distribute(Lattice l, std::vector<double>& field, std::size_t p, double value) const {
    for_each(l, p, [&](std::size_t node, double w) { field[node] += w * value; });
  }
  // distribute() of every particle p in order, K fields at once, interleaved node by node:
  // field[K j + k] += w_j values[K p + k] (3.5, 3.48; a node's K values loaded and stored
  // together). On several threads each thread adds only into its own range of the lattice's
  // z-planes (an equal share of the particles), so every node still sums its particles in
  // particle order: the same bits on any number of threads. K = 1 or 2.
  template <std::size_t K>
  void distribute_all(Lattice l, double* field, const std::vector<double>& values) const;

 private:
  friend class Mapping;
  // f(node, w) over particle p's stencil on lattice l, in its planes z_begin <= z < z_end.
  template <class F>
  void for_each(Lattice l, std::size_t p, F f, int z_begin = 0,
                int z_end = std::numeric_limits<int>::max()) const {
    const int li = static_cast<int>(l);
    std::size_t row[3];
    for (int a = 0; a < 3; ++a)
      row[a] = 6 * p + 2 * static_cast<std::size_t>(a) + (li - 1 == a ? 1 : 0);
    const double* wx = weight_.data() + row[0] * static_cast<std::size_t>(slot_);
    const double* wy = weight_.data() + row[1] * static_cast<std::size_t>(slot_);
    const double* wz = weight_.data() + row[2] * static_cast<std::size_t>(slot_);
    const int x0 = first_[row[0]], y0 = first_[row[1]], z0 = first_[row[2]];
    const int nx = count_[row[0]], ny = count_[row[1]], nz = count_[row[2]];
    const std::array<int, 3>& n = dims_[static_cast<std::size_t>(li)];
    for (int k = std::max(0, z_begin - z0); k < nz && z0 + k < z_end; ++k)
      for (int j = 0; j < ny; ++j) {
        const double w_y = wy[j];
        const auto base = static_cast<std::size_t>(((z0 + k) * n[1] + y0 + j) * n[0] + x0);
        for (int i = 0; i < nx; ++i) f(base + static_cast<std::size_t>(i), wx[i] * w_y * wz[k]);
      }
  }
  // The first node plane of particle p's stencil along z on lattice l, and one past its last.
  std::pair<int, int> planes(Lattice l, std::size_t p) const {
    const std::size_t r = 6 * p + 4 + (l == Lattice::kFacesZ ? 1 : 0);
    return {first_[r], first_[r] + count_[r]};
  }
  std::array<std::array<int, 3>, 4> dims_{};  // node counts of each lattice
  // Particle p's weights along axis a for cells (k = 0) or faces (k = 1) form row
  // r = 6p + 2a + k: count_[r] weights, stored from weight_[r slot_] on, for the consecutive
  // nodes from first_[r] on.
  int slot_ = 0;
  std::vector<int> first_, count_;
  std::vector<double> weight_;
  mutable std::vector<int> plane_bounds_;  // scratch of distribute_all(): one call at a time
};

class Mapping {
 public:
  // InputError if Hoomans' method is asked for cells smaller than a particle.
  Mapping(const KernelSpec& kernel, const GridGeometry& grid, double max_diameter);

  // Node count of a lattice and the linear index of node (i, j, k) in it.
  std::array<int, 3> nodes(Lattice l) const;
  void stencil(Vec3 x, double d_p, Lattice l, Stencil& out) const;
  // Every particle's stencils on all four lattices (cells, faces x, y, z).
  void stencils(const std::vector<Vec3>& x, const std::vector<double>& d_p,
                ParticleStencils& out) const;

  // eps_f per cell: 1 - sum_i w_ij V_i / V_cell (3.45, 3.48).
  std::vector<double> porosity(const std::vector<Vec3>& x, const std::vector<double>& d) const;
  // sum_j w_j phi_j over the particle's stencil on lattice l (3.49).
  double interpolate(const std::vector<double>& field, Vec3 x, double d_p, Lattice l) const;
  // field_j += w_j value for every node of the stencil: the reaction force of (3.5).
  void distribute(std::vector<double>& field, Vec3 x, double d_p, Lattice l, double value) const;

  const GridGeometry& grid() const { return grid_; }
  const KernelSpec& kernel() const { return kernel_; }

 private:
  template <class F>
  void with_profile(F&& f) const;
  // The 1-D weights along `axis` of a particle of diameter d_p at x on the cells (or the
  // interior faces), cdf(t, r) the profile's: emit(node, w) for each w > 0, nodes ascending.
  template <class Cdf, class Emit>
  void profile_weights(Cdf cdf, int axis, double x, double d_p, bool faces, Emit&& emit) const;
  void weights_1d(int axis, double x, double d_p, bool faces,
                  std::vector<std::pair<int, double>>& out) const;
  int slot_width(double d_max) const;
  KernelSpec kernel_;
  GridGeometry grid_;
};

}  // namespace sfb::dpm
