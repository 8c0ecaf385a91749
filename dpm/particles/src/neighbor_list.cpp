#include "sfb/dpm/neighbor_list.hpp"

#include <algorithm>
#include <cmath>

#include "parallel_threshold.hpp"

namespace sfb::dpm {

void NeighborList::sort_by_cell(ParticleState& p, const BoxWalls& box,
                                std::vector<ContactHistory>& walls,
                                std::vector<std::int32_t>& order) {
  const std::size_t n = p.size();
  const double r_max = n ? *std::max_element(p.radius.begin(), p.radius.end()) : 0;
  const double cutoff = 2 * r_max + skin_;
  const Vec3 extent = box.upper - box.lower;
  nx_ = std::max(1, static_cast<int>(extent.x / cutoff));
  ny_ = std::max(1, static_cast<int>(extent.y / cutoff));
  nz_ = std::max(1, static_cast<int>(extent.z / cutoff));
  lower_ = box.lower;
  cell_ = {extent.x / nx_, extent.y / ny_, extent.z / nz_};
  auto cell_of = [&](Vec3 x) {
    const int ix = std::clamp(static_cast<int>((x.x - lower_.x) / cell_.x), 0, nx_ - 1);
    const int iy = std::clamp(static_cast<int>((x.y - lower_.y) / cell_.y), 0, ny_ - 1);
    const int iz = std::clamp(static_cast<int>((x.z - lower_.z) / cell_.z), 0, nz_ - 1);
    return (ix * ny_ + iy) * nz_ + iz;
  };
  // Counting sort by cell, stable: the order within a cell is the previous order.
  const std::size_t cells = static_cast<std::size_t>(nx_) * ny_ * nz_;
  std::vector<std::int32_t> cell(n);
  cell_start_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell[i] = cell_of(p.position[i]);
    ++cell_start_[static_cast<std::size_t>(cell[i]) + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  std::vector<std::int32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  order.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    order[static_cast<std::size_t>(fill[cell[i]]++)] = static_cast<std::int32_t>(i);
  p.permute(order);
  std::vector<ContactHistory> w(walls.size());
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 6; ++k) w[6 * i + k] = walls[6 * static_cast<std::size_t>(order[i]) + k];
  walls.swap(w);
  slab_start_.resize(static_cast<std::size_t>(nx_) + 1);
  for (int s = 0; s <= nx_; ++s)
    slab_start_[static_cast<std::size_t>(s)] = cell_start_[static_cast<std::size_t>(s) * ny_ * nz_];
}

void NeighborList::rebuild(ParticleState& p, const BoxWalls& box,
                           std::vector<ContactHistory>& wall_history,
                           const std::vector<std::int32_t>& species_class, int n_species) {
  old_row_start_.swap(row_start_);
  old_neighbor_.swap(neighbor_);
  old_history_.swap(history_);
  std::vector<std::int32_t> order;
  sort_by_cell(p, box, wall_history, order);
  const std::size_t n = p.size();

  // One pass over the forward half of the 27-cell stencil, in blocks of rows: each block lists
  // its rows' partners in a buffer of its own (row_start_ holds the counts within the block),
  // then the blocks are laid end to end in row order, so the list does not depend on which
  // thread took which block.
  auto visit = [&](std::size_t i, std::vector<std::int32_t>& out) {
    const Vec3 xi = p.position[i];
    const int ix = std::clamp(static_cast<int>((xi.x - lower_.x) / cell_.x), 0, nx_ - 1);
    const int iy = std::clamp(static_cast<int>((xi.y - lower_.y) / cell_.y), 0, ny_ - 1);
    const int iz = std::clamp(static_cast<int>((xi.z - lower_.z) / cell_.z), 0, nz_ - 1);
    // z is the cells' fastest index, so the three cells dz = -1, 0, 1 of a column are one run
    // of rows: six runs, each in ascending rows as the cells one by one would give them.
    const int z_lo = std::max(iz - 1, 0), z_hi = std::min(iz + 1, nz_ - 1);
    for (int dx = 0; dx <= 1; ++dx) {
      if (ix + dx >= nx_) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        if (iy + dy < 0 || iy + dy >= ny_) continue;
        const int column = ((ix + dx) * ny_ + iy + dy) * nz_;
        for (std::int32_t j = std::max<std::int32_t>(cell_start_[column + z_lo],
                                                     static_cast<std::int32_t>(i) + 1);
             j < cell_start_[column + z_hi + 1]; ++j) {
          const double reach = p.radius[i] + p.radius[j] + skin_;
          if (norm2(p.position[j] - xi) < reach * reach) out.push_back(j);
        }
      }
    }
  };
  const std::size_t blocks = (n + kRowBlock - 1) / kRowBlock;
  if (block_partners_.size() < blocks) block_partners_.resize(blocks);
  row_start_.assign(n + 1, 0);
  const auto block_count = static_cast<long>(blocks);
#pragma omp parallel for schedule(dynamic, 1) if (n >= detail::kSoftSphereParallelMin)
  for (long b = 0; b < block_count; ++b) {
    std::vector<std::int32_t>& out = block_partners_[static_cast<std::size_t>(b)];
    out.clear();
    const std::size_t end = std::min(n, (static_cast<std::size_t>(b) + 1) * kRowBlock);
    for (std::size_t i = static_cast<std::size_t>(b) * kRowBlock; i < end; ++i) {
      visit(i, out);
      row_start_[i + 1] = static_cast<std::int32_t>(out.size());
    }
  }
  std::int32_t offset = 0;
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t end = std::min(n, (b + 1) * kRowBlock);
    for (std::size_t i = b * kRowBlock; i < end; ++i) row_start_[i + 1] += offset;
    offset += static_cast<std::int32_t>(block_partners_[b].size());
  }
  const std::size_t pairs = static_cast<std::size_t>(row_start_[n]);
  neighbor_.resize(pairs);
  class_.resize(pairs);
  sqrt_m_ab_.resize(pairs);
  history_.assign(pairs, {});
#pragma omp parallel for schedule(dynamic, 1) if (n >= detail::kSoftSphereParallelMin)
  for (long b = 0; b < block_count; ++b) {
    const auto ub = static_cast<std::size_t>(b);
    const std::size_t first = ub * kRowBlock, end = std::min(n, (ub + 1) * kRowBlock);
    const std::int32_t* partner = block_partners_[ub].data() - row_start_[first];
    for (std::size_t i = first; i < end; ++i)
      for (std::int32_t k = row_start_[i]; k < row_start_[i + 1]; ++k) {
        const std::int32_t j = partner[k];
        const auto uj = static_cast<std::size_t>(j), uk = static_cast<std::size_t>(k);
        neighbor_[uk] = j;
        class_[uk] =
            species_class[static_cast<std::size_t>(p.species[i] * n_species + p.species[uj])];
        sqrt_m_ab_[uk] = std::sqrt(p.mass[i] * p.mass[uj] / (p.mass[i] + p.mass[uj]));  // (3.22)
      }
  }
  carry_history(order);
  derive_from_list();
  built_at_ = p.position;
  ++rebuilds_;
}

void NeighborList::keep_only(const std::vector<std::int32_t>& kept, std::size_t old_count) {
  std::vector<std::int32_t> renumbered(old_count, -1);
  for (std::size_t i = 0; i < kept.size(); ++i)
    renumbered[static_cast<std::size_t>(kept[i])] = static_cast<std::int32_t>(i);
  std::vector<std::int32_t> rows(kept.size() + 1, 0), neighbor, pair_class;
  std::vector<double> sqrt_m_ab;
  std::vector<ContactHistory> history;
  const bool listed = row_start_.size() == old_count + 1;
  for (std::size_t i = 0; i < kept.size() && listed; ++i) {
    const auto old = static_cast<std::size_t>(kept[i]);
    for (auto k = row_start_[old]; k < row_start_[old + 1]; ++k) {
      const auto uk = static_cast<std::size_t>(k);
      const std::int32_t j = renumbered[static_cast<std::size_t>(neighbor_[uk])];
      if (j < 0) continue;
      neighbor.push_back(j);  // kept ascending: j stays above i
      pair_class.push_back(class_[uk]);
      sqrt_m_ab.push_back(sqrt_m_ab_[uk]);
      history.push_back(history_[uk]);
    }
    rows[i + 1] = static_cast<std::int32_t>(neighbor.size());
  }
  row_start_ = listed ? std::move(rows) : std::vector<std::int32_t>{};
  neighbor_ = std::move(neighbor);
  class_ = std::move(pair_class);
  sqrt_m_ab_ = std::move(sqrt_m_ab);
  history_ = std::move(history);
  // One slab and no cells until the rebuild: a snapshot taken now restores consistently.
  slab_start_ = listed ? std::vector<std::int32_t>{0, static_cast<std::int32_t>(kept.size())}
                       : std::vector<std::int32_t>{};
  cell_start_.clear();
  built_at_.clear();
  derive_from_list();
}

// The previous list stored pair {a, b} in row min(a, b) of the previous numbering, oriented
// from the lower slot to the higher: find it and flip the sign if the orientation changed.
void NeighborList::carry_history(const std::vector<std::int32_t>& order) {
  if (old_row_start_.size() != order.size() + 1) return;
#pragma omp parallel for schedule(dynamic, 256) if (order.size() >= detail::kSoftSphereParallelMin)
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (auto k = row_start_[i]; k < row_start_[i + 1]; ++k) {
      const std::int32_t oi = order[i], oj = order[static_cast<std::size_t>(neighbor_[k])];
      const std::int32_t a = std::min(oi, oj), b = std::max(oi, oj);
      for (auto m = old_row_start_[a]; m < old_row_start_[a + 1]; ++m) {
        if (old_neighbor_[m] != b) continue;
        ContactHistory h = old_history_[m];
        if (oi > oj) h = {-h.shear, -h.normal};
        history_[k] = h;
        break;
      }
    }
  }
}

void NeighborList::derive_from_list() {
  owner_.resize(neighbor_.size());
  for (std::size_t i = 0; i + 1 < row_start_.size(); ++i)
    std::fill(owner_.begin() + row_start_[i], owner_.begin() + row_start_[i + 1],
              static_cast<std::int32_t>(i));
  most_slab_pairs_ = 0;
  for (std::size_t s = 0; s + 1 < slab_start_.size(); ++s)
    most_slab_pairs_ = std::max(
        most_slab_pairs_,
        static_cast<std::size_t>(row_start_[slab_start_[s + 1]] - row_start_[slab_start_[s]]));
  touching_.resize(history_.size());
  for (std::size_t k = 0; k < history_.size(); ++k) touching_[k] = norm2(history_[k].normal) > 0;
}

NeighborList::Snapshot NeighborList::snapshot() const {
  return {static_cast<std::int64_t>(rebuilds_),
          {nx_, ny_, nz_},
          lower_,
          cell_,
          cell_start_,
          slab_start_,
          row_start_,
          neighbor_,
          class_,
          sqrt_m_ab_,
          history_,
          built_at_};
}

void NeighborList::restore(Snapshot s) {
  rebuilds_ = static_cast<std::size_t>(s.rebuilds);
  nx_ = s.cells[0], ny_ = s.cells[1], nz_ = s.cells[2];
  lower_ = s.lower;
  cell_ = s.cell;
  cell_start_ = std::move(s.cell_start);
  slab_start_ = std::move(s.slab_start);
  row_start_ = std::move(s.row_start);
  neighbor_ = std::move(s.neighbor);
  class_ = std::move(s.pair_class);
  sqrt_m_ab_ = std::move(s.sqrt_m_ab);
  history_ = std::move(s.history);
  built_at_ = std::move(s.built_at);
  derive_from_list();
}

std::size_t NeighborList::bytes() const {
  return row_start_.capacity() * 4 + neighbor_.capacity() * 4 + class_.capacity() * 4 +
         sqrt_m_ab_.capacity() * 8 + history_.capacity() * sizeof(ContactHistory) +
         built_at_.capacity() * sizeof(Vec3) + cell_start_.capacity() * 4 +
         old_row_start_.capacity() * 4 + old_neighbor_.capacity() * 4 +
         old_history_.capacity() * sizeof(ContactHistory) + touching_.capacity() +
         owner_.capacity() * 4 + block_bytes();
}

std::size_t NeighborList::block_bytes() const {
  std::size_t b = block_partners_.capacity() * sizeof(std::vector<std::int32_t>);
  for (const std::vector<std::int32_t>& v : block_partners_) b += v.capacity() * 4;
  return b;
}

}  // namespace sfb::dpm
