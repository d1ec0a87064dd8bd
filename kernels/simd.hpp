#pragma once
// The SIMD layer: a batch of 8 doubles (std::experimental::simd, the Parallelism TS v2 that GCC 12's
// libstdc++ ships), one register with AVX-512, two with AVX2, four with SSE2. Chosen over Highway
// and xsimd because it needs no package, reads as ordinary arithmetic (the kernels and pair terms
// are the same source for a double and a batch) and is on its way into the standard (C++26
// std::simd). The width is fixed rather than native so that a pair loop sums its terms in the same
// order whatever the instruction set: a portable and a native build give the same numbers.
#include <array>
#include <cstdint>
#include <experimental/simd>
#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace sph::kernels {

namespace stdx = std::experimental;

inline constexpr int batch_lanes = 8;
// deduce_t picks the native ABI where one register holds 8 (AVX-512) and fixed_size elsewhere.
using Batch = stdx::simd<double, stdx::simd_abi::deduce_t<double, batch_lanes>>;
using BatchMask = Batch::mask_type;

// max(x, 0), lane by lane.
inline Batch positive_part(Batch x) {
  stdx::where(x < 0.0, x) = 0.0;
  return x;
}

// max(a, b), lane by lane. Written as a masked assignment: GCC 12 left stdx::max out of line
// here, a call per batch in every pair loop (1.7% of a 3D impact's time, and the live registers
// saved around it).
inline Batch larger(Batch a, const Batch& b) {
  stdx::where(a < b, a) = b;
  return a;
}

// √x, lane by lane, correctly rounded. With AVX-512 the zero-masked form with every lane kept:
// stdx::sqrt's starts from an undefined register, which GCC 12 reports as maybe-uninitialized
// wherever it is inlined. The same instruction and bits either way.
inline Batch square_root(const Batch& x) {
#if defined(__AVX512F__)
  return Batch(_mm512_maskz_sqrt_pd(0xFF, static_cast<__m512d>(x)));
#else
  return stdx::sqrt(x);
#endif
}

// mask ? a : b, lane by lane.
inline Batch select(const BatchMask& mask, Batch a, const Batch& b) {
  stdx::where(!mask, a) = b;
  return a;
}

// The sum of the lanes in a fixed order, (0+1 + 2+3) + (4+5 + 6+7), independent of the ISA.
inline double lane_sum(const Batch& b) {
  std::array<double, batch_lanes> a;
  b.copy_to(a.data(), stdx::element_aligned);
  return ((a[0] + a[1]) + (a[2] + a[3])) + ((a[4] + a[5]) + (a[6] + a[7]));
}

// base[stride · index[l]] for the 8 lanes: one hardware gather with AVX-512, 8 loads otherwise.
inline Batch gather(const double* base, const std::uint32_t* index, int stride) {
#if defined(__AVX512F__)
  const __m256i offsets = _mm256_mullo_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(index)),
                                             _mm256_set1_epi32(stride));
  // The masked form from a zeroed source: the plain one starts from an undefined register, which
  // GCC 12 reports as maybe-uninitialized wherever the gather is inlined.
  return Batch(_mm512_mask_i32gather_pd(_mm512_setzero_pd(), 0xFF, offsets, base, 8));
#else
  return Batch([&](auto l) { return base[static_cast<std::size_t>(stride) * index[l]]; });
#endif
}

// Records of N ≥ 4 doubles, one per particle: the first 4 fields f of records[index[l]] for the 8
// lanes, as 4 batches (all of a record of 4; the leading fields of a longer one, where a loop
// reads no other). With AVX-512 each lane's 4 fields are one 32-byte load and the 8 loads are
// transposed in registers (8 loads and 12 shuffles, against 4 hardware gathers of 8 loads each);
// otherwise lane by lane. Either way each batch holds exactly the stored doubles. The shuffles take their
// zero-masked forms with every lane kept (`all`): the plain ones start from an undefined
// register, which GCC 12 reports as (maybe-)uninitialized wherever they are inlined.
template <std::size_t N>
inline std::array<Batch, 4> gather_first_four(const std::array<double, N>* records, const std::uint32_t* index) {
  static_assert(N >= 4);
#if defined(__AVX512F__)
  constexpr __mmask8 all = 0xFF;
  const auto pair_of = [&](int a, int b) {  // records index[a] and index[b] in the low and high halves
    const __m512d low_half = _mm512_maskz_insertf64x4(all, _mm512_setzero_pd(), _mm256_loadu_pd(records[index[a]].data()), 0);
    return _mm512_maskz_insertf64x4(all, low_half, _mm256_loadu_pd(records[index[b]].data()), 1);
  };
  const __m512d r0 = pair_of(0, 4), r1 = pair_of(1, 5), r2 = pair_of(2, 6), r3 = pair_of(3, 7);
  // t0 = (f0 of 0, 1; f2 of 0, 1 | the same of 4, 5), t1 the same for f1 and f3; t2, t3 for 2, 3 and 6, 7.
  const __m512d t0 = _mm512_maskz_unpacklo_pd(all, r0, r1), t1 = _mm512_maskz_unpackhi_pd(all, r0, r1);
  const __m512d t2 = _mm512_maskz_unpacklo_pd(all, r2, r3), t3 = _mm512_maskz_unpackhi_pd(all, r2, r3);
  const __m512i low = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0), high = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);
  return {Batch(_mm512_permutex2var_pd(t0, low, t2)), Batch(_mm512_permutex2var_pd(t1, low, t3)),
          Batch(_mm512_permutex2var_pd(t0, high, t2)), Batch(_mm512_permutex2var_pd(t1, high, t3))};
#else
  std::array<Batch, 4> fields;
  for (std::size_t f = 0; f < 4; ++f) fields[f] = Batch([&](auto l) { return records[index[l]][f]; });
  return fields;
#endif
}

inline std::array<Batch, 4> gather_records(const std::array<double, 4>* records, const std::uint32_t* index) {
  return gather_first_four(records, index);
}

// The same for records of 8 doubles: one 64-byte load a lane, transposed in 24 shuffles.
inline std::array<Batch, 8> gather_records(const std::array<double, 8>* records, const std::uint32_t* index) {
#if defined(__AVX512F__)
  constexpr __mmask8 all = 0xFF;
  __m512d r[8];
  for (int l = 0; l < 8; ++l) r[l] = _mm512_loadu_pd(records[index[l]].data());
  // Pairs of lanes: t[2m] = (f0 of 2m, 2m+1; f2 …; f4 …; f6 …), t[2m+1] the odd fields.
  __m512d t[8];
  for (int m = 0; m < 4; ++m)
    t[2 * m] = _mm512_maskz_unpacklo_pd(all, r[2 * m], r[2 * m + 1]),
    t[2 * m + 1] = _mm512_maskz_unpackhi_pd(all, r[2 * m], r[2 * m + 1]);
  // Quads: u[…] = (f of lanes 0–3 | f + 4 of lanes 0–3) for lanes 0–3, the same for lanes 4–7.
  const __m512i low = _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0), high = _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2);
  __m512d u[8];
  for (int q = 0; q < 2; ++q) {  // lanes 4q … 4q + 3
    const __m512d even_a = t[4 * q], odd_a = t[4 * q + 1], even_b = t[4 * q + 2], odd_b = t[4 * q + 3];
    u[4 * q + 0] = _mm512_permutex2var_pd(even_a, low, even_b);   // f0 | f4
    u[4 * q + 1] = _mm512_permutex2var_pd(odd_a, low, odd_b);     // f1 | f5
    u[4 * q + 2] = _mm512_permutex2var_pd(even_a, high, even_b);  // f2 | f6
    u[4 * q + 3] = _mm512_permutex2var_pd(odd_a, high, odd_b);    // f3 | f7
  }
  std::array<Batch, 8> fields;
  for (int f = 0; f < 4; ++f) {
    // u[f] = (f: lanes 0–3 in 128-bit blocks 0, 1 | f + 4: blocks 2, 3); u[4 + f] the same for lanes 4–7.
    fields[static_cast<std::size_t>(f)] = Batch(_mm512_maskz_shuffle_f64x2(all, u[f], u[4 + f], 0x44));
    fields[static_cast<std::size_t>(f + 4)] = Batch(_mm512_maskz_shuffle_f64x2(all, u[f], u[4 + f], 0xEE));
  }
  return fields;
#else
  std::array<Batch, 8> fields;
  for (std::size_t f = 0; f < 8; ++f) fields[f] = Batch([&](auto l) { return records[index[l]][f]; });
  return fields;
#endif
}

// acc + c in the lanes of `mask`, acc elsewhere. With AVX-512 one masked add on registers:
// through stdx::where the accumulators of a pair loop lived on the stack. The mask register is
// libstdc++'s own (`__data`, its AVX-512 mask is an __mmask8), so no copy through a bitset.
inline void masked_add(Batch& acc, const BatchMask& mask, const Batch& c) {
#if defined(__AVX512F__)
  const __mmask8 bits = __data(mask);
  acc = Batch(_mm512_mask_add_pd(static_cast<__m512d>(acc), bits, static_cast<__m512d>(acc), static_cast<__m512d>(c)));
#else
  stdx::where(mask, acc) += c;
#endif
}

// min(acc, c) in the lanes of `mask`, acc elsewhere; the same on registers with AVX-512.
inline void masked_min(Batch& acc, const BatchMask& mask, const Batch& c) {
#if defined(__AVX512F__)
  const __mmask8 bits = __data(mask);
  acc = Batch(_mm512_mask_min_pd(static_cast<__m512d>(acc), bits, static_cast<__m512d>(acc), static_cast<__m512d>(c)));
#else
  stdx::where(mask, acc) = stdx::min(acc, c);
#endif
}

// The lanes of `keep`, in lane order, written as records {index[l], value[l]} to out[0 .. count),
// count returned: a search's kept candidates without a branch on which lanes they are. Record
// is 16 bytes, a std::uint32_t at offset 0 and a double at offset 8 (engine/neighbour_search.hpp
// asserts it), constructible from the two. `index` must hold batch_lanes readable entries and
// `out` room for batch_lanes records: with AVX-512 the lanes are compressed to the front of two
// registers and all 8 records stored, the ones past the count to be overwritten or dropped.
template <class Record>
inline int store_kept(const BatchMask& keep, const std::uint32_t* index, const Batch& value, Record* out) {
#if defined(__AVX512F__)
  const __mmask8 bits = __data(keep);
  const __m512i indices = _mm512_cvtepu32_epi64(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(index)));
  const __m512i kept_index = _mm512_maskz_compress_epi64(bits, indices);
  const __m512i kept_value = _mm512_castpd_si512(_mm512_maskz_compress_pd(bits, static_cast<__m512d>(value)));
  // Records 0–3 and 4–7: index and value of each lane side by side.
  const __m512i first = _mm512_set_epi64(11, 3, 10, 2, 9, 1, 8, 0);
  const __m512i second = _mm512_set_epi64(15, 7, 14, 6, 13, 5, 12, 4);
  _mm512_storeu_si512(out, _mm512_permutex2var_epi64(kept_index, first, kept_value));
  _mm512_storeu_si512(out + 4, _mm512_permutex2var_epi64(kept_index, second, kept_value));
  return __builtin_popcount(bits);
#else
  int count = 0;
  for (int l = 0; l < batch_lanes; ++l)
    if (keep[l]) out[count++] = Record(index[l], value[l]);
  return count;
#endif
}

// The instruction set the compiler was allowed to use for this build.
constexpr const char* simd_instruction_set() {
#if defined(__AVX512F__)
  return "avx512";
#elif defined(__AVX2__)
  return "avx2";
#elif defined(__AVX__)
  return "avx";
#elif defined(__SSE4_2__)
  return "sse4.2";
#elif defined(__SSE2__)
  return "sse2";
#else
  return "scalar";
#endif
}

}  // namespace sph::kernels
