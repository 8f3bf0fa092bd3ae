// The vectorised pair loop of the fast CPU force loop, compiled once per
// instruction set (GCC function multi-versioning: the loader picks the best
// clone the running CPU supports), so the default build runs everywhere and
// still uses AVX2 / AVX-512 where they exist.
#include "backends/cpu/rates_fast.hpp"

#include <atomic>

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>

#include <cstring>
#define DAMSPH_AVX512_FILTER 1
#endif

namespace damsph {

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
// flatten: every call in the clone's body is inlined into it (the pair
// terms must be compiled for the clone's instruction set, and a call per
// pair would stop the vectorisation).
#define DAMSPH_SIMD_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"), flatten))
#else
#define DAMSPH_SIMD_CLONES
#endif

#define DAMSPH_FLUID_PAIRS(D, KERNEL, T)                                                        \
  DAMSPH_SIMD_CLONES void fluid_pairs_dispatch(const PairConstants<D, T>& c,                    \
                                               const KERNEL<D, T>& kernel,                      \
                                               fast_rates_detail::NeighbourBlock<D, T>& blk,    \
                                               std::uint32_t m, Rates<D>& rates) {              \
    fast_rates_detail::fluid_pairs_simd<D, T>(c, kernel, blk, m, rates);                       \
  }

const char* fluid_pairs_instruction_set() {
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
  // The resolver's choice: x86-64-v4 needs AVX-512 F/BW/CD/DQ/VL, v3 AVX2 + FMA + BMI.
  if (__builtin_cpu_supports("x86-64-v4")) return "AVX-512 (x86-64-v4 clone)";
  if (__builtin_cpu_supports("x86-64-v3")) return "AVX2 (x86-64-v3 clone)";
  return "baseline x86-64 (SSE2)";
#else
  return "the compiler's default target";
#endif
}

DAMSPH_FOR_EACH_FLUID_PAIRS(DAMSPH_FLUID_PAIRS)


namespace fast_rates_detail {
#if defined(DAMSPH_AVX512_FILTER)
namespace {

// The components of `left` (at most 8; lanes past it are 0) consecutive
// Vec<D> from p (D doubles each, no padding): D loads of 8 doubles, split
// by two-source permutes.
// Doubles p[from] ... p[from + 7] of the n that may be read, 0 past them.
__attribute__((target("avx512f,avx512vl"))) inline __m512d load_part(const Real* p, std::uint32_t n,
                                                                     std::uint32_t from) {
  const std::uint32_t have = n > from ? n - from : 0;
  const __mmask8 mask = have >= 8 ? __mmask8(0xff) : __mmask8((1u << have) - 1u);
  return _mm512_maskz_loadu_pd(mask, p + from);
}

template <int D>
__attribute__((target("avx512f,avx512vl"))) inline void load_components(const Real* p,
                                                                        std::uint32_t left,
                                                                        __m512d* out) {
  const std::uint32_t n = D * (left < 8 ? left : 8);  // doubles to read
  if constexpr (D == 3) {
    const __m512d a = load_part(p, n, 0), b = load_part(p, n, 8), c = load_part(p, n, 16);
    // x: a0 a3 a6 b1 b4 b7 c2 c5; y: a1 a4 a7 b2 b5 c0 c3 c6; z: a2 a5 b0 b3 b6 c1 c4 c7.
    const __m512d xab = _mm512_permutex2var_pd(a, _mm512_setr_epi64(0, 3, 6, 9, 12, 15, 0, 0), b);
    const __m512d yab = _mm512_permutex2var_pd(a, _mm512_setr_epi64(1, 4, 7, 10, 13, 0, 0, 0), b);
    const __m512d zab = _mm512_permutex2var_pd(a, _mm512_setr_epi64(2, 5, 8, 11, 14, 0, 0, 0), b);
    out[0] = _mm512_permutex2var_pd(xab, _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 10, 13), c);
    out[1] = _mm512_permutex2var_pd(yab, _mm512_setr_epi64(0, 1, 2, 3, 4, 8, 11, 14), c);
    out[2] = _mm512_permutex2var_pd(zab, _mm512_setr_epi64(0, 1, 2, 3, 4, 9, 12, 15), c);
  } else {
    const __m512d a = load_part(p, n, 0), b = load_part(p, n, 8);
    out[0] = _mm512_permutex2var_pd(a, _mm512_setr_epi64(0, 2, 4, 6, 8, 10, 12, 14), b);
    out[1] = _mm512_permutex2var_pd(a, _mm512_setr_epi64(1, 3, 5, 7, 9, 11, 13, 15), b);
  }
}


// filter_row for 8 candidates at a time: the squared distance as filter_row
// computes it (the same operations in the same order, no FMA), the tests as a
// mask, the indices kept written by a compress-store. The list is the same,
// element for element.
template <int D>
__attribute__((target("avx512f,avx512vl"))) std::uint32_t filter_row_avx512(
    const Vec<D>& x, const Real* const* coordinate, const std::uint8_t* fluid, bool fluid_only,
    bool mirrored, Real support2, std::uint32_t b, std::uint32_t e, std::uint32_t* list,
    std::uint32_t m) {
  const __m512d x0 = _mm512_set1_pd(x[0]), x1 = _mm512_set1_pd(x[1]);
  const __m512d x2 = _mm512_set1_pd(D == 3 ? x[2] : 0.0);
  const __m512d sign = _mm512_set1_pd(D == 3 && mirrored ? -1.0 : 1.0);
  const __m512d limit = _mm512_set1_pd(support2), zero = _mm512_setzero_pd();
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (std::uint32_t k = b; k < e; k += 8) {
    const std::uint32_t left = e - k;
    const __mmask8 live = left >= 8 ? __mmask8(0xff) : __mmask8((1u << left) - 1u);
    const __m512d d0 = _mm512_sub_pd(x0, _mm512_maskz_loadu_pd(live, coordinate[0] + k));
    __m512d r2;
    if constexpr (D == 3) {
      const __m512d d1 = _mm512_sub_pd(x1, _mm512_mul_pd(sign, _mm512_maskz_loadu_pd(live, coordinate[1] + k)));
      const __m512d d2 = _mm512_sub_pd(x2, _mm512_maskz_loadu_pd(live, coordinate[2] + k));
      r2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(d0, d0), _mm512_mul_pd(d1, d1)), _mm512_mul_pd(d2, d2));
    } else {
      (void)x2;
      (void)sign;
      const __m512d d1 = _mm512_sub_pd(x1, _mm512_maskz_loadu_pd(live, coordinate[1] + k));
      r2 = _mm512_add_pd(_mm512_mul_pd(d0, d0), _mm512_mul_pd(d1, d1));
    }
    unsigned keep = _mm512_mask_cmp_pd_mask(live, r2, limit, _CMP_LT_OQ) &
                    _mm512_cmp_pd_mask(r2, zero, _CMP_NEQ_OQ);
    if (fluid_only) {
      // The 8 flags (each 0 or 1) as the bits of one byte: flag i sits at bit
      // 8 i; the product moves it to bit 56 + i, and no two partial products
      // share a bit, so nothing carries. Past e the flags are other particles'
      // (or the array's padding), masked out by live above.
      std::uint64_t flags;
      std::memcpy(&flags, fluid + k, sizeof flags);
      keep &= static_cast<unsigned>((flags * 0x0102040810204080ULL) >> 56);
    }
    const __m256i index = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(k)), lane);
    _mm256_mask_compressstoreu_epi32(list + m, static_cast<__mmask8>(keep), index);
    m += static_cast<std::uint32_t>(__builtin_popcount(keep));
  }
  return m;
}

// One field of 8 candidates into the block at m: the kept lanes, rounded to
// float, compressed to the front of a register and stored whole (the lanes
// past the kept ones are overwritten later or never read).
__attribute__((target("avx512f,avx512vl"))) inline void append_kept(float* field, std::uint32_t m,
                                                                   __mmask8 keep, __m512d v) {
  _mm256_storeu_ps(field + m, _mm256_maskz_compress_ps(keep, _mm512_maskz_cvtpd_ps(keep, v)));
}

// filter_row_avx512 and fill_block in one pass: the same squared distances
// and tests as filter_row (so the same candidates, in order), and each kept
// pair's fields formed as fill_block forms them (the same operations on the
// same doubles, then rounded to float), so the block is the same.
template <int D>
__attribute__((target("avx512f,avx512vl"))) std::uint32_t row_to_block_avx512(
    const Vec<D>& x, const PairSide<D>& a, const RowSources<D>& src, bool mirrored, Real support2,
    std::uint32_t b, std::uint32_t e, NeighbourBlock<D, float>& blk, std::uint32_t m) {
  const __m512d sign = _mm512_set1_pd(D == 3 && mirrored ? -1.0 : 1.0);
  const __m512d limit = _mm512_set1_pd(support2), zero = _mm512_setzero_pd();
  __m512d xa[D], va[D];
  for (int c = 0; c < D; ++c) {
    xa[c] = _mm512_set1_pd(x[c]);
    va[c] = _mm512_set1_pd(a.velocity[c]);
  }
  const __m512d rho_a = _mm512_set1_pd(a.density), pt_a = _mm512_set1_pd(a.pressure_term);
  const __m512d c_a = _mm512_set1_pd(a.sound_speed);
  // Local copies of every pointer: the intrinsics' stores may alias anything,
  // so pointers read through src or blk would be reloaded after each store.
  const Real* coordinate[D];
  const Real* velocity = reinterpret_cast<const Real*>(src.velocity);
  float* rab[D];
  float* vab_out[D];
  for (int c = 0; c < D; ++c) {
    coordinate[c] = src.coordinate[c];
    rab[c] = blk.rab[c];
    vab_out[c] = blk.vab[c];
  }
  const Real* density = src.density;
  const float *pressure_term = src.pressure_term, *sound = src.sound;
  const std::uint8_t* fluid_flags = src.fluid;
  float *rho_b = blk.rho_b, *rho_diff = blk.rho_diff, *rho_sum = blk.rho_sum;
  float *pressure_sum = blk.pressure_sum, *sound_sum = blk.sound_sum, *fluid_out = blk.fluid;
  for (std::uint32_t k = b; k < e; k += 8) {
    const std::uint32_t left = e - k;
    const __mmask8 live = left >= 8 ? __mmask8(0xff) : __mmask8((1u << left) - 1u);
    __m512d d[D];
    for (int c = 0; c < D; ++c) {
      const __m512d xj = _mm512_maskz_loadu_pd(live, coordinate[c] + k);
      // x - s x_j with s = -1 for the mirrored y only (s = 1 multiplies exactly).
      d[c] = (D == 3 && c == 1) ? _mm512_sub_pd(xa[c], _mm512_mul_pd(sign, xj)) : _mm512_sub_pd(xa[c], xj);
    }
    __m512d r2 = _mm512_add_pd(_mm512_mul_pd(d[0], d[0]), _mm512_mul_pd(d[1], d[1]));
    if constexpr (D == 3) r2 = _mm512_add_pd(r2, _mm512_mul_pd(d[2], d[2]));
    const __mmask8 keep = static_cast<__mmask8>(_mm512_mask_cmp_pd_mask(live, r2, limit, _CMP_LT_OQ) &
                                                _mm512_cmp_pd_mask(r2, zero, _CMP_NEQ_OQ));
    if (keep == 0) continue;  // (cheaper than storing nothing: measured)
    // The velocities from the particles' own array (D doubles each): no
    // per-axis copy (24 B per particle), and only for groups that keep a pair.
    __m512d vj[D];
    load_components<D>(velocity + D * std::size_t(k), left, vj);
    for (int c = 0; c < D; ++c) {
      append_kept(rab[c], m, keep, d[c]);
      const __m512d vab = (D == 3 && c == 1) ? _mm512_sub_pd(va[c], _mm512_mul_pd(sign, vj[c]))
                                             : _mm512_sub_pd(va[c], vj[c]);
      append_kept(vab_out[c], m, keep, vab);
    }
    const __m512d rho_j = _mm512_maskz_loadu_pd(live, density + k);
    append_kept(rho_b, m, keep, rho_j);
    append_kept(rho_diff, m, keep, _mm512_sub_pd(rho_a, rho_j));
    append_kept(rho_sum, m, keep, _mm512_add_pd(rho_a, rho_j));
    // The derived fields are floats: widened exactly, added in double as fill_block adds them.
    const __m512d pt_j = _mm512_maskz_cvtps_pd(live, _mm256_maskz_loadu_ps(live, pressure_term + k));
    const __m512d c_j = _mm512_maskz_cvtps_pd(live, _mm256_maskz_loadu_ps(live, sound + k));
    append_kept(pressure_sum, m, keep, _mm512_add_pd(pt_a, pt_j));
    append_kept(sound_sum, m, keep, _mm512_add_pd(c_a, c_j));
    // The 8 fluid flags (0 or 1; the array is padded by 8) as 1.0f or 0.0f.
    const __m128i flags = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(fluid_flags + k));
    const __m256 fluid = _mm256_cvtepi32_ps(_mm256_cvtepu8_epi32(flags));
    _mm256_storeu_ps(fluid_out + m, _mm256_maskz_compress_ps(keep, fluid));
    m += static_cast<std::uint32_t>(__builtin_popcount(keep));
  }
  return m;
}

}  // namespace

template <int D>
RowFilter<D> avx512_row_filter() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl")) return &filter_row_avx512<D>;
  return nullptr;
}
template <int D>
RowToBlock<D> avx512_row_to_block() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl")) return &row_to_block_avx512<D>;
  return nullptr;
}
#else
template <int D>
RowFilter<D> avx512_row_filter() {
  return nullptr;
}
template <int D>
RowToBlock<D> avx512_row_to_block() {
  return nullptr;
}
#endif

template RowFilter<2> avx512_row_filter<2>();
template RowFilter<3> avx512_row_filter<3>();
template RowToBlock<2> avx512_row_to_block<2>();
template RowToBlock<3> avx512_row_to_block<3>();

namespace {
std::atomic<bool> g_fused_rows{true};
}
void set_fused_rows_enabled(bool enabled) { g_fused_rows = enabled; }
bool fused_rows_enabled() { return g_fused_rows; }
}  // namespace fast_rates_detail

}  // namespace damsph
