#include "sfb/dpm/hard_neighborhoods.hpp"

#include <algorithm>
#include <cmath>

namespace sfb::dpm {

CellGrid CellGrid::cover(const BoxWalls& box, double min_size, std::size_t particles) {
  CellGrid g;
  const Vec3 extent = box.upper - box.lower;
  double size = std::max(min_size, 1e-6 * std::max({extent.x, extent.y, extent.z}));
  const double max_cells = std::max<double>(2.0 * static_cast<double>(particles), 4096);
  auto count = [&](double e) { return std::max(1, static_cast<int>(std::min(e / size, 1e6))); };
  for (;;) {
    g.nx = count(extent.x);
    g.ny = count(extent.y);
    g.nz = count(extent.z);
    if (static_cast<double>(g.nx) * g.ny * g.nz <= max_cells) break;
    size *= 1.25;
  }
  g.lower = box.lower;
  g.inv_cell = {g.nx / extent.x, g.ny / extent.y, g.nz / extent.z};
  return g;
}

int CellGrid::cell_of(Vec3 x) const {
  const int ix = std::clamp(static_cast<int>((x.x - lower.x) * inv_cell.x), 0, nx - 1);
  const int iy = std::clamp(static_cast<int>((x.y - lower.y) * inv_cell.y), 0, ny - 1);
  const int iz = std::clamp(static_cast<int>((x.z - lower.z) * inv_cell.z), 0, nz - 1);
  return (ix * ny + iy) * nz + iz;
}

void Neighborhoods::build(const std::vector<Vec3>& x, const std::vector<double>& r,
                          const BoxWalls& box, double skin) {
  const std::size_t n = x.size();
  skin_ = skin;
  ball_.resize(n);
  for (std::size_t i = 0; i < n; ++i) ball_[i] = {x[i], r[i]};
  const double r_max = n ? *std::max_element(r.begin(), r.end()) : 0;
  reach_max_ = 2 * r_max + skin;
  grid_ = CellGrid::cover(box, reach_max_, n);  // partners lie in the 27 cells around one's own
  cell_.assign(n, 0);
  at_.assign(n, 0);
  mark_.assign(n, 0);
  // The particles by cell (counting sort; the identity if they are sorted already).
  const std::size_t cells = grid_.cells();
  std::vector<std::int32_t> start(cells + 1, 0), order(n);
  for (std::size_t i = 0; i < n; ++i) {
    cell_[i] = grid_.cell_of(x[i]);
    ++start[static_cast<std::size_t>(cell_[i]) + 1];
  }
  std::int32_t fullest = 0;
  for (std::size_t c = 0; c < cells; ++c) {
    fullest = std::max(fullest, start[c + 1]);
    start[c + 1] += start[c];
  }
  std::vector<std::int32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    order[static_cast<std::size_t>(fill[static_cast<std::size_t>(cell_[i])]++)] =
        static_cast<std::int32_t>(i);
  cell_cap_ = static_cast<std::size_t>(fullest) + 2;
  members_.assign(cells * cell_cap_, -1);
  cell_count_.assign(cells, 0);
  for (std::size_t i = 0; i < n; ++i) link(static_cast<std::int32_t>(i), cell_[i]);

  // Each pair once: within a cell the later members, then the 13 cells of the forward half of
  // the stencil, reading the centres cell by cell.
  count_.assign(n, 0);
  nb_.assign(n * cap_, -1);
  const int nx = grid_.nx, ny = grid_.ny, nz = grid_.nz;
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < ny; ++iy)
      for (int iz = 0; iz < nz; ++iz) {
        const auto c = static_cast<std::size_t>((ix * ny + iy) * nz + iz);
        for (int k = 0; k < 14; ++k) {
          // k = 0: the cell itself; then the 13 offsets after (0, 0, 0) in x-major order.
          const int o = 13 + k;
          const int jx = ix + o / 9 - 1, jy = iy + (o / 3) % 3 - 1, jz = iz + o % 3 - 1;
          if (jx >= nx || jy < 0 || jy >= ny || jz < 0 || jz >= nz) continue;
          const auto d = static_cast<std::size_t>((jx * ny + jy) * nz + jz);
          for (std::int32_t a = start[c]; a < start[c + 1]; ++a) {
            const std::int32_t ia = order[static_cast<std::size_t>(a)];
            const Ball ba = ball_[static_cast<std::size_t>(ia)];
            const double ra = ba.r + skin_;
            for (std::int32_t b = k == 0 ? a + 1 : start[d]; b < start[d + 1]; ++b) {
              const std::int32_t ib = order[static_cast<std::size_t>(b)];
              const Ball& bb = ball_[static_cast<std::size_t>(ib)];
              const double reach = ra + bb.r;
              if (norm2(bb.c - ba.c) >= reach * reach) continue;
              add(ia, ib);
              add(ib, ia);
            }
          }
        }
      }
}

void Neighborhoods::link(std::int32_t i, int cell) {
  const auto c = static_cast<std::size_t>(cell);
  if (static_cast<std::size_t>(cell_count_[c]) == cell_cap_) grow_cells();
  const auto ui = static_cast<std::size_t>(i);
  cell_[ui] = cell;
  at_[ui] = cell_count_[c]++;
  cell_begin(cell)[at_[ui]] = i;
}

void Neighborhoods::unlink(std::int32_t i) {
  const auto ui = static_cast<std::size_t>(i);
  std::int32_t* m = cell_begin(cell_[ui]);
  const std::int32_t last = --cell_count_[static_cast<std::size_t>(cell_[ui])];
  m[at_[ui]] = m[last];
  at_[static_cast<std::size_t>(m[at_[ui]])] = at_[ui];
}

void Neighborhoods::grow_cells() {
  const std::size_t cap = 2 * cell_cap_;
  std::vector<std::int32_t> m(grid_.cells() * cap, -1);
  for (std::size_t c = 0; c < grid_.cells(); ++c)
    std::copy_n(members_.data() + c * cell_cap_, cell_count_[c], m.data() + c * cap);
  members_.swap(m);
  cell_cap_ = cap;
}

void Neighborhoods::add(std::int32_t i, std::int32_t j) {
  const auto ui = static_cast<std::size_t>(i);
  if (static_cast<std::size_t>(count_[ui]) == cap_) grow();
  nb_[ui * cap_ + static_cast<std::size_t>(count_[ui]++)] = j;
}

void Neighborhoods::remove(std::int32_t i, std::int32_t j) {
  const auto ui = static_cast<std::size_t>(i);
  std::int32_t* row = nb_.data() + ui * cap_;
  const std::int32_t last = --count_[ui];
  for (std::int32_t k = 0; k < last; ++k)
    if (row[k] == j) {
      row[k] = row[last];
      break;
    }
}

void Neighborhoods::grow() {
  const std::size_t n = count_.size(), cap = 2 * cap_;
  std::vector<std::int32_t> nb(n * cap, -1);
  for (std::size_t i = 0; i < n; ++i)
    std::copy_n(nb_.data() + i * cap_, count_[i], nb.data() + i * cap);
  nb_.swap(nb);
  cap_ = cap;
}

// Only the partners that change are edited: the new list is found first, then i is added to
// the rows of its new partners and removed from those of the dropped ones.
const std::vector<std::int32_t>& Neighborhoods::move(std::int32_t i, Vec3 x) {
  const auto ui = static_cast<std::size_t>(i);
  serial_ += 2;
  if (serial_ < 2) {  // the marks wrapped around: clear them
    std::fill(mark_.begin(), mark_.end(), 0);
    serial_ = 2;
  }
  const std::uint32_t was = serial_, kept = serial_ + 1;
  old_.assign(begin(i), end(i));
  for (std::int32_t j : old_) mark_[static_cast<std::size_t>(j)] = was;
  unlink(i);
  ball_[ui].c = x;
  const int cell = grid_.cell_of(x);
  link(i, cell);

  // The 27 cells around, column by column along z (contiguous in memory), skipping the
  // columns and end cells farther from x than any partner can be.
  std::size_t found = 0;  // partners in fresh_[0 .. found)
  const int nx = grid_.nx, ny = grid_.ny, nz = grid_.nz;
  const int iz = cell % nz, iy = (cell / nz) % ny, ix = cell / (nz * ny);
  // Distances from x to the faces of its cell, below and above, per axis (>= 0).
  double below[3], above[3];
  const int idx[3] = {ix, iy, iz};
  for (int axis = 0; axis < 3; ++axis) {
    const double size = 1 / grid_.inv_cell[axis];
    const double lo = grid_.lower[axis] + idx[axis] * size;
    below[axis] = std::max(x[axis] - lo, 0.0);
    above[axis] = std::max(lo + size - x[axis], 0.0);
  }
  const double ri = ball_[ui].r + skin_, reach2 = reach_max_ * reach_max_;
  const int z0 = std::max(iz - 1, 0), z1 = std::min(iz + 1, nz - 1);
  const double gz_lo = below[2] * below[2], gz_hi = above[2] * above[2];
  for (int cx = std::max(ix - 1, 0); cx <= std::min(ix + 1, nx - 1); ++cx) {
    const double gx = cx < ix ? below[0] : cx > ix ? above[0] : 0.0;
    for (int cy = std::max(iy - 1, 0); cy <= std::min(iy + 1, ny - 1); ++cy) {
      const double gy = cy < iy ? below[1] : cy > iy ? above[1] : 0.0;
      const double gxy = gx * gx + gy * gy;
      if (gxy >= reach2) continue;
      const int za = gxy + gz_lo < reach2 ? z0 : iz, zb = gxy + gz_hi < reach2 ? z1 : iz;
      for (int cz = za; cz <= zb; ++cz) {
        const int c = (cx * ny + cy) * nz + cz;
        const std::int32_t* m = cell_begin(c);
        const std::int32_t* const e = m + cell_count_[static_cast<std::size_t>(c)];
        // Without a branch on the distance, which goes either way unpredictably: every
        // member is written, and the count advances over the ones within reach.
        const auto members = static_cast<std::size_t>(e - m);
        if (found + members > fresh_.size()) fresh_.resize(2 * (found + members));
        for (; m != e; ++m) {
          const Ball& b = ball_[static_cast<std::size_t>(*m)];
          const double reach = ri + b.r;
          fresh_[found] = *m;
          found += (norm2(b.c - x) < reach * reach) & (*m != i);
        }
      }
    }
  }
  count_[ui] = 0;
  for (std::size_t k = 0; k < found; ++k) {
    const std::int32_t j = fresh_[k];
    add(i, j);
    std::uint32_t& mj = mark_[static_cast<std::size_t>(j)];
    if (mj == was)
      mj = kept;
    else
      add(j, i);
  }
  dropped_.clear();
  for (std::int32_t j : old_)
    if (mark_[static_cast<std::size_t>(j)] == was) {
      remove(j, i);
      dropped_.push_back(j);
    }
  return dropped_;
}

std::size_t Neighborhoods::pairs() const {
  std::size_t s = 0;
  for (std::int32_t c : count_) s += static_cast<std::size_t>(c);
  return s / 2;
}

std::size_t Neighborhoods::bytes() const {
  return ball_.capacity() * sizeof(Ball) +
         (members_.capacity() + cell_count_.capacity() + cell_.capacity() + at_.capacity() +
          nb_.capacity() + count_.capacity() + mark_.capacity()) *
             4;
}

}  // namespace sfb::dpm
