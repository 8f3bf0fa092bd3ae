// The AVX-512 row filter and filter-and-fill of the fast CPU force loops
// (8 candidates per register, compress-stores), and the SSE2 kind tests
// that the AVX2 versions share. One source, included twice: by
// rates_simd.cpp, compiled for AVX-512 (DAMSPH_AVX512 is the target
// attribute; chosen at run time on a CPU that has it), and by
// tests/avx512_emulated.cpp, with the intrinsics emulated in portable code
// (SIMDe) and DAMSPH_AVX512 empty, so that the tests check this code against
// the scalar filter and fill_block on any CPU, also where none can run it.
//
// Included inside namespace damsph::fast_rates_detail (an anonymous one
// within it), after rates_fast.hpp and the intrinsics' declarations.
#ifndef DAMSPH_AVX512
#error "define DAMSPH_AVX512 (the target attribute, or nothing) before including rates_avx512.inl"
#endif

// Doubles p[from] ... p[from + 7] of the n that may be read, 0 past them.
DAMSPH_AVX512 inline __m512d load_part(const Real* p, std::uint32_t n, std::uint32_t from) {
  const std::uint32_t have = n > from ? n - from : 0;
  const __mmask8 mask = have >= 8 ? __mmask8(0xff) : __mmask8((1u << have) - 1u);
  return _mm512_maskz_loadu_pd(mask, p + from);
}

// The components of `left` (at most 8; lanes past it are 0) consecutive
// Vec<D> from p (D doubles each, no padding): D loads of 8 doubles, split
// by two-source permutes.
template <int D>
DAMSPH_AVX512 inline void load_components(const Real* p, std::uint32_t left, __m512d* out) {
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


// The kinds of the n <= 8 particles from k, one byte each, as 0xff where the
// particle is fluid (its kind byte is 0) and 0 elsewhere, reading none at or
// past size (the bytes past it read as not fluid). SSE2 only: callable from
// every target.
inline __m128i fluid_bytes(const ParticleKind* kind, std::uint32_t k, std::uint32_t size, unsigned n) {
  std::uint64_t bytes = ~std::uint64_t(0);
  if (k + n <= size)
    std::memcpy(&bytes, kind + k, n);
  else
    std::memcpy(&bytes, kind + k, size - k);
  return _mm_cmpeq_epi8(_mm_cvtsi64_si128(static_cast<long long>(bytes)), _mm_setzero_si128());
}
// The same as bits (bit i: particle k + i is fluid).
inline unsigned fluid_bits(const ParticleKind* kind, std::uint32_t k, std::uint32_t size, unsigned n) {
  return static_cast<unsigned>(_mm_movemask_epi8(fluid_bytes(kind, k, size, n))) & ((1u << n) - 1u);
}

// filter_row for 8 candidates at a time: the squared distance as filter_row
// computes it (the same operations in the same order, no FMA), the tests as a
// mask, the indices kept written by a compress-store. The list is the same,
// element for element.
template <int D>
DAMSPH_AVX512 std::uint32_t filter_row_avx512(
    const Vec<D>& x, const Real* const* coordinate, const ParticleKind* kind, std::uint32_t size,
    KindSelect kinds, bool mirrored, Real support2, std::uint32_t b, std::uint32_t e,
    std::uint32_t* list, std::uint32_t m) {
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
    // Past e the kinds are other particles', masked out by live above.
    if (kinds == KindSelect::Fluid) keep &= fluid_bits(kind, k, size, 8);
    const __m256i index = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(k)), lane);
    _mm256_mask_compressstoreu_epi32(list + m, static_cast<__mmask8>(keep), index);
    m += static_cast<std::uint32_t>(__builtin_popcount(keep));
  }
  return m;
}

// One field of 8 candidates into the block at m: the kept lanes, rounded to
// float, compressed to the front of a register and stored whole (the lanes
// past the kept ones are overwritten later or never read).
DAMSPH_AVX512 inline void append_kept(float* field, std::uint32_t m, __mmask8 keep, __m512d v) {
  _mm256_storeu_ps(field + m, _mm256_maskz_compress_ps(keep, _mm512_maskz_cvtpd_ps(keep, v)));
}

// filter_row_avx512 and fill_block in one pass: the same squared distances
// and tests as filter_row (so the same candidates, in order), and each kept
// pair's fields formed as fill_block forms them (the same operations on the
// same doubles, then rounded to float), so the block is the same.
template <int D, bool Indexed>
DAMSPH_AVX512 std::uint32_t row_to_block_avx512(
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
  const ParticleKind* kind = src.kind;
  const std::uint32_t size = src.size;
  float *rho_b = blk.rho_b, *rho_diff = blk.rho_diff, *rho_sum = blk.rho_sum;
  float *pressure_sum = blk.pressure_sum, *sound_b = blk.sound_b, *fluid_out = blk.fluid;
  std::uint32_t* index_out = blk.index;
  const __m256 one = _mm256_set1_ps(1.0f);
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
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
    append_kept(pressure_sum, m, keep, _mm512_add_pd(pt_a, pt_j));
    _mm256_storeu_ps(sound_b + m, _mm256_maskz_compress_ps(keep, _mm256_maskz_loadu_ps(live, sound + k)));
    // The 8 kinds as 1.0f for fluid, else 0.0f.
    const __m256 fluid = _mm256_maskz_mov_ps(static_cast<__mmask8>(fluid_bits(kind, k, size, 8)), one);
    _mm256_storeu_ps(fluid_out + m, _mm256_maskz_compress_ps(keep, fluid));
    if constexpr (Indexed) {
      const __m256i index = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(k)), lane);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(index_out + m), _mm256_maskz_compress_epi32(keep, index));
    }
    m += static_cast<std::uint32_t>(__builtin_popcount(keep));
  }
  return m;
}

// row_to_block_avx512 for each piece of append_rows_in_pieces (its setup
// per piece: not measured on an AVX-512 CPU since the AVX2 version's setup
// moved out of its rows). a's scalars written by every call, as the AVX2
// version and fill_block write them, also when no piece is appended.
template <int D, bool Indexed>
std::uint32_t rows_to_block_avx512(const Vec<D>& x, const PairSide<D>& a, const RowSources<D>& src,
                                   bool mirrored, Real support2, const CandidateRows& rows,
                                   RowsCursor& at, NeighbourBlock<D, float>& blk, std::uint32_t m) {
  blk.rho_a = static_cast<float>(a.density);
  blk.sound_a = static_cast<float>(a.sound_speed);
  return append_rows_in_pieces<NeighbourBlock<D, float>::kChunk>(
      rows, at, m, [&](std::uint32_t b, std::uint32_t e, std::uint32_t k) {
        return row_to_block_avx512<D, Indexed>(x, a, src, mirrored, support2, b, e, blk, k);
      });
}
