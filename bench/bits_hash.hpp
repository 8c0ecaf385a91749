#pragma once
// FNV-1a hashes of doubles' bits: equal hashes mean bit-identical results (thread counts,
// instruction sets, before and after a change that should not alter results).
#include <cstdint>
#include <cstring>
#include <vector>

namespace sfb::bench {

inline constexpr std::uint64_t kHashStart = 1469598103934665603ull;

inline std::uint64_t hash_bits(std::uint64_t h, double c) {
  std::uint64_t bits;
  std::memcpy(&bits, &c, sizeof bits);
  return (h ^ bits) * 1099511628211ull;
}

inline std::uint64_t hash_bits(std::uint64_t h, const std::vector<double>& values) {
  for (double c : values) h = hash_bits(h, c);
  return h;
}

}  // namespace sfb::bench
