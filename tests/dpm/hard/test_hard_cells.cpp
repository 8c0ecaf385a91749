// The cell lists of the hard-sphere search (hard_cells.hpp) against brute force: the members of
// the 27 cells around a particle, every adjacent pair once in the half-stencil sweep, and both
// after crowding a cell far beyond the three members its block holds (the rest go to its
// overflow list) and after crossings, also out of the crowded cell.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "sfb/dpm/hard_cells.hpp"

using namespace sfb::dpm;

namespace {

bool adjacent(const CellLists& cells, std::int32_t i, std::int32_t j) {
  for (int axis = 0; axis < 3; ++axis)
    if (std::abs(cells.index(i, axis) - cells.index(j, axis)) > 1) return false;
  return true;
}

// around(i) as a sorted list, and what it should be.
void expect_around(const CellLists& cells, std::int32_t i, std::int32_t n) {
  std::int32_t count = 0;
  const std::int32_t* list = cells.around(i, count);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(list[count + k], i) << "the padding";
  std::vector<std::int32_t> got(list, list + count), want;
  std::sort(got.begin(), got.end());
  for (std::int32_t j = 0; j < n; ++j)
    if (adjacent(cells, i, j)) want.push_back(j);
  EXPECT_EQ(got, want) << "particle " << i;
}

// entered(i, face) right after i went through `face`: those adjacent to i's cell now and not
// to the cell it came from.
void expect_entered(const CellLists& cells, std::int32_t i, int face, std::int32_t n) {
  std::int32_t count = 0;
  const std::int32_t* list = cells.entered(i, face, count);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(list[count + k], i) << "the padding";
  std::vector<std::int32_t> got(list, list + count), want;
  std::sort(got.begin(), got.end());
  int from[3] = {cells.index(i, 0), cells.index(i, 1), cells.index(i, 2)};
  from[face / 2] -= face % 2 ? 1 : -1;
  for (std::int32_t j = 0; j < n; ++j) {
    bool was = true;
    for (int axis = 0; axis < 3; ++axis)
      was = was && std::abs(from[axis] - cells.index(j, axis)) <= 1;
    if (adjacent(cells, i, j) && !was) want.push_back(j);
  }
  EXPECT_EQ(got, want) << "particle " << i << ", face " << face;
}

void expect_half_stencil(const CellLists& cells, std::int32_t n) {
  std::map<std::pair<std::int32_t, std::int32_t>, int> seen;
  cells.for_each_half_stencil([&](std::int32_t* list, std::int32_t own, std::int32_t count) {
    for (std::int32_t k = 0; k < own; ++k)
      for (std::int32_t m = k + 1; m < count; ++m)
        ++seen[{std::min(list[k], list[m]), std::max(list[k], list[m])}];
  });
  int pairs = 0;
  for (std::int32_t i = 0; i < n; ++i)
    for (std::int32_t j = i + 1; j < n; ++j) {
      const auto it = seen.find({i, j});
      const int times = it == seen.end() ? 0 : it->second;
      ASSERT_EQ(times, adjacent(cells, i, j) ? 1 : 0) << "pair " << i << ", " << j;
      pairs += times;
    }
  EXPECT_EQ(static_cast<std::size_t>(pairs), seen.size());
}

}  // namespace

TEST(HardCells, NeighboursAndPairsMatchBruteForce) {
  BoxWalls box;
  box.upper = {0.02, 0.01, 0.03};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> x(600);
  for (Vec3& p : x) p = {0.02 * u(rng), 0.01 * u(rng), 0.03 * u(rng)};
  CellLists cells;
  cells.build(x, CellGrid::cover(box, 2.5e-3, x.size()));
  const auto n = static_cast<std::int32_t>(x.size());
  EXPECT_GE(cells.grid().width.x, 2.5e-3);
  for (std::int32_t i = 0; i < n; i += 7) expect_around(cells, i, n);
  expect_half_stencil(cells, n);

  // Forty particles into one cell: 37 of them in its overflow list.
  for (std::int32_t i = 0; i < 40; ++i) cells.move(i, {0.011, 0.004, 0.016});
  for (std::int32_t i = 0; i < n; i += 5) expect_around(cells, i, n);
  expect_half_stencil(cells, n);

  // Crossings: particle 0 walks up through the cells along z, particle 1 down along x.
  for (int k = 0; k < 3; ++k) {
    cells.cross(0, 5);
    expect_entered(cells, 0, 5, n);
  }
  cells.cross(1, 0);
  expect_entered(cells, 1, 0, n);
  // Every face, from inner cells and into the grid's edges (where the layer beyond is missing).
  for (std::int32_t i = 100; i < 400; i += 11)
    for (int face = 0; face < 6; ++face) {
      const int axis = face / 2, up = face % 2;
      if (cells.index(i, axis) == (up ? cells.grid().n[axis] - 1 : 0)) continue;  // no cell beyond
      cells.cross(i, face);
      expect_entered(cells, i, face, n);
    }
  EXPECT_EQ(cells.index(0, 2), cells.grid().index({0.011, 0.004, 0.016}, 2) + 3);
  for (std::int32_t i = 0; i < n; i += 3) expect_around(cells, i, n);
  expect_half_stencil(cells, n);
}
