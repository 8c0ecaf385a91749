#pragma once
// The partner search of the hard-sphere solver (thesis 3.5.1), by cells. The thesis lists the
// partners within r_a + r_max + 2 v_max dt_flow (3.54), which holds while no particle moves
// faster than v_max; a collision can make one faster, and then a collision could be missed. Here
// the box is cut into cells at least as wide as the largest diameter, and a particle's partners
// are the members of the 27 cells around its own: spheres whose cells are farther apart cannot
// touch. Reaching a face of its cell is an event of the search like a collision (whatever the
// speed); the particle then joins the cell beyond and looks for partners in the layer of cells
// that came within reach (the others' are as they were). A particle's cell is the
// one its events put it in, not the one its rounded position falls in, so membership never
// flickers at a face; the cells are made wider than the diameter by a margin far above the
// round-off between the two.
#include <array>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "sfb/dpm/box_walls.hpp"
#include "sfb/dpm/vec3.hpp"

namespace sfb::dpm {

// A grid of cells over the box, at least `min_size` wide, coarser if the box is much larger
// than its particles (at most kMaxCellsPerParticle cells per particle, or 4096 cells, whichever is
// more: narrower cells make a
// dilute gas's predictions cheaper and its crossings more frequent; the choice is measured in
// docs/accuracy-vs-cost.md). Points outside go to the nearest cell.
inline constexpr double kMaxCellsPerParticle = 4;
// A cell's block: its count and three members (most cells of a diameter hold fewer; the rest of
// a fuller one is kept aside), 16 bytes, so the blocks of a gas at phi = 0.3 fit in 0.6 MB.
inline constexpr std::size_t kStride = 4;
inline constexpr std::int32_t kInBlock = 3;
struct CellGrid {
  int n[3] = {1, 1, 1};
  Vec3 lower, width, inv_width;
  static CellGrid cover(const BoxWalls& box, double min_size, std::size_t particles);
  std::size_t cells() const { return static_cast<std::size_t>(n[0]) * n[1] * n[2]; }
  int cell(int ix, int iy, int iz) const { return (ix * n[1] + iy) * n[2] + iz; }
  int index(Vec3 x, int axis) const;  // the cell along `axis` that x falls in
  int cell_of(Vec3 x) const { return cell(index(x, 0), index(x, 1), index(x, 2)); }
};

class CellLists {
 public:
  // The cells of `grid` (CellGrid::cover), particle i in the cell x[i] falls in. Fastest when
  // the particles are sorted by that cell.
  void build(const std::vector<Vec3>& x, const CellGrid& grid);
  const CellGrid& grid() const { return grid_; }
  // Particle i's cell along `axis`.
  int index(std::int32_t i, int axis) const {
    return place_[static_cast<std::size_t>(i)].index[axis];
  }
  // The coordinate of the k-th cell face along `axis` (0: the box's lower edge).
  double face(int axis, int k) const { return grid_.lower[axis] + k * grid_.width[axis]; }
  // The members of the 27 cells around particle i's, i among them: [around(i), + count), then
  // three copies of i (padding for groups of four). Valid until the next call of around(),
  // entered(), for_each_half_stencil(), cross() or move().
  const std::int32_t* around(std::int32_t i, std::int32_t& count) const;
  // After particle i went through `face` into its cell: the members of the cells that came
  // among the 27 around it (the layer of up to 9 on the far side), then three copies of i.
  // Valid as around().
  const std::int32_t* entered(std::int32_t i, int face, std::int32_t& count) const;
  // Each pair once: for every cell with members, visit(list, own, count) with the cell's
  // members first (`own` of them) and then those of the 13 cells after it among the 27 around
  // it (x-major order): list[0 .. count), with room for 4 more entries.
  template <class Visit>
  void for_each_half_stencil(Visit&& visit) const {
    for (int ix = 0; ix < grid_.n[0]; ++ix)
      for (int iy = 0; iy < grid_.n[1]; ++iy)
        for (int iz = 0; iz < grid_.n[2]; ++iz) {
          const int c = grid_.cell(ix, iy, iz);
          const std::int32_t own = blocks_[static_cast<std::size_t>(c) * kStride];
          if (own == 0) continue;
          std::int32_t* list = around_.data();
          visit(list, own, half_stencil(c, {ix, iy, iz}, list));
        }
  }
  // Particle i goes through face 2 axis + up of its cell into the cell beyond.
  void cross(std::int32_t i, int face);
  // Particle i, put at x by someone else, joins the cell x falls in.
  void move(std::int32_t i, Vec3 x);
  std::size_t bytes() const;

 private:
  std::int32_t* block(int cell) {
    return blocks_.data() + static_cast<std::size_t>(cell) * kStride;
  }
  void link(std::int32_t i);
  void unlink(std::int32_t i);
  void place_columns();
  std::int32_t half_stencil(int c, std::array<int, 3> index, std::int32_t* out) const;

  CellGrid grid_;
  struct Place {
    std::int32_t index[3];  // the cell along x, y, z
    std::int32_t slot;      // in the cell's block
  };
  std::vector<Place> place_;
  // Cell c's block: blocks_[c kStride] = members m, then the first kInBlock members; members
  // kInBlock .. m - 1 in overflow_[c]. One block more at the end, read (not used) by the
  // whole-block copies of the last cell.
  std::vector<std::int32_t> blocks_;
  std::unordered_map<std::int32_t, std::vector<std::int32_t>> overflow_;
  std::int32_t fullest_ = 0;                  // the most members a cell has had (sizes around_)
  std::ptrdiff_t columns_[9] = {};            // see place_columns()
  std::ptrdiff_t forward_[13] = {};           // the same for the 13 cells after a cell
  std::ptrdiff_t layers_[6][9] = {};          // and for the layer beyond each face
  mutable std::vector<std::int32_t> around_;  // scratch of around()
};

}  // namespace sfb::dpm
