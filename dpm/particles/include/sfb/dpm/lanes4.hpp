#pragma once
// Four doubles in GCC's generic vectors: AVX lanes where the function is built for AVX, SSE2
// pairs otherwise, the same IEEE arithmetic either way. For kernels that load records of four
// doubles by index (a gather) and work on one field of four records at a time. Pass these only
// between inlined functions: their ABI differs between instruction sets (-Wno-psabi).
#include <cstddef>
#include <cstring>

namespace sfb::dpm::lanes4 {

typedef double v4d __attribute__((vector_size(32)));
typedef long long v4l __attribute__((vector_size(32)));

// Four doubles from the bytes at p (memcpy: any alignment, no aliasing question).
[[gnu::always_inline]] inline v4d load(const void* p) {
  v4d v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

[[gnu::always_inline]] inline void store(void* p, v4d v) {
  std::memcpy(p, &v, sizeof v);
}

// The address `offset` bytes into a record (a row of it that spans several members).
template <class Record>
[[gnu::always_inline]] inline const void* at(const Record& record, std::size_t offset) {
  return reinterpret_cast<const char*>(&record) + offset;
}

[[gnu::always_inline]] inline v4d broadcast(double a) {
  return a - v4d{};
}

// Rows (a0 a1 a2 a3) of four records in, columns (field k of all four) out.
[[gnu::always_inline]] inline void transpose(v4d p0, v4d p1, v4d p2, v4d p3, v4d& c0, v4d& c1,
                                             v4d& c2, v4d& c3) {
  const v4d t0 = __builtin_shuffle(p0, p1, v4l{0, 4, 2, 6});
  const v4d t1 = __builtin_shuffle(p0, p1, v4l{1, 5, 3, 7});
  const v4d t2 = __builtin_shuffle(p2, p3, v4l{0, 4, 2, 6});
  const v4d t3 = __builtin_shuffle(p2, p3, v4l{1, 5, 3, 7});
  c0 = __builtin_shuffle(t0, t2, v4l{0, 1, 4, 5});
  c1 = __builtin_shuffle(t1, t3, v4l{0, 1, 4, 5});
  c2 = __builtin_shuffle(t0, t2, v4l{2, 3, 6, 7});
  c3 = __builtin_shuffle(t1, t3, v4l{2, 3, 6, 7});
}

// Whether any lane of a comparison's result is set.
[[gnu::always_inline]] inline bool any(v4l m) {
  const v4l half = m | __builtin_shuffle(m, v4l{2, 3, 0, 1});
  return (half[0] | half[1]) != 0;
}

// The lanes set in a comparison's result, as bits 0..3.
[[gnu::always_inline]] inline unsigned bits(v4l m) {
  const v4l b = m & v4l{1, 2, 4, 8};
  const v4l half = b | __builtin_shuffle(b, v4l{2, 3, 0, 1});
  return static_cast<unsigned>(half[0] | half[1]);
}

}  // namespace sfb::dpm::lanes4
