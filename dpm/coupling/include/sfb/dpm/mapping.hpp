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
#include <array>
#include <string>
#include <vector>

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
KernelSpec parse_kernel(const std::string& name,
                        double cube_ratio);  // "cube" | "hoomans" | "smooth"

// Weights of one particle on the nodes of one lattice: node indices (x fastest) and weights
// summing to 1.
struct Stencil {
  std::vector<int> node;
  std::vector<double> weight;
};

// Fewer particles than this are mapped on one thread: below it OpenMP's start-up and
// barriers cost more than they save.
inline constexpr std::size_t kParallelParticles = 4096;

// The stencils of many particles on one lattice, one after the other: particle p's nodes and
// weights are node[start[p] .. start[p+1]) and weight[...]. Computed once per flow step and
// used for every quantity mapped with it.
struct StencilSet {
  std::vector<std::size_t> start;
  std::vector<int> node;
  std::vector<double> weight;
  std::size_t size() const { return start.empty() ? 0 : start.size() - 1; }
  double interpolate(const std::vector<double>& field, std::size_t p) const {
    double v = 0;
    for (std::size_t q = start[p]; q < start[p + 1]; ++q)
      v += weight[q] * field[static_cast<std::size_t>(node[q])];
    return v;
  }
  void distribute(std::vector<double>& field, std::size_t p, double value) const {
    for (std::size_t q = start[p]; q < start[p + 1]; ++q)
      field[static_cast<std::size_t>(node[q])] += weight[q] * value;
  }
};

class Mapping {
 public:
  // InputError if Hoomans' method is asked for cells smaller than a particle.
  Mapping(const KernelSpec& kernel, const GridGeometry& grid, double max_diameter);

  // Node count of a lattice and the linear index of node (i, j, k) in it.
  std::array<int, 3> nodes(Lattice l) const;
  void stencil(Vec3 x, double d_p, Lattice l, Stencil& out) const;
  // Every particle's stencil on all four lattices (cells, faces x, y, z; index = Lattice).
  // Keeps work buffers between calls: not for concurrent use from several threads.
  void stencils(const std::vector<Vec3>& x, const std::vector<double>& d_p,
                std::array<StencilSet, 4>& out) const;

  // eps_f per cell: 1 - sum_i w_ij V_i / V_cell (3.45, 3.48).
  std::vector<double> porosity(const std::vector<Vec3>& x, const std::vector<double>& d) const;
  // sum_j w_j phi_j over the particle's stencil on lattice l (3.49).
  double interpolate(const std::vector<double>& field, Vec3 x, double d_p, Lattice l) const;
  // field_j += w_j value for every node of the stencil: the reaction force of (3.5).
  void distribute(std::vector<double>& field, Vec3 x, double d_p, Lattice l, double value) const;

  const GridGeometry& grid() const { return grid_; }
  const KernelSpec& kernel() const { return kernel_; }

 private:
  void weights_1d(int axis, double x, double d_p, bool faces,
                  std::vector<std::pair<int, double>>& out) const;
  KernelSpec kernel_;
  GridGeometry grid_;
  mutable std::vector<std::array<StencilSet, 4>> blocks_;  // per thread, for stencils()
};

}  // namespace sfb::dpm
