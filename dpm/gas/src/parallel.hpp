#pragma once
// Where the gas solver's loops use threads, and sums that do not depend on how many there
// are. Internal to sfb_dpm_gas.

namespace sfb::dpm::detail {

// Loops of at most this many entries run on one thread: below it OpenMP's start-up (about
// 1 µs per parallel loop on two cores) costs more than it saves (bench/bench_gas.cpp).
inline constexpr long kParallelMin = 4000;

// Sums that do not depend on the thread count add f(p) over kSumBlocks fixed blocks of [0, n),
// each in order, then the blocks' sums in block order (the multigrid-CG's SolveTeam::sum).
// This is block blk's sum; f may have side effects on element p (each p is visited once).
inline constexpr int kSumBlocks = 8;
template <class F>
double block_sum(long n, long blk, F& f) {
  const long lo = n * blk / kSumBlocks, hi = n * (blk + 1) / kSumBlocks;
  double s = 0;
  for (long p = lo; p < hi; ++p) s += f(p);
  return s;
}

}  // namespace sfb::dpm::detail
