#pragma once
// std::vector on cache-line (64-byte) aligned storage, for the packed records the pair loops load
// whole (PairState, PairMotion, PositionMass, ClusterRecord) and the fixed-point sums they add 8
// lanes into. malloc aligns to 16 bytes only, so whether a 64-byte record spanned two cache lines
// depended on what had been allocated before it: the density-gradient stage, which loads one
// PairState a neighbour, ran 12% slower in builds whose records started 32 bytes into a line
// (perf/RESULTS.md, "Records on cache lines").
#include <cstddef>
#include <new>
#include <vector>

namespace sph::engine {

inline constexpr std::size_t cache_line = 64;

template <class T>
struct CacheLineAllocator {
  using value_type = T;
  CacheLineAllocator() = default;
  template <class U>
  CacheLineAllocator(const CacheLineAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{cache_line})); }
  void deallocate(T* p, std::size_t n) noexcept { ::operator delete(p, n * sizeof(T), std::align_val_t{cache_line}); }
  friend bool operator==(const CacheLineAllocator&, const CacheLineAllocator&) { return true; }
};

template <class T>
using AlignedVector = std::vector<T, CacheLineAllocator<T>>;

}  // namespace sph::engine
