#pragma once
// Where the gas solver's loops use threads, and sums that do not depend on how many there
// are. Internal to sfb_dpm_gas.
#include <array>

namespace sfb::dpm::detail {

// Loops shorter than this run on one thread: below it OpenMP's start-up (about 1 µs per
// parallel loop on two cores) costs more than it saves (bench/bench_gas.cpp).
inline constexpr long kParallelMin = 4000;

// sum_{p < n} f(p) in one fixed order whatever the thread count: kBlocks fixed blocks, each
// summed in order (in parallel when `parallel`), then the blocks' sums in block order.
// f may have side effects on element p (each p is visited once).
template <class F>
double fixed_order_sum(long n, bool parallel, F&& f) {
  constexpr int kBlocks = 8;
  std::array<double, kBlocks> part{};
#pragma omp parallel for schedule(static) if (parallel)
  for (int blk = 0; blk < kBlocks; ++blk) {
    const long lo = n * blk / kBlocks, hi = n * (blk + 1) / kBlocks;
    double s = 0;
    for (long p = lo; p < hi; ++p) s += f(p);
    part[blk] = s;
  }
  double sum = 0;
  for (double s : part) sum += s;
  return sum;
}

}  // namespace sfb::dpm::detail
