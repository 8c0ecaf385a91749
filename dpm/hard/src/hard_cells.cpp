#include "sfb/dpm/hard_cells.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>
#include <unordered_map>

namespace sfb::dpm {

CellGrid CellGrid::cover(const BoxWalls& box, double min_size, std::size_t particles) {
  CellGrid g;
  const Vec3 extent = box.upper - box.lower;
  double size = std::max(min_size, 1e-6 * std::max({extent.x, extent.y, extent.z}));
  const double max_cells =
      std::max<double>(kMaxCellsPerParticle * static_cast<double>(particles), 4096);
  auto count = [&](double e) { return std::max(1, static_cast<int>(std::min(e / size, 1e6))); };
  for (;;) {
    for (int axis = 0; axis < 3; ++axis) g.n[axis] = count(extent[axis]);
    if (static_cast<double>(g.n[0]) * g.n[1] * g.n[2] <= max_cells) break;
    size *= 1.25;
  }
  g.lower = box.lower;
  for (int axis = 0; axis < 3; ++axis) {
    g.width[axis] = extent[axis] / g.n[axis];  // >= size
    g.inv_width[axis] = g.n[axis] / extent[axis];
  }
  return g;
}

// Clamped before the conversion (which is undefined for NaN and beyond int's range).
int CellGrid::index(Vec3 x, int axis) const {
  const double u = (x[axis] - lower[axis]) * inv_width[axis];
  return u >= 1 ? static_cast<int>(std::min(u, n[axis] - 1.0)) : 0;  // NaN: 0
}

void CellLists::build(const std::vector<Vec3>& x, const CellGrid& grid) {
  const std::size_t n = x.size();
  grid_ = grid;
  place_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int axis = 0; axis < 3; ++axis) place_[i].index[axis] = grid_.index(x[i], axis);
  blocks_.assign((grid_.cells() + 1) * kStride, 0);  // + 1: what around() reads past the last
  overflow_.clear();
  fullest_ = 0;
  around_.assign(27 * kInBlock + 8, -1);
  place_columns();
  for (std::size_t i = 0; i < n; ++i) link(static_cast<std::int32_t>(i));
}

namespace {

// Appends a cell's members to out[count ..]: the block's three slots copied whole, with the
// next block's count after them (one 16-byte copy), and the count advanced by the members; a
// cell of more than three (rare: cells are about a diameter wide) adds the rest from its
// overflow list.
struct Take {
  const std::int32_t* blocks;
  const std::unordered_map<std::int32_t, std::vector<std::int32_t>>* overflow;
  std::int32_t* out;
  std::int32_t count = 0;
  [[gnu::always_inline]] void operator()(const std::int32_t* b) {
    std::memcpy(out + count, b + 1, kStride * sizeof(std::int32_t));
    if (b[0] > kInBlock) [[unlikely]] {
      const auto& more = overflow->at(static_cast<std::int32_t>((b - blocks) / kStride));
      std::copy(more.begin(), more.end(), out + count + kInBlock);
    }
    count += b[0];
  }
};

bool inner(const CellGrid& g, const std::int32_t* index) {
  return index[0] > 0 && index[0] + 1 < g.n[0] && index[1] > 0 && index[1] + 1 < g.n[1] &&
         index[2] > 0 && index[2] + 1 < g.n[2];
}

// The members of the cells (ix - 1 .. ix + 1, iy - 1 .. iy + 1, iz - 1 .. iz + 1) within the
// grid, into take.out.
std::int32_t gather(const CellGrid& g, const std::int32_t* blocks, const std::ptrdiff_t* columns,
                    const std::int32_t* index, Take take) {
  constexpr std::size_t stride = kStride;
  const std::int32_t* centre =
      blocks + static_cast<std::size_t>(g.cell(index[0], index[1], index[2])) * stride;
  if (inner(g, index)) {  // the 9 columns of 3 blocks along z, adjacent in memory
    for (int k = 0; k < 9; ++k) {
      const std::int32_t* b = centre + columns[k];
      take(b);
      take(b + stride);
      take(b + 2 * stride);
    }
    return take.count;
  }
  const int z0 = std::max(index[2] - 1, 0), z1 = std::min(index[2] + 1, g.n[2] - 1);
  for (int cx = std::max(index[0] - 1, 0); cx <= std::min(index[0] + 1, g.n[0] - 1); ++cx)
    for (int cy = std::max(index[1] - 1, 0); cy <= std::min(index[1] + 1, g.n[1] - 1); ++cy) {
      const std::int32_t* b = blocks + static_cast<std::size_t>(g.cell(cx, cy, z0)) * stride;
      for (int cz = z0; cz <= z1; ++cz, b += stride) take(b);
    }
  return take.count;
}

// The members of cell c, then those of the 13 cells after it (see for_each_half_stencil).
std::int32_t half(const CellGrid& g, const std::int32_t* blocks, const std::ptrdiff_t* forward,
                  int c, const std::int32_t* index, Take take) {
  constexpr std::size_t stride = kStride;
  const std::int32_t* centre = blocks + static_cast<std::size_t>(c) * stride;
  take(centre);
  if (inner(g, index)) {
    for (int k = 0; k < 13; ++k) take(centre + forward[k]);
    return take.count;
  }
  for (int o = 14; o < 27; ++o) {  // the offsets after (0, 0, 0), x slowest
    const int jx = index[0] + o / 9 - 1, jy = index[1] + (o / 3) % 3 - 1, jz = index[2] + o % 3 - 1;
    if (jx < g.n[0] && jy >= 0 && jy < g.n[1] && jz >= 0 && jz < g.n[2])
      take(blocks + static_cast<std::size_t>(g.cell(jx, jy, jz)) * stride);
  }
  return take.count;
}

// The members of the cells in the layer beyond `face` of the cell at `index` that are among
// the 27 around it, into take.out.
std::int32_t layer(const CellGrid& g, const std::int32_t* blocks, const std::ptrdiff_t* offsets,
                   const std::int32_t* index, int face, Take take) {
  constexpr std::size_t stride = kStride;
  if (inner(g, index)) {  // the 9 cells at offsets from the cell's block
    const std::int32_t* centre =
        blocks + static_cast<std::size_t>(g.cell(index[0], index[1], index[2])) * stride;
    for (int k = 0; k < 9; ++k) take(centre + offsets[k]);
    return take.count;
  }
  const int axis = face / 2, u = (axis + 1) % 3, w = (axis + 2) % 3;
  int j[3];
  j[axis] = index[axis] + (face % 2 ? 1 : -1);
  if (j[axis] < 0 || j[axis] >= g.n[axis]) return 0;
  for (j[u] = std::max(index[u] - 1, 0); j[u] <= std::min(index[u] + 1, g.n[u] - 1); ++j[u])
    for (j[w] = std::max(index[w] - 1, 0); j[w] <= std::min(index[w] + 1, g.n[w] - 1); ++j[w])
      take(blocks + static_cast<std::size_t>(g.cell(j[0], j[1], j[2])) * stride);
  return take.count;
}

}  // namespace

const std::int32_t* CellLists::entered(std::int32_t i, int face, std::int32_t& count) const {
  const std::int32_t* index = place_[static_cast<std::size_t>(i)].index;
  std::int32_t* out = around_.data();
  count = layer(grid_, blocks_.data(), layers_[face], index, face,
                Take{blocks_.data(), &overflow_, out});
  for (int k = 0; k < 3; ++k) out[count + k] = i;  // the padding
  return out;
}

const std::int32_t* CellLists::around(std::int32_t i, std::int32_t& count) const {
  const std::int32_t* index = place_[static_cast<std::size_t>(i)].index;
  std::int32_t* out = around_.data();
  count = gather(grid_, blocks_.data(), columns_, index, Take{blocks_.data(), &overflow_, out});
  for (int k = 0; k < 3; ++k) out[count + k] = i;  // the padding
  return out;
}

std::int32_t CellLists::half_stencil(int c, std::array<int, 3> index, std::int32_t* out) const {
  return half(grid_, blocks_.data(), forward_, c, index.data(),
              Take{blocks_.data(), &overflow_, out});
}

// The offsets from a cell's block to the first (lowest z) blocks of the 9 columns around it, to
// the 13 blocks after it, and to the 9 blocks of the layer beyond each face.
void CellLists::place_columns() {
  const std::ptrdiff_t step[3] = {static_cast<std::ptrdiff_t>(grid_.n[1]) * grid_.n[2], grid_.n[2],
                                  1};
  for (int face = 0; face < 6; ++face) {
    const int axis = face / 2, u = (axis + 1) % 3, w = (axis + 2) % 3;
    int k = 0;
    for (int du = -1; du <= 1; ++du)
      for (int dw = -1; dw <= 1; ++dw)
        layers_[face][k++] = ((face % 2 ? 1 : -1) * step[axis] + du * step[u] + dw * step[w]) *
                             static_cast<std::ptrdiff_t>(kStride);
  }
  for (int o = 14; o < 27; ++o)
    forward_[o - 14] = (static_cast<std::ptrdiff_t>(o / 9 - 1) * grid_.n[1] * grid_.n[2] +
                        static_cast<std::ptrdiff_t>((o / 3) % 3 - 1) * grid_.n[2] + (o % 3 - 1)) *
                       static_cast<std::ptrdiff_t>(kStride);
  int k = 0;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      columns_[k++] = (static_cast<std::ptrdiff_t>(dx) * grid_.n[1] * grid_.n[2] +
                       static_cast<std::ptrdiff_t>(dy) * grid_.n[2] - 1) *
                      static_cast<std::ptrdiff_t>(kStride);
}

void CellLists::cross(std::int32_t i, int face) {
  unlink(i);
  place_[static_cast<std::size_t>(i)].index[face / 2] += face % 2 ? 1 : -1;
  link(i);
}

void CellLists::move(std::int32_t i, Vec3 x) {
  unlink(i);
  for (int axis = 0; axis < 3; ++axis)
    place_[static_cast<std::size_t>(i)].index[axis] = grid_.index(x, axis);
  link(i);
}

void CellLists::link(std::int32_t i) {
  Place& p = place_[static_cast<std::size_t>(i)];
  const int c = grid_.cell(p.index[0], p.index[1], p.index[2]);
  std::int32_t* b = block(c);
  p.slot = b[0]++;
  if (p.slot < kInBlock) {
    b[1 + p.slot] = i;
    return;
  }
  overflow_[c].push_back(i);  // at p.slot - kInBlock
  if (b[0] > fullest_) {
    fullest_ = b[0];
    around_.assign(27 * static_cast<std::size_t>(fullest_) + 8, -1);
  }
}

// The last member takes i's slot.
void CellLists::unlink(std::int32_t i) {
  const Place& p = place_[static_cast<std::size_t>(i)];
  const int c = grid_.cell(p.index[0], p.index[1], p.index[2]);
  std::int32_t* b = block(c);
  const std::int32_t last_slot = --b[0];
  std::int32_t& last = last_slot < kInBlock ? b[1 + last_slot] : overflow_.at(c).back();
  const std::int32_t moved = last;
  if (p.slot < kInBlock)
    b[1 + p.slot] = moved;
  else
    overflow_.at(c)[static_cast<std::size_t>(p.slot - kInBlock)] = moved;
  place_[static_cast<std::size_t>(moved)].slot = p.slot;
  if (last_slot >= kInBlock) overflow_.at(c).pop_back();
}

std::size_t CellLists::bytes() const {
  std::size_t more = 0;
  for (const auto& [cell, members] : overflow_) more += 32 + members.capacity() * 4;
  return place_.capacity() * sizeof(Place) + (blocks_.capacity() + around_.capacity()) * 4 + more;
}

}  // namespace sfb::dpm
