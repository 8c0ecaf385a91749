#pragma once
// Cell lists with a Verlet skin (DESIGN.md §3 "Data and speed"). Each rebuild re-sorts the
// particles by cell (x slowest), then lists every pair (i, j > i) closer than r_i + r_j + skin
// once, with its contact history carried over from the previous list. Because cells are sorted
// x-major, a pair's j lies in i's slab of cells or the next one: processing the even slabs in
// parallel, then the odd ones, no two threads touch one particle, and every particle's forces
// are summed in the same order whatever the thread count (bit-identical results).
#include <array>
#include <cstdint>
#include <vector>

#include "sfb/dpm/box_walls.hpp"
#include "sfb/dpm/particle_state.hpp"
#include "sfb/dpm/soft_contact.hpp"

namespace sfb::dpm {

class NeighborList {
 public:
  explicit NeighborList(double skin) : skin_(skin) {}

  // Sorts `p` by cell (permuting the per-particle wall histories, 6 per particle, alongside),
  // builds the list and carries the contact histories over. `species_class[a * n + b]` is the
  // contact-table index of species a against species b.
  void rebuild(ParticleState& p, const BoxWalls& box, std::vector<ContactHistory>& wall_history,
               const std::vector<std::int32_t>& species_class, int n_species);

  // After the particles were reduced to the slots `kept` (ascending, ParticleState::permute):
  // the list renumbered to them, pairs with a removed particle dropped, so that the next
  // rebuild (due now: built_for fails) carries the kept pairs' histories over.
  void keep_only(const std::vector<std::int32_t>& kept, std::size_t old_count);

  // Positions at the last rebuild, for the caller's displacement check (half the skin).
  const Vec3* built_positions() const { return built_at_.data(); }
  bool built_for(std::size_t n) const { return built_at_.size() == n && n > 0; }

  std::size_t pairs() const { return neighbor_.size(); }
  std::size_t rebuilds() const { return rebuilds_; }
  double skin() const { return skin_; }
  // A new skin; the list is due for a rebuild (built_for fails), which keeps the histories.
  void set_skin(double skin) {
    skin_ = skin;
    built_at_.clear();
  }
  std::size_t slabs() const { return slab_start_.empty() ? 0 : slab_start_.size() - 1; }
  // Particles [slab_start(s), slab_start(s + 1)) form slab s.
  std::int32_t slab_start(std::size_t s) const { return slab_start_[s]; }
  std::int32_t row_start(std::size_t i) const { return row_start_[i]; }
  std::int32_t neighbor(std::size_t k) const { return neighbor_[k]; }
  const std::int32_t* neighbors() const { return neighbor_.data(); }
  // The particle whose row holds pair k, so that a slab's pairs go in one flat loop.
  const std::int32_t* owners() const { return owner_.data(); }
  std::size_t most_pairs_in_a_slab() const { return most_slab_pairs_; }
  std::int32_t pair_class(std::size_t k) const { return class_[k]; }
  double sqrt_m_ab(std::size_t k) const { return sqrt_m_ab_[k]; }
  ContactHistory& history(std::size_t k) { return history_[k]; }
  // The same per pair, as arrays indexed by k.
  const std::int32_t* pair_classes() const { return class_.data(); }
  const double* sqrt_m_abs() const { return sqrt_m_ab_.data(); }
  ContactHistory* histories() { return history_.data(); }
  const ContactHistory& history_at(std::size_t k) const { return history_[k]; }
  // 1 where pair k touched at the last force evaluation. A history is non-zero only while its
  // flag is set, so the force loop reads the 48-byte history of touching pairs only.
  std::uint8_t* touching() { return touching_.data(); }
  std::size_t bytes() const;

  // Everything a restart needs to continue bit for bit (checkpoints, dpm/run).
  struct Snapshot {
    std::int64_t rebuilds = 0;
    std::array<int, 3> cells{};
    Vec3 lower, cell;
    std::vector<std::int32_t> cell_start, slab_start, row_start, neighbor, pair_class;
    std::vector<double> sqrt_m_ab;
    std::vector<ContactHistory> history;
    std::vector<Vec3> built_at;
  };
  Snapshot snapshot() const;
  void restore(Snapshot s);

 private:
  void sort_by_cell(ParticleState& p, const BoxWalls& box, std::vector<ContactHistory>& walls,
                    std::vector<std::int32_t>& order);
  void carry_history(const std::vector<std::int32_t>& order);
  // The pairs' owners, the most pairs in a slab and the touching flags (from the histories),
  // after a rebuild or a restore.
  void derive_from_list();
  std::size_t block_bytes() const;

  double skin_;
  std::size_t rebuilds_ = 0;
  int nx_ = 1, ny_ = 1, nz_ = 1;
  Vec3 lower_, cell_;
  std::vector<std::int32_t> cell_start_;  // CSR over cells, after sorting
  std::vector<std::int32_t> slab_start_;
  std::vector<std::int32_t> row_start_, neighbor_, class_;  // CSR over particles
  std::vector<std::int32_t> owner_;                         // the row of each pair
  std::vector<double> sqrt_m_ab_;
  std::vector<ContactHistory> history_;
  std::vector<std::uint8_t> touching_;
  std::size_t most_slab_pairs_ = 0;
  std::vector<Vec3> built_at_;  // positions at the last rebuild
  // The previous list, in the previous slot numbering, for carrying histories over.
  std::vector<std::int32_t> old_row_start_, old_neighbor_;
  std::vector<ContactHistory> old_history_;
  // Each block of kRowBlock rows' partners during a rebuild (kept: no allocation per rebuild).
  static constexpr std::size_t kRowBlock = 256;
  std::vector<std::vector<std::int32_t>> block_partners_;
};

}  // namespace sfb::dpm
